# hallux_planner_node: the planner's LCM side (message conversions, the node).
add_library(hallux_planner_node STATIC src/messages.cpp src/planner_node.cpp)
target_include_directories(hallux_planner_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_planner_node PUBLIC hallux_planner hallux_lcmtypes)
# lcm-gen's code for messages with nested types compares a void* with a
# function pointer (-Wpedantic); treat the generated headers as system headers.
target_include_directories(hallux_planner_node SYSTEM PUBLIC
  $<TARGET_PROPERTY:hallux_lcmtypes,INTERFACE_INCLUDE_DIRECTORIES>)
hallux_warnings(hallux_planner_node)
