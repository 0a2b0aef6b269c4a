// Both views on the real simulator's scene as `emtrust devices` serves it, through the real
// pipeline with the simulator's true calibration: the 3D view has the whole setup with the
// textured B-scan framed in the state's colour, the video view the overlay. Screenshots for a
// person to look at: SimulatorScene_*.png, SimulatorVideo_*.png.
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include "Scene/SceneShapes.h"
#include "ViewFeeds.h"
#include "ViewPixels.h"
#include "Views/qSlicerEMTrustSceneView.h"
#include "Views/qSlicerEMTrustVideoView.h"

namespace emtrust::testing {
namespace {

// Pixels that differ between two grabs of one size.
int CountChanged(const QImage& a, const QImage& b) {
  int count = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) count += !Near(PixelAt(a, x, y), PixelAt(b, x, y), 6);
  }
  return count;
}

// Grey pixels of the B-scan's range (speckle), leaving out white (the truth's marker).
int CountSpeckle(const QImage& image) {
  int count = 0;
  for (int level = 0; level < 240; level += 5) count += CountGrey(image, level + 2, 2);
  return count;
}

// The screen area (pixels) of the B-scan's rectangle, by the shoelace formula over its corners.
double ProjectedArea(QWidget* view, const NodeImage& bscan) {
  vtkRenderer* renderer = RenderWindowOf(view)->GetRenderers()->GetFirstRenderer();
  const Box box = ImageRectangle(bscan.width, bscan.height, bscan.spacing_mm);
  const std::array<Eigen::Vector3d, 4> corners = {
      box.min_mm, Eigen::Vector3d(box.max_mm.x(), box.min_mm.y(), 0.0), box.max_mm,
      Eigen::Vector3d(box.min_mm.x(), box.max_mm.y(), 0.0)};
  std::array<Eigen::Vector2d, 4> screen;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector3d world = bscan.imageToTracker * corners[i];
    renderer->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
    renderer->WorldToDisplay();
    screen[i] = Eigen::Vector2d(renderer->GetDisplayPoint()[0], renderer->GetDisplayPoint()[1]);
  }
  double twice = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = screen[i];
    const Eigen::Vector2d& b = screen[(i + 1) % 4];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}

struct Case {
  const char* name;  // of the test
  const char* scenario;
  double time_s;
};
void PrintTo(const Case& c, std::ostream* out) { *out << c.scenario << " at " << c.time_s << " s"; }

class SimulatorViews : public ::testing::TestWithParam<Case> {};

TEST_P(SimulatorViews, ShowTheWholeSetupAndTheOverlay) {
  const Case c = GetParam();
  SimulatorFeed simulator(c.scenario, 1);
  qSlicerEMTrustSceneView scene;
  qSlicerEMTrustVideoView video;
  scene.setCameraModel(&*simulator.settings().camera);
  ShowAt(&scene, 1000, 760);
  ShowAt(&video, 720, 576);
  const QImage empty = Grab(&scene);
  scene.setSceneModel(&simulator.model());
  video.setSceneModel(&simulator.model());
  simulator.RunUntil(c.time_s);
  simulator.model().DispatchChanges();
  ProcessEvents();
  const QImage shown = Grab(&scene);
  const std::string name = std::string(c.scenario) + "_" + std::to_string(int(c.time_s * 10));
  SaveScreenshot(shown, "SimulatorScene_" + name);
  const QImage frame = Grab(&video);
  SaveScreenshot(frame, "SimulatorVideo_" + name);

  EXPECT_GT(CountChanged(empty, shown), shown.width() * shown.height() / 50) << "not empty";
  // Where the B-scan projects, the screen has its grey texels (speckle), unlit.
  const std::optional<SceneNode> us = simulator.model().Node(outputs::kUltrasound);
  ASSERT_TRUE(us && us->image);
  const double area_px = ProjectedArea(&scene, *us->image);
  EXPECT_GT(area_px, 500.0);
  EXPECT_GT(CountSpeckle(shown), 0.6 * area_px) << "the B-scan's texture";
  const std::optional<SceneNode> status = simulator.model().Node(scene::kStatus);
  ASSERT_TRUE(status);
  const OutlineStyle outline = OutlineStyleOf(status->state);
  EXPECT_GT(CountNear(shown, {outline.red, outline.green, outline.blue}, 12), 100)
      << ToString(status->state) << ": " << status->reason;
  // Closer, round the B-scan: the bent tip, the plane on it and the markers.
  vtkRenderer* renderer = RenderWindowOf(&scene)->GetRenderers()->GetFirstRenderer();
  const Eigen::Vector3d centre = us->image->imageToTracker.translation();
  renderer->GetActiveCamera()->SetFocalPoint(centre.data());
  renderer->GetActiveCamera()->Dolly(4.0);
  renderer->ResetCameraClippingRange();
  RenderWindowOf(&scene)->Render();
  SaveScreenshot(Grab(&scene), "SimulatorScene_" + name + "_close");

  EXPECT_GE(video.framesShown(), 1u);
  QRect picture;
  EXPECT_GT(CountUnlike(frame, {0, 0, 0}, 10, &picture), frame.width() * frame.height() / 2);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SimulatorViews,
                         ::testing::Values(Case{"PaperProtocol", "paper-protocol", 3.2},
                                           Case{"Freehand", "freehand", 6.0}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace emtrust::testing
