// The calibration panel offscreen: it shows what the simulator's true calibration file holds,
// saves it back unchanged, shows errors instead of throwing, and follows a hand-eye capture fed
// with the real simulator's session, through Solve and Apply.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QTreeWidget>
#include <chrono>
#include <filesystem>
#include <thread>

#include "Host/OnlineSession.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Config/CalibrationSummary.h"
#include "Pipeline/HandEyeCapture.h"
#include "Pipeline/SimulatorFeed.h"
#include "Pipeline/SyntheticHand.h"
#include "Scene/SceneModel.h"
#include "qSlicerEMTrustCalibrationWidget.h"

// QString in GoogleTest's messages as text, not as UTF-16 code units.
void PrintTo(const QString& text, std::ostream* out) { *out << '"' << text.toStdString() << '"'; }

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::SimulatorFeed;

template <typename T>
T* Child(const QWidget& widget, const char* name) {
  T* child = widget.findChild<T*>(name);
  EXPECT_NE(child, nullptr) << name;
  return child;
}

// The value shown under `name` in the contents, or "(absent)".
QString Shown(const qSlicerEMTrustCalibrationWidget& panel, const QString& name) {
  const QTreeWidget* tree = Child<QTreeWidget>(panel, "contentsTree");
  for (int i = 0; i < tree->topLevelItemCount(); ++i) {
    const QTreeWidgetItem* title = tree->topLevelItem(i);
    if (title->text(0) == name && title->childCount() == 1) return title->child(0)->text(0);
  }
  return "(absent)";
}

QString Label(const QWidget& panel, const char* name) { return Child<QLabel>(panel, name)->text(); }

class CalibrationPanel : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) /
              ("emtrust_calibration_panel_" + std::to_string(getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(folder_);
    truePath_ = Path("true-calibration.xml");
    feed_.TrueCalibrationFile().Save(truePath_.toStdString());
  }
  void TearDown() override { fs::remove_all(folder_); }
  QString Path(const char* name) const { return QString::fromStdString((folder_ / name).string()); }

  SimulatorFeed feed_{"handeye-calibration", 3};
  fs::path folder_;
  QString truePath_;
};

TEST_F(CalibrationPanel, ShowsWhatTheSimulatorsTrueCalibrationHolds) {
  qSlicerEMTrustCalibrationWidget panel;
  EXPECT_EQ(Shown(panel, "X = ShaftToShaftBody"), kNotCalibrated);
  ASSERT_TRUE(panel.loadCalibration(truePath_)) << Label(panel, "messageLabel").toStdString();

  const EMTrustCalibration truth =
      ReadCalibration(PlusConfiguration::Load(truePath_.toStdString()));
  EXPECT_EQ(Shown(panel, "X = ShaftToShaftBody"),
            " 0.3600  0.4800 -0.8000    12.00\n"
            "-0.8000  0.6000  0.0000   -35.00\n"
            " 0.4800  0.6400  0.6000   240.00\n"
            " 0.0000  0.0000  0.0000     1.00\n"
            "error 0.000 mm");
  EXPECT_THAT(Shown(panel, "Y = EmTrackerToEmBody").toStdString(),
              HasSubstr(" 0.6000  0.0000  0.8000   -40.00\n"));
  EXPECT_EQ(Shown(panel, "Distrust threshold"), QString::number(*truth.distrustThreshold, 'f', 3));
  EXPECT_EQ(Shown(panel, "Rotation weight"), "3 mm/°");
  EXPECT_EQ(Shown(panel, "Redundancy method"), "Paper");
  EXPECT_THAT(Shown(panel, "ImageToTip").toStdString(), HasSubstr("pixel size 0.0500 × 0.1000 mm"));
  EXPECT_EQ(Shown(panel, "Camera intrinsics"),
            "720 × 576 px\nfocal length 620.0, 620.0 px\nprincipal point 360.0, 288.0 px");
  EXPECT_EQ(Shown(panel, "Camera distortion"),
            "k1 -0.3200, k2 0.1200, k3 0.0000\np1 0.0000, p2 0.0000");
  EXPECT_NE(Shown(panel, "Tip axis b"), kNotCalibrated);
  EXPECT_EQ(Shown(panel, "Time offset OpticalTrackerDevice"), "-0.0040 s");
  EXPECT_EQ(Shown(panel, "Time offset EmTrackerDevice"), "-0.0350 s");
  EXPECT_EQ(Shown(panel, "Time offset EMTrustSimulator"), kNotCalibrated);
  EXPECT_EQ(panel.calibrationPath(), truePath_);
}

TEST_F(CalibrationPanel, SavesTheCalibrationAsItLoadedIt) {
  qSlicerEMTrustCalibrationWidget panel;
  ASSERT_TRUE(panel.loadCalibration(truePath_));
  const QString saved = Path("saved.xml");
  ASSERT_TRUE(panel.saveCalibration(saved));
  EXPECT_EQ(PlusConfiguration::Load(saved.toStdString()).ToString(),
            PlusConfiguration::Load(truePath_.toStdString()).ToString());
  EXPECT_THAT(Label(panel, "messageLabel").toStdString(), HasSubstr("Saved"));
}

TEST_F(CalibrationPanel, ShowsErrorsInsteadOfThrowingAndKeepsWhatItHad) {
  qSlicerEMTrustCalibrationWidget panel;
  ASSERT_TRUE(panel.loadCalibration(truePath_));
  const QString missing = Path("missing.xml");
  EXPECT_FALSE(panel.loadCalibration(missing));
  EXPECT_THAT(Label(panel, "messageLabel").toStdString(), HasSubstr(missing.toStdString()));
  const QString broken = Path("broken.xml");
  PlusConfiguration::Parse(
      "<PlusConfiguration><EMTrust RedundancyMethod=\"Sideways\"/></PlusConfiguration>", "x")
      .Save(broken.toStdString());
  EXPECT_FALSE(panel.loadCalibration(broken));
  EXPECT_THAT(Label(panel, "messageLabel").toStdString(), HasSubstr("RedundancyMethod"));
  EXPECT_FALSE(panel.saveCalibration(Path("no/such/folder/c.xml")));
  EXPECT_EQ(panel.calibrationPath(), truePath_);
  EXPECT_NE(Shown(panel, "X = ShaftToShaftBody"), kNotCalibrated);
}

TEST_F(CalibrationPanel, WithoutASessionItLoadsShowsAndSavesOnly) {
  qSlicerEMTrustCalibrationWidget panel;
  EXPECT_FALSE(Child<QPushButton>(panel, "startButton")->isEnabled());
  EXPECT_FALSE(Child<QPushButton>(panel, "solveButton")->isEnabled());
  EXPECT_FALSE(Child<QPushButton>(panel, "applyButton")->isEnabled());
  EXPECT_FALSE(panel.startCapture());
  EXPECT_THAT(Label(panel, "messageLabel").toStdString(), HasSubstr("No session"));
  panel.resize(480, 900);
  QDir().mkpath(EMTRUST_SCREENSHOT_DIR);
  EXPECT_TRUE(panel.grab().save(QString(EMTRUST_SCREENSHOT_DIR) + "/calibration-panel-empty.png"));
}

TEST_F(CalibrationPanel, FollowsACaptureThroughSolveAndApply) {
  qSlicerEMTrustCalibrationWidget panel;
  panel.resize(480, 1100);
  ASSERT_TRUE(panel.loadCalibration(truePath_));
  auto capture = std::make_shared<HandEyeCapture>(CaptureOptionsFor(panel.calibration()));
  panel.setCapture(capture);
  const auto send = [&](const TransformMessage& m) { capture->OnTransform(m); };

  feed_.SendUntil(8.0, send);  // five holds
  panel.updateCaptureStatus();
  HandEyeCaptureStatus status = capture->status();
  ASSERT_GE(status.stations, 3);
  ASSERT_LT(status.stations, 12);
  EXPECT_EQ(Label(panel, "stationsLabel"), QString("%1 of 12").arg(status.stations));
  EXPECT_EQ(Child<QProgressBar>(panel, "captureProgress")->value(),
            int(std::lround(100.0 * status.stations / 12.0)));
  EXPECT_EQ(Child<QListWidget>(panel, "stationList")->count(), status.stations);
  EXPECT_EQ(Label(panel, "hintLabel").toStdString(), status.hint);

  // The whole session, and the start of the move back to its first pose.
  feed_.SendUntil(feed_.duration_s() + 0.2, send);
  panel.updateCaptureStatus();
  status = capture->status();
  EXPECT_EQ(Child<QProgressBar>(panel, "captureProgress")->value(), 100);
  EXPECT_EQ(Label(panel, "hintLabel"), "enough stations: solve");
  EXPECT_EQ(Child<QListWidget>(panel, "stationList")->count(), status.stations);
  EXPECT_EQ(Child<QListWidget>(panel, "stationList")->item(1)->text().toStdString(),
            Describe(capture->stations()[1], 2));

  ASSERT_TRUE(panel.solve());
  const HandEyeCaptureResult result = capture->Solve();
  EXPECT_EQ(Label(panel, "resultLabel").toStdString(), Describe(result));
  ASSERT_TRUE(Child<QPushButton>(panel, "applyButton")->isEnabled());
  ASSERT_TRUE(panel.apply());
  const EMTrustCalibration applied = ReadCalibration(panel.calibration());
  EXPECT_TRUE(applied.shaftToShaftBody->isApprox(result.handEye.shaftToShaftBody, 1e-9));
  EXPECT_EQ(applied.distrustThreshold, result.handEye.distrustThreshold);
  EXPECT_TRUE(applied.imageToTip.has_value());  // the rest of the file is kept
  EXPECT_THAT(
      Shown(panel, "X = ShaftToShaftBody").toStdString(),
      HasSubstr(
          QString("error %1 mm").arg(result.handEye.residualRms_mm, 0, 'f', 3).toStdString()));

  QDir().mkpath(EMTRUST_SCREENSHOT_DIR);
  const QImage shot = panel.grab().toImage();
  EXPECT_TRUE(shot.save(QString(EMTRUST_SCREENSHOT_DIR) + "/calibration-panel.png"));
  // The progress bar is full: its chunk colour runs across it.
  const QProgressBar* bar = Child<QProgressBar>(panel, "captureProgress");
  const QPoint left = bar->mapTo(&panel, QPoint(6, bar->height() / 2));
  const QPoint right = bar->mapTo(&panel, QPoint(bar->width() - 60, bar->height() / 2));
  EXPECT_EQ(shot.pixelColor(left * shot.devicePixelRatio()),
            shot.pixelColor(right * shot.devicePixelRatio()));
}

TEST_F(CalibrationPanel, ARefusedSolveIsShownWithItsReason) {
  qSlicerEMTrustCalibrationWidget panel;
  auto capture = std::make_shared<HandEyeCapture>();
  panel.setCapture(capture);
  testing::SyntheticHand hand(21);
  const Rigid3 a = hand.setup.RandomShaftToEmTracker(hand.random, 0.0);
  Rigid3 b = a;
  b.linear() = a.linear() * Eigen::AngleAxisd(RadFromDeg(40.0), Eigen::Vector3d::UnitX()).matrix();
  hand.Play({{a, 0.8}, {b, 0.8}}, 0.7, 0.0,
            [&](const TransformMessage& m) { capture->OnTransform(m); });
  panel.updateCaptureStatus();
  EXPECT_EQ(Label(panel, "stationsLabel"), "2 of 12");
  EXPECT_FALSE(panel.solve());
  EXPECT_THAT(Label(panel, "resultLabel").toStdString(), HasSubstr("at least 3"));
  EXPECT_FALSE(Child<QPushButton>(panel, "applyButton")->isEnabled());
  EXPECT_FALSE(panel.apply());
  panel.clearCapture();
  EXPECT_EQ(Label(panel, "stationsLabel"), "0 of 12");
  EXPECT_EQ(Child<QListWidget>(panel, "stationList")->count(), 0);
}

TEST_F(CalibrationPanel, CapturesFromTheSessionAndAppliesTheResultToIt) {
  const PlusConfiguration trueCalibration = PlusConfiguration::Load(truePath_.toStdString());
  SceneModel model;
  OnlineSession session(trueCalibration, &model);
  PipelineTuning tuning = session.tuning();
  tuning.visionCorrection = false;  // it wants the camera's full frame size
  session.Apply(tuning);
  UpstreamSpec spec;
  spec.kind = UpstreamSpec::Kind::kSimulator;
  spec.scenario = "handeye-calibration";
  spec.videoWidth_px = 360;
  spec.videoHeight_px = 288;
  session.Connect(spec);

  qSlicerEMTrustCalibrationWidget panel;
  panel.setSession(&session);
  panel.setCalibration(trueCalibration);
  EXPECT_TRUE(panel.calibrationPath().isEmpty());
  EXPECT_NE(Shown(panel, "ImageToTip"), kNotCalibrated);
  EXPECT_TRUE(Child<QPushButton>(panel, "startButton")->isEnabled());
  ASSERT_TRUE(panel.startCapture());
  EXPECT_FALSE(Child<QPushButton>(panel, "startButton")->isEnabled());
  EXPECT_TRUE(Child<QPushButton>(panel, "stopButton")->isEnabled());
  // Four holds of the simulator's session, in real time; the panel's timer shows them.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (Child<QListWidget>(panel, "stationList")->count() < 4 &&
         std::chrono::steady_clock::now() < deadline) {
    QCoreApplication::processEvents();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GE(Child<QListWidget>(panel, "stationList")->count(), 4)
      << Label(panel, "hintLabel").toStdString();
  panel.stopCapture();
  EXPECT_TRUE(Child<QPushButton>(panel, "startButton")->isEnabled());

  ASSERT_TRUE(panel.solve()) << Label(panel, "resultLabel").toStdString();
  const HandEyeCaptureResult result = panel.capture()->Solve();
  ASSERT_TRUE(panel.apply()) << Label(panel, "messageLabel").toStdString();
  EXPECT_DOUBLE_EQ(session.tuning().threshold, result.handEye.distrustThreshold);
  model.DispatchChanges();
  const std::optional<SceneNode> x = model.Node("ShaftToShaftBody");
  ASSERT_TRUE(x.has_value());
  EXPECT_TRUE(x->toParent.isApprox(result.handEye.shaftToShaftBody, 1e-9));
  EXPECT_EQ(session.status().connections, 1u);  // the link kept
  session.Disconnect();
}

TEST_F(CalibrationPanel, ALoadedFileGoesToTheSessionUnlessItRefusesIt) {
  SceneModel model;
  OnlineSession session(PlusConfiguration::Load(truePath_.toStdString()), &model);
  qSlicerEMTrustCalibrationWidget panel;
  panel.setSession(&session);
  PlusConfiguration higher = PlusConfiguration::Load(truePath_.toStdString());
  higher.SetNumberAttribute("EMTrust", "DistrustThreshold", 12.5);
  const QString higherPath = Path("higher.xml");
  higher.Save(higherPath.toStdString());
  ASSERT_TRUE(panel.loadCalibration(higherPath));
  EXPECT_DOUBLE_EQ(session.tuning().threshold, 12.5);
  EXPECT_THAT(Label(panel, "messageLabel").toStdString(), HasSubstr("the session runs with it"));

  // Devices and offsets only, to be calibrated by a capture: shown, and the session keeps 12.5.
  PlusConfiguration bare = PlusConfiguration::Load(testing::SimulatorDeviceSetPath());
  bare.SetDeviceTimeOffset_s("EmTrackerDevice", -0.035);
  const QString barePath = Path("bare.xml");
  bare.Save(barePath.toStdString());
  ASSERT_TRUE(panel.loadCalibration(barePath));
  EXPECT_EQ(Shown(panel, "X = ShaftToShaftBody"), kNotCalibrated);
  EXPECT_EQ(Shown(panel, "Time offset EmTrackerDevice"), "-0.0350 s");
  EXPECT_THAT(Label(panel, "messageLabel").toStdString(),
              HasSubstr("the session keeps its calibration"));
  EXPECT_DOUBLE_EQ(session.tuning().threshold, 12.5);
}

}  // namespace
}  // namespace emtrust
