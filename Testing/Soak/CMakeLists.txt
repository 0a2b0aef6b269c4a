# The soak of the whole chain (SoakChain.h): `emtrust devices` → `emtrust run --record` → a
# downstream client. In short as a test (two minutes of the simulator's time), for 20 minutes as
# a benchmark.
add_library(emtrust_soak_chain STATIC SoakChain.cc ../Cli/ChildProcess.cc)
target_include_directories(emtrust_soak_chain PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
                                                     "${PROJECT_SOURCE_DIR}/Testing/Cli")
target_link_libraries(emtrust_soak_chain PUBLIC emtrust_host emtrust_igtl emtrust_sequence
                                         PRIVATE emtrust_warnings)
target_compile_definitions(emtrust_soak_chain PUBLIC
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")
add_dependencies(emtrust_soak_chain emtrust)

if(EMTRUST_BUILD_TESTING)
  emtrust_add_test(emtrust_soak_test
    SOURCES SoakTest.cc
    DEPENDS emtrust_soak_chain)
endif()
if(EMTRUST_BUILD_BENCHMARKS)
  add_executable(emtrust_soak_benchmark SoakBenchmark.cc)
  target_link_libraries(emtrust_soak_benchmark PRIVATE emtrust_soak_chain benchmark::benchmark
                                                       emtrust_warnings)
endif()
