# hallux_model: the URDF as plain Eigen data (no simulator), shared by every component.
add_library(hallux_model STATIC src/robot_model.cpp src/urdf_loader.cpp src/kinematics.cpp)
target_include_directories(hallux_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_model PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
hallux_warnings(hallux_model)
