# hallux_plant_node: command validation, the plant's LCM loop (lockstep / realtime),
# its fall-by-sliding watch, scheduled pushes and the final-state file.
add_library(hallux_plant_node STATIC src/command_check.cpp src/plant_node.cpp src/slide_watch.cpp
            src/final_state.cpp src/push_spec.cpp src/terrain_start.cpp)
target_include_directories(hallux_plant_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_plant_node PUBLIC hallux_plant hallux_lcmtypes hallux_terrain_message)
hallux_warnings(hallux_plant_node)
