add_executable(hallux-log-summary main.cpp)
target_link_libraries(hallux-log-summary PRIVATE hallux_run_log hallux_cli)
hallux_warnings(hallux-log-summary)
