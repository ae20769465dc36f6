# Tests that start real processes (tools/hallux in a private network namespace).
hallux_gtest(process_tests SOURCES process_roundtrip_test.cpp
             LIBS hallux_plant_node hallux_hold LABELS integration)
add_dependencies(process_tests hallux-plant hallux-hold)
