#include "Pipeline/OnlineSettings.h"

namespace emtrust {

CameraModel CameraModelOf(const CameraIntrinsics& c) {
  const LensDistortion distortion{c.distortion[0], c.distortion[1], c.distortion[2],
                                  c.distortion[3], c.distortion[4]};
  return CameraModel(c.width_px, c.height_px, c.focalLength_px.x(), c.focalLength_px.y(),
                     c.principalPoint_px.x(), c.principalPoint_px.y(), distortion);
}

OnlineSettings ReadOnlineSettings(const PlusConfiguration& configuration,
                                  const std::string& source) {
  const EMTrustCalibration calibration = ReadCalibration(configuration);
  OnlineSettings settings;
  settings.distrust = MakeDistrustSettings(calibration, source);
  settings.tip = MakeTipEstimatorSettings(calibration);
  settings.distrust.opticalTimeOffset_s =
      configuration.DeviceTimeOffset_s(devices::kOptical).value_or(0.0);
  settings.emTimeOffset_s = configuration.DeviceTimeOffset_s(devices::kEm).value_or(0.0);
  settings.ultrasoundTimeOffset_s =
      configuration.DeviceTimeOffset_s(devices::kUltrasound).value_or(0.0);
  settings.videoTimeOffset_s = configuration.DeviceTimeOffset_s(devices::kVideo).value_or(0.0);
  if (calibration.imageToTip) {
    settings.imageToTip =
        ScaledImagePose::FromMatrix(*calibration.imageToTip, source + ": ImageToTip");
  }
  settings.cameraToLapBody = calibration.cameraToLapBody;
  settings.telescopeToLapBody = calibration.telescopeToLapBody;
  if (calibration.camera) settings.camera = CameraModelOf(*calibration.camera);
  return settings;
}

}  // namespace emtrust
