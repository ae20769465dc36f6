# hallux_cli: what every program's command line shares: number validators and
# one exit code for a bad command line.
add_library(hallux_cli INTERFACE)
target_include_directories(hallux_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_cli INTERFACE CLI11::CLI11)
