# hallux-view: one self-contained HTML page (three.js, meshes, states, plots)
# replaying one or more walk logs.  The page's JavaScript, CSS and HTML live
# in web/ and are compiled into the program (embed_web.cmake); three.js is
# read at run time from Debian's libjs-three.  The logic is a library so
# test/view can call it.
if(NOT TARGET hallux_render)
  message(WARNING "tools/view: hallux_render is not built (OSMesa/libpng missing): hallux-view is not built")
  return()
endif()
find_package(nlohmann_json 3 QUIET)
if(NOT TARGET nlohmann_json::nlohmann_json)
  message(WARNING "tools/view: nlohmann_json not found (install nlohmann-json3-dev): hallux-view is not built")
  return()
endif()

# The web files, in the order the page loads them (later ones use earlier ones).
set(hallux_view_scripts
  web/base.js web/data.js web/robot_mesh.js web/overlays.js web/scene.js web/plots.js
  web/player.js web/controls.js web/main.js)
set(hallux_view_web web/page.html web/style.css ${hallux_view_scripts})
list(TRANSFORM hallux_view_web PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE web_files)
string(REPLACE ";" "|" web_file_arg "${web_files}")  # one argument through the shell
set(web_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets_data.cpp)
add_custom_command(
  OUTPUT ${web_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${web_cpp} -DFILES=${web_file_arg} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding hallux-view's web files"
  VERBATIM)

add_library(hallux_view STATIC
  src/mesh_cut.cpp
  src/robot_geometry.cpp
  src/frame_selection.cpp
  src/walk_track.cpp
  src/human_band.cpp
  src/binary_blob.cpp
  src/page_data.cpp
  src/web_assets.cpp
  src/html_page.cpp
  src/pending_file.cpp
  src/view_app.cpp
  ${web_cpp})
target_include_directories(hallux_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_view
  PUBLIC hallux_render hallux_walk_report hallux_grf
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::LCM)
hallux_warnings(hallux_view)

add_executable(hallux-view src/main.cpp)
target_link_libraries(hallux-view PRIVATE hallux_view CLI11::CLI11)
hallux_warnings(hallux-view)
