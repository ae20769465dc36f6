hallux_gtest(controller_dynamics_tests SOURCES dynamics_test.cpp
             LIBS hallux_controller hallux_plant LABELS controller)
