// The 3D view on a real scene model fed by the real online pipeline (the synthetic rig): the
// B-scan plane shows the B-scan's grey levels, its outline the state's colour as the state
// changes, the tips are marked side by side, reset frames the scene, one render per dispatch and
// nothing new per frame.
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTexture.h>

#include "Scene/SceneShapes.h"
#include "Scene/SceneStyle.h"
#include "ViewFeeds.h"
#include "ViewPixels.h"
#include "Views/qSlicerEMTrustSceneView.h"

namespace emtrust::testing {
namespace {

constexpr int kDark = 70;    // the B-scan's left half
constexpr int kLight = 190;  // and its right half: neither is UNKNOWN's grey (160)

Rgb ColourOf(TrustState state) {
  const OutlineStyle style = OutlineStyleOf(state);
  return {style.red, style.green, style.blue};
}

vtkRenderer* SceneRenderer(QWidget* view) {
  return RenderWindowOf(view)->GetRenderers()->GetFirstRenderer();
}

// Puts the camera `distance_mm` from `point`, looking at it along `direction`, and draws.
void LookAt(QWidget* view, const Eigen::Vector3d& point, const Eigen::Vector3d& direction,
            double distance_mm) {
  vtkRenderer* renderer = SceneRenderer(view);
  vtkCamera* camera = renderer->GetActiveCamera();
  const Eigen::Vector3d eye = point - distance_mm * direction.normalized();
  camera->SetFocalPoint(point.data());
  camera->SetPosition(eye.data());
  const Eigen::Vector3d up = direction.unitOrthogonal();
  camera->SetViewUp(up.data());
  renderer->ResetCameraClippingRange();
  RenderWindowOf(view)->Render();
}

// Where a point of the tracker frame appears in a grab of the view.
QPoint Project(QWidget* view, const QImage& image, const Eigen::Vector3d& point) {
  vtkRenderer* renderer = SceneRenderer(view);
  renderer->SetWorldPoint(point.x(), point.y(), point.z(), 1.0);
  renderer->WorldToDisplay();
  const double* display = renderer->GetDisplayPoint();
  return QPoint(int(std::lround(display[0])), image.height() - 1 - int(std::lround(display[1])));
}

class SceneView : public ::testing::Test {
 protected:
  void SetUp() override {
    view.setSceneModel(&model());
    ShowAt(&view, 800, 640);
  }
  SceneModel& model() { return feed.feed.model; }
  // Tracking from `from_s` for 0.2 s, then a B-scan, dispatched and drawn.
  void Run(double from_s) {
    feed.Track(from_s, 0.2);
    feed.BScan(from_s + 0.2 - 0.004, kDark, kLight);
    model().DispatchChanges();
    ProcessEvents();
  }
  const NodeImage& Ultrasound() { return *model().Node(outputs::kUltrasound)->image; }
  Eigen::Vector3d BScanCentre() {
    const NodeImage& us = Ultrasound();
    return us.imageToTracker * Eigen::Vector3d(0.5 * (us.width - 1) * us.spacing_mm.x(),
                                               0.5 * (us.height - 1) * us.spacing_mm.y(), 0.0);
  }
  // As the laparoscope's camera, which sees the B-scan face on 80 mm away, with a wider angle:
  // the 40 × 32 mm B-scan fills half the view.
  void LookThroughLaparoscope() {
    const Eigen::Vector3d eye = model().NodeToTracker("CameraToLapBody")->translation();
    SceneRenderer(&view)->GetActiveCamera()->SetViewAngle(55.0);
    LookAt(&view, BScanCentre(), BScanCentre() - eye, (BScanCentre() - eye).norm());
  }
  int OutlinePixels(const QImage& image, TrustState state) {
    return CountNear(image, ColourOf(state), 5);
  }

  RigFeed feed;
  qSlicerEMTrustSceneView view;
};

TEST_F(SceneView, ShowsTheBScansGreyLevelsOnItsPlaneFramedGreenWhenOk) {
  Run(0.0);
  SaveScreenshot(Grab(&view), "SceneView_Overview");
  LookThroughLaparoscope();
  const QImage image = Grab(&view);
  SaveScreenshot(image, "SceneView_Ok");
  ASSERT_EQ(model().Node(scene::kStatus)->state, TrustState::kOk);
  // 100 × 80 pixels of 0.4 mm, half and half: both halves' own grey levels, unlit.
  const int dark = CountGrey(image, kDark, 2);
  const int light = CountGrey(image, kLight, 2);
  EXPECT_GT(dark, 20000);
  EXPECT_NEAR(light, dark, 0.1 * dark) << "two halves of one size";
  EXPECT_GT(OutlinePixels(image, TrustState::kOk), 1000);
  EXPECT_EQ(OutlinePixels(image, TrustState::kDistorted), 0);
  // The B-scan's middle, where its two halves meet, is where the plane's centre projects.
  const QPoint at = Project(&view, image, BScanCentre());
  ASSERT_TRUE(image.rect().contains(at));
  const Rgb middle = PixelAt(image, at.x(), at.y());
  EXPECT_EQ(middle.red, middle.green);
  EXPECT_EQ(middle.green, middle.blue);
  EXPECT_GE(middle.red, kDark - 2);
  EXPECT_LE(middle.red, kLight + 2);
}

TEST_F(SceneView, TheOutlineTakesTheColourOfEachNewState) {
  Run(0.0);
  EXPECT_GT(OutlinePixels(Grab(&view), TrustState::kOk), 100) << "seen from afar";
  LookThroughLaparoscope();
  const int solid = OutlinePixels(Grab(&view), TrustState::kOk);
  EXPECT_GT(solid, 1000);

  feed.rig.emError.translation() = Eigen::Vector3d(4.0, -3.0, 0.0);
  Run(0.2);
  ASSERT_EQ(model().Node(scene::kStatus)->state, TrustState::kDistorted);
  LookThroughLaparoscope();
  QImage image = Grab(&view);
  SaveScreenshot(image, "SceneView_Distorted");
  EXPECT_NEAR(OutlinePixels(image, TrustState::kDistorted), solid, 0.2 * solid);
  EXPECT_EQ(OutlinePixels(image, TrustState::kOk), 0);

  const Rigid3 visionTip = feed.rig.TrueTipToTracker(0.6);
  feed.feed.pipeline().SetVisionCorrection(
      [&](const VisionFrame&) -> std::optional<Rigid3> { return visionTip; });
  feed.Track(0.4, 0.2);
  feed.Video(feed.rig.VideoFrame(0.6 - 0.004));
  feed.BScan(0.6 - 0.004, kDark, kLight);
  model().DispatchChanges();
  ProcessEvents();
  ASSERT_EQ(model().Node(scene::kStatus)->state, TrustState::kCorrected);
  LookThroughLaparoscope();
  image = Grab(&view);
  SaveScreenshot(image, "SceneView_Corrected");
  EXPECT_NEAR(OutlinePixels(image, TrustState::kCorrected), solid, 0.2 * solid);
  EXPECT_EQ(OutlinePixels(image, TrustState::kDistorted), 0);

  // Silence: UNKNOWN, grey and dashed: dashes as long as the gaps, each edge ending in dashes.
  for (double now = 0.6; now < 1.0; now += 0.01) feed.feed.Tick(now);
  model().DispatchChanges();
  ProcessEvents();
  ASSERT_EQ(model().Node(scene::kStatus)->state, TrustState::kUnknown);
  LookThroughLaparoscope();
  image = Grab(&view);
  SaveScreenshot(image, "SceneView_Unknown");
  const int dashed = OutlinePixels(image, TrustState::kUnknown);
  EXPECT_GT(dashed, 0.4 * solid);
  EXPECT_LT(dashed, 0.85 * solid);
  EXPECT_EQ(OutlinePixels(image, TrustState::kCorrected), 0);
}

TEST_F(SceneView, ResetViewFramesEverythingPresent) {
  Run(0.0);
  SaveScreenshot(Grab(&view), "SceneView_BeforeReset");
  vtkRenderer* renderer = SceneRenderer(&view);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Dolly(8.0);
  camera->Azimuth(70.0);
  renderer->ResetCameraClippingRange();
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  const auto cornersInside = [&](const QImage& image) {
    int inside = 0;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner(bounds[i & 1], bounds[2 + ((i >> 1) & 1)],
                                   bounds[4 + ((i >> 2) & 1)]);
      inside += image.rect().contains(Project(&view, image, corner));
    }
    return inside;
  };
  EXPECT_LT(cornersInside(Grab(&view)), 8) << "moved away";
  view.resetView();
  const QImage image = Grab(&view);
  SaveScreenshot(image, "SceneView_Reset");
  EXPECT_EQ(cornersInside(image), 8);
  // Framed, not lost in the middle: the bounding box spans most of the view one way.
  const Eigen::Vector3d low(bounds[0], bounds[2], bounds[4]);
  const Eigen::Vector3d high(bounds[1], bounds[3], bounds[5]);
  QRect box;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(bounds[i & 1], bounds[2 + ((i >> 1) & 1)],
                                 bounds[4 + ((i >> 2) & 1)]);
    box |= QRect(Project(&view, image, corner), QSize(1, 1));
  }
  EXPECT_TRUE(box.width() > image.width() / 2 || box.height() > image.height() / 2)
      << box.width() << " × " << box.height() << " of " << (high - low).norm() << " mm";
}

TEST_F(SceneView, RendersOncePerDispatchAndCreatesNothingPerFrame) {
  Run(0.0);
  Grab(&view);
  vtkRenderer* renderer = SceneRenderer(&view);
  const int actors = renderer->GetActors()->GetNumberOfItems();
  vtkTexture* texture = nullptr;
  vtkActorCollection* all = renderer->GetActors();  // rebuilt by each call
  all->InitTraversal();
  while (vtkActor* actor = all->GetNextActor()) {
    if (actor->GetTexture()) texture = actor->GetTexture();
  }
  ASSERT_NE(texture, nullptr);
  vtkImageData* texels = vtkImageData::SafeDownCast(texture->GetInputDataObject(0, 0));
  ASSERT_NE(texels, nullptr);
  void* buffer = texels->GetScalarPointer();
  const RenderCount renders(&view);
  for (int i = 1; i <= 3; ++i) {
    // 50 tracking samples and a B-scan between two dispatches: one render.
    Run(0.2 * i);
    ProcessEvents();
    EXPECT_EQ(renders.value(), i);
  }
  model().DispatchChanges();
  ProcessEvents();
  EXPECT_EQ(renders.value(), 3) << "nothing changed, nothing drawn";
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), actors);
  EXPECT_EQ(texels->GetScalarPointer(), buffer);
}

// Pixels for which `test` holds within `radius` of `at`.
template <typename Test>
int CountAround(const QImage& image, const QPoint& at, int radius, const Test& test) {
  int count = 0;
  for (int y = at.y() - radius; y <= at.y() + radius; ++y) {
    for (int x = at.x() - radius; x <= at.x() + radius; ++x) {
      if (image.rect().contains(x, y)) count += test(PixelAt(image, x, y));
    }
  }
  return count;
}

TEST_F(SceneView, MarksTheMeasuredAndTheCorrectedTipSideBySide) {
  feed.rig.emError.translation() = Eigen::Vector3d(6.0, -6.0, 0.0);
  Run(0.0);
  // Close enough to tell markers 8 mm apart: the camera 150 mm from the measured tip, looking
  // across the transducer.
  const Rigid3 tipPose = *model().NodeToTracker(outputs::kTipToTracker);
  const Eigen::Vector3d tip = tipPose.translation();
  LookAt(&view, tip, tipPose.linear().col(0), 150.0);
  const QImage image = Grab(&view);
  SaveScreenshot(image, "SceneView_Markers");
  const auto magenta = [](const Rgb& p) { return p.red > p.green + 60 && p.blue > p.green + 60; };
  const auto cyan = [](const Rgb& p) { return p.blue > p.red + 60 && p.green > p.red + 60; };
  const QPoint measured = Project(&view, image, tip);
  const QPoint corrected =
      Project(&view, image, model().NodeToTracker(outputs::kTipRedundToTracker)->translation());
  EXPECT_GT((measured - corrected).manhattanLength(), 20);
  EXPECT_GT(CountAround(image, measured, 4, magenta), 20);
  EXPECT_GT(CountAround(image, corrected, 4, cyan), 20);
  EXPECT_EQ(CountAround(image, corrected, 2, magenta), 0);
}

TEST_F(SceneView, DrawsTheTransducerLitFromTheViewersSide) {
  Run(0.0);
  // The shaft's middle, seen from the side: the surface facing the viewer is lit, not black
  // (triangles wound inwards are taken for back faces and turn their normals away).
  const Rigid3 shaft = *model().NodeToTracker(outputs::kShaftToTracker);
  const TransducerShape shape;
  const Eigen::Vector3d middle =
      shaft * (shape.shaftAxisPoint_mm - 0.5 * shape.shaftLength_mm * shape.shaftAxisDirection);
  LookAt(&view, middle, shaft.linear() * shape.shaftAxisDirection.unitOrthogonal(), 200.0);
  const QImage image = Grab(&view);
  SaveScreenshot(image, "SceneView_Shaft");
  const Rgb shown = PixelAt(image, image.width() / 2, image.height() / 2);
  const SceneColour& steel = scene_colours::kShaft;
  EXPECT_GT(shown.red, steel.red / 2);
  EXPECT_GT(shown.blue, steel.blue / 2);
  EXPECT_GT(shown.blue, shown.red) << "the steel's own blue tint";
}

}  // namespace
}  // namespace emtrust::testing
