#include "vtkSlicerEMTrustLogic.h"

#include <vtkIntArray.h>
#include <vtkMRMLScene.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

#include "MRML/MrmlModuleCore.h"
#include "OpenIgtLinkIfMessageTime.h"

vtkStandardNewMacro(vtkSlicerEMTrustLogic);

vtkSlicerEMTrustLogic::vtkSlicerEMTrustLogic() = default;

vtkSlicerEMTrustLogic::~vtkSlicerEMTrustLogic() {
  if (this->Core) this->InvokeEvent(SessionStoppingEvent);
}

void vtkSlicerEMTrustLogic::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Running: " << (this->Core && this->Core->running() ? "yes" : "no") << "\n";
}

emtrust::MrmlModuleCore* vtkSlicerEMTrustLogic::GetCore() const { return this->Core.get(); }

void vtkSlicerEMTrustLogic::SetMRMLSceneInternal(vtkMRMLScene* newScene) {
  if (this->Core) this->InvokeEvent(SessionStoppingEvent);
  this->Core.reset();  // the old scene's session and nodes' writer go first
  vtkNew<vtkIntArray> events;
  events->InsertNextValue(vtkMRMLScene::StartCloseEvent);
  events->InsertNextValue(vtkMRMLScene::EndCloseEvent);
  events->InsertNextValue(vtkMRMLScene::EndImportEvent);
  this->SetAndObserveMRMLSceneEventsInternal(newScene, events);
  if (newScene) {
    this->Core =
        std::make_unique<emtrust::MrmlModuleCore>(newScene, &emtrust::OpenIgtLinkIfMessageTime);
  }
}

// A scene being closed takes the output nodes with it: the session stops before.
void vtkSlicerEMTrustLogic::OnMRMLSceneStartClose() {
  if (!this->Core || !this->Core->running()) return;
  this->InvokeEvent(SessionStoppingEvent);
  this->Core->Stop();
}

void vtkSlicerEMTrustLogic::OnMRMLSceneEndClose() { this->InvokeEvent(ParametersChangedEvent); }

void vtkSlicerEMTrustLogic::OnMRMLSceneEndImport() { this->InvokeEvent(ParametersChangedEvent); }
