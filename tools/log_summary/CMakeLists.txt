add_executable(hallux-log-summary main.cpp)
target_link_libraries(hallux-log-summary PRIVATE hallux_lcmtypes CLI11::CLI11)
hallux_warnings(hallux-log-summary)
set_target_properties(hallux-log-summary PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
