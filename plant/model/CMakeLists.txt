# hallux_model: the URDF as plain Eigen data (no simulator), forward kinematics
# and the standing-posture IK; shared by every component.
add_library(hallux_model STATIC src/robot_model.cpp src/urdf_loader.cpp src/kinematics.cpp
                                src/standing_pose.cpp
                                src/static_torques.cpp src/model_files.cpp)
target_include_directories(hallux_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_model PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model NLopt::nlopt)
hallux_warnings(hallux_model)
target_compile_definitions(hallux_model PRIVATE HALLUX_MODEL_DIR="${PROJECT_SOURCE_DIR}/plant/models")
