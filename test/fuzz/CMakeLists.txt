# Fuzz tests: mutated messages through every node's decode path, mutated logs
# through every log reader, mutated GRF files through the GRF reader.  Seeds
# are fixed: each run sends the same inputs.
hallux_gtest(fuzz_message_tests SOURCES mutator.cpp message_fuzz_test.cpp
             LIBS hallux_plant_node hallux_planner_node hallux_controller_node hallux_hold LABELS fuzz)
hallux_gtest(fuzz_log_tests SOURCES mutator.cpp log_fuzz_test.cpp
             LIBS hallux_walk_run hallux_run_log hallux_lcm_log LABELS fuzz)
add_dependencies(fuzz_log_tests hallux-log-summary)
if(TARGET hallux_render)  # hallux-render's log reader too, when it is built
  target_link_libraries(fuzz_log_tests PRIVATE hallux_render)
  target_compile_definitions(fuzz_log_tests PRIVATE HALLUX_HAVE_RENDER=1)
endif()
hallux_gtest(fuzz_grf_tests SOURCES mutator.cpp mot_fuzz_test.cpp ${PROJECT_SOURCE_DIR}/test/grf/synthetic_files.cpp
             LIBS hallux_grf LABELS fuzz)
target_include_directories(fuzz_grf_tests PRIVATE ${PROJECT_SOURCE_DIR}/test/grf)
