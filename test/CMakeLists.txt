find_package(GTest REQUIRED)
include(GoogleTest)

# hallux_gtest(name sources... LIBS libs...): one GoogleTest executable, its
# cases registered with ctest.  HALLUX_SOURCE_DIR and HALLUX_SHARED_DIR (the
# team's ../shared, absent in a user's clone) reach the tests as definitions.
function(hallux_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  hallux_warnings(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${arg_LIBS})
  target_compile_definitions(${name} PRIVATE
    HALLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HALLUX_BINARY_DIR="${PROJECT_BINARY_DIR}"
    HALLUX_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${arg_LABELS}")
endfunction()

hallux_add_component_dirs()
