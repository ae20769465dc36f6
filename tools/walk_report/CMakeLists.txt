# hallux-walk-report: the paper's Figs. 4-6 and the toe vs flat-foot table from
# two walk logs.  The logic is a library so test/walk_report can call it.
add_library(hallux_walk_report STATIC
  src/walk_series.cpp
  src/gait_events.cpp
  src/run_outcome.cpp
  src/walk_metrics.cpp
  src/model_run.cpp
  src/series_csv.cpp
  src/report_tables.cpp
  src/walk_plots.cpp
  src/walk_report.cpp
  src/stance_metrics.cpp
  src/gnuplot_draw.cpp
  src/stance_plots.cpp
  src/stance_tables.cpp)
target_include_directories(hallux_walk_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_walk_report PUBLIC hallux_run_log hallux_grf)
hallux_warnings(hallux_walk_report)

add_executable(hallux-walk-report src/main.cpp)
target_link_libraries(hallux-walk-report PRIVATE hallux_walk_report hallux_cli)
hallux_warnings(hallux-walk-report)
