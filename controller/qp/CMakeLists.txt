# hallux_qp: dense convex QP solver (Goldfarb-Idnani dual active set) for the
# whole-body controller, plus synthetic controller-like problems for tests
# and benchmarks.
add_library(hallux_qp STATIC
  src/qp_solver.cpp
  src/synthetic.cpp)
target_include_directories(hallux_qp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hallux_qp PUBLIC Eigen3::Eigen)
hallux_warnings(hallux_qp)
