# Tests of tools/report (host only: OpenCV). Requirement ids REP-xxx are in tools/report/README.md.
if(IMITFILM_HOST_TOOLS AND NOT CMAKE_CROSSCOMPILING)
  imitfilm_add_gtest(report_tests
    SOURCES plot_test.cpp html_report_test.cpp side_by_side_test.cpp
    LIBS imitfilm_report)
endif()
