# hallux-add-toes: gives a URDF's feet toe joints (see plant/models/README.md).
# The logic is a library so the tests in test/toes can call it directly.
add_library(hallux_toe_split STATIC
  src/mass_split.cpp
  src/urdf_xml.cpp
  src/toe_split.cpp
  src/cli.cpp)
target_include_directories(hallux_toe_split PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_toe_split PUBLIC Eigen3::Eigen PRIVATE PkgConfig::TINYXML2)
hallux_warnings(hallux_toe_split)

add_executable(hallux-add-toes src/main.cpp)
target_link_libraries(hallux-add-toes PRIVATE hallux_toe_split)
hallux_warnings(hallux-add-toes)
