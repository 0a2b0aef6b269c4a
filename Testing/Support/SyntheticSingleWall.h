#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "Core/Calibration/HandEyeStation.h"
#include "Core/Calibration/SingleWallObservation.h"
#include "Core/Calibration/UltrasoundAccuracy.h"
#include "Support/RandomPoses.h"

namespace emtrust::testing {

// How the B-scan meets the wall in one view: the wall line's angle in the image (y down, so a
// positive angle falls to the right), the elevational tilt of the image plane against the wall
// normal, the line's depth at the middle column as a fraction of the image height, and where
// on the wall the view is (a spin about the wall normal and an offset along the wall). The last
// two leave the image unchanged, but change the probe's pose.
struct WallView {
  double lineAngle_rad = 0.0;
  double tilt_rad = 0.0;
  double depthFraction = 0.5;
  double spin_rad = 0.0;
  Eigen::Vector2d offset_mm = Eigen::Vector2d::Zero();
};

// A seeded single-wall ultrasound calibration setup with known truth: ImageToTip with pixel
// sizes like a laparoscopic transducer's (about 0.1–0.2 mm per pixel), and a membrane in the EM
// tracker's working volume.
struct SingleWallSetup {
  ScaledImagePose truth;
  Plane wall;  // in EmTracker
  Eigen::Vector2d imageSize_px{640.0, 480.0};

  static SingleWallSetup Make(Random& random);

  // The true TipToEmTracker that shows the wall as `view` says.
  Rigid3 TipToReference(const WallView& view) const;
  // A view with the line within ±25° (the line detector takes up to 30°), the tilt within ±35°
  // and the depth within 25–75 % of the image.
  static WallView RandomView(Random& random);

  // The wall line's points at 5 % and 95 % of the image width for a probe at `tipToReference`;
  // nullopt when the line leaves the image between them.
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> TrueLine(
      const Rigid3& tipToReference) const;

  // `views` random views, each held still for `framesPerView` frames, every frame measured with
  // the EM tracker's noise on the probe pose and Gaussian noise of `lineNoise_px` on the lines'
  // points (perpendicular to the image rows).
  std::vector<SingleWallObservation> Observations(Random& random, int views, int framesPerView,
                                                  const TrackerNoise& emNoise,
                                                  double lineNoise_px) const;

  // The paper's accuracy check: a point target in each of 5 regions of the B-scan (the middle and
  // the four quadrants), seen from each of `poses` probe poses; target pixels with
  // `targetNoise_px` of segmentation noise, probe poses with the EM noise (pass it divided by
  // √n for a pose held still and averaged over n samples), target positions true.
  std::vector<PointTargetObservation> TargetObservations(Random& random, int poses,
                                                         const TrackerNoise& emNoise,
                                                         double targetNoise_px) const;
};

}  // namespace emtrust::testing
