// Slicer's real Plus Remote module (SlicerOpenIGTLink) driving `emtrust devices` and
// `emtrust run` as it drives a PlusServer: its panel, as a user uses it — the connector chosen,
// the capture device it asked for chosen, a file name typed, Start recording and Stop recording
// pressed — and the recording written by the server, read back.
#include <gtest/gtest.h>
#include <qMRMLNodeComboBox.h>
#include <qSlicerAbstractCoreModule.h>
#include <qSlicerAbstractModuleRepresentation.h>
#include <qSlicerApplication.h>
#include <qSlicerLayoutManager.h>
#include <vtkMRMLIGTLConnectorNode.h>
#include <vtkMRMLPlusRemoteNode.h>
#include <vtkMRMLScene.h>

#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QWidget>

#include "ChildProcess.h"
#include "IO/Sequence/SequenceReader.h"
#include "SlicerApp.h"

namespace emtrust {
namespace {

using namespace testing;
using std::chrono::milliseconds;
using std::chrono::seconds;

template <class Widget>
Widget* Child(QWidget* panel, const char* name) {
  auto* child = panel->findChild<Widget*>(name);
  EXPECT_TRUE(child) << "Plus Remote's panel has no " << name;
  return child;
}

// Plus Remote on `port` records to `file` for a few seconds; the message its panel shows then.
std::string RecordWithPlusRemote(std::uint16_t port, const std::filesystem::path& file) {
  auto* connector = vtkMRMLIGTLConnectorNode::SafeDownCast(
      SlicerScene()->AddNewNodeByClass("vtkMRMLIGTLConnectorNode", "PlusServerConnector"));
  connector->SetTypeClient("127.0.0.1", port);
  connector->Start();
  EXPECT_TRUE(ProcessEventsUntil(
      [&] { return connector->GetState() == vtkMRMLIGTLConnectorNode::StateConnected; },
      seconds(20)));

  SlicerApp()->layoutManager()->selectModule("PlusRemote");
  ProcessEventsFor(milliseconds(200));
  auto* panel = dynamic_cast<QWidget*>(SlicerModule("PlusRemote")->widgetRepresentation());
  if (!panel) return "no Plus Remote panel";
  auto* parameters = vtkMRMLPlusRemoteNode::SafeDownCast(
      Child<qMRMLNodeComboBox>(panel, "ParameterNodeSelector")->currentNode());
  if (!parameters) return "Plus Remote made no parameter node";
  Child<qMRMLNodeComboBox>(panel, "OpenIGTLinkConnectorNodeSelector")->setCurrentNode(connector);
  // Plus Remote asks the server for its capture devices (RequestDeviceIds, VirtualCapture).
  auto* capture = Child<QComboBox>(panel, "CaptureIDSelector");
  if (!ProcessEventsUntil([&] { return capture->findText("CaptureDevice") >= 0; }, seconds(20))) {
    return "no CaptureDevice offered; " + parameters->GetRecordingMessage();
  }
  capture->setCurrentText("CaptureDevice");
  Child<QCheckBox>(panel, "RecordingAddTimestampToFilenameCheckBox")->setChecked(false);
  auto* name = Child<QLineEdit>(panel, "RecordingFilenameLineEdit");
  name->setText(QString::fromStdString(file.string()));
  emit name->textEdited(name->text());  // as typing it does

  auto* button = Child<QPushButton>(panel, "RecordingStartStopButton");
  button->click();
  EXPECT_TRUE(ProcessEventsUntil(
      [&] {
        return parameters->GetRecordingStatus() == vtkMRMLPlusRemoteNode::PLUS_REMOTE_RECORDING;
      },
      seconds(20)))
      << parameters->GetRecordingMessage();
  ProcessEventsFor(seconds(3));
  button->click();
  EXPECT_TRUE(ProcessEventsUntil(
      [&] {
        return parameters->GetRecordingStatus() == vtkMRMLPlusRemoteNode::PLUS_REMOTE_SUCCESS;
      },
      seconds(20)))
      << parameters->GetRecordingMessage();
  return parameters->GetRecordingMessage();
}

TEST(SlicerAppPlusRemote, StartsAndStopsRecordingsOnEmtrustDevicesAndEmtrustRun) {
  const std::filesystem::path folder = TestFolder();
  ChildProcess devices({"devices", "--config", SimulatorConfig(), "--scenario", "freehand",
                        "--seed", "2", "--port", "0"},
                       folder / "devices.log", milliseconds(60000));
  ASSERT_NE(devices.Port(), 0) << devices.Errors();
  ChildProcess run({"run", "--upstream", "127.0.0.1:" + std::to_string(devices.Port()), "--listen",
                    "0", "--calibration", WriteSimulatorCalibration(folder)},
                   folder / "run.log", milliseconds(60000));
  ASSERT_NE(run.Port(), 0) << run.Errors();

  for (const auto& [port, file] : {std::pair{devices.Port(), folder / "devices.igs.mha"},
                                   std::pair{run.Port(), folder / "run.igs.mha"}}) {
    const std::string message = RecordWithPlusRemote(port, file);
    std::cout << file.filename() << ": Plus Remote says \"" << message << "\"\n";
    EXPECT_NE(message.find(file.filename().string()), std::string::npos) << message;
    ASSERT_TRUE(std::filesystem::exists(file)) << message << "\n"
                                               << devices.Errors() << run.Errors();
    const Sequence recording = ReadSequence(file.string());
    EXPECT_GT(recording.frameCount(), 40u) << file;  // 3 s of 40 Hz EM samples at least
    EXPECT_FALSE(recording.TransformNames().empty()) << file;
  }
  SlicerScene()->Clear(false);
}

}  // namespace
}  // namespace emtrust
