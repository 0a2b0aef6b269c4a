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
    SyntheticSingleWall.cc
    TipModels.cc
  DEPENDS emtrust_geometry emtrust_tracking emtrust_calibration)
target_include_directories(emtrust_synthetic PUBLIC "${PROJECT_SOURCE_DIR}/Testing")

# Synthetic recordings as PLUS sequences, and the generator the demo and CLI tests run.
emtrust_add_library(emtrust_synthetic_sequence
  SOURCES
    SyntheticSequence.cc
  DEPENDS emtrust_synthetic emtrust_sequence)
target_include_directories(emtrust_synthetic_sequence PUBLIC "${PROJECT_SOURCE_DIR}/Testing")

# Rendered single-wall ultrasound calibration recordings.
emtrust_add_library(emtrust_synthetic_ultrasound
  SOURCES
    SyntheticUltrasoundRecording.cc
  DEPENDS emtrust_synthetic emtrust_sequence emtrust_render)
target_include_directories(emtrust_synthetic_ultrasound PUBLIC "${PROJECT_SOURCE_DIR}/Testing")

add_executable(emtrust_synthesize SynthesizeMain.cc)
target_link_libraries(emtrust_synthesize PRIVATE emtrust_synthetic_sequence emtrust_plusconfig
                                                 CLI11::CLI11 emtrust_warnings)

# The hand-eye accuracy study against OpenCV, shared by its test and the benchmark.
emtrust_add_library(emtrust_handeye_accuracy
  SOURCES
    HandEyeAccuracy.cc
  DEPENDS emtrust_calibration emtrust_synthetic ${OpenCV_LIBS})
target_include_directories(emtrust_handeye_accuracy SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# OpenIGTLink messages built byte by byte from the protocol's description, and a plain-socket
# peer that sends and receives them whole: for the codec, server, client and command tests.
emtrust_add_library(emtrust_igtl_wire
  SOURCES
    HandBuiltIgtl.cc
    RawIgtlPeer.cc
  DEPENDS emtrust_igtl emtrust::OpenIGTLink Eigen3::Eigen)
target_include_directories(emtrust_igtl_wire PUBLIC "${PROJECT_SOURCE_DIR}/Testing")
