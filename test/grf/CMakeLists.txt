# Tests of tools/fit_toe/grf (hallux_grf) and hallux-grf-profile.
hallux_gtest(grf_synthetic_test SOURCES synthetic_files.cpp synthetic_test.cpp frame_test.cpp
             LIBS hallux_grf LABELS grf)
hallux_gtest(grf_error_test SOURCES synthetic_files.cpp error_test.cpp LIBS hallux_grf LABELS grf)
hallux_gtest(grf_reference_test SOURCES reference_test.cpp LIBS hallux_grf LABELS grf)
# Reads the human GRF files of HALLUX_HUMAN_GRF_DIR; skips itself without them.
hallux_gtest(grf_human_files_test SOURCES human_files_test.cpp LIBS hallux_grf LABELS grf)

add_test(NAME grf_exe_help COMMAND hallux-grf-profile --help)
set_tests_properties(grf_exe_help PROPERTIES LABELS grf
                     PASS_REGULAR_EXPRESSION "hallux-grf-profile.*--body-mass")
add_test(NAME grf_exe_missing_file
         COMMAND hallux-grf-profile ${CMAKE_CURRENT_BINARY_DIR}/no_such_grf.mot --no-plot
                 --csv ${CMAKE_CURRENT_BINARY_DIR}/never_written.csv)
set_tests_properties(grf_exe_missing_file PROPERTIES LABELS grf WILL_FAIL TRUE)
