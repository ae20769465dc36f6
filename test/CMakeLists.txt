find_package(GTest REQUIRED)
include(GoogleTest)

# hallux_gtest(name SOURCES sources... LIBS libs... [PREFIX p]): one GoogleTest
# executable, its cases registered with ctest (named p + Suite.Case, so
# `ctest -R p` selects them).  HALLUX_SOURCE_DIR and HALLUX_HUMAN_GRF_DIR
# (measured human GRF files, docs/human-grf.md; empty: those tests skip)
# reach the tests as definitions.
set(HALLUX_HUMAN_GRF_DIR "" CACHE PATH "Folder of the human GRF .mot files of docs/human-grf.md (tests that read them skip without)")
function(hallux_gtest name)
  cmake_parse_arguments(arg "" "PREFIX" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  hallux_warnings(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${arg_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/include)
  target_compile_definitions(${name} PRIVATE
    HALLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HALLUX_BINARY_DIR="${PROJECT_BINARY_DIR}"
    HALLUX_HUMAN_GRF_DIR="${HALLUX_HUMAN_GRF_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${arg_PREFIX}" PROPERTIES LABELS "${arg_LABELS}")
endfunction()

hallux_add_component_dirs()

# The sources follow .clang-format (tools/check-format --fix rewrites them).
add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/tools/check-format)
set_tests_properties(format.clang_format PROPERTIES LABELS format)
