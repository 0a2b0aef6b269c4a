#pragma once

#include <memory>
#include <string>
#include <vector>

#include "MRML/MrmlNodeInput.h"

class vtkMRMLScene;
class vtkMRMLScriptedModuleNode;

namespace emtrust {

class OnlineSession;
class SceneModel;

// What EMTrust's Slicer module does, with Slicer's MRML core alone (ARCHITECTURE §3, Logic/MRML):
// vtkSlicerEMTrustLogic (Logic/Slicer) holds one and forwards to it, so that all of it is built
// and tested without Slicer's application. On the thread that owns the scene (Slicer's main
// thread); the session's threads never touch MRML.
//  - Start(): the session on the parameter node's settings — the calibration file, the input
//    (the nodes OpenIGTLinkIF makes, through MrmlNodeInput; or its own OpenIGTLink client to a
//    PlusServer or `emtrust devices`), the tuning;
//  - Update(), from the host's display-rate timer: the scene model's changes into the scene
//    (MrmlSceneWriter), the B-scan frame model in the state's colour;
//  - CreateModels(): the transducer (shaft and tip) and the B-scan's frame as model nodes under
//    ShaftToTracker, TipToTracker and ImageToTracker.
class MrmlModuleCore {
 public:
  // The scene must outlive the core. `messageTime`: where the input nodes' producer keeps the
  // time stamps of their messages (MrmlNodeInput; none: stamped on arrival).
  explicit MrmlModuleCore(vtkMRMLScene* scene, MrmlNodeInput::MessageTime messageTime = {});
  ~MrmlModuleCore();
  MrmlModuleCore(const MrmlModuleCore&) = delete;
  MrmlModuleCore& operator=(const MrmlModuleCore&) = delete;

  // The scene's EMTrust parameter node (made when absent).
  vtkMRMLScriptedModuleNode* parameterNode() const;

  // Throws InputError naming the parameter node's calibration path or value that is wrong; a
  // running session is stopped first.
  void Start();
  void Stop();
  bool running() const;
  void Update();
  void CreateModels();

  // While running; null otherwise. The panel's widgets use them (connection, plot, settings).
  OnlineSession* session() const;
  SceneModel* model() const;
  // While running on the nodes; null otherwise.
  const MrmlNodeInput* nodeInput() const;

  // The OpenIGTLinkIF nodes the input reads: the PLUS device names of the optical bodies, the EM
  // sensors, the laparoscope's telescope, and the B-scan and video streams.
  static std::vector<std::string> InputTransformNames();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emtrust
