hallux_gtest(qp_solver_tests
  SOURCES qp_solver_test.cpp ../support/alloc_counter.cpp
  LIBS hallux_qp
  LABELS qp)
