cmake_minimum_required(VERSION 3.22)
project(hallux VERSION 0.1.0 LANGUAGES CXX)

# Release with debug info unless the user says otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every program in one place: build/bin (the launcher looks there).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(HALLUX_BUILD_TESTS "Build the ctest suite" ON)
set(HALLUX_SKIP "" CACHE STRING "Components not to build (e.g. render), for partial builds")

include(cmake/HalluxDependencies.cmake)
include(cmake/HalluxHelpers.cmake)

add_subdirectory(lcmtypes)
add_subdirectory(cli)
add_subdirectory(terrain)
add_subdirectory(plant)
foreach(component planner controller render tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt AND NOT component IN_LIST HALLUX_SKIP)
    add_subdirectory(${component})
  endif()
endforeach()

if(HALLUX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
