# hallux_planner: the walking plan as plain Eigen maths (no LCM, no files):
# gait parameters and their config reader, footsteps, CMP way-points from the
# robot model, the ICP reference, swing trajectories, CSV/gnuplot export.
add_library(hallux_planner STATIC
  src/gait_parameters.cpp src/config_file.cpp src/footsteps.cpp src/footstep_file.cpp
  src/cmp_waypoints.cpp src/icp_segments.cpp src/swing_trajectory.cpp
  src/walking_plan.cpp src/plan_export.cpp src/terrain_fit.cpp src/step_adjustment.cpp)
target_include_directories(hallux_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_planner PUBLIC hallux_model hallux_terrain Eigen3::Eigen)
hallux_warnings(hallux_planner)
