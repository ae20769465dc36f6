add_executable(hallux-plant main.cpp)
target_link_libraries(hallux-plant PRIVATE hallux_plant_node CLI11::CLI11)
hallux_warnings(hallux-plant)
