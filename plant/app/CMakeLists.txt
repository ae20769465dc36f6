add_executable(hallux-plant main.cpp)
target_link_libraries(hallux-plant PRIVATE hallux_plant_node hallux_cli)
hallux_warnings(hallux-plant)
