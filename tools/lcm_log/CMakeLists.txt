# hallux_lcm_log: a bounded reader of LCM log files, for every program that reads logs.
add_library(hallux_lcm_log STATIC src/log_reader.cpp)
target_include_directories(hallux_lcm_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
hallux_warnings(hallux_lcm_log)
