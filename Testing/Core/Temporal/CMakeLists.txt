emtrust_add_test(emtrust_temporal_test
  SOURCES
    TemporalCalibrationTest.cc
    TransformPathTest.cc
  DEPENDS emtrust_temporal)

# The real water-tank recordings (skipped when absent).
emtrust_add_test(emtrust_temporal_plusdata_test
  SOURCES
    TemporalPlusDataTest.cc
  DEPENDS emtrust_pipeline)
