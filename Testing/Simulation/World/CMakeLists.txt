emtrust_add_test(emtrust_world_test
  SOURCES
    BendingTipTest.cc
    PaperProtocolTest.cc
    RecordingTest.cc
    WorldPhysicsTest.cc
  DEPENDS emtrust_world)
target_compile_definitions(emtrust_world_test PRIVATE
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")
