#include "Views/TubeMesh.h"

#include <vtkCellArray.h>
#include <vtkPointData.h>

#include "Scene/SceneShapes.h"

namespace emtrust::views {

TubeMesh::TubeMesh(int rings, int sides, bool capStart, bool capEnd)
    : rings_(rings), sides_(sides), capStart_(capStart), capEnd_(capEnd) {
  const vtkIdType surfacePoints = vtkIdType(rings) * sides;
  points_->SetNumberOfPoints(surfacePoints + (capStart + capEnd) * sides);
  normals_->SetNumberOfComponents(3);
  normals_->SetNumberOfTuples(points_->GetNumberOfPoints());
  // A strip between each two rings, closed round the tube. Ring points turn counter-clockwise
  // about the line's direction; taking the next ring's point first winds the triangles
  // counter-clockwise seen from outside, so OpenGL takes the outside for the front and lights it
  // (two-sided lighting turns the normals of back faces away).
  vtkNew<vtkCellArray> strips;
  for (int k = 0; k + 1 < rings; ++k) {
    strips->InsertNextCell(2 * (sides + 1));
    for (int j = 0; j <= sides; ++j) {
      strips->InsertCellPoint(vtkIdType(k + 1) * sides + j % sides);
      strips->InsertCellPoint(vtkIdType(k) * sides + j % sides);
    }
  }
  // Caps have points of their own: the same places with the line's direction as normal, wound
  // to face outwards (the start cap backwards along the line, the end cap forwards).
  vtkNew<vtkCellArray> caps;
  for (int cap = 0; cap < capStart + capEnd; ++cap) {
    const bool backwards = cap == 0 && capStart;
    caps->InsertNextCell(sides);
    for (int j = 0; j < sides; ++j) {
      caps->InsertCellPoint(surfacePoints + cap * sides + (backwards ? sides - 1 - j : j));
    }
  }
  polyData_->SetPoints(points_);
  polyData_->SetStrips(strips);
  polyData_->SetPolys(caps);
  polyData_->GetPointData()->SetNormals(normals_);
}

void TubeMesh::Update(const Eigen::Vector3d* centre, double radius_mm) {
  TubeSurface(centre, rings_, radius_mm, sides_, &surface_, &surfaceNormals_);
  for (std::size_t i = 0; i < surface_.size(); ++i) {
    points_->SetPoint(vtkIdType(i), surface_[i].data());
    normals_->SetTuple(vtkIdType(i), surfaceNormals_[i].data());
  }
  vtkIdType next = vtkIdType(surface_.size());
  const Eigen::Vector3d* first = surface_.data();
  const Eigen::Vector3d* last = surface_.data() + (rings_ - 1) * sides_;
  if (capStart_) {
    SetCap(next, first, first + sides_, (centre[0] - centre[1]).normalized());
    next += sides_;
  }
  if (capEnd_)
    SetCap(next, last, last + sides_, (centre[rings_ - 1] - centre[rings_ - 2]).normalized());
  points_->Modified();
  normals_->Modified();
}

void TubeMesh::SetCap(vtkIdType first, const Eigen::Vector3d* ring, const Eigen::Vector3d* ringEnd,
                      const Eigen::Vector3d& normal) {
  for (vtkIdType id = first; ring != ringEnd; ++ring, ++id) {
    points_->SetPoint(id, ring->data());
    normals_->SetTuple(id, normal.data());
  }
}

}  // namespace emtrust::views
