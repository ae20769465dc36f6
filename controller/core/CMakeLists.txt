# hallux_controller_core: the whole-body core (dynamics model, contacts,
# tasks, formulation, QP, inverse dynamics).  Knows nothing of walking.
add_library(hallux_controller_core STATIC
  src/robot_dynamics.cpp
  src/dynamics_model.cpp
  src/contacts.cpp
  src/tasks.cpp
  src/formulation.cpp
  src/whole_body_core.cpp)
target_include_directories(hallux_controller_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_controller_core PUBLIC hallux_model hallux_qp hallux_simbody Eigen3::Eigen)
hallux_warnings(hallux_controller_core)
