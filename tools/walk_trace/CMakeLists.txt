add_executable(hallux-walk-trace main.cpp)
target_link_libraries(hallux-walk-trace PRIVATE hallux_controller hallux_planner_node hallux_plant CLI11::CLI11)
hallux_warnings(hallux-walk-trace)
