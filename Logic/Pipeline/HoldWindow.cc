#include "Pipeline/HoldWindow.h"

#include <cmath>

namespace emtrust {
namespace {

constexpr double kSigmas = 3.0;
constexpr std::size_t kInitialCapacity = 64;  // 1.6 s of a 40 Hz EM tracker

// A sum of poses for their mean: quaternions turned into the hemisphere of a reference first,
// so that q and −q, the same rotation, add up instead of cancelling.
struct PoseSum {
  Eigen::Vector4d rotation = Eigen::Vector4d::Zero();
  Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();
  int count = 0;

  void Add(const Eigen::Quaterniond& q, const Eigen::Vector3d& t_mm,
           const Eigen::Quaterniond& reference) {
    rotation += (q.dot(reference) < 0.0 ? -1.0 : 1.0) * q.coeffs();
    translation_mm += t_mm;
    ++count;
  }
  Eigen::Quaterniond MeanRotation() const { return Eigen::Quaterniond(rotation.normalized()); }
  Eigen::Vector3d MeanTranslation_mm() const { return translation_mm / count; }
  Rigid3 Mean() const { return MakeRigid(MeanRotation(), MeanTranslation_mm()); }
};

PoseSum operator+(PoseSum a, const PoseSum& b) {
  a.rotation += b.rotation;
  a.translation_mm += b.translation_mm;
  a.count += b.count;
  return a;
}

double AngleBetween_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return DegFromRad(2.0 * std::atan2(d.vec().norm(), std::abs(d.w())));
}

// One sample's noise of ShaftBodyToEmBody = EmBodyToTracker⁻¹ · ShaftBodyToTracker: both
// bodies' position noise, and the transmitter body's orientation noise swinging the shaft body
// round it at the distance between the two.
TrackerNoise RelativeNoise(const TrackerNoise& optical, double distance_mm) {
  const double swing_mm = RadFromDeg(optical.rotation_deg) * distance_mm;
  return {std::sqrt(2.0 * optical.position_mm * optical.position_mm + swing_mm * swing_mm),
          std::sqrt(2.0) * optical.rotation_deg};
}

}  // namespace

HoldWindow::HoldWindow(double hold_s, const StillLimits& limits)
    : hold_s_(hold_s), limits_(limits), ring_(kInitialCapacity) {}

const HoldWindow::Sample& HoldWindow::Nth(std::size_t index) const {
  return ring_[(begin_ + index) % ring_.size()];
}

double HoldWindow::newestTime_s() const { return count_ == 0 ? 0.0 : Nth(count_ - 1).time_s; }

double HoldWindow::heldFor_s() const { return count_ == 0 ? 0.0 : newestTime_s() - runStart_s_; }

void HoldWindow::Clear() {
  begin_ = 0;
  count_ = 0;
}

void HoldWindow::DropOldest() {
  begin_ = (begin_ + 1) % ring_.size();
  --count_;
}

void HoldWindow::Add(double time_s, const HandEyeStation& poses) {
  if (count_ == ring_.size()) {
    std::vector<Sample> larger;
    larger.reserve(2 * ring_.size());
    for (std::size_t i = 0; i < count_; ++i) larger.push_back(Nth(i));
    larger.resize(2 * ring_.size());
    ring_.swap(larger);
    begin_ = 0;
  }
  Sample& sample = ring_[(begin_ + count_) % ring_.size()];
  const Rigid3 relative = ShaftBodyToEmBody(poses);
  sample = Sample{time_s,
                  poses,
                  Eigen::Quaterniond(relative.linear()),
                  relative.translation(),
                  Eigen::Quaterniond(poses.shaftToEmTracker.linear()),
                  poses.shaftToEmTracker.translation()};
  if (count_ == 0) runStart_s_ = time_s;
  ++count_;
  while (count_ > 1 && Nth(0).time_s < time_s - hold_s_) DropOldest();
  while (count_ > 1 && !Still()) {
    DropOldest();
    runStart_s_ = Nth(0).time_s;
  }
}

bool HoldWindow::StreamStill(Eigen::Quaterniond Sample::*rotation,
                             Eigen::Vector3d Sample::*translation_mm,
                             const TrackerNoise& noise) const {
  const Eigen::Quaterniond& reference = Nth(0).*rotation;
  const std::size_t half = count_ / 2;
  PoseSum halves[2];
  for (std::size_t i = 0; i < count_; ++i) {
    halves[i >= half].Add(Nth(i).*rotation, Nth(i).*translation_mm, reference);
  }
  // The standard deviation of the difference of the halves' means, in samples' deviations.
  const double drift = std::sqrt(1.0 / halves[0].count + 1.0 / halves[1].count);
  const double driftLimit_mm = limits_.motion_mm + kSigmas * drift * noise.position_mm;
  const double driftLimit_deg = limits_.motion_deg + kSigmas * drift * noise.rotation_deg;
  if ((halves[1].MeanTranslation_mm() - halves[0].MeanTranslation_mm()).norm() > driftLimit_mm ||
      AngleBetween_deg(halves[0].MeanRotation(), halves[1].MeanRotation()) > driftLimit_deg) {
    return false;
  }
  const PoseSum all = halves[0] + halves[1];
  const Eigen::Quaterniond meanRotation = all.MeanRotation();
  const Eigen::Vector3d meanTranslation_mm = all.MeanTranslation_mm();
  const double jerkLimit_mm = limits_.motion_mm + kSigmas * noise.position_mm;
  const double jerkLimit_deg = limits_.motion_deg + kSigmas * noise.rotation_deg;
  for (std::size_t i = 0; i < count_; ++i) {
    if ((Nth(i).*translation_mm - meanTranslation_mm).norm() > jerkLimit_mm ||
        AngleBetween_deg(meanRotation, Nth(i).*rotation) > jerkLimit_deg) {
      return false;
    }
  }
  return true;
}

bool HoldWindow::Still() const {
  const double distance_mm = Nth(count_ - 1).relativeTranslation_mm.norm();
  return StreamStill(&Sample::relativeRotation, &Sample::relativeTranslation_mm,
                     RelativeNoise(limits_.opticalNoise, distance_mm)) &&
         StreamStill(&Sample::emRotation, &Sample::emTranslation_mm, limits_.emNoise);
}

HandEyeStation HoldWindow::Mean() const {
  PoseSum shaftBody, emBody, shaftSensor;
  const HandEyeStation& reference = Nth(0).poses;
  const auto add = [](PoseSum& sum, const Rigid3& pose, const Rigid3& referencePose) {
    sum.Add(Eigen::Quaterniond(pose.linear()), pose.translation(),
            Eigen::Quaterniond(referencePose.linear()));
  };
  for (std::size_t i = 0; i < count_; ++i) {
    const HandEyeStation& poses = Nth(i).poses;
    add(shaftBody, poses.shaftBodyToTracker, reference.shaftBodyToTracker);
    add(emBody, poses.emBodyToTracker, reference.emBodyToTracker);
    add(shaftSensor, poses.shaftToEmTracker, reference.shaftToEmTracker);
  }
  return HandEyeStation{shaftBody.Mean(), emBody.Mean(), shaftSensor.Mean()};
}

std::vector<HandEyeStation> HoldWindow::Samples() const {
  std::vector<HandEyeStation> samples;
  samples.reserve(count_);
  for (std::size_t i = 0; i < count_; ++i) samples.push_back(Nth(i).poses);
  return samples;
}

}  // namespace emtrust
