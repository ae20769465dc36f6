# hallux_grf: human ground-reaction-force profiles (OpenSim .mot / CSV in,
# stance-normalised BW profiles out).  No dependencies beyond the standard
# library: see table.cpp for why the parser is hand-written.
add_library(hallux_grf STATIC
  table.cpp layout.cpp known_trials.cpp frame.cpp filter.cpp stance.cpp
  resample.cpp profile.cpp characteristics.cpp reference.cpp load.cpp force_stances.cpp human_band.cpp)
target_include_directories(hallux_grf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
hallux_warnings(hallux_grf)
