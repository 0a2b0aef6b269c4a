#pragma once

#include <cstddef>
#include <memory>
#include <string>

class vtkMRMLNode;
class vtkMRMLScene;

namespace emtrust {

class SceneModel;

// The scene model in Slicer's scene (ARCHITECTURE §3, Logic/MRML): every node of `model` that
// PlanSlicerNode gives a class becomes an MRML node of that class and name, created once and then
// only modified — the linear transforms under their parent transform nodes, the B-scan as a
// scalar volume under ImageToTracker, the Overlay as an RGB vector volume, EMTrustStatus as a
// text node, the state and distrust as `EMTrust.*` attributes. It writes when the host calls
// `model.DispatchChanges()`, on the thread that owns the MRML scene (Slicer's main thread), one
// batch per dispatch; the pipeline never waits on it. Images are not copied: the volumes' voxel
// arrays point into the model's published frames, which stay held until the next frame. A node
// of the same name already in the scene without EMTrust's attributes is another's (the one
// OpenIGTLinkIF fills, which MrmlNodeInput reads): it is never written, only hung under.
class MrmlSceneWriter {
 public:
  // Both must outlive the writer; it observes `model` from now on and writes what is there.
  MrmlSceneWriter(SceneModel* model, vtkMRMLScene* scene);
  ~MrmlSceneWriter();  // stops observing; the nodes stay in the scene
  MrmlSceneWriter(const MrmlSceneWriter&) = delete;
  MrmlSceneWriter& operator=(const MrmlSceneWriter&) = delete;

  // The MRML node written for a scene node (by its contract name), or null.
  vtkMRMLNode* NodeFor(const std::string& name) const;
  std::size_t nodesCreated() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emtrust
