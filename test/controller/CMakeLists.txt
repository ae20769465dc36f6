hallux_gtest(controller_dynamics_tests SOURCES dynamics_test.cpp
             LIBS hallux_controller hallux_plant LABELS controller)
# Closed loop in hallux-walk's loop, standing (closed_loop_support.hpp).
hallux_gtest(controller_standing_tests SOURCES standing_test.cpp LIBS hallux_walk_run LABELS controller)
target_compile_definitions(controller_standing_tests PRIVATE ACCEL_TOLERANCE=1.0)
# hallux-plant + hallux-controller as processes (tools/hallux, private network namespace).
hallux_gtest(controller_process_tests SOURCES process_test.cpp LIBS hallux_lcmtypes LABELS "controller;integration")
add_dependencies(controller_process_tests hallux-plant hallux-controller)
hallux_gtest(controller_push_tests SOURCES push_test.cpp LIBS hallux_walk_run LABELS controller)
# Knee state machine and foot modes on a synthetic gait.
hallux_gtest(controller_walking_state_tests SOURCES walking_state_test.cpp LIBS hallux_controller LABELS controller)
# ICP feedback on hand-made states.
hallux_gtest(controller_icp_feedback_tests SOURCES icp_feedback_test.cpp LIBS hallux_controller LABELS controller)
# The controller's parameter table (config files, assignments, errors).
hallux_gtest(controller_parameter_tests SOURCES parameter_table_test.cpp LIBS hallux_controller LABELS controller)
# The whole-body core driven by hand-made commands.
hallux_gtest(controller_core_tests SOURCES whole_body_core_test.cpp LIBS hallux_controller LABELS controller)
hallux_gtest(controller_toe_spring_tests SOURCES toe_spring_test.cpp LIBS hallux_controller hallux_plant LABELS controller)
hallux_gtest(controller_effort_guard_tests SOURCES effort_guard_test.cpp LIBS hallux_controller hallux_plant LABELS controller)
# ControllerNode's plans by tick and run filter, over memq://.
hallux_gtest(controller_node_tests SOURCES plan_by_tick_test.cpp
             LIBS hallux_controller_node hallux_plant LABELS controller)
# No heap allocation in the controller's tick over the walk (malloc interposed).
hallux_gtest(controller_tick_allocation_tests SOURCES tick_allocation_test.cpp ../support/alloc_counter.cpp
             LIBS hallux_walk_run LABELS controller)
