#pragma once

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include <Eigen/Core>

#include "Core/Tracking/TrustState.h"
#include "Scene/SceneNode.h"

namespace emtrust::views {

// The live B-scan in the 3D view: a rectangle in the image's place (NodeImage::imageToTracker,
// pixel (i, j) at (i·sx, j·sy, 0)) textured with its pixels, unlit so that the screen shows the
// B-scan's own grey levels, and framed in the state's outline (OutlineStyleOf). A new B-scan of
// the same size only refills the texture's image data.
class BScanPlaneProp {
 public:
  explicit BScanPlaneProp(vtkRenderer* renderer);

  // Hidden until a placed B-scan is shown.
  void Show(const NodeImage& image);
  void SetState(TrustState state);

 private:
  void Reshape(int width_px, int height_px, const Eigen::Vector3d& spacing_mm);
  void CopyPixels(const NodeImage& image);

  int width_px_ = 0;
  int height_px_ = 0;
  Eigen::Vector3d spacing_mm_ = Eigen::Vector3d::Zero();
  TrustState state_ = TrustState::kUnknown;
  vtkNew<vtkMatrix4x4> imageToTracker_;
  vtkNew<vtkImageData> texels_;
  vtkNew<vtkTexture> texture_;
  vtkNew<vtkPolyData> plane_;
  vtkNew<vtkPolyDataMapper> planeMapper_;
  vtkNew<vtkActor> planeActor_;
  vtkNew<vtkPolyData> solid_;  // the outline of the states shown as verified
  vtkNew<vtkPolyDataMapper> solidMapper_;
  vtkNew<vtkActor> solidActor_;
  vtkNew<vtkPolyData> dashed_;  // UNKNOWN's: shown, not verified
  vtkNew<vtkPolyDataMapper> dashedMapper_;
  vtkNew<vtkActor> dashedActor_;
};

}  // namespace emtrust::views
