#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

class qSlicerAbstractCoreModule;
class qSlicerApplication;
class qSlicerEMTrustModuleWidget;
class QMainWindow;
class vtkMRMLScene;

namespace emtrust {

class MrmlModuleCore;

namespace testing {

// The real Slicer application this test program runs (SlicerAppMain.cc): started as SlicerApp's
// own main() starts it — its main window, its module factories, the loadable modules of Slicer,
// SlicerOpenIGTLink and EMTrust — with a profile (HOME, XDG folders) of its own, under Xvfb.
qSlicerApplication* SlicerApp();
QMainWindow* SlicerWindow();
vtkMRMLScene* SlicerScene();
qSlicerAbstractCoreModule* SlicerModule(const char* name);  // null when not loaded

// EMTrust's panel, opened in Slicer's module panel as a user opens it; and its logic's core.
qSlicerEMTrustModuleWidget* OpenEMTrustPanel();
MrmlModuleCore* EMTrustCore();

// Runs Slicer's event loop until `done` holds or `bound` has passed; whether it held. The bound
// only ends a wait: no test asserts on time.
bool ProcessEventsUntil(const std::function<bool()>& done, std::chrono::milliseconds bound);
void ProcessEventsFor(std::chrono::milliseconds duration);

// A folder of the current test's own, made empty.
std::filesystem::path TestFolder();

// The simulator's device set and its true calibration written to `folder`/calibration.xml.
std::string SimulatorConfig();
std::string WriteSimulatorCalibration(const std::filesystem::path& folder);

}  // namespace testing
}  // namespace emtrust
