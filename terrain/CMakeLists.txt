# hallux_terrain: the ground (the plane z = 0 with boxes set into it), its
# --terrain parser and sphere contact geometry, shared by the plant, the
# planner and the renderers; hallux_terrain_message: it as terrain_t.
add_library(hallux_terrain STATIC src/terrain.cpp src/terrain_spec.cpp src/sphere_contact.cpp src/terrain_cells.cpp)
target_include_directories(hallux_terrain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_terrain PUBLIC Eigen3::Eigen)
hallux_warnings(hallux_terrain)

add_library(hallux_terrain_message STATIC src/terrain_message.cpp)
target_link_libraries(hallux_terrain_message PUBLIC hallux_terrain hallux_lcmtypes)
hallux_warnings(hallux_terrain_message)
