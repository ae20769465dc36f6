# hallux-bench-fit: times one toe-spring fit (prints, never a test).
add_executable(hallux-bench-fit main.cpp)
target_link_libraries(hallux-bench-fit PRIVATE hallux_fit_toe hallux_cli)
hallux_warnings(hallux-bench-fit)
