# Tests of tools/add_toes and of the committed plant/models/atlas_v3_toe.urdf.
hallux_gtest(toes_mass_split_test SOURCES mass_split_test.cpp
             LIBS hallux_toe_split LABELS toes)
# Parses models with urdfdom and checks them with its own arithmetic, so it
# does not share the tool's code path (it only calls the tool to make a
# non-default variant).
hallux_gtest(toes_model_test SOURCES toe_model_test.cpp
             LIBS hallux_toe_split urdfdom::urdfdom_model Eigen3::Eigen LABELS toes)
hallux_gtest(toes_cli_test SOURCES cli_test.cpp drift_test.cpp
             LIBS hallux_toe_split PkgConfig::TINYXML2 LABELS toes)

# The real executable's exit codes.
add_test(NAME toes_exe_help COMMAND hallux-add-toes --help)
set_tests_properties(toes_exe_help PROPERTIES LABELS toes
                     PASS_REGULAR_EXPRESSION "usage: hallux-add-toes")
add_test(NAME toes_exe_missing_input
         COMMAND hallux-add-toes --in ${CMAKE_CURRENT_BINARY_DIR}/no_such.urdf
                 --out ${CMAKE_CURRENT_BINARY_DIR}/never_written.urdf)
set_tests_properties(toes_exe_missing_input PROPERTIES LABELS toes WILL_FAIL TRUE)
add_test(NAME toes_exe_bad_fraction
         COMMAND hallux-add-toes --in ${PROJECT_SOURCE_DIR}/plant/models/atlas_v3_flat.urdf
                 --out ${CMAKE_CURRENT_BINARY_DIR}/never_written.urdf --toe-fraction 1.5)
set_tests_properties(toes_exe_bad_fraction PROPERTIES LABELS toes WILL_FAIL TRUE)
