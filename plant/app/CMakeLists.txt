add_executable(hallux-plant main.cpp)
target_link_libraries(hallux-plant PRIVATE hallux_plant_node CLI11::CLI11)
hallux_warnings(hallux-plant)
set_target_properties(hallux-plant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
