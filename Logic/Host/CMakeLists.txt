# Logic/Host: what every host runs — the upstream link (OpenIGTLink or the simulator in this
# process), the pipeline's tracking and image threads, the downstream server and the recording.
emtrust_add_library(emtrust_host
  SOURCES
    HeapPolicy.cc
    MessageQueue.cc
    OnlineSession.cc
    OnlineSessionCapture.cc
    RecordingThread.cc
    SessionCommands.cc
    SessionSinks.cc
    SimulatorCalibration.cc
    SimulatorTruth.cc
    StreamTable.cc
    Upstream.cc
  DEPENDS emtrust_scene emtrust_pipeline emtrust_igtl emtrust_devices emtrust_live emtrust_world
          emtrust_vision_correction emtrust_plusconfig emtrust_remote)
# The simulator's device set in the source tree: the in-process simulator's default.
target_compile_definitions(emtrust_host PRIVATE
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")
