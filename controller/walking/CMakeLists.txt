# hallux_controller: the walking layer over the whole-body core, its
# parameters, and the decoding of the messages it takes.  No LCM sockets: the
# node library wraps it.
add_library(hallux_controller STATIC
  src/robot_state_input.cpp
  src/walking_command.cpp
  src/support_polygon.cpp
  src/icp_feedback.cpp
  src/knee_state_machine.cpp
  src/foot_modes.cpp
  src/walking_layer.cpp
  src/walking_balance.cpp
  src/walking_tasks.cpp
  src/walking_load.cpp
  src/knee_posture.cpp
  src/fallback_hold.cpp
  src/walking_controller.cpp
  src/parameter_table.cpp)
target_include_directories(hallux_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_controller PUBLIC hallux_controller_core hallux_lcmtypes)
hallux_warnings(hallux_controller)
