# The report of a bridge run and the report page (Logic/Report).
emtrust_add_test(emtrust_report_test
  SOURCES
    HtmlReportTest.cc
    ReportTest.cc
  DEPENDS emtrust_report ${OpenCV_LIBS})
target_include_directories(emtrust_report_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Table 3's overlay errors (eq. 10–11) against a synthetic camera with a known marker.
emtrust_add_test(emtrust_overlay_errors_test
  SOURCES
    OverlayErrorsTest.cc
    OverlayEvaluationTest.cc
    ../Support/AllocationCounter.cc
  DEPENDS emtrust_report)
