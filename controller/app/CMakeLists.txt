add_executable(hallux-controller main.cpp)
target_link_libraries(hallux-controller PRIVATE hallux_controller_node hallux_controller_cli hallux_cli)
hallux_warnings(hallux-controller)
set_target_properties(hallux-controller PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
