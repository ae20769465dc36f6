add_executable(hallux-walk-trace main.cpp trace_observer.cpp)
target_link_libraries(hallux-walk-trace PRIVATE hallux_walk_run)
hallux_warnings(hallux-walk-trace)
