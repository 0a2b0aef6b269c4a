// EMTrust in the real Slicer as a user finds it: loaded by Slicer's module factory beside
// SlicerOpenIGTLink's modules, listed under IGT in the module menu, its panel set up inside
// Slicer's module panel with its controls and the shared widgets, drawn (its pixels checked).
#include <gtest/gtest.h>
#include <qSlicerAbstractCoreModule.h>
#include <qSlicerApplication.h>
#include <qSlicerModuleManager.h>
#include <qSlicerModulePanel.h>
#include <qSlicerModuleSelectorToolBar.h>
#include <qSlicerModulesMenu.h>

#include <QLabel>
#include <QMainWindow>
#include <QPushButton>
#include <QRadioButton>
#include <set>

#include "SlicerApp.h"
#include "qSlicerEMTrustModuleWidget.h"
#include "vtkSlicerEMTrustLogic.h"

namespace emtrust {
namespace {

using namespace testing;

TEST(SlicerAppModule, EMTrustIsLoadedBesideOpenIgtLinkIfAndListedUnderIgt) {
  const QStringList loaded = SlicerApp()->moduleManager()->modulesNames();
  for (const char* name : {"EMTrust", "OpenIGTLinkIF", "OpenIGTLinkRemote", "PlusRemote",
                           "Transforms", "Volumes", "Models", "Sequences", "Data"}) {
    EXPECT_TRUE(loaded.contains(name)) << name << " not loaded";
  }
  qSlicerAbstractCoreModule* module = SlicerModule("EMTrust");
  ASSERT_TRUE(module);
  EXPECT_TRUE(module->categories().contains("IGT"));
  EXPECT_TRUE(module->dependencies().contains("OpenIGTLinkIF"));
  auto* logic = vtkSlicerEMTrustLogic::SafeDownCast(module->logic());
  ASSERT_TRUE(logic) << "the module's logic is "
                     << (module->logic() ? module->logic()->GetClassName() : "none");
  EXPECT_EQ(logic->GetMRMLScene(), SlicerScene());
  ASSERT_TRUE(logic->GetCore());

  auto* selector = SlicerWindow()->findChild<qSlicerModuleSelectorToolBar*>();
  ASSERT_TRUE(selector);
  qSlicerModulesMenu* menu = selector->modulesMenu();
  QAction* entry = menu->moduleAction("EMTrust");
  ASSERT_TRUE(entry) << "EMTrust is not in the module menu";
  QMenu* igt = nullptr;
  for (QAction* action : menu->actions()) {
    if (action->menu() && action->text() == "IGT") igt = action->menu();
  }
  ASSERT_TRUE(igt) << "no IGT category in the module menu";
  std::set<QString> inIgt;
  for (QAction* action : igt->actions()) inIgt.insert(action->text());
  EXPECT_TRUE(inIgt.count("EMTrust")) << "EMTrust is not under IGT";
  EXPECT_TRUE(inIgt.count(SlicerModule("OpenIGTLinkIF")->title())) << "OpenIGTLinkIF not under IGT";
}

TEST(SlicerAppModule, ItsPanelSetsUpInSlicersModulePanel) {
  qSlicerEMTrustModuleWidget* panel = OpenEMTrustPanel();
  ASSERT_TRUE(panel);
  auto* modulePanel = SlicerWindow()->findChild<qSlicerModulePanel*>();
  ASSERT_TRUE(modulePanel);
  EXPECT_EQ(modulePanel->currentModuleName(), "EMTrust");
  EXPECT_TRUE(modulePanel->isAncestorOf(panel)) << "the panel is not inside Slicer's module panel";
  ASSERT_TRUE(ProcessEventsUntil([&] { return panel->isVisible(); }, std::chrono::seconds(10)));
  for (const char* name : {"StartButton", "LoadCalibrationButton", "CreateModelsButton"}) {
    auto* button = panel->findChild<QPushButton*>(name);
    ASSERT_TRUE(button) << name;
    EXPECT_TRUE(button->isVisible()) << name;
  }
  EXPECT_EQ(panel->findChild<QPushButton*>("StartButton")->text(), "Start");
  EXPECT_TRUE(panel->findChild<QRadioButton*>("NodesInputRadio")->isChecked())
      << "OpenIGTLinkIF's nodes are the default input";
  EXPECT_FALSE(panel->isRunning());

  // Drawn: the panel's picture has its text and widgets, not one flat colour.
  const QImage picture = panel->grab().toImage();
  ASSERT_GT(picture.width(), 200);
  ASSERT_GT(picture.height(), 300);
  std::set<QRgb> colours;
  for (int y = 0; y < picture.height(); y += 3) {
    for (int x = 0; x < picture.width(); x += 3) colours.insert(picture.pixel(x, y));
  }
  EXPECT_GT(colours.size(), 20u);
}

}  // namespace
}  // namespace emtrust
