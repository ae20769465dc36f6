hallux_gtest(terrain_tests SOURCES terrain_spec_test.cpp sphere_contact_test.cpp terrain_cells_test.cpp
             LIBS hallux_terrain_message LABELS terrain)
