# hallux-logger: records the bus like lcm-logger, with no queue limit.
add_executable(hallux-logger main.cpp)
target_link_libraries(hallux-logger PRIVATE hallux_lcmtypes hallux_cli)
hallux_warnings(hallux-logger)
