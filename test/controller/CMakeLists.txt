hallux_gtest(controller_dynamics_tests SOURCES dynamics_test.cpp
             LIBS hallux_controller hallux_plant LABELS controller)
# Closed loop over memq://: PlantNode + ControllerNode in one process.
hallux_gtest(controller_standing_tests SOURCES standing_test.cpp
             LIBS hallux_controller_node hallux_plant_node LABELS controller)
target_compile_definitions(controller_standing_tests PRIVATE ACCEL_TOLERANCE=1.0)
