# hallux_walk_run: plant, planner and controller nodes in one process over
# memq:// (tests, benchmark, toe fit); hallux-walk: the same as a program.
add_library(hallux_walk_run STATIC
  src/walk_runner.cpp src/walk_result.cpp src/bus_log_writer.cpp src/tick_recorder.cpp
  src/records_csv.cpp src/walk_cli.cpp)
target_include_directories(hallux_walk_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_walk_run PUBLIC hallux_plant_node hallux_planner_node hallux_controller_node
                      hallux_controller_cli hallux_cli)
hallux_warnings(hallux_walk_run)

add_executable(hallux-walk src/main.cpp)
target_link_libraries(hallux-walk PRIVATE hallux_walk_run)
hallux_warnings(hallux-walk)
