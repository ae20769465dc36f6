# Every dependency comes from Debian 12's archive (see tools/install-deps.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody REQUIRED)
find_package(urdfdom REQUIRED)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# lcm.pc requires glib-2.0 (libglib2.0-dev); OSMesa has no CMake config.
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(PNG IMPORTED_TARGET libpng)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

find_program(LCM_GEN lcm-gen REQUIRED)
find_package(Java COMPONENTS Development QUIET)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)

# Debian's SimTKcommon is built without NDEBUG and StateImpl.h changes its
# layout under NDEBUG: anything that includes Simbody must be compiled with
# NDEBUG undefined or it crashes in realizeTopology().
add_library(hallux_simbody INTERFACE)
target_link_libraries(hallux_simbody INTERFACE ${Simbody_LIBRARIES})
target_include_directories(hallux_simbody SYSTEM INTERFACE ${Simbody_INCLUDE_DIR})
target_compile_options(hallux_simbody INTERFACE -UNDEBUG)
