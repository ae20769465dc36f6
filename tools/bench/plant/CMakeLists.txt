# hallux-bench-plant: how fast the Simbody plant runs standing under a joint
# hold, in-process (no LCM) and optionally through the memq PlantNode loop.
add_executable(hallux-bench-plant src/main.cpp src/bench.cpp)
target_include_directories(hallux-bench-plant PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hallux-bench-plant PRIVATE hallux_plant_node hallux_hold hallux_cli)
hallux_warnings(hallux-bench-plant)
set_target_properties(hallux-bench-plant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
