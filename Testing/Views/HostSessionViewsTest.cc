// Both views on the real host session: the in-process simulator and the pipeline on their own
// threads write the scene model, the UI thread dispatches its changes on a display-rate timer
// as the host does, and the views draw at most once per dispatch. Screenshots:
// HostSession_Scene.png, HostSession_Video.png.
#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkRenderWindow.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTimer>

#include "Host/OnlineSession.h"
#include "Host/SimulatorCalibration.h"
#include "ViewFeeds.h"
#include "ViewPixels.h"
#include "Views/qSlicerEMTrustSceneView.h"
#include "Views/qSlicerEMTrustVideoView.h"

namespace emtrust::testing {
namespace {

void CountRenders(vtkRenderWindow* window, vtkCallbackCommand* command, int* renders) {
  command->SetClientData(renders);
  command->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  window->AddObserver(vtkCommand::EndEvent, command);
}

TEST(HostSessionViews, FollowTheSessionAtTheDisplayRateAndShowItsLastState) {
  SceneModel model;
  qSlicerEMTrustSceneView scene;
  qSlicerEMTrustVideoView video;
  ShowAt(&scene, 800, 600);
  ShowAt(&video, 720, 576);
  scene.setSceneModel(&model);
  video.setSceneModel(&model);
  ProcessEvents();  // their first, empty renders
  int sceneRenders = 0;
  int videoRenders = 0;
  vtkNew<vtkCallbackCommand> sceneCount;
  vtkNew<vtkCallbackCommand> videoCount;
  CountRenders(RenderWindowOf(&scene), sceneCount, &sceneRenders);
  CountRenders(RenderWindowOf(&video), videoCount, &videoRenders);

  OnlineSession session(SimulatorCalibration(DefaultSimulatorConfig()), &model);
  UpstreamSpec simulator;
  simulator.kind = UpstreamSpec::Kind::kSimulator;
  simulator.scenario = "freehand";
  session.Connect(simulator);
  int dispatches = 0;
  QTimer display;
  QObject::connect(&display, &QTimer::timeout, [&] {
    model.DispatchChanges();
    ++dispatches;
  });
  display.start(40);  // 25 Hz
  QElapsedTimer waited;
  waited.start();
  const auto ready = [&] {
    const std::optional<SceneNode> status = model.Node(scene::kStatus);
    return status && status->updates > 100 && model.Node(outputs::kUltrasound) &&
           video.framesShown() > 10;
  };
  while (!ready() && waited.elapsed() < 30000) QCoreApplication::processEvents();
  session.Disconnect();
  display.stop();
  model.DispatchChanges();
  ++dispatches;
  ProcessEvents();
  ASSERT_TRUE(ready()) << session.status().evaluatedSamples << " samples evaluated";

  EXPECT_GT(sceneRenders, 10);
  EXPECT_LE(sceneRenders, dispatches);
  EXPECT_LE(videoRenders, dispatches);
  const QImage shown = Grab(&scene);
  SaveScreenshot(shown, "HostSession_Scene");
  SaveScreenshot(Grab(&video), "HostSession_Video");
  const OutlineStyle outline = OutlineStyleOf(model.Node(scene::kStatus)->state);
  EXPECT_GT(CountNear(shown, {outline.red, outline.green, outline.blue}, 5), 50)
      << ToString(model.Node(scene::kStatus)->state);
}

}  // namespace
}  // namespace emtrust::testing
