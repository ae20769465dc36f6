# hallux-bench-walk: the walk's real-time factor in one process and in three.
add_executable(hallux-bench-walk main.cpp process_cpu.cpp)
target_link_libraries(hallux-bench-walk PRIVATE hallux_walk_run)
target_compile_definitions(hallux-bench-walk PRIVATE HALLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HALLUX_BINARY_DIR="${PROJECT_BINARY_DIR}")
hallux_warnings(hallux-bench-walk)
