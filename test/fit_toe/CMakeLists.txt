# Tests of tools/fit_toe/fit (hallux_fit_toe) and hallux-fit-toe.
# fit: no simulation; fit_sim: real walks (about a minute); fit_long: the
# synthetic recovery (about 30 walks).
hallux_gtest(fit_toe_residual_test SOURCES residual_test.cpp LIBS hallux_fit_toe LABELS fit)
hallux_gtest(fit_toe_identifiability_test SOURCES identifiability_test.cpp LIBS hallux_fit_toe LABELS fit)
hallux_gtest(fit_toe_simulation_test SOURCES simulation_test.cpp LIBS hallux_fit_toe LABELS fit_sim)
# Reads the human GRF files of HALLUX_HUMAN_GRF_DIR; skips itself without them.
hallux_gtest(fit_toe_human_data_test SOURCES human_data_test.cpp LIBS hallux_fit_toe LABELS fit_sim)
hallux_gtest(fit_toe_recovery_test SOURCES recovery_test.cpp LIBS hallux_fit_toe LABELS fit_long)

add_test(NAME fit_toe_exe_help COMMAND hallux-fit-toe --help)
set_tests_properties(fit_toe_exe_help PROPERTIES LABELS fit
                     PASS_REGULAR_EXPRESSION "hallux-fit-toe.*--start-stiffness")
add_test(NAME fit_toe_exe_missing_file COMMAND hallux-fit-toe ${CMAKE_CURRENT_BINARY_DIR}/no_such_grf.mot
         --out ${CMAKE_CURRENT_BINARY_DIR}/never)
set_tests_properties(fit_toe_exe_missing_file PROPERTIES LABELS fit
                     PASS_REGULAR_EXPRESSION "hallux-fit-toe: .*no_such_grf.mot")
# Two walks: the program end to end (synthetic reference, no iterations): the
# same spring reproduces its own profile exactly, the three files appear and
# fit.txt carries its identifiability lines
# (PASS_REGULAR_EXPRESSION ignores the exit code, hence the marker).
add_test(NAME fit_toe_exe_synthetic
         COMMAND sh -c "$<TARGET_FILE:hallux-fit-toe> --synthetic-stiffness 60 --start-stiffness 60 --scan 0 --max-iterations 0 --out '${CMAKE_CURRENT_BINARY_DIR}/synthetic' && test -s '${CMAKE_CURRENT_BINARY_DIR}/synthetic/fit.txt' && test -s '${CMAKE_CURRENT_BINARY_DIR}/synthetic/profiles.csv' && grep -q '^identified: ' '${CMAKE_CURRENT_BINARY_DIR}/synthetic/fit.txt' && grep -q '^human_scaled_stiffness: 22 56' '${CMAKE_CURRENT_BINARY_DIR}/synthetic/fit.txt' && { ! command -v gnuplot >/dev/null || test -s '${CMAKE_CURRENT_BINARY_DIR}/synthetic/fit.png'; } && echo FILES_WRITTEN")
set_tests_properties(fit_toe_exe_synthetic PROPERTIES LABELS fit_sim PASS_REGULAR_EXPRESSION "cost 0 -> 0 .*FILES_WRITTEN")
