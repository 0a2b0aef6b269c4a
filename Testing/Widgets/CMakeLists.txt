# The Qt widgets offscreen: each shows what the scene model says (state colours, texts, plot
# points against the model's values) and its controls change the session. Screenshots of each go
# to screenshots/ in this build folder.
add_executable(emtrust_widgets_test
  ConnectionWidgetTest.cc
  PlotWidgetTest.cc
  SettingsWidgetTest.cc
  StateWidgetTest.cc
  qSlicerEMTrustCalibrationWidgetTest.cc
  UpstreamRig.cc
  WidgetTesting.cc
  WidgetTestMain.cc)
target_link_libraries(emtrust_widgets_test PRIVATE
  emtrust_widgets emtrust_online_rig emtrust_capture_streams emtrust_world emtrust_testsupport
  Qt5::Test GTest::gtest emtrust_warnings)
target_compile_definitions(emtrust_widgets_test PRIVATE
  EMTRUST_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
gtest_discover_tests(emtrust_widgets_test DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 ENVIRONMENT QT_QPA_PLATFORM=offscreen)
