#include "Views/BScanPlaneProp.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkProperty.h>

#include <cstring>

#include "IO/Sequence/ImageGeometry.h"
#include "Scene/SceneShapes.h"
#include "Views/ViewConversions.h"

namespace emtrust::views {

namespace {

constexpr double kOutlineWidth_px = 4.0;
constexpr double kDash_mm = 3.0;
// The outline's lines lie on the plane's edges, where their depth would fight the plane's: one
// copy a little in front of each face, so that the one on the viewer's side is always on top.
constexpr double kOutlineLift_mm = 0.2;

// `segments` (end points in pairs) as the lines of `lines`, on both faces of the plane.
void SetSegments(const std::vector<Eigen::Vector3d>& segments, vtkPolyData* lines) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const double lift_mm : {kOutlineLift_mm, -kOutlineLift_mm}) {
    const Eigen::Vector3d offset(0.0, 0.0, lift_mm);
    for (std::size_t i = 0; i + 1 < segments.size(); i += 2) {
      const vtkIdType ends[2] = {points->InsertNextPoint((segments[i] + offset).eval().data()),
                                 points->InsertNextPoint((segments[i + 1] + offset).eval().data())};
      cells->InsertNextCell(2, ends);
    }
  }
  lines->SetPoints(points);
  lines->SetLines(cells);
}

void SetUpOutline(vtkPolyData* lines, vtkPolyDataMapper* mapper, vtkActor* actor,
                  vtkMatrix4x4* pose, vtkRenderer* renderer) {
  mapper->SetInputData(lines);
  actor->SetMapper(mapper);
  actor->SetUserMatrix(pose);
  actor->GetProperty()->SetLineWidth(kOutlineWidth_px);
  actor->GetProperty()->LightingOff();
  actor->VisibilityOff();
  renderer->AddActor(actor);
}

}  // namespace

BScanPlaneProp::BScanPlaneProp(vtkRenderer* renderer) {
  texture_->SetInputData(texels_);
  texture_->InterpolateOn();
  // Texture coordinate (0, 0) is the first texel of the first row, which is the B-scan's first
  // row as it comes: pixel (0, 0) sits at the rectangle's origin, no flip.
  vtkNew<vtkPoints> corners;
  corners->SetNumberOfPoints(4);
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(2);
  const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& c : st) coordinates->InsertNextTuple2(c[0], c[1]);
  vtkNew<vtkCellArray> quad;
  const vtkIdType ids[4] = {0, 1, 2, 3};
  quad->InsertNextCell(4, ids);
  plane_->SetPoints(corners);
  plane_->SetPolys(quad);
  plane_->GetPointData()->SetTCoords(coordinates);
  planeMapper_->SetInputData(plane_);
  planeActor_->SetMapper(planeMapper_);
  planeActor_->SetTexture(texture_);
  planeActor_->SetUserMatrix(imageToTracker_);
  planeActor_->GetProperty()->LightingOff();
  planeActor_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  planeActor_->VisibilityOff();
  renderer->AddActor(planeActor_);
  SetUpOutline(solid_, solidMapper_, solidActor_, imageToTracker_, renderer);
  SetUpOutline(dashed_, dashedMapper_, dashedActor_, imageToTracker_, renderer);
  SetState(state_);
}

void BScanPlaneProp::Show(const NodeImage& image) {
  if (!image.placed || image.format != PixelFormat::kGray8 || image.width < 1 || image.height < 1) {
    return;
  }
  // Pixel sizes within the tolerance of one stream's geometry are the same plane.
  if (image.width != width_px_ || image.height != height_px_ ||
      !NearlyEqual(image.spacing_mm, spacing_mm_)) {
    Reshape(image.width, image.height, image.spacing_mm);
  }
  CopyPixels(image);
  SetPose(image.imageToTracker, imageToTracker_);
  planeActor_->VisibilityOn();
  SetState(state_);
}

void BScanPlaneProp::SetState(TrustState state) {
  state_ = state;
  const OutlineStyle style = OutlineStyleOf(state);
  const bool shown = planeActor_->GetVisibility();
  solidActor_->SetVisibility(shown && !style.dashed);
  dashedActor_->SetVisibility(shown && style.dashed);
  SetColour(style, solidActor_->GetProperty());
  SetColour(style, dashedActor_->GetProperty());
}

// A B-scan of another size or pixel spacing (rare: a new calibration or scanner depth).
void BScanPlaneProp::Reshape(int width_px, int height_px, const Eigen::Vector3d& spacing_mm) {
  width_px_ = width_px;
  height_px_ = height_px;
  spacing_mm_ = spacing_mm;
  texels_->SetDimensions(width_px, height_px, 1);
  texels_->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  const Box rectangle = ImageRectangle(width_px, height_px, spacing_mm);
  const Eigen::Vector3d& a = rectangle.min_mm;
  const Eigen::Vector3d& c = rectangle.max_mm;
  vtkPoints* corners = plane_->GetPoints();
  corners->SetPoint(0, a.x(), a.y(), 0.0);
  corners->SetPoint(1, c.x(), a.y(), 0.0);
  corners->SetPoint(2, c.x(), c.y(), 0.0);
  corners->SetPoint(3, a.x(), c.y(), 0.0);
  corners->Modified();
  SetSegments(OutlineSegments(rectangle, false, kDash_mm), solid_);
  SetSegments(OutlineSegments(rectangle, true, kDash_mm), dashed_);
}

void BScanPlaneProp::CopyPixels(const NodeImage& image) {
  std::memcpy(texels_->GetScalarPointer(), image.pixels.data(),
              std::min(image.pixels.size(), std::size_t(width_px_) * std::size_t(height_px_)));
  texels_->Modified();
}

}  // namespace emtrust::views
