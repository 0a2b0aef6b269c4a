#pragma once

#include <cstdint>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Core/Tracking/TrustState.h"
#include "Vision/CameraModel.h"
#include "Vision/ImageBuffer.h"

namespace emtrust {

// A grey B-scan borrowed from its owner: `height` packed rows of `width` bytes.
struct GrayView {
  const std::uint8_t* pixels = nullptr;
  int width = 0;
  int height = 0;
};

// How the B-scan's outline is drawn: its colour, and dashed or solid.
struct OutlineStyle {
  std::uint8_t red = 0;
  std::uint8_t green = 0;
  std::uint8_t blue = 0;
  bool dashed = false;
};

// Each state's outline (ARCHITECTURE §1), as the overlay draws it and as hosts colour the state:
// green OK, red DISTORTED, yellow CORRECTED, grey and dashed UNKNOWN (shown, not verified).
OutlineStyle OutlineStyleOf(TrustState state);

struct OverlayOptions {
  double alpha = 0.6;       // weight of the B-scan over the video
  int meshStep_px = 16;     // B-scan pixels between the mesh's vertices
  int outlineWidth_px = 3;  // in video pixels
  double dash_px = 12.0;    // length of a dash and of the gap after it
};

// Draws a B-scan into a laparoscope frame in perspective: the B-scan's pixel grid is sampled
// on a coarse mesh, each vertex is projected through the camera model (lens distortion
// included, so straight B-scan edges bend as the lens bends them), and each mesh triangle is
// filled by mapping video pixels back into the B-scan (bilinear) and alpha-blending. The
// distortion is smooth, so the error of the piecewise-affine map inside a mesh cell stays far
// below a pixel at the default step. Buffers are kept between frames: once frame and B-scan
// sizes repeat, drawing allocates nothing.
class BScanOverlay {
 public:
  explicit BScanOverlay(const CameraModel& camera, const OverlayOptions& options = {});

  // `imageToCamera` maps the B-scan's image frame (mm) to the Camera frame; `spacing_mm` is the
  // B-scan's pixel size. A frame of another size than the camera's is drawn with the camera
  // rescaled to it (CameraModel::Scaled). Vertices behind the camera leave their cells empty.
  void Draw(const GrayView& bscan, const Eigen::Vector2d& spacing_mm, const Rigid3& imageToCamera,
            const OutlineStyle& outline, Rgb8Image* frame);

 private:
  struct Vertex {
    double x_px = 0.0;  // in the video frame
    double y_px = 0.0;
    double u_px = 0.0;  // in the B-scan
    double v_px = 0.0;
    bool valid = false;
  };
  const CameraModel& CameraFor(int width_px, int height_px);
  void ProjectMesh(const GrayView& bscan, const Eigen::Vector2d& spacing_mm,
                   const Rigid3& imageToCamera, const CameraModel& camera);
  void FillTriangle(const Vertex& a, const Vertex& b, const Vertex& c, const GrayView& bscan,
                    Rgb8Image* frame) const;
  void DrawOutline(const OutlineStyle& outline, Rgb8Image* frame);

  CameraModel camera_;
  CameraModel scaled_;
  OverlayOptions options_;
  int columns_ = 0;  // mesh vertices per row
  int rows_ = 0;
  std::vector<Vertex> mesh_;
  std::vector<const Vertex*> boundary_;
};

}  // namespace emtrust
