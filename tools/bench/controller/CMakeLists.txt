add_executable(hallux-bench-controller main.cpp)
target_link_libraries(hallux-bench-controller PRIVATE hallux_walk_run)
hallux_warnings(hallux-bench-controller)
set_target_properties(hallux-bench-controller PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
