emtrust_add_test(emtrust_pipeline_test
  SOURCES
    RecordingDetectorTest.cc
    UltrasoundFramesTest.cc
  DEPENDS emtrust_pipeline emtrust_synthetic_sequence emtrust_synthetic_bscan)
target_include_directories(emtrust_pipeline_test PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Vision")
