# hallux_render: offscreen OSMesa renderer (library) and hallux-render (thin main).
if(NOT TARGET PkgConfig::OSMESA OR NOT TARGET PkgConfig::PNG)
  message(WARNING "render/: OSMesa or libpng not found (install libosmesa6-dev libpng-dev); "
                  "hallux-render is not built")
  return()
endif()

add_library(hallux_render STATIC
  src/gl_context.cpp
  src/camera.cpp
  src/mesh_library.cpp
  src/robot_drawables.cpp
  src/colors.cpp
  src/shapes.cpp
  src/scene.cpp
  src/overlays.cpp
  src/png_writer.cpp
  src/video_pipe.cpp
  src/state_pose.cpp
  src/frame_renderer.cpp
  src/render_run.cpp
  src/log_input.cpp
  src/live_input.cpp
  src/options.cpp
  src/standing_state.cpp)
target_include_directories(hallux_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_render
  PUBLIC hallux_model hallux_lcmtypes hallux_terrain_message Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::PNG hallux_lcm_log)
# Where the default models live (model_name -> URDF lookup); HALLUX_MODEL_PATH adds more.
target_compile_definitions(hallux_render PRIVATE
  HALLUX_MODELS_DIR="${PROJECT_SOURCE_DIR}/plant/models")
hallux_warnings(hallux_render)
# lcm-gen's headers trip -Wpedantic; mark them as system headers for us and
# our dependants (GCC drops the plain -I for a directory that is also -isystem).
get_target_property(hallux_lcm_include hallux_lcmtypes INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(hallux_render SYSTEM PUBLIC ${hallux_lcm_include})

# Meshes are optional: without assimp the renderer draws the URDF primitives.
find_package(assimp QUIET CONFIG)
if(TARGET assimp::assimp)
  target_link_libraries(hallux_render PRIVATE assimp::assimp)
  target_compile_definitions(hallux_render PRIVATE HALLUX_HAVE_ASSIMP=1)
else()
  message(STATUS "render/: assimp not found (libassimp-dev): meshes disabled, primitives only")
endif()

add_executable(hallux-render src/main.cpp)
target_link_libraries(hallux-render PRIVATE hallux_render)
hallux_warnings(hallux-render)
install(TARGETS hallux-render RUNTIME DESTINATION bin)
