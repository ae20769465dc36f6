# Tests of tools/walk_report (hallux_walk_report and hallux-walk-report) on
# synthetic LCM logs with known answers.  libpng decodes the figures.
if(NOT TARGET PkgConfig::PNG)
  message(WARNING "libpng not found (install libpng-dev): walk_report tests not built")
  return()
endif()
hallux_gtest(walk_report_tests
  SOURCES synthetic_walk.cpp events_test.cpp metrics_test.cpp output_test.cpp errors_test.cpp
  LIBS hallux_walk_report PkgConfig::PNG LABELS walk_report PREFIX walk_report.)
# errors_test runs the real executable.
add_dependencies(walk_report_tests hallux-walk-report)

add_test(NAME walk_report.exe_help COMMAND hallux-walk-report --help)
set_tests_properties(walk_report.exe_help PROPERTIES LABELS walk_report
                     PASS_REGULAR_EXPRESSION "hallux-walk-report.*--toe.*--flat.*--out")
