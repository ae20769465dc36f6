# Renderer tests: overlay maths, camera model, and images of known poses.
if(NOT TARGET hallux_render)
  return()  # OSMesa/libpng missing: render/ said so at configure time
endif()
hallux_gtest(render_overlay_tests SOURCES overlays_test.cpp camera_test.cpp
             LIBS hallux_render LABELS render unit)
hallux_gtest(render_image_tests SOURCES image_test.cpp LIBS hallux_render LABELS render)
hallux_gtest(render_cli_tests SOURCES cli_test.cpp LIBS hallux_render Threads::Threads LABELS render integration)
# The CLI test runs the real program as a user would.
add_dependencies(render_cli_tests hallux-render)
target_compile_definitions(render_cli_tests PRIVATE HALLUX_RENDER_EXE="$<TARGET_FILE:hallux-render>")
