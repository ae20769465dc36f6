hallux_gtest(planner_tests
  SOURCES cmp_waypoints_test.cpp footsteps_test.cpp icp_test.cpp swing_test.cpp replan_test.cpp
          config_test.cpp node_test.cpp turn_test.cpp terrain_plan_test.cpp step_adjust_test.cpp
  LIBS hallux_planner_node LABELS planner)
