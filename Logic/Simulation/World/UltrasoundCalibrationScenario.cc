#include "Simulation/World/UltrasoundCalibrationScenario.h"

#include "Simulation/World/ScenarioGeometry.h"
#include "Simulation/World/StationScenario.h"

namespace emtrust::world {
namespace {

constexpr int kCalibrationPoses = 40;
constexpr int kCheckPosesPerRegion = 4;
constexpr double kHold_s = 0.5;
constexpr double kMove_s = 0.5;

// The membrane lies flat in the middle of the working volume, facing up (+z, away from the
// table); the bead hangs beside it, 60 mm off to the side so that no calibration pose (whose
// image reaches at most 41 mm from the membrane point it is centred on) ever shows it.
struct CalibrationPhantom {
  Eigen::Vector3d membranePoint_mm;
  Eigen::Vector3d membraneNormal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d bead_mm;
};

CalibrationPhantom PhantomFor(const WorldConfig& config) {
  const Eigen::Vector3d centre_mm = 0.5 * (config.volume.min_mm + config.volume.max_mm);
  CalibrationPhantom phantom;
  phantom.membranePoint_mm = centre_mm - Eigen::Vector3d(0.0, 0.0, 60.0);
  phantom.bead_mm = centre_mm + Eigen::Vector3d(0.0, 60.0, -35.0);
  return phantom;
}

// The Image frame's orientation in EmTracker: depth (image y) straight down, lateral (image x)
// turned by `turn_rad` about the vertical, then tilted out of the image plane (about image x)
// and in it (about image z).
Eigen::Matrix3d LookingDown(double turn_rad, double outOfPlane_rad, double inPlane_rad) {
  Eigen::Matrix3d down;
  down.col(0) = Eigen::Vector3d::UnitX();
  down.col(1) = -Eigen::Vector3d::UnitZ();
  down.col(2) = down.col(0).cross(down.col(1));
  return Eigen::AngleAxisd(turn_rad, Eigen::Vector3d::UnitZ()) * down *
         Eigen::AngleAxisd(outOfPlane_rad, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(inPlane_rad, Eigen::Vector3d::UnitZ());
}

// The station that puts pixel (u, v) of the B-scan, with the image turned by `imageRotation`,
// on `point_mm`: the transducer straight, the laparoscope parked above.
Station StationShowing(const WorldConfig& config, const Eigen::Matrix3d& imageRotation,
                       const Eigen::Vector2d& pixel, const Eigen::Vector3d& point_mm,
                       const char* phase) {
  const UltrasoundGeometry& us = config.ultrasound;
  Rigid3 imageToEmTracker = Rigid3::Identity();
  imageToEmTracker.linear() = imageRotation;
  const Eigen::Vector3d inImage_mm(pixel.x() * us.pixelSpacing_mm.x(),
                                   pixel.y() * us.pixelSpacing_mm.y(), 0.0);
  imageToEmTracker.translation() = point_mm - imageRotation * inImage_mm;
  const Rigid3 tipToEmTracker = imageToEmTracker * us.imageToTipRigid.inverse();
  Station station;
  station.hold_s = kHold_s;
  station.scene.shaftToEmTracker =
      tipToEmTracker * TipToShaft(config.transducer, Steering{}).inverse();
  station.scene.lapBodyToTracker =
      LaparoscopeAt(config, station.scene, Eigen::Vector3d(0.3, 0.2, 1.0), 150.0);
  station.scene.phase = phase;
  return station;
}

Station CalibrationStation(const WorldConfig& config, const CalibrationPhantom& phantom,
                           Random& random) {
  const Eigen::Matrix3d rotation =
      LookingDown(Uniform(random, -kPi, kPi), RadFromDeg(Uniform(random, -30.0, 30.0)),
                  RadFromDeg(Uniform(random, -20.0, 20.0)));
  const UltrasoundGeometry& us = config.ultrasound;
  // The centre column meets the membrane at 30–70 % depth, somewhere within 20 mm of its point.
  const Eigen::Vector2d pixel(0.5 * (us.width_px - 1), Uniform(random, 0.3, 0.7) * us.height_px);
  const Eigen::Vector3d onMembrane_mm =
      phantom.membranePoint_mm +
      Eigen::Vector3d(Uniform(random, -20.0, 20.0), Uniform(random, -20.0, 20.0), 0.0);
  return StationShowing(config, rotation, pixel, onMembrane_mm, "calibration");
}

// The bead in image region `region`: 0 the centre, 1–4 the quadrants' centres, ±5 % jitter.
Station CheckStation(const WorldConfig& config, const CalibrationPhantom& phantom, int region,
                     Random& random) {
  static const double kRegion[5][2] = {
      {0.5, 0.5}, {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
  const UltrasoundGeometry& us = config.ultrasound;
  const Eigen::Vector2d pixel((kRegion[region][0] + Uniform(random, -0.05, 0.05)) * us.width_px,
                              (kRegion[region][1] + Uniform(random, -0.05, 0.05)) * us.height_px);
  const Eigen::Matrix3d rotation =
      LookingDown(Uniform(random, -kPi, kPi), RadFromDeg(Uniform(random, -15.0, 15.0)),
                  RadFromDeg(Uniform(random, -15.0, 15.0)));
  return StationShowing(config, rotation, pixel, phantom.bead_mm, "check");
}

class UltrasoundCalibrationScenario : public StationScenario {
 public:
  UltrasoundCalibrationScenario(std::vector<Station> stations, const CalibrationPhantom& phantom,
                                std::optional<double> duration_s)
      : StationScenario(std::move(stations), kMove_s, false, duration_s) {
    phantom_.planes.push_back({phantom.membranePoint_mm, phantom.membraneNormal});
    phantom_.targets.push_back({phantom.bead_mm, 1.5});
  }
  UltrasoundPhantom PhantomInEmTracker() const override { return phantom_; }

 private:
  UltrasoundPhantom phantom_;
};

}  // namespace

std::unique_ptr<Scenario> MakeUltrasoundCalibrationScenario(const WorldConfig& config,
                                                            Random& random,
                                                            std::optional<double> duration_s) {
  const CalibrationPhantom phantom = PhantomFor(config);
  std::vector<Station> stations;
  for (int i = 0; i < kCalibrationPoses; ++i) {
    stations.push_back(CalibrationStation(config, phantom, random));
  }
  for (int i = 0; i < 5 * kCheckPosesPerRegion; ++i) {
    stations.push_back(CheckStation(config, phantom, i % 5, random));
  }
  return std::make_unique<UltrasoundCalibrationScenario>(std::move(stations), phantom, duration_s);
}

}  // namespace emtrust::world
