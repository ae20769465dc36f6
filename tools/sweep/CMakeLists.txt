# hallux-sweep: a grid of walks (models x gait, toe-spring, push and terrain
# values), one hallux-sweep-walk process per walk, gathered into results.csv
# and heatmaps.  The logic is a library so test/sweep can call it.
add_library(hallux_sweep STATIC
  src/sweep_settings.cpp
  src/sweep_grid.cpp
  src/walk_record.cpp
  src/sweep_collect.cpp
  src/job_runner.cpp)
target_include_directories(hallux_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_sweep PUBLIC hallux_walk_run hallux_walk_report)
hallux_warnings(hallux_sweep)

add_executable(hallux-sweep-walk src/sweep_walk_main.cpp)
target_link_libraries(hallux-sweep-walk PRIVATE hallux_sweep CLI11::CLI11)
hallux_warnings(hallux-sweep-walk)

add_executable(hallux-sweep src/sweep_main.cpp)
target_link_libraries(hallux-sweep PRIVATE hallux_sweep CLI11::CLI11)
hallux_warnings(hallux-sweep)
# hallux-sweep starts hallux-sweep-walk from its own directory.
add_dependencies(hallux-sweep hallux-sweep-walk)
