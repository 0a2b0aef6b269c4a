emtrust_add_test(emtrust_pipeline_test
  SOURCES
    RecordingDetectorTest.cc
    UltrasoundFramesTest.cc
  DEPENDS emtrust_pipeline emtrust_synthetic_sequence emtrust_synthetic_bscan)
target_include_directories(emtrust_pipeline_test PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Vision")

# Synthetic streams for the online pipeline, shared by its tests and benchmark.
emtrust_add_library(emtrust_online_rig
  SOURCES OnlineRig.cc
  DEPENDS emtrust_pipeline emtrust_synthetic)
target_include_directories(emtrust_online_rig PUBLIC "${PROJECT_SOURCE_DIR}/Testing")

emtrust_add_test(emtrust_online_pipeline_test
  SOURCES
    IgtlSceneSinkTest.cc
    OnlinePipelineTest.cc
    OnlinePipelineAllocationTest.cc
    ../Support/AllocationCounter.cc
  DEPENDS emtrust_online_rig emtrust_testsupport)
