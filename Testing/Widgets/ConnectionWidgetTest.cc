// The connection panel drives a real session: connected to a real device server on loopback and
// to the simulator in this process, it shows the link's state and fills the stream table; its
// downstream server shows the port it bound and its clients; what the session refuses is shown
// in the panel. Waits are bounded; nothing depends on how fast this machine is.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <set>

#include "Host/OnlineSession.h"
#include "IGTL/IgtlClient.h"
#include "Scene/SceneModel.h"
#include "Simulation/World/TrueCalibration.h"
#include "UpstreamRig.h"
#include "WidgetTesting.h"
#include "qSlicerEMTrustConnectionWidget.h"

namespace emtrust {
namespace {

using testing::Find;
using testing::Grab;
using testing::SaveScreenshot;
using testing::UpstreamRig;
using testing::WaitUntil;

QString Text(qSlicerEMTrustConnectionWidget& widget, const char* label) {
  return Find<QLabel>(widget, label)->text();
}

// The table's rows by stream name: messages, rate (Hz) and age (s) as shown.
struct Row {
  QString type;
  double messages;
  double rate_Hz;
  double age_s;
};
std::map<QString, Row> Streams(qSlicerEMTrustConnectionWidget& widget) {
  QTableWidget* table = Find<QTableWidget>(widget, "streamTable");
  std::map<QString, Row> rows;
  for (int r = 0; r < table->rowCount(); ++r) {
    const auto cell = [&](int c) { return table->item(r, c) ? table->item(r, c)->text() : ""; };
    rows[cell(0)] = {cell(1), cell(2).toDouble(), cell(3).toDouble(), cell(4).toDouble()};
  }
  return rows;
}

TEST(ConnectionWidget, AloneItIsIdleAndCannotConnect) {
  qSlicerEMTrustConnectionWidget widget;
  widget.resize(440, 560);
  SaveScreenshot(Grab(widget), "connection-alone");
  EXPECT_FALSE(Find<QPushButton>(widget, "connectButton")->isEnabled());
  EXPECT_FALSE(Find<QPushButton>(widget, "disconnectButton")->isEnabled());
  EXPECT_EQ(Text(widget, "linkStateLabel"), "idle");
  EXPECT_EQ(Find<QTableWidget>(widget, "streamTable")->rowCount(), 0);
  const UpstreamSpec upstream = widget.upstream();
  EXPECT_EQ(upstream.kind, UpstreamSpec::Kind::kIgtl);
  EXPECT_EQ(upstream.host, "127.0.0.1");
  EXPECT_EQ(upstream.port, kDefaultIgtlPort);
  EXPECT_FALSE(Find<QPushButton>(widget, "connectButton")->icon().isNull()) << "the qrc's icon";
}

class ConnectionWidgetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    widget_.resize(440, 560);
    widget_.show();
    widget_.setSession(&session_);
  }

  UpstreamRig upstream_;
  SceneModel model_;
  OnlineSession session_{upstream_.Calibration(), &model_};
  qSlicerEMTrustConnectionWidget widget_;
};

TEST_F(ConnectionWidgetTest, ConnectedToADeviceServerItShowsTheLinkAndEachStream) {
  UpstreamSpec spec;
  spec.port = upstream_.server.port();
  widget_.setUpstream(spec);
  Find<QPushButton>(widget_, "connectButton")->click();
  ASSERT_TRUE(upstream_.Send(0.0, 2.0));
  const std::set<QString> expected = {"ShaftBodyToTracker", "EmBodyToTracker", "LapBodyToTracker",
                                      "ShaftToEmTracker", "TipToEmTracker"};
  EXPECT_TRUE(WaitUntil([&] {
    const auto rows = Streams(widget_);
    for (const QString& name : expected) {
      if (!rows.count(name) || rows.at(name).messages < 80) return false;
    }
    return true;
  })) << "the table fills from the session's status on the panel's timer";
  const auto rows = Streams(widget_);
  for (const QString& name : expected) {
    EXPECT_EQ(rows.at(name).type, "TRANSFORM") << name.toStdString();
    EXPECT_EQ(rows.at(name).messages, 80) << name.toStdString();
    EXPECT_GE(rows.at(name).age_s, 0.0);
  }
  EXPECT_TRUE(Text(widget_, "linkStateLabel").startsWith("connected"))
      << Text(widget_, "linkStateLabel").toStdString();
  EXPECT_EQ(Text(widget_, "connectionsLabel"), "1");
  EXPECT_TRUE(Find<QPushButton>(widget_, "disconnectButton")->isEnabled());
  SaveScreenshot(Grab(widget_), "connection-igtl");

  Find<QPushButton>(widget_, "disconnectButton")->click();
  EXPECT_EQ(Text(widget_, "linkStateLabel"), "idle");
  EXPECT_FALSE(Find<QPushButton>(widget_, "disconnectButton")->isEnabled());
}

TEST_F(ConnectionWidgetTest, AServerThatIsNotThereLeavesItConnectingWithTheClientsError) {
  const std::uint16_t port = upstream_.server.port();
  upstream_.server.Stop();
  UpstreamSpec spec;
  spec.port = port;
  widget_.setUpstream(spec);
  Find<QPushButton>(widget_, "connectButton")->click();
  EXPECT_TRUE(WaitUntil([&] { return !Text(widget_, "lastErrorLabel").isEmpty(); }));
  EXPECT_TRUE(Text(widget_, "linkStateLabel").startsWith("connecting"))
      << Text(widget_, "linkStateLabel").toStdString();
  SaveScreenshot(Grab(widget_), "connection-refused");
}

TEST(ConnectionWidget, ConnectedToTheSimulatorInThisProcessItShowsItsStreams) {
  PlusConfiguration truth;
  world::WriteTrueCalibration(world::DefaultWorldConfig(), 0.01, &truth);
  SceneModel model;
  OnlineSession session(truth, &model);
  qSlicerEMTrustConnectionWidget widget;
  widget.resize(440, 560);
  widget.setSession(&session);
  UpstreamSpec spec;
  spec.kind = UpstreamSpec::Kind::kSimulator;
  spec.scenario = "freehand";
  spec.seed = 3;
  widget.setUpstream(spec);
  EXPECT_EQ(widget.upstream().scenario, "freehand");
  EXPECT_EQ(widget.upstream().seed, 3u);
  Find<QPushButton>(widget, "connectButton")->click();
  EXPECT_TRUE(WaitUntil([&] {
    const auto rows = Streams(widget);
    return rows.count("ShaftToEmTracker") && rows.at("ShaftToEmTracker").rate_Hz > 0.0 &&
           rows.count("ShaftBodyToTracker") && rows.at("ShaftBodyToTracker").messages > 0;
  }));
  EXPECT_TRUE(Text(widget, "linkStateLabel").startsWith("connected"))
      << Text(widget, "linkStateLabel").toStdString();
  EXPECT_TRUE(Text(widget, "linkStateLabel").contains("freehand"));
  SaveScreenshot(Grab(widget), "connection-simulator");
  Find<QPushButton>(widget, "disconnectButton")->click();
}

TEST_F(ConnectionWidgetTest, TheDownstreamServerShowsTheBoundPortAndItsClients) {
  Find<QSpinBox>(widget_, "listenPortSpinBox")->setValue(0);  // any free port
  Find<QCheckBox>(widget_, "listenCheckBox")->setChecked(true);
  const SessionStatus status = session_.status();
  ASSERT_TRUE(status.listening) << Text(widget_, "errorLabel").toStdString();
  ASSERT_NE(status.listenPort, 0);
  EXPECT_TRUE(Text(widget_, "listenStatusLabel").contains(QString::number(status.listenPort)));
  IgtlClientOptions options;
  options.port = status.listenPort;
  IgtlClient slicer(options);  // as Slicer's OpenIGTLinkIF connects
  slicer.Start();
  EXPECT_TRUE(WaitUntil([&] { return Text(widget_, "listenStatusLabel").endsWith("· 1 client"); }))
      << Text(widget_, "listenStatusLabel").toStdString();
  SaveScreenshot(Grab(widget_), "connection-listening");
  slicer.Stop();
  Find<QCheckBox>(widget_, "listenCheckBox")->setChecked(false);
  EXPECT_FALSE(session_.status().listening);
  EXPECT_EQ(Text(widget_, "listenStatusLabel"), "not serving");
}

TEST_F(ConnectionWidgetTest, APortThatCannotBeBoundIsShownInThePanel) {
  Find<QSpinBox>(widget_, "listenPortSpinBox")->setValue(upstream_.server.port());  // taken
  Find<QCheckBox>(widget_, "listenCheckBox")->setChecked(true);
  EXPECT_FALSE(session_.status().listening);
  EXPECT_FALSE(Text(widget_, "errorLabel").isEmpty());
  EXPECT_FALSE(Find<QCheckBox>(widget_, "listenCheckBox")->isChecked());
  EXPECT_EQ(Text(widget_, "listenStatusLabel"), "not serving");
  SaveScreenshot(Grab(widget_), "connection-port-taken");
}

}  // namespace
}  // namespace emtrust
