# Tests of tools/sweep: the grid, settings and result files (no walks), and
# the real programs on a 2x2 sweep of short walks (about 40 s on 2 cores).
hallux_gtest(sweep_tests
  SOURCES grid_test.cpp record_test.cpp
  LIBS hallux_sweep LABELS sweep PREFIX sweep.)
hallux_gtest(sweep_run_tests
  SOURCES sweep_run_test.cpp
  LIBS hallux_sweep LABELS "sweep;walk" PREFIX sweep.)
add_dependencies(sweep_run_tests hallux-sweep hallux-sweep-walk)

add_test(NAME sweep.exe_help COMMAND hallux-sweep --help)
set_tests_properties(sweep.exe_help PROPERTIES LABELS sweep
                     PASS_REGULAR_EXPRESSION "hallux-sweep.*--model.*--grid.*--jobs.*--out.*--emit-commands.*--collect")
