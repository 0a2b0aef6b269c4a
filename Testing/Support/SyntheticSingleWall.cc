#include "Support/SyntheticSingleWall.h"

#include <cmath>

#include "Support/SyntheticSetup.h"

namespace emtrust::testing {
namespace {

constexpr double kLineEnds[] = {0.05, 0.95};  // of the image width

// The wall's unit normal in the image frame for a view (pointing from the wall to the probe,
// i.e. up the image): perpendicular to the line direction (cos a, sin a) in the image plane,
// tilted out of it by the elevational tilt.
Eigen::Vector3d NormalInImage(const WallView& view) {
  return Eigen::Vector3d(std::sin(view.lineAngle_rad) * std::cos(view.tilt_rad),
                         -std::cos(view.lineAngle_rad) * std::cos(view.tilt_rad),
                         std::sin(view.tilt_rad));
}

}  // namespace

SingleWallSetup SingleWallSetup::Make(Random& random) {
  SingleWallSetup setup;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // The image plane near the tip sensor, its top edge a few mm away, its axes turned at random.
  setup.truth.imageToTip.linear() = RandomRotation(random);
  setup.truth.imageToTip.translation() =
      Eigen::Vector3d(-30.0 + 10.0 * unit(random), 8.0 + 6.0 * unit(random), 5.0 * unit(random));
  setup.truth.spacing_mm = Eigen::Vector2d(0.10 + 0.08 * unit(random), 0.10 + 0.08 * unit(random));
  // A membrane across the middle of the working volume (x 200–360 mm), its normal within 30° of
  // the transmitter's −x axis.
  setup.wall.normal =
      (RandomRotationUpTo(random, 30.0 * kPi / 180.0) * -Eigen::Vector3d::UnitX()).normalized();
  setup.wall.distance_mm = setup.wall.normal.dot(Eigen::Vector3d(300.0, 0.0, 0.0));
  return setup;
}

WallView SingleWallSetup::RandomView(Random& random) {
  std::uniform_real_distribution<double> symmetric(-1.0, 1.0);
  WallView view;
  view.lineAngle_rad = 25.0 * kPi / 180.0 * symmetric(random);
  view.tilt_rad = 35.0 * kPi / 180.0 * symmetric(random);
  view.depthFraction = 0.5 + 0.25 * symmetric(random);
  view.spin_rad = kPi * symmetric(random);
  view.offset_mm = 60.0 * Eigen::Vector2d(symmetric(random), symmetric(random));
  return view;
}

Rigid3 SingleWallSetup::TipToReference(const WallView& view) const {
  // ImageToReference: the view's normal onto the wall's, then the spin about it, then a shift
  // that puts the middle column's line point on the wall at the chosen place.
  const Eigen::Matrix3d toWall =
      Eigen::AngleAxisd(view.spin_rad, wall.normal).toRotationMatrix() *
      Eigen::Quaterniond::FromTwoVectors(NormalInImage(view), wall.normal).toRotationMatrix();
  const Eigen::Vector3d lineCentre_mm(0.5 * imageSize_px.x() * truth.spacing_mm.x(),
                                      view.depthFraction * imageSize_px.y() * truth.spacing_mm.y(),
                                      0.0);
  const Eigen::Matrix3d along =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), wall.normal).toRotationMatrix();
  const Eigen::Vector3d onWall = wall.distance_mm * wall.normal +
                                 along.col(0) * view.offset_mm.x() +
                                 along.col(1) * view.offset_mm.y();
  Rigid3 imageToReference = Rigid3::Identity();
  imageToReference.linear() = toWall;
  imageToReference.translation() = onWall - toWall * lineCentre_mm;
  return imageToReference * truth.imageToTip.inverse();
}

std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> SingleWallSetup::TrueLine(
    const Rigid3& tipToReference) const {
  const Rigid3 imageToReference = tipToReference * truth.imageToTip;
  const Eigen::Vector3d n = imageToReference.linear().transpose() * wall.normal;
  const double c = wall.distance_mm - wall.normal.dot(imageToReference.translation());
  // n_x s_x u + n_y s_y v = c on the image plane (z = 0).
  if (std::abs(n.y()) < 1e-9) return std::nullopt;
  Eigen::Vector2d ends[2];
  for (int k = 0; k < 2; ++k) {
    const double u = kLineEnds[k] * imageSize_px.x();
    const double v = (c - n.x() * truth.spacing_mm.x() * u) / (n.y() * truth.spacing_mm.y());
    if (v < 0.0 || v > imageSize_px.y()) return std::nullopt;
    ends[k] = Eigen::Vector2d(u, v);
  }
  return std::make_pair(ends[0], ends[1]);
}

std::vector<SingleWallObservation> SingleWallSetup::Observations(Random& random, int views,
                                                                 int framesPerView,
                                                                 const TrackerNoise& emNoise,
                                                                 double lineNoise_px) const {
  std::normal_distribution<double> lineNoise(0.0, lineNoise_px);
  std::vector<SingleWallObservation> observations;
  int viewsMade = 0;
  while (viewsMade < views) {
    const Rigid3 truePose = TipToReference(RandomView(random));
    const auto line = TrueLine(truePose);
    if (!line) continue;
    ++viewsMade;
    for (int frame = 0; frame < framesPerView; ++frame) {
      SingleWallObservation o;
      o.tipToReference = Perturb(random, truePose, emNoise);
      o.first_px = line->first + Eigen::Vector2d(0.0, lineNoise(random));
      o.last_px = line->second + Eigen::Vector2d(0.0, lineNoise(random));
      observations.push_back(o);
    }
  }
  return observations;
}

std::vector<PointTargetObservation> SingleWallSetup::TargetObservations(
    Random& random, int poses, const TrackerNoise& emNoise, double targetNoise_px) const {
  const Eigen::Vector2d regions[] = {
      {0.50, 0.50}, {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
  std::normal_distribution<double> pixelNoise(0.0, targetNoise_px);
  std::vector<PointTargetObservation> targets;
  for (int pose = 0; pose < poses; ++pose) {
    const Rigid3 truePose = TipToReference(RandomView(random));
    for (const Eigen::Vector2d& region : regions) {
      const Eigen::Vector2d pixel = region.cwiseProduct(imageSize_px);
      PointTargetObservation target;
      target.targetInReference_mm = truePose * truth.PixelToTip(pixel);
      target.tipToReference = Perturb(random, truePose, emNoise);
      target.target_px = pixel + Eigen::Vector2d(pixelNoise(random), pixelNoise(random));
      targets.push_back(target);
    }
  }
  return targets;
}

}  // namespace emtrust::testing
