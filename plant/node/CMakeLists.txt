# hallux_plant_node: command validation and the plant's LCM loop (lockstep / realtime).
add_library(hallux_plant_node STATIC src/command_check.cpp src/plant_node.cpp)
target_include_directories(hallux_plant_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_plant_node PUBLIC hallux_plant hallux_lcmtypes)
hallux_warnings(hallux_plant_node)
