# tools/fit_toe: the toe-stiffness fit.  The human-GRF input side is
# the library in grf/; hallux-grf-profile inspects what it reads.  fit/ is
# the fit itself (hallux_fit_toe): simulated profile, residual, Ceres.
add_subdirectory(grf)

add_executable(hallux-grf-profile grf_profile_main.cpp grf_plot.cpp grf_csv_out.cpp)
target_link_libraries(hallux-grf-profile PRIVATE hallux_grf hallux_cli)
hallux_warnings(hallux-grf-profile)

# hallux_walk_run is defined later (tools/walk_run); CMake resolves the name at generate time.
add_library(hallux_fit_toe STATIC
  fit/robot_profile.cpp fit/simulation.cpp fit/residual.cpp fit/evaluator.cpp fit/fit.cpp
  fit/fit_plot.cpp fit/human_reference.cpp fit/identifiability.cpp)
target_include_directories(hallux_fit_toe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hallux_fit_toe PUBLIC hallux_grf hallux_walk_run Ceres::ceres Threads::Threads)
hallux_warnings(hallux_fit_toe)

add_executable(hallux-fit-toe fit_toe_main.cpp fit_report.cpp grf_plot.cpp)
target_link_libraries(hallux-fit-toe PRIVATE hallux_fit_toe hallux_cli)
hallux_warnings(hallux-fit-toe)
