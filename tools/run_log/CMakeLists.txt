# hallux_run_log: reads a recorded hallux run (an LCM log file) into decoded
# messages, one per tick.  Shared by hallux-log-summary and hallux-walk-report.
add_library(hallux_run_log STATIC src/run_log.cpp)
target_include_directories(hallux_run_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_run_log PUBLIC hallux_lcmtypes PRIVATE hallux_lcm_log)
hallux_warnings(hallux_run_log)
