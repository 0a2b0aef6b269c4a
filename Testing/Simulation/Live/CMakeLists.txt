emtrust_add_test(emtrust_live_test
  SOURCES
    ImageRecordingsTest.cc
    SimulatorSourceTest.cc
  DEPENDS emtrust_live emtrust_vision)
