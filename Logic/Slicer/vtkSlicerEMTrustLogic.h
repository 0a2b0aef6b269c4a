#pragma once

#include <vtkCommand.h>

#include <memory>

#include "vtkSlicerEMTrustModuleLogicExport.h"
#include "vtkSlicerModuleLogic.h"

namespace emtrust {
class MrmlModuleCore;
}

// EMTrust's module logic in Slicer's application: it only holds the module's core
// (Logic/MRML/MrmlModuleCore.h, built and tested with Slicer's MRML core alone) for the
// application's scene, with the message time stamps of OpenIGTLinkIF's nodes
// (OpenIgtLinkIfMessageTime), and stops the session when the scene is closed. Everything it does
// is the core's; this class decides nothing.
class VTK_SLICER_EMTRUST_MODULE_LOGIC_EXPORT vtkSlicerEMTrustLogic : public vtkSlicerModuleLogic {
 public:
  enum {
    // Before the session stops because the scene closes or is replaced: whoever holds the
    // session or its scene model lets go of them.
    SessionStoppingEvent = vtkCommand::UserEvent + 2201,
    // A scene was loaded or closed: the parameter node may be another one.
    ParametersChangedEvent,
  };
  static vtkSlicerEMTrustLogic* New();
  vtkTypeMacro(vtkSlicerEMTrustLogic, vtkSlicerModuleLogic);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The core of the current scene; null before the application has given the logic a scene.
  emtrust::MrmlModuleCore* GetCore() const;

 protected:
  vtkSlicerEMTrustLogic();
  ~vtkSlicerEMTrustLogic() override;

  void SetMRMLSceneInternal(vtkMRMLScene* newScene) override;
  void OnMRMLSceneStartClose() override;
  void OnMRMLSceneEndClose() override;
  void OnMRMLSceneEndImport() override;

 private:
  vtkSlicerEMTrustLogic(const vtkSlicerEMTrustLogic&) = delete;
  void operator=(const vtkSlicerEMTrustLogic&) = delete;

  std::unique_ptr<emtrust::MrmlModuleCore> Core;
};
