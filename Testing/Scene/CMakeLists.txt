# The host-neutral scene model (Logic/Scene), fed by the real online pipeline.
emtrust_add_test(emtrust_scene_test
  SOURCES
    SceneModelTest.cc
    SlicerNodesTest.cc
    ../Support/AllocationCounter.cc
  DEPENDS emtrust_scene emtrust_online_rig)
