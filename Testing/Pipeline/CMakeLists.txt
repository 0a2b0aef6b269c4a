emtrust_add_test(emtrust_pipeline_test
  SOURCES
    RecordingDetectorTest.cc
  DEPENDS emtrust_pipeline emtrust_synthetic_sequence)
