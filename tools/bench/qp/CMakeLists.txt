# hallux-bench-qp: timing of hallux_qp on controller-like problems, against
# ALGLIB's dense QP solvers when libalglib-dev is installed.
add_executable(hallux-bench-qp src/main.cpp)
target_link_libraries(hallux-bench-qp PRIVATE hallux_qp)
hallux_warnings(hallux-bench-qp)

# Debian's ALGLIBConfig.cmake defines ALGLIB_INCLUDE_DIRS / ALGLIB_LIB only.
find_package(ALGLIB QUIET CONFIG)
if(NOT ALGLIB_FOUND OR NOT ALGLIB_LIB OR NOT ALGLIB_INCLUDE_DIRS)
  find_path(ALGLIB_INCLUDE_DIRS optimization.h PATH_SUFFIXES libalglib)
  find_library(ALGLIB_LIB NAMES alglib)
endif()
if(ALGLIB_LIB AND ALGLIB_INCLUDE_DIRS)
  target_include_directories(hallux-bench-qp SYSTEM PRIVATE ${ALGLIB_INCLUDE_DIRS})
  target_link_libraries(hallux-bench-qp PRIVATE ${ALGLIB_LIB})
  target_compile_definitions(hallux-bench-qp PRIVATE HALLUX_HAVE_ALGLIB=1)
else()
  message(STATUS "tools/bench/qp: ALGLIB not found (libalglib-dev): benchmark without it")
endif()
