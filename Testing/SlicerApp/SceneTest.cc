// EMTrust's scene in the real Slicer: its parameter node saved with the scene by Slicer's own
// writer and restored by Slicer's own reader (the panel shows it again), and a scene closed
// while a session runs (the session stops first, the panel lets go, a new one starts).
#include <gtest/gtest.h>
#include <qSlicerApplication.h>
#include <qSlicerCoreIOManager.h>
#include <vtkMRMLNode.h>
#include <vtkMRMLScene.h>

#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>

#include "ChildProcess.h"
#include "Host/OnlineSession.h"
#include "MRML/MrmlModuleCore.h"
#include "MRML/MrmlParameters.h"
#include "SlicerApp.h"
#include "qSlicerEMTrustModuleWidget.h"

namespace emtrust {
namespace {

using namespace testing;
using std::chrono::milliseconds;
using std::chrono::seconds;

const char* TipState() {
  vtkMRMLNode* tip = SlicerScene()->GetFirstNodeByName("TipToTracker");
  return tip ? tip->GetAttribute("EMTrust.State") : nullptr;
}

TEST(SlicerAppScene, TheParameterNodeIsSavedWithTheSceneAndRestored) {
  const std::filesystem::path folder = TestFolder();
  qSlicerEMTrustModuleWidget* panel = OpenEMTrustPanel();
  ASSERT_TRUE(panel);
  MrmlModuleCore* core = EMTrustCore();
  ModuleParameters saved;
  saved.input = ModuleParameters::Input::kUpstream;
  saved.upstream = "127.0.0.1:18999";
  saved.calibrationPath = (folder / "calibration.xml").string();
  saved.tuning.threshold = 4.25;
  saved.tuning.rotationWeight_mmPerDeg = 2.5;
  saved.tuning.staleLimit_s = 0.375;
  saved.tuning.visionCorrection = false;
  WriteParameters(saved, core->parameterNode());
  const QString scene = QString::fromStdString((folder / "emtrust.mrml").string());
  ASSERT_TRUE(SlicerApp()->coreIOManager()->saveScene(scene, QImage()));

  SlicerScene()->Clear(false);  // File > Close scene
  ProcessEventsFor(milliseconds(200));
  EXPECT_EQ(ReadParameters(core->parameterNode()).calibrationPath, "")
      << "a new scene, new parameters";

  ASSERT_TRUE(SlicerApp()->coreIOManager()->loadScene(scene, true));
  ProcessEventsFor(milliseconds(200));
  const ModuleParameters restored = ReadParameters(core->parameterNode());
  EXPECT_EQ(restored.input, saved.input);
  EXPECT_EQ(restored.upstream, saved.upstream);
  EXPECT_EQ(restored.calibrationPath, saved.calibrationPath);
  EXPECT_EQ(restored.tuning.threshold, saved.tuning.threshold);
  EXPECT_EQ(restored.tuning.rotationWeight_mmPerDeg, saved.tuning.rotationWeight_mmPerDeg);
  EXPECT_EQ(restored.tuning.staleLimit_s, saved.tuning.staleLimit_s);
  EXPECT_EQ(restored.tuning.visionCorrection, saved.tuning.visionCorrection);
  EXPECT_EQ(SlicerScene()->GetNumberOfNodesByClass("vtkMRMLScriptedModuleNode") > 0, true);
  // The panel shows the restored scene's settings.
  EXPECT_TRUE(panel->findChild<QRadioButton*>("UpstreamInputRadio")->isChecked());
  EXPECT_EQ(panel->findChild<QLineEdit*>("UpstreamEdit")->text().toStdString(), saved.upstream);
  EXPECT_EQ(panel->findChild<QLabel*>("CalibrationPathLabel")->text().toStdString(),
            saved.calibrationPath);
  SlicerScene()->Clear(false);
}

TEST(SlicerAppScene, ClosingTheSceneWhileRunningStopsTheSessionFirst) {
  const std::filesystem::path folder = TestFolder();
  ChildProcess devices({"devices", "--config", SimulatorConfig(), "--scenario", "freehand",
                        "--seed", "5", "--port", "0"},
                       folder / "devices.log", milliseconds(60000));
  ASSERT_NE(devices.Port(), 0) << devices.Errors();
  qSlicerEMTrustModuleWidget* panel = OpenEMTrustPanel();
  ASSERT_TRUE(panel);
  MrmlModuleCore* core = EMTrustCore();
  const auto startOnOwnClient = [&] {
    ModuleParameters parameters;
    parameters.input = ModuleParameters::Input::kUpstream;
    parameters.upstream = "127.0.0.1:" + std::to_string(devices.Port());
    parameters.calibrationPath = WriteSimulatorCalibration(folder);
    WriteParameters(parameters, core->parameterNode());
    panel->updateFromParameterNode();
    QString error;
    EXPECT_TRUE(panel->start(&error)) << error.toStdString();
    panel->createModels();
    return ProcessEventsUntil([] { return TipState() && std::string(TipState()) != "UNKNOWN"; },
                              seconds(30));
  };
  ASSERT_TRUE(startOnOwnClient()) << (TipState() ? TipState() : "no TipToTracker");

  SlicerScene()->Clear(false);  // File > Close scene, the session running
  EXPECT_FALSE(core->running());
  EXPECT_FALSE(panel->isRunning());
  EXPECT_EQ(panel->findChild<QPushButton*>("StartButton")->text(), "Start");
  ProcessEventsFor(seconds(1));  // the panel's timers, the views: nothing holds the old session
  EXPECT_EQ(SlicerScene()->GetFirstNodeByName("TipToTracker"), nullptr);

  // The new scene runs a new session, left running for Slicer's quitting (SlicerAppMain.cc).
  ASSERT_TRUE(startOnOwnClient()) << (TipState() ? TipState() : "no TipToTracker");
  EXPECT_TRUE(core->running());
}

}  // namespace
}  // namespace emtrust
