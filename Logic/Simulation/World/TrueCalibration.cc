#include "Simulation/World/TrueCalibration.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "Core/Tracking/Distrust.h"
#include "Simulation/World/BendingTip.h"
#include "Simulation/World/ScenarioGeometry.h"

namespace emtrust::world {

double NoiseDistrustThreshold(const WorldConfig& config, double falseAlarmRate, int samples) {
  Random random(20080501);
  std::vector<double> distrust;
  distrust.reserve(std::size_t(samples));
  for (int i = 0; i < samples; ++i) {
    const Rigid3 shaftToEmTracker = RandomShaftPose(random, config, RadFromDeg(60.0));
    const Rigid3 shaftToTracker = config.EmTrackerToTracker() * shaftToEmTracker;
    const Rigid3 shaftBody =
        Noisy(random, shaftToTracker * config.shaftToShaftBody.inverse(), config.opticalNoise);
    const Rigid3 emBody = Noisy(random, config.emBodyToTracker, config.opticalNoise);
    const Rigid3 shaft = Noisy(random, shaftToEmTracker, config.emNoise);
    distrust.push_back(
        DistrustOfLoop(DistrustLoop(config.shaftToShaftBody, config.emTrackerToEmBody, shaftBody,
                                    emBody, shaft))
            .value);
  }
  const double rank = std::ceil((1.0 - falseAlarmRate) * samples) - 1.0;
  const std::size_t k = std::size_t(std::clamp(rank, 0.0, double(samples - 1)));
  std::nth_element(distrust.begin(), distrust.begin() + long(k), distrust.end());
  return distrust[k];
}

EMTrustCalibration TrueCalibration(const WorldConfig& config, double falseAlarmRate) {
  EMTrustCalibration calibration;
  calibration.shaftToShaftBody = config.shaftToShaftBody;
  calibration.emTrackerToEmBody = config.emTrackerToEmBody;
  calibration.shaftToShaftBodyError_mm = 0.0;
  calibration.emTrackerToEmBodyError_mm = 0.0;
  calibration.distrustThreshold = NoiseDistrustThreshold(config, falseAlarmRate);
  const TipAxis axis = TrueTipAxis(config.transducer);
  calibration.tipAxisBase_mm = axis.base_mm;
  calibration.tipAxisDirection = axis.direction;
  calibration.imageToTip = config.ultrasound.ImageToTip();
  calibration.cameraToLapBody = config.laparoscope.cameraToLapBody;
  calibration.telescopeToLapBody = config.laparoscope.telescopeToLapBody;  // the angle-0 reference
  calibration.tipToTipBody = config.transducer.tipToTipBody;
  calibration.tipToTipBodyError_mm = 0.0;
  CameraIntrinsics camera;
  camera.width_px = config.laparoscope.width_px;
  camera.height_px = config.laparoscope.height_px;
  camera.focalLength_px = config.laparoscope.focalLength_px;
  camera.principalPoint_px = config.laparoscope.principalPoint_px;
  camera.distortion = config.laparoscope.distortion;
  calibration.camera = camera;
  return calibration;
}

void WriteTrueCalibration(const WorldConfig& config, double falseAlarmRate,
                          PlusConfiguration* configuration) {
  WriteCalibration(TrueCalibration(config, falseAlarmRate), configuration);
  // A PLUS device's LocalTimeOffsetSec is added to its timestamps: minus the latency puts them
  // back on the true time.
  configuration->SetDeviceTimeOffset_s(kOpticalDeviceId, -config.opticalClock.latency_s);
  configuration->SetDeviceTimeOffset_s(kEmDeviceId, -config.emClock.latency_s);
  configuration->SetDeviceTimeOffset_s(kUltrasoundDeviceId, -config.ultrasound.clock.latency_s);
}

}  // namespace emtrust::world
