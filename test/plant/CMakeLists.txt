hallux_gtest(plant_tests SOURCES standing_test.cpp friction_test.cpp model_test.cpp physics_test.cpp node_test.cpp
             validity_test.cpp terrain_contact_test.cpp tree_inertia_test.cpp
             LIBS hallux_plant_node hallux_hold PkgConfig::TINYXML2 LABELS plant)
