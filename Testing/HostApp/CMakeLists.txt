# EMTrustHost run as a user runs it, under Xvfb (the test program and its children share the
# virtual display; discovery included, through CROSSCOMPILING_EMULATOR) with Mesa's software GL.
add_executable(emtrust_host_app_test
  HostAppTest.cc
  ../Cli/ChildProcess.cc)
target_include_directories(emtrust_host_app_test PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cli")
target_include_directories(emtrust_host_app_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(emtrust_host_app_test PRIVATE emtrust_host emtrust_vision ${OpenCV_LIBS}
                      nlohmann_json::nlohmann_json GTest::gtest_main emtrust_warnings)
target_compile_definitions(emtrust_host_app_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_HOST_EXECUTABLE="$<TARGET_FILE:EMTrustHost>")
add_dependencies(emtrust_host_app_test emtrust EMTrustHost)
# OpenIGTLink's example client (Testing/IGTL builds it when Debian's examples are installed).
if(TARGET emtrust_igtl_receive_client)
  target_compile_definitions(emtrust_host_app_test PRIVATE
    EMTRUST_RECEIVE_CLIENT="$<TARGET_FILE:emtrust_igtl_receive_client>")
  add_dependencies(emtrust_host_app_test emtrust_igtl_receive_client)
endif()
set_target_properties(emtrust_host_app_test PROPERTIES
  CROSSCOMPILING_EMULATOR "xvfb-run;-a;-s;-screen 0 1920x1200x24")
gtest_discover_tests(emtrust_host_app_test DISCOVERY_TIMEOUT 120
  PROPERTIES TIMEOUT 300 ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
