# hallux-bench-bus: the LCM round trip of one lockstep exchange, the floor under
# the three-process walk's tick.
add_executable(hallux-bench-bus main.cpp)
target_link_libraries(hallux-bench-bus PRIVATE hallux_lcmtypes hallux_cli)
target_compile_definitions(hallux-bench-bus PRIVATE HALLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hallux_warnings(hallux-bench-bus)
