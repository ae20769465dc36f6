# hallux_controller: the whole-body momentum QP controller (dynamics model,
# contacts, tasks, formulation, ICP feedback).  No LCM sockets: the node
# library wraps it.
add_library(hallux_controller STATIC
  src/robot_dynamics.cpp
  src/contacts.cpp
  src/tasks.cpp
  src/formulation.cpp
  src/support_polygon.cpp
  src/icp_feedback.cpp
  src/robot_state_input.cpp
  src/walking_command.cpp
  src/knee_state_machine.cpp
  src/foot_modes.cpp
  src/whole_body_controller.cpp)
target_include_directories(hallux_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_controller PUBLIC hallux_model hallux_qp hallux_simbody hallux_lcmtypes Eigen3::Eigen)
hallux_warnings(hallux_controller)
