hallux_gtest(plant_tests SOURCES standing_test.cpp LIBS hallux_plant LABELS plant)
