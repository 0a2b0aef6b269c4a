#include "Support/SyntheticRecording.h"

#include <cmath>

namespace emtrust::testing {
namespace {

SyntheticFrame MeasureFrame(const SyntheticSetup& setup, Random& random, double time_s,
                            const Rigid3& shaftToEmTracker, const Rigid3& tipToShaft,
                            const SyntheticDistortion& distortion) {
  SyntheticFrame frame;
  frame.time_s = time_s;
  const Rigid3 emTrackerToTracker = setup.emBodyToTracker * setup.emTrackerToEmBody;
  const Rigid3 tipTrueToEmTracker = shaftToEmTracker * tipToShaft;
  frame.measured = setup.NoisyStation(random, shaftToEmTracker);
  frame.measured.shaftToEmTracker =
      distortion.Distort(Perturb(random, shaftToEmTracker, setup.emNoise));
  frame.tipToEmTracker = distortion.Distort(Perturb(random, tipTrueToEmTracker, setup.emNoise));
  frame.shaftTrueToTracker = emTrackerToTracker * shaftToEmTracker;
  frame.tipTrueToTracker = emTrackerToTracker * tipTrueToEmTracker;
  frame.tipError_mm =
      (frame.tipToEmTracker.translation() - tipTrueToEmTracker.translation()).norm();
  return frame;
}

Rigid3 TipToShaft(double bend_rad) {
  // The tip sensor sits 25 mm ahead of the shaft sensor; the tip bends about the shaft's x axis
  // at a joint 10 mm ahead of the shaft sensor.
  Rigid3 joint = Rigid3::Identity();
  joint.translation() = Eigen::Vector3d(0.0, 0.0, 10.0);
  Rigid3 bend = Rigid3::Identity();
  bend.linear() = Eigen::AngleAxisd(bend_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Rigid3 ahead = Rigid3::Identity();
  ahead.translation() = Eigen::Vector3d(0.0, 0.0, 15.0);
  return joint * bend * ahead;
}

Rigid3 SweepPose(const SyntheticSetup& setup, double t) {
  const Eigen::Vector3d centre = 0.5 * (setup.volume.min_mm + setup.volume.max_mm);
  const Eigen::Vector3d amplitude = 0.35 * (setup.volume.max_mm - setup.volume.min_mm);
  Rigid3 pose = Rigid3::Identity();
  pose.translation() = centre + Eigen::Vector3d(amplitude.x() * std::sin(0.31 * t),
                                                amplitude.y() * std::sin(0.23 * t + 1.0),
                                                amplitude.z() * std::sin(0.17 * t + 2.0));
  const Eigen::Matrix3d reference =
      Eigen::AngleAxisd(-kPi / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.linear() = Eigen::AngleAxisd(0.5 * std::sin(0.29 * t), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(0.4 * std::sin(0.37 * t + 0.5), Eigen::Vector3d::UnitY()) *
                  reference;
  return pose;
}

// The metal present at time t near a transducer at `shaft` (EmTracker coordinates).
SyntheticDistortion MetalAt(double t, const Rigid3& shaft, std::string* label) {
  const int segment = static_cast<int>(t / 10.0) % 3;
  if (segment == 0) {
    *label = "none";
    return SyntheticDistortion();
  }
  if (segment == 1) {
    *label = "static";
    DistortionSource plate;
    plate.position_mm = Eigen::Vector3d(280.0, 0.0, -190.0);
    plate.translationAt50mm_mm = 100.0;
    plate.rotationAt50mm_deg = 25.0;
    plate.rotationAxis = Eigen::Vector3d(1.0, 0.3, 0.0);
    return SyntheticDistortion({plate});
  }
  *label = "dynamic";
  // The rod comes to within 20 mm of the shaft sensor at the segment's middle and leaves again.
  const double phase = std::fmod(t, 10.0) / 10.0;
  const double distance_mm = 20.0 + 180.0 * std::abs(2.0 * phase - 1.0);
  DistortionSource rod;
  rod.position_mm = shaft.translation() + shaft.linear() * Eigen::Vector3d(distance_mm, 0.0, 12.0);
  rod.translationAt50mm_mm = 1.0;
  rod.rotationAt50mm_deg = 0.4;
  rod.rotationAxis = shaft.linear() * Eigen::Vector3d(0.0, 1.0, 0.2);
  return SyntheticDistortion({rod});
}

}  // namespace

std::vector<SyntheticFrame> MakeCalibrationFrames(const SyntheticSetup& setup, Random& random,
                                                  int stations, double maxRotation_rad) {
  std::vector<SyntheticFrame> frames;
  frames.reserve(stations);
  for (int i = 0; i < stations; ++i) {
    const Rigid3 shaft = setup.RandomShaftToEmTracker(random, maxRotation_rad);
    frames.push_back(
        MeasureFrame(setup, random, 1.0 + i, shaft, setup.tipToShaft, SyntheticDistortion()));
  }
  return frames;
}

std::vector<SyntheticFrame> MakeFreehandFrames(const SyntheticSetup& setup, Random& random,
                                               double duration_s, double rate_Hz) {
  std::vector<SyntheticFrame> frames;
  const int count = static_cast<int>(duration_s * rate_Hz);
  frames.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double t = i / rate_Hz;
    const Rigid3 shaft = SweepPose(setup, t);
    std::string label;
    const SyntheticDistortion metal = MetalAt(t, shaft, &label);
    SyntheticFrame frame = MeasureFrame(setup, random, t, shaft,
                                        TipToShaft(RadFromDeg(40.0) * std::sin(0.41 * t)), metal);
    frame.distortion = label;
    if (std::fmod(t, 15.0) >= 14.5) frame.shaftBodyStatus = TransformStatus::kOutOfView;
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace emtrust::testing
