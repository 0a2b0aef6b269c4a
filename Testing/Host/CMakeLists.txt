# The host session (Logic/Host) for real: the in-process simulator, loopback upstream and
# downstream, recording, tuning.
emtrust_add_test(emtrust_host_test
  SOURCES
    OnlineSessionTest.cc
    SessionUpstreamsTest.cc
  DEPENDS emtrust_host emtrust_online_rig emtrust_sequence)

# The session's streams into the guided hand-eye capture, with the in-process simulator.
emtrust_add_test(emtrust_host_capture_test
  SOURCES
    HandEyeCaptureSessionTest.cc
  DEPENDS emtrust_host)
target_compile_definitions(emtrust_host_capture_test PRIVATE
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")

# The session's downstream server driven by PLUS's remote-control commands, built by hand.
emtrust_add_test(emtrust_host_commands_test
  SOURCES
    SessionCommandsTest.cc
  DEPENDS emtrust_host emtrust_sequence emtrust_igtl_wire)
target_compile_definitions(emtrust_host_commands_test PRIVATE
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")

# `run --record`'s recording thread against the heap policy of emtrust's main (HeapPolicy.h).
emtrust_add_test(emtrust_recording_thread_test
  SOURCES
    RecordingThreadTest.cc
  DEPENDS emtrust_host emtrust_sequence)
