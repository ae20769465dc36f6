# hallux_controller_cli: the controller's command-line options, one binder for
# every program that runs the controller.
add_library(hallux_controller_cli STATIC src/controller_cli.cpp)
target_include_directories(hallux_controller_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_controller_cli PUBLIC hallux_controller CLI11::CLI11)
hallux_warnings(hallux_controller_cli)
