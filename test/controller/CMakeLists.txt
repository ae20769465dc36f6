hallux_gtest(controller_dynamics_tests SOURCES dynamics_test.cpp
             LIBS hallux_controller hallux_plant LABELS controller)
# Closed loop over memq://: PlantNode + ControllerNode in one process.
hallux_gtest(controller_standing_tests SOURCES standing_test.cpp
             LIBS hallux_controller_node hallux_plant_node LABELS controller)
target_compile_definitions(controller_standing_tests PRIVATE ACCEL_TOLERANCE=1.0)
# hallux-plant + hallux-controller as processes (tools/hallux, private network namespace).
hallux_gtest(controller_process_tests SOURCES process_test.cpp LIBS hallux_lcmtypes LABELS "controller;integration")
add_dependencies(controller_process_tests hallux-plant hallux-controller)
hallux_gtest(controller_push_tests SOURCES push_test.cpp
             LIBS hallux_controller_node hallux_plant_node LABELS controller)
# Knee state machine and foot modes on a synthetic gait.
hallux_gtest(controller_walking_state_tests SOURCES walking_state_test.cpp LIBS hallux_controller LABELS controller)
# ControllerNode's plans by tick and run filter, over memq://.
hallux_gtest(controller_node_tests SOURCES plan_by_tick_test.cpp
             LIBS hallux_controller_node hallux_plant LABELS controller)
