#include "SlicerApp.h"

#include <gtest/gtest.h>
#include <qSlicerAbstractCoreModule.h>
#include <qSlicerApplication.h>
#include <qSlicerLayoutManager.h>
#include <qSlicerModuleManager.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include "Host/SimulatorCalibration.h"
#include "qSlicerEMTrustModuleWidget.h"
#include "vtkSlicerEMTrustLogic.h"

namespace emtrust::testing {

namespace fs = std::filesystem;

qSlicerApplication* SlicerApp() { return qSlicerApplication::application(); }

QMainWindow* SlicerWindow() { return SlicerApp()->mainWindow(); }

vtkMRMLScene* SlicerScene() { return SlicerApp()->mrmlScene(); }

qSlicerAbstractCoreModule* SlicerModule(const char* name) {
  return SlicerApp()->moduleManager()->module(name);
}

qSlicerEMTrustModuleWidget* OpenEMTrustPanel() {
  SlicerApp()->layoutManager()->selectModule("EMTrust");
  ProcessEventsFor(std::chrono::milliseconds(100));
  qSlicerAbstractCoreModule* module = SlicerModule("EMTrust");
  return module ? dynamic_cast<qSlicerEMTrustModuleWidget*>(module->widgetRepresentation())
                : nullptr;
}

MrmlModuleCore* EMTrustCore() {
  qSlicerAbstractCoreModule* module = SlicerModule("EMTrust");
  auto* logic = module ? vtkSlicerEMTrustLogic::SafeDownCast(module->logic()) : nullptr;
  return logic ? logic->GetCore() : nullptr;
}

bool ProcessEventsUntil(const std::function<bool()>& done, std::chrono::milliseconds bound) {
  QElapsedTimer since;
  since.start();
  while (!done()) {
    if (since.elapsed() > bound.count()) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(2);
  }
  return true;
}

void ProcessEventsFor(std::chrono::milliseconds duration) {
  ProcessEventsUntil([] { return false; }, duration);
}

fs::path TestFolder() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path folder = fs::temp_directory_path() /
                          ("emtrust_slicer_" + std::to_string(getpid()) + "_" + test->name());
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string SimulatorConfig() { return DefaultSimulatorConfig(); }

std::string WriteSimulatorCalibration(const fs::path& folder) {
  const std::string path = (folder / "calibration.xml").string();
  SimulatorCalibration(SimulatorConfig()).Save(path);
  return path;
}

}  // namespace emtrust::testing
