# hallux-bench-render: frames per second of the offscreen renderer.
if(NOT TARGET hallux_render)
  return()
endif()
add_executable(hallux-bench-render main.cpp)
target_link_libraries(hallux-bench-render PRIVATE hallux_render)
target_compile_definitions(hallux-bench-render PRIVATE
  HALLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hallux_warnings(hallux-bench-render)
