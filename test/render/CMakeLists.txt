# Renderer tests: overlay maths, camera model, and images of known poses.
if(NOT TARGET hallux_render)
  return()  # OSMesa/libpng missing: render/ said so at configure time
endif()
hallux_gtest(test_render_overlays SOURCES test_overlays.cpp test_camera.cpp
             LIBS hallux_render LABELS render unit)
hallux_gtest(test_render_image SOURCES test_image.cpp LIBS hallux_render LABELS render)
hallux_gtest(test_render_cli SOURCES test_cli.cpp LIBS hallux_render Threads::Threads LABELS render integration)
# The CLI test runs the real program as a user would.
add_dependencies(test_render_cli hallux-render)
target_compile_definitions(test_render_cli PRIVATE HALLUX_RENDER_EXE="$<TARGET_FILE:hallux-render>")
