# tools/fit_toe: the toe-stiffness fit (issue 6).  The human-GRF input side is
# the library in grf/; hallux-grf-profile inspects what it reads.
add_subdirectory(grf)

add_executable(hallux-grf-profile grf_profile_main.cpp grf_plot.cpp grf_csv_out.cpp)
target_link_libraries(hallux-grf-profile PRIVATE hallux_grf CLI11::CLI11)
hallux_warnings(hallux-grf-profile)
