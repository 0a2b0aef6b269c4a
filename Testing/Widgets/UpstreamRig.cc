#include "UpstreamRig.h"

#include <QCoreApplication>
#include <QThread>

#include "IO/Config/CalibrationFile.h"

namespace emtrust::testing {

namespace {

// Any free port, and room for a whole burst: what a test sends must all arrive.
IgtlServerOptions AnyPort() {
  IgtlServerOptions options;
  options.port = 0;
  options.maxQueuedPerClient = 1 << 14;
  return options;
}

}  // namespace

UpstreamRig::UpstreamRig() : server(AnyPort()) { server.Start(); }

namespace {

EMTrustCalibration RigCalibration(const OnlineRig& rig) {
  EMTrustCalibration calibration;
  calibration.shaftToShaftBody = rig.settings.distrust.shaftToShaftBody;
  calibration.emTrackerToEmBody = rig.settings.distrust.emTrackerToEmBody;
  calibration.distrustThreshold = rig.settings.distrust.threshold;
  calibration.rotationWeight_mmPerDeg = rig.settings.distrust.rotationWeight_mmPerDeg;
  calibration.redundancyMethod = rig.settings.distrust.redundancyMethod;
  return calibration;
}

}  // namespace

PlusConfiguration UpstreamRig::Calibration() const {
  PlusConfiguration configuration;
  WriteCalibration(RigCalibration(rig), &configuration);
  return configuration;
}

PlusConfiguration UpstreamRig::CalibrationWithBending() const {
  EMTrustCalibration calibration = RigCalibration(rig);
  const TipEstimatorSettings hinge = rig.HingeAtTheTip();
  BendingCalibrationRecord bending;
  bending.model = hinge.fit.model;
  bending.minimum = hinge.fit.minimum;
  bending.maximum = hinge.fit.maximum;
  bending.tipDistrustThreshold_mm = hinge.threshold_mm;
  calibration.bending = bending;
  PlusConfiguration configuration;
  WriteCalibration(calibration, &configuration);
  return configuration;
}

bool UpstreamRig::Send(double from_s, double duration_s) {
  const bool connected =
      server.WaitFor([](const IgtlServerStats& stats) { return stats.connectedClients > 0; },
                     std::chrono::milliseconds(10000));
  if (!connected) return false;
  constexpr double kSample_s = 0.025;
  for (double t = from_s; t < from_s + duration_s - 1e-9; t += kSample_s) {
    for (const Message& message : rig.TrackingSample(t)) server.Broadcast(message);
  }
  return true;
}

bool WaitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(5);
  }
  return true;
}

}  // namespace emtrust::testing
