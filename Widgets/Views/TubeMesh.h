#pragma once

#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <Eigen/Core>
#include <vector>

namespace emtrust::views {

// The surface of a tube round a polyline of `rings` points (TubeSurface, Logic/Scene), with
// flat caps where asked: one polydata whose cells are made once, so that following the line
// moves its points and normals and creates nothing.
class TubeMesh {
 public:
  TubeMesh(int rings, int sides, bool capStart, bool capEnd);

  vtkPolyData* polyData() const { return polyData_; }
  // `centre` holds the line's `rings` points.
  void Update(const Eigen::Vector3d* centre, double radius_mm);

 private:
  void SetCap(vtkIdType first, const Eigen::Vector3d* ring, const Eigen::Vector3d* ringEnd,
              const Eigen::Vector3d& normal);

  int rings_;
  int sides_;
  bool capStart_;
  bool capEnd_;
  vtkNew<vtkPolyData> polyData_;
  vtkNew<vtkPoints> points_;
  vtkNew<vtkFloatArray> normals_;
  std::vector<Eigen::Vector3d> surface_;  // TubeSurface's output, kept between updates
  std::vector<Eigen::Vector3d> surfaceNormals_;
};

}  // namespace emtrust::views
