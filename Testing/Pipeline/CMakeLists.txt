emtrust_add_test(emtrust_pipeline_test
  SOURCES
    MessageRecorderMetadataTest.cc
    MessageRecorderTest.cc
    RecordingDetectorTest.cc
    UltrasoundFramesTest.cc
    UpstreamTimingTest.cc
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

# The live simulator and a synthetic hand as message streams, for the hand-eye capture's tests
# and the calibration panel's.
emtrust_add_library(emtrust_capture_streams
  SOURCES
    SimulatorFeed.cc
    SyntheticHand.cc
  DEPENDS emtrust_pipeline emtrust_devices emtrust_live emtrust_world emtrust_synthetic)
target_include_directories(emtrust_capture_streams PUBLIC "${PROJECT_SOURCE_DIR}/Testing")
target_compile_definitions(emtrust_capture_streams PRIVATE
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")

# Guided hand-eye capture, against `emtrust calibrate handeye` on the simulator's recording.
emtrust_add_test(emtrust_handeye_capture_test
  SOURCES
    HandEyeCaptureTest.cc
    ../Cli/CommandRun.cc
    ../Support/AllocationCounter.cc
  DEPENDS emtrust_capture_streams emtrust_plusconfig)
target_compile_definitions(emtrust_handeye_capture_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_handeye_capture_test emtrust)
