# Logic/Scene: the host-neutral scene model, the latest value of every published item as a node.
emtrust_add_library(emtrust_scene
  SOURCES
    DistrustHistory.cc
    SceneModel.cc
    SceneNode.cc
    SceneShapes.cc
    SceneStyle.cc
    SlicerNodes.cc
  DEPENDS emtrust_pipeline)
