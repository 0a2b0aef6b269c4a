# The device server behind `emtrust devices`: configuration, transform resolution, replay.
add_library(emtrust_devices_testdata STATIC DeviceTestData.cc)
target_include_directories(emtrust_devices_testdata PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(emtrust_devices_testdata PUBLIC emtrust_sequence PRIVATE emtrust_warnings)

emtrust_add_test(emtrust_devices_test
  SOURCES
    DeviceListTest.cc
    DevicesReplayTest.cc
    PlusServerConfigTest.cc
    StreamerLanesTest.cc
    TransformResolverTest.cc
  DEPENDS emtrust_devices emtrust_devices_testdata emtrust::OpenIGTLink)
target_compile_definitions(emtrust_devices_test PRIVATE
  EMTRUST_PLUSCONFIG_DIR="${PROJECT_SOURCE_DIR}/PlusConfig")
