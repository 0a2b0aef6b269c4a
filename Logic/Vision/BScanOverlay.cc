#include "Vision/BScanOverlay.h"

#include <algorithm>
#include <cmath>

namespace emtrust {

namespace {

// Mesh vertex positions along one B-scan axis of `size` pixels: every `step`, and the last
// pixel, so that the mesh covers the B-scan exactly.
int VertexCount(int size, int step) { return (size - 2 + step) / step + 1; }
double VertexAt(int index, int size, int step) { return std::min(index * step, size - 1); }

std::uint8_t Bilinear(const GrayView& image, double u, double v) {
  const int u0 = std::clamp(static_cast<int>(u), 0, image.width - 1);
  const int v0 = std::clamp(static_cast<int>(v), 0, image.height - 1);
  const int u1 = std::min(u0 + 1, image.width - 1);
  const int v1 = std::min(v0 + 1, image.height - 1);
  const double fu = std::clamp(u - u0, 0.0, 1.0);
  const double fv = std::clamp(v - v0, 0.0, 1.0);
  const std::uint8_t* row0 = image.pixels + static_cast<std::ptrdiff_t>(v0) * image.width;
  const std::uint8_t* row1 = image.pixels + static_cast<std::ptrdiff_t>(v1) * image.width;
  const double top = row0[u0] + fu * (row0[u1] - row0[u0]);
  const double bottom = row1[u0] + fu * (row1[u1] - row1[u0]);
  return static_cast<std::uint8_t>(top + fv * (bottom - top) + 0.5);
}

void PaintDot(Rgb8Image* frame, double x, double y, int width, const OutlineStyle& style) {
  const int x0 = static_cast<int>(std::lround(x)) - width / 2;
  const int y0 = static_cast<int>(std::lround(y)) - width / 2;
  for (int yy = std::max(y0, 0); yy < std::min(y0 + width, frame->height); ++yy) {
    std::uint8_t* row = frame->Row(yy);
    for (int xx = std::max(x0, 0); xx < std::min(x0 + width, frame->width); ++xx) {
      row[3 * xx] = style.red;
      row[3 * xx + 1] = style.green;
      row[3 * xx + 2] = style.blue;
    }
  }
}

// The first and last pixel index of [value, ...] and [..., value] within 0..size−1.
int CeilWithin(double value, int size) {
  return static_cast<int>(std::clamp(std::ceil(value), 0.0, static_cast<double>(size)));
}
int FloorWithin(double value, int size) {
  return static_cast<int>(std::clamp(std::floor(value), -1.0, static_cast<double>(size - 1)));
}

// Clips the segment from → to to the rectangle [low, xHigh] × [low, yHigh] (Liang–Barsky):
// false when it misses it, else the fractions along it where it enters and leaves.
bool ClipSegment(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double xHigh, double yHigh,
                 double low, double* enter, double* leave) {
  const Eigen::Vector2d d = to - from;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {from.x() - low, xHigh - from.x(), from.y() - low, yHigh - from.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      *enter = std::max(*enter, t);
    } else {
      *leave = std::min(*leave, t);
    }
  }
  return *enter <= *leave;
}

}  // namespace

OutlineStyle OutlineStyleOf(TrustState state) {
  switch (state) {
    case TrustState::kOk:
      return {0, 200, 0, false};
    case TrustState::kDistorted:
      return {230, 0, 0, false};
    case TrustState::kCorrected:
      return {255, 220, 0, false};
    case TrustState::kUnknown:
      break;
  }
  return {160, 160, 160, true};
}

BScanOverlay::BScanOverlay(const CameraModel& camera, const OverlayOptions& options)
    : camera_(camera), scaled_(camera), options_(options) {}

const CameraModel& BScanOverlay::CameraFor(int width_px, int height_px) {
  if (width_px == camera_.width_px() && height_px == camera_.height_px()) return camera_;
  if (width_px != scaled_.width_px() || height_px != scaled_.height_px()) {
    scaled_ = camera_.Scaled(width_px, height_px);
  }
  return scaled_;
}

void BScanOverlay::Draw(const GrayView& bscan, const Eigen::Vector2d& spacing_mm,
                        const Rigid3& imageToCamera, const OutlineStyle& outline,
                        Rgb8Image* frame) {
  if (bscan.width < 2 || bscan.height < 2 || frame->width <= 0 || frame->height <= 0) return;
  ProjectMesh(bscan, spacing_mm, imageToCamera, CameraFor(frame->width, frame->height));
  for (int r = 0; r + 1 < rows_; ++r) {
    for (int c = 0; c + 1 < columns_; ++c) {
      const Vertex& v00 = mesh_[r * columns_ + c];
      const Vertex& v10 = mesh_[r * columns_ + c + 1];
      const Vertex& v01 = mesh_[(r + 1) * columns_ + c];
      const Vertex& v11 = mesh_[(r + 1) * columns_ + c + 1];
      FillTriangle(v00, v10, v11, bscan, frame);
      FillTriangle(v00, v11, v01, bscan, frame);
    }
  }
  DrawOutline(outline, frame);
}

void BScanOverlay::ProjectMesh(const GrayView& bscan, const Eigen::Vector2d& spacing_mm,
                               const Rigid3& imageToCamera, const CameraModel& camera) {
  const int step = std::max(options_.meshStep_px, 1);
  columns_ = VertexCount(bscan.width, step);
  rows_ = VertexCount(bscan.height, step);
  mesh_.resize(static_cast<std::size_t>(columns_) * rows_);
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < columns_; ++c) {
      Vertex& vertex = mesh_[r * columns_ + c];
      vertex.u_px = VertexAt(c, bscan.width, step);
      vertex.v_px = VertexAt(r, bscan.height, step);
      const Eigen::Vector3d p = imageToCamera * Eigen::Vector3d(vertex.u_px * spacing_mm.x(),
                                                                vertex.v_px * spacing_mm.y(), 0.0);
      const std::optional<PixelPoint> pixel = camera.Project(p.x(), p.y(), p.z());
      vertex.valid = pixel.has_value();
      if (pixel) {
        vertex.x_px = pixel->x_px;
        vertex.y_px = pixel->y_px;
      }
    }
  }
  // The outline runs once around the mesh: top row, right column, bottom row, left column.
  boundary_.clear();
  for (int c = 0; c < columns_; ++c) boundary_.push_back(&mesh_[c]);
  for (int r = 1; r < rows_; ++r) boundary_.push_back(&mesh_[r * columns_ + columns_ - 1]);
  for (int c = columns_ - 2; c >= 0; --c) boundary_.push_back(&mesh_[(rows_ - 1) * columns_ + c]);
  for (int r = rows_ - 2; r >= 0; --r) boundary_.push_back(&mesh_[r * columns_]);
}

void BScanOverlay::FillTriangle(const Vertex& a, const Vertex& b, const Vertex& c,
                                const GrayView& bscan, Rgb8Image* frame) const {
  if (!a.valid || !b.valid || !c.valid) return;
  const double area = (b.x_px - a.x_px) * (c.y_px - a.y_px) - (c.x_px - a.x_px) * (b.y_px - a.y_px);
  if (std::abs(area) < 1e-9) return;
  // Clamped before the conversion: a vertex near the camera plane projects far outside.
  const int xMin = CeilWithin(std::min({a.x_px, b.x_px, c.x_px}), frame->width);
  const int xMax = FloorWithin(std::max({a.x_px, b.x_px, c.x_px}), frame->width);
  const int yMin = CeilWithin(std::min({a.y_px, b.y_px, c.y_px}), frame->height);
  const int yMax = FloorWithin(std::max({a.y_px, b.y_px, c.y_px}), frame->height);
  const int alpha = static_cast<int>(std::lround(std::clamp(options_.alpha, 0.0, 1.0) * 256.0));
  for (int y = yMin; y <= yMax; ++y) {
    std::uint8_t* row = frame->Row(y);
    for (int x = xMin; x <= xMax; ++x) {
      // Barycentric weights of b and c; the point is inside when all three are in [0, 1].
      const double wb =
          ((x - a.x_px) * (c.y_px - a.y_px) - (c.x_px - a.x_px) * (y - a.y_px)) / area;
      const double wc =
          ((b.x_px - a.x_px) * (y - a.y_px) - (x - a.x_px) * (b.y_px - a.y_px)) / area;
      if (wb < 0.0 || wc < 0.0 || wb + wc > 1.0) continue;
      const double u = a.u_px + wb * (b.u_px - a.u_px) + wc * (c.u_px - a.u_px);
      const double v = a.v_px + wb * (b.v_px - a.v_px) + wc * (c.v_px - a.v_px);
      const int gray = Bilinear(bscan, u, v);
      for (int k = 0; k < 3; ++k) {
        std::uint8_t& out = row[3 * x + k];
        out = static_cast<std::uint8_t>((out * (256 - alpha) + gray * alpha) >> 8);
      }
    }
  }
}

void BScanOverlay::DrawOutline(const OutlineStyle& outline, Rgb8Image* frame) {
  double travelled_px = 0.0;
  for (std::size_t i = 0; i + 1 < boundary_.size(); ++i) {
    const Vertex& from = *boundary_[i];
    const Vertex& to = *boundary_[i + 1];
    const double length = std::hypot(to.x_px - from.x_px, to.y_px - from.y_px);
    if (!from.valid || !to.valid) {
      travelled_px += length;
      continue;
    }
    // Only the part inside the frame is stepped along: an edge near the camera plane can be
    // millions of pixels long.
    double enter = 0.0;
    double leave = 1.0;
    const double margin_px = options_.outlineWidth_px;
    if (ClipSegment({from.x_px, from.y_px}, {to.x_px, to.y_px}, frame->width - 1 + margin_px,
                    frame->height - 1 + margin_px, -margin_px, &enter, &leave)) {
      const double inside_px = (leave - enter) * length;
      const int steps = std::max(1, static_cast<int>(std::ceil(inside_px * 2.0)));
      for (int s = 0; s <= steps; ++s) {
        const double f = enter + (leave - enter) * static_cast<double>(s) / steps;
        const double along = travelled_px + f * length;
        if (outline.dashed && std::fmod(along, 2.0 * options_.dash_px) >= options_.dash_px) {
          continue;
        }
        PaintDot(frame, from.x_px + f * (to.x_px - from.x_px),
                 from.y_px + f * (to.y_px - from.y_px), options_.outlineWidth_px, outline);
      }
    }
    travelled_px += length;
  }
}

}  // namespace emtrust
