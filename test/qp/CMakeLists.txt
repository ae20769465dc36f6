hallux_gtest(test_qp_solver
  SOURCES test_qp_solver.cpp alloc_counter.cpp
  LIBS hallux_qp
  LABELS qp)
