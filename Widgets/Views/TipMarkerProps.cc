#include "Views/TipMarkerProps.h"

#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace emtrust::views {

namespace {

constexpr double kMarkerRadius_px = 6.0;

// A filled polygon of `corners` points on a circle of `radius`, the first at `angle_rad`.
vtkSmartPointer<vtkPolyData> Polygon(int corners, double radius, double angle_rad) {
  auto polygon = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(corners);
  for (int i = 0; i < corners; ++i) {
    const double a = angle_rad + 2.0 * kPi * i / corners;
    cells->InsertCellPoint(points->InsertNextPoint(radius * std::cos(a), radius * std::sin(a), 0));
  }
  polygon->SetPoints(points);
  polygon->SetPolys(cells);
  return polygon;
}

vtkSmartPointer<vtkPolyData> Cross(double radius) {
  auto cross = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const double a : {0.25 * kPi, 0.75 * kPi}) {
    const vtkIdType ends[2] = {
        points->InsertNextPoint(radius * std::cos(a), radius * std::sin(a), 0.0),
        points->InsertNextPoint(-radius * std::cos(a), -radius * std::sin(a), 0.0)};
    lines->InsertNextCell(2, ends);
  }
  cross->SetPoints(points);
  cross->SetLines(lines);
  return cross;
}

vtkSmartPointer<vtkPolyData> Symbol(MarkerShape shape) {
  const double r = kMarkerRadius_px;
  switch (shape) {
    case MarkerShape::kDisc:
      return Polygon(20, r, 0.0);
    case MarkerShape::kSquare:
      return Polygon(4, 1.15 * r, 0.25 * kPi);
    case MarkerShape::kDiamond:
      return Polygon(4, 1.3 * r, 0.0);
    case MarkerShape::kTriangle:
      return Polygon(3, 1.4 * r, 0.5 * kPi);
    case MarkerShape::kCross:
      break;
  }
  return Cross(1.4 * r);
}

}  // namespace

TipMarkerProps::TipMarkerProps(vtkRenderer* renderer) {
  const auto& styles = TipMarkerStyles();
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    Marker& marker = markers_[i];
    marker.symbol = Symbol(styles[i].shape);
    marker.mapper->SetInputData(marker.symbol);
    marker.actor->SetMapper(marker.mapper);
    // The symbol's points are pixels from the actor's position, which is the tip in the world.
    marker.actor->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    const SceneColour& c = styles[i].colour;
    marker.actor->GetProperty()->SetColor(c.red / 255.0, c.green / 255.0, c.blue / 255.0);
    marker.actor->GetProperty()->SetLineWidth(3.0);
    marker.actor->VisibilityOff();
    renderer->AddActor2D(marker.actor);
  }
  legend_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend_->GetPositionCoordinate()->SetValue(0.01, 0.01);
  legend_->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  legend_->BorderOff();
  legend_->UseBackgroundOn();
  legend_->SetBackgroundColor(0.0, 0.0, 0.0);
  legend_->SetBackgroundOpacity(0.4);
  const SceneColour& text = scene_colours::kText;
  legend_->GetEntryTextProperty()->SetColor(text.red / 255.0, text.green / 255.0,
                                            text.blue / 255.0);
  legend_->VisibilityOff();
  renderer->AddViewProp(legend_);
}

void TipMarkerProps::Update(const Poses& poses) {
  std::array<bool, kTipMarkers> present{};
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    present[i] = poses[i].has_value();
    markers_[i].actor->SetVisibility(present[i]);
    if (!present[i]) continue;
    const Eigen::Vector3d& at = poses[i]->translation();
    markers_[i].actor->GetPositionCoordinate()->SetValue(at.x(), at.y(), at.z());
  }
  if (present != listed_) ListInLegend(present);
}

// The legend lists the markers shown; it changes only when a pose appears or goes.
void TipMarkerProps::ListInLegend(const std::array<bool, kTipMarkers>& present) {
  listed_ = present;
  const auto& styles = TipMarkerStyles();
  const int entries = int(std::count(present.begin(), present.end(), true));
  legend_->SetNumberOfEntries(entries);
  int entry = 0;
  for (std::size_t i = 0; i < present.size(); ++i) {
    if (!present[i]) continue;
    const SceneColour& c = styles[i].colour;
    double colour[3] = {c.red / 255.0, c.green / 255.0, c.blue / 255.0};
    legend_->SetEntry(entry++, markers_[i].symbol, styles[i].label, colour);
  }
  // One line per entry, so the words keep their size whatever is listed.
  legend_->GetPosition2Coordinate()->SetValue(0.3, 0.045 * std::max(entries, 1));
  legend_->SetVisibility(entries > 0);
}

}  // namespace emtrust::views
