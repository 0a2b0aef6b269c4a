#include "Pipeline/OnlineRig.h"

#include "IO/Config/CalibrationFile.h"
#include "Vision/TelescopeRotation.h"

namespace emtrust::testing {

namespace {

Rigid3 Translation(double x, double y, double z) {
  Rigid3 t = Rigid3::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

}  // namespace

OnlineRig::OnlineRig(std::uint64_t seed) : random(seed), setup(SyntheticSetup::Make(random)) {
  settings.distrust.shaftToShaftBody = setup.shaftToShaftBody;
  settings.distrust.emTrackerToEmBody = setup.emTrackerToEmBody;
  settings.distrust.threshold = 1.0;
  settings.distrust.redundancyMethod = RedundancyMethod::kRigid;
  ScaledImagePose imageToTip;
  imageToTip.imageToTip = RandomPose(random, 30.0);
  imageToTip.spacing_mm = Eigen::Vector2d(0.4, 0.4);
  settings.imageToTip = imageToTip;
  settings.cameraToLapBody = RandomPose(random, 50.0);
  settings.camera = CameraModel::DefaultLaparoscope();
  // 100 × 80 pixels of 0.4 mm, centred on the optical axis, 80 mm away.
  imageToCamera = Translation(-20.0, -16.0, 80.0);
}

Rigid3 OnlineRig::TrueShaftToEmTracker(double time_s) const {
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(280.0, -50.0 + speed_mm_s * time_s, 0.0);
  return pose;
}

TipEstimatorSettings OnlineRig::HingeAtTheTip() const {
  TipEstimatorSettings tip;
  tip.fit.model.bendBaseToShaft = setup.tipToShaft;
  tip.fit.minimum = {-0.5, -0.5};
  tip.fit.maximum = {0.5, 0.5};
  tip.threshold_mm = 3.0;
  return tip;
}

Rigid3 OnlineRig::TrueTipToTracker(double time_s) const {
  return setup.emBodyToTracker * setup.emTrackerToEmBody * TrueShaftToEmTracker(time_s) *
         setup.tipToShaft;
}

std::vector<Message> OnlineRig::TrackingSample(double time_s) const {
  const HandEyeStation station = setup.TrueStation(TrueShaftToEmTracker(time_s));
  // The EM device stamps its samples late: what it sends now was measured emLatency_s ago.
  const Rigid3 measured = emError * TrueShaftToEmTracker(time_s - emLatency_s);
  const Rigid3 imageToTracker = TrueTipToTracker(time_s) * settings.imageToTip->imageToTip;
  Rigid3 cameraToLapBody = *settings.cameraToLapBody;
  Rigid3 telescopeToLapBody = Rigid3::Identity();
  if (settings.telescopeToLapBody) {
    telescopeToLapBody = telescopeTurn * *settings.telescopeToLapBody;
    cameraToLapBody =
        CameraToLapBodyAt({cameraToLapBody, *settings.telescopeToLapBody}, telescopeToLapBody);
  }
  const Rigid3 lapBodyToTracker =
      imageToTracker * imageToCamera.inverse() * cameraToLapBody.inverse();
  std::vector<Message> messages = {
      TransformMessage{"ShaftBodyToTracker", station.shaftBodyToTracker, time_s},
      TransformMessage{"EmBodyToTracker", station.emBodyToTracker, time_s},
      TransformMessage{"LapBodyToTracker", lapBodyToTracker, time_s},
      TransformMessage{"ShaftToEmTracker", measured, time_s},
      TransformMessage{"TipToEmTracker", measured * setup.tipToShaft, time_s}};
  if (settings.telescopeToLapBody) {
    messages.push_back(
        TransformMessage{"TelescopeToTracker", lapBodyToTracker * telescopeToLapBody, time_s});
  }
  return messages;
}

ImageMessage OnlineRig::BScan(double time_s, int width, int height, std::uint8_t gray) const {
  ImageMessage image;
  image.deviceName = settings.ultrasoundImageName;
  image.timestamp_s = time_s;
  image.width = width;
  image.height = height;
  image.pixels.assign(static_cast<std::size_t>(width) * height, gray);
  return image;
}

ImageMessage OnlineRig::VideoFrame(double time_s, int width, int height, std::uint8_t gray) const {
  ImageMessage image;
  image.deviceName = settings.videoImageName;
  image.timestamp_s = time_s;
  image.format = PixelFormat::kRgb8;
  image.width = width;
  image.height = height;
  image.pixels.assign(static_cast<std::size_t>(width) * height * 3, gray);
  return image;
}

void SceneRecord::SetTransform(std::string_view name, const Rigid3& transform, double) {
  transforms[std::string(name)] = transform;
}

void SceneRecord::SetScalar(std::string_view name, double value, double) {
  scalars[std::string(name)] = value;
}

void SceneRecord::SetState(TrustState state, std::string_view reason, double time_s) {
  states.push_back({state, std::string(reason), time_s});
}

void SceneRecord::SetImage(std::string_view name, const SceneImage& image) {
  Image& kept = images[std::string(name)];
  kept.header = image;
  const std::size_t bytes =
      static_cast<std::size_t>(image.width) * image.height * ComponentCount(image.format);
  kept.pixels.assign(image.pixels, image.pixels + bytes);
  kept.header.pixels = kept.pixels.data();
}

PlusConfiguration RigCalibrationFile(const OnlineRig& rig, bool withCamera) {
  EMTrustCalibration calibration;
  calibration.shaftToShaftBody = rig.settings.distrust.shaftToShaftBody;
  calibration.emTrackerToEmBody = rig.settings.distrust.emTrackerToEmBody;
  calibration.distrustThreshold = rig.settings.distrust.threshold;
  calibration.redundancyMethod = rig.settings.distrust.redundancyMethod;
  if (withCamera) {
    calibration.imageToTip = rig.settings.imageToTip->Matrix();
    calibration.cameraToLapBody = rig.settings.cameraToLapBody;
    const CameraModel& camera = *rig.settings.camera;
    CameraIntrinsics intrinsics;
    intrinsics.width_px = camera.width_px();
    intrinsics.height_px = camera.height_px();
    intrinsics.focalLength_px = {camera.fx_px(), camera.fy_px()};
    intrinsics.principalPoint_px = {camera.cx_px(), camera.cy_px()};
    const LensDistortion& d = camera.distortion();
    intrinsics.distortion = {d.k1, d.k2, d.p1, d.p2, d.k3};
    calibration.camera = intrinsics;
  }
  PlusConfiguration configuration =
      PlusConfiguration::Parse("<PlusConfiguration version=\"2.1\"/>", "rig.xml");
  WriteCalibration(calibration, &configuration);
  return configuration;
}

}  // namespace emtrust::testing
