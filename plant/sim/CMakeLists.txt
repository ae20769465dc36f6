# hallux_plant: the Simbody world (robot, contact, toe springs, sensors).
add_library(hallux_plant STATIC src/simbody_robot.cpp src/joint_forces.cpp src/sphere_ground_contact.cpp src/plant.cpp src/implicit_damping.cpp
            src/tree_inertia.cpp)
target_include_directories(hallux_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_plant PUBLIC hallux_model hallux_simbody hallux_lcmtypes hallux_cli hallux_terrain)
hallux_warnings(hallux_plant)
