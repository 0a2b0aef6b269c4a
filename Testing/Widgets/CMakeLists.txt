# Widget tests, offscreen: one program per widget, each with a QApplication (WidgetTestMain.cc).
# Screenshots go to the build folder's Testing/Widgets/screenshots.
set(EMTRUST_WIDGET_SCREENSHOTS "${CMAKE_CURRENT_BINARY_DIR}/screenshots")

function(emtrust_add_widget_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} WidgetTestMain.cc)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} emtrust_testsupport GTest::gtest
                                        Qt5::Widgets emtrust_warnings)
  target_compile_definitions(${name} PRIVATE
    EMTRUST_WIDGET_SCREENSHOTS="${EMTRUST_WIDGET_SCREENSHOTS}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

emtrust_add_widget_test(emtrust_calibration_widget_test
  SOURCES qSlicerEMTrustCalibrationWidgetTest.cc
  DEPENDS emtrust_widgets emtrust_capture_streams emtrust_host emtrust_world)
