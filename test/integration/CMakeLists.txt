# Tests that start real processes (tools/hallux in a private network namespace).
hallux_gtest(process_tests SOURCES process_roundtrip_test.cpp
             LIBS hallux_plant_node hallux_hold LABELS integration)
add_dependencies(process_tests hallux-plant hallux-hold)
# Every program's command line refuses bad numbers with one line and exit code 1.
hallux_gtest(bad_numbers_tests SOURCES bad_numbers_test.cpp LABELS integration)
add_dependencies(bad_numbers_tests hallux-plant hallux-walk hallux-planner hallux-controller hallux-hold
                 hallux-send-footsteps hallux-walk-report hallux-grf-profile hallux-fit-toe)
if(TARGET hallux-render)
  add_dependencies(bad_numbers_tests hallux-render)
endif()
# tools/hallux --placement, read from stand-in programs.
hallux_gtest(launcher_placement_tests SOURCES launcher_placement_test.cpp LABELS integration)
