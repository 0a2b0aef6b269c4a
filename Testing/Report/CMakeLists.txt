# The report of a bridge run (Logic/Report).
emtrust_add_test(emtrust_report_test
  SOURCES
    ReportTest.cc
  DEPENDS emtrust_report ${OpenCV_LIBS})
target_include_directories(emtrust_report_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
