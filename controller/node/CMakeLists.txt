# hallux_controller_node: the whole-body controller on an LCM bus.
add_library(hallux_controller_node STATIC src/controller_node.cpp)
target_include_directories(hallux_controller_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_controller_node PUBLIC hallux_controller hallux_lcmtypes PkgConfig::LCM)
hallux_warnings(hallux_controller_node)
