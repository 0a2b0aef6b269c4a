#include "Scene/SceneShapes.h"

#include <algorithm>
#include <cmath>

namespace emtrust {

namespace {

// Any unit vector perpendicular to the unit vector `v`.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d other =
      std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return v.cross(other).normalized();
}

// The line's direction at point k: through its neighbours, so that a ring bisects the angle
// between its two segments; the previous direction where the points coincide.
Eigen::Vector3d DirectionAt(const Eigen::Vector3d* centre, int count, int k,
                            const Eigen::Vector3d& previous) {
  const Eigen::Vector3d step = centre[std::min(k + 1, count - 1)] - centre[std::max(k - 1, 0)];
  const double length = step.norm();
  return length > 1e-9 ? Eigen::Vector3d(step / length) : previous;
}

}  // namespace

TransducerLine TransducerCentreLine(const TransducerShape& shape, const Rigid3& shaftToTracker,
                                    const Rigid3& tipToTracker) {
  const Eigen::Vector3d start = shaftToTracker * shape.shaftAxisPoint_mm;
  const Eigen::Vector3d startTangent =
      (shaftToTracker.linear() * shape.shaftAxisDirection).normalized();
  const Eigen::Vector3d end = tipToTracker * shape.tipAxisBase_mm;
  const Eigen::Vector3d endTangent = (tipToTracker.linear() * shape.tipAxisDirection).normalized();
  // Tangents longer than the chord the more the tip is bent: a factor fitted to the simulator's
  // transducer (a constant-curvature section of 30 mm between straight pieces of 10 and 8 mm)
  // keeps the curve within 0.7 mm of its axis for bends up to 90° and 1.7 mm at 127°, the
  // steering's extreme, where chord-long tangents leave 5 and 8 mm.
  const double bend_rad = std::acos(std::clamp(startTangent.dot(endTangent), -1.0, 1.0));
  const double tangent_mm = (end - start).norm() * (1.3 + 0.3 * bend_rad);
  TransducerLine line;
  line.points.front() = start - shape.shaftLength_mm * startTangent;
  for (int k = 0; k <= TransducerLine::kBendSegments; ++k) {
    const double t = double(k) / TransducerLine::kBendSegments;
    const double t2 = t * t;
    const double t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1;
    const double h10 = t3 - 2 * t2 + t;
    const double h01 = -2 * t3 + 3 * t2;
    const double h11 = t3 - t2;
    line.points[TransducerLine::kShaftEnd + k] =
        h00 * start + h10 * tangent_mm * startTangent + h01 * end + h11 * tangent_mm * endTangent;
  }
  line.points.back() = end + shape.tipLength_mm * endTangent;
  return line;
}

void TubeSurface(const Eigen::Vector3d* centre, int count, double radius_mm, int sides,
                 std::vector<Eigen::Vector3d>* points, std::vector<Eigen::Vector3d>* normals) {
  const std::size_t size = static_cast<std::size_t>(count) * static_cast<std::size_t>(sides);
  points->resize(size);
  normals->resize(size);
  Eigen::Vector3d direction = DirectionAt(centre, count, 0, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d normal = Perpendicular(direction);
  for (int k = 0; k < count; ++k) {
    direction = DirectionAt(centre, count, k, direction);
    // Parallel transport: the previous ring's normal, made perpendicular to this direction.
    normal -= normal.dot(direction) * direction;
    normal = normal.norm() > 1e-9 ? Eigen::Vector3d(normal.normalized()) : Perpendicular(direction);
    const Eigen::Vector3d binormal = direction.cross(normal);
    for (int j = 0; j < sides; ++j) {
      const double angle = 2.0 * kPi * j / sides;
      const Eigen::Vector3d radial = std::cos(angle) * normal + std::sin(angle) * binormal;
      const std::size_t index = static_cast<std::size_t>(k) * sides + j;
      (*points)[index] = centre[k] + radius_mm * radial;
      (*normals)[index] = radial;
    }
  }
}

CameraModel NominalLaparoscope() {
  const int width_px = 720;
  const int height_px = 576;
  const double focal_px = 0.5 * width_px / std::tan(RadFromDeg(35.0));
  return CameraModel(width_px, height_px, focal_px, focal_px, 0.5 * width_px - 0.5,
                     0.5 * height_px - 0.5);
}

Frustum CameraFrustum(const CameraModel* camera, double depth_mm) {
  const CameraModel nominal = NominalLaparoscope();
  const CameraModel& model = camera ? *camera : nominal;
  const double right = model.width_px() - 0.5;
  const double bottom = model.height_px() - 0.5;
  const std::array<PixelPoint, 4> corners = {PixelPoint{-0.5, -0.5}, PixelPoint{right, -0.5},
                                             PixelPoint{right, bottom}, PixelPoint{-0.5, bottom}};
  Frustum frustum;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    // A lens whose model folds over before the corner: its pinhole ray, which is narrower.
    const NormalisedPoint ray =
        model.Undistort(corners[i])
            .value_or(NormalisedPoint{(corners[i].x_px - model.cx_px()) / model.fx_px(),
                                      (corners[i].y_px - model.cy_px()) / model.fy_px()});
    frustum.corners_mm[i] = depth_mm * Eigen::Vector3d(ray.x, ray.y, 1.0);
  }
  return frustum;
}

std::optional<ViewDirection> OverviewDirection(const std::optional<Rigid3>& imageToTracker,
                                               const std::optional<Rigid3>& cameraToTracker) {
  Eigen::Vector3d forward;
  Eigen::Vector3d up;
  if (imageToTracker) {
    const Eigen::Matrix3d& image = imageToTracker->linear();
    Eigen::Vector3d into = -image.col(2);
    if (cameraToTracker &&
        into.dot(cameraToTracker->translation() - imageToTracker->translation()) > 0.0) {
      into = -into;
    }
    const double turn_rad = RadFromDeg(20.0);
    forward = std::cos(turn_rad) * into + std::sin(turn_rad) * image.col(0);
    up = -image.col(1);
  } else if (cameraToTracker) {
    const Eigen::Matrix3d& camera = cameraToTracker->linear();
    forward = camera * Eigen::Vector3d(0.45, 0.35, 1.0);
    up = -camera.col(1);  // OpenCV's y points down the image
  } else {
    return std::nullopt;
  }
  ViewDirection view;
  view.forward = forward.normalized();
  view.up = (up - up.dot(view.forward) * view.forward).normalized();
  return view;
}

Box FieldGeneratorBox() {
  return Box{Eigen::Vector3d(-70.0, -100.0, -100.0), Eigen::Vector3d(0.0, 100.0, 100.0)};
}

Box ImageRectangle(int width_px, int height_px, const Eigen::Vector3d& spacing_mm) {
  return Box{
      Eigen::Vector3d(-0.5 * spacing_mm.x(), -0.5 * spacing_mm.y(), 0.0),
      Eigen::Vector3d((width_px - 0.5) * spacing_mm.x(), (height_px - 0.5) * spacing_mm.y(), 0.0)};
}

std::vector<Eigen::Vector3d> OutlineSegments(const Box& rectangle, bool dashed, double dash_mm) {
  const Eigen::Vector3d& a = rectangle.min_mm;
  const Eigen::Vector3d& c = rectangle.max_mm;
  const std::array<Eigen::Vector3d, 4> corners = {a, Eigen::Vector3d(c.x(), a.y(), 0.0), c,
                                                  Eigen::Vector3d(a.x(), c.y(), 0.0)};
  std::vector<Eigen::Vector3d> segments;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector3d& from = corners[i];
    const Eigen::Vector3d edge = corners[(i + 1) % corners.size()] - from;
    // n dashes and n − 1 gaps of one length, as near dash_mm as fits the edge.
    const int dashes =
        dashed ? std::max(1, int(std::lround((edge.norm() / dash_mm + 1.0) / 2.0))) : 1;
    const Eigen::Vector3d step = edge / double(2 * dashes - 1);
    for (int k = 0; k < dashes; ++k) {
      segments.push_back(from + double(2 * k) * step);
      segments.push_back(from + double(2 * k + 1) * step);
    }
  }
  return segments;
}

}  // namespace emtrust
