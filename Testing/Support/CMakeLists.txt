# Test support: pose matchers and access to the real PLUS recordings (GoogleTest), and the
# seeded synthetic data generator that tests, benchmarks and the demo share (no GoogleTest).
emtrust_add_library(emtrust_testsupport
  SOURCES
    PoseMatchers.cc
    PlusData.cc
  DEPENDS emtrust_geometry emtrust_synthetic GTest::gtest GTest::gmock)
target_include_directories(emtrust_testsupport PUBLIC "${PROJECT_SOURCE_DIR}/Testing")
target_compile_definitions(emtrust_testsupport
  PRIVATE EMTRUST_DEFAULT_PLUS_DATA="${EMTRUST_DEFAULT_PLUS_DATA}")

emtrust_add_library(emtrust_synthetic
  SOURCES
    RandomPoses.cc
    SyntheticDistortion.cc
    SyntheticRecording.cc
    SyntheticSetup.cc
  DEPENDS emtrust_geometry emtrust_tracking)
target_include_directories(emtrust_synthetic PUBLIC "${PROJECT_SOURCE_DIR}/Testing")
