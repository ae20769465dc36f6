# Tests of tools/view: the library on synthetic logs (mesh cut, frame
# choice, the page's data), the executable's errors, and the page itself in
# headless Chromium on real walks (browser_test.py).
if(NOT TARGET hallux_view)
  return()  # tools/view said why at configure time
endif()
find_package(nlohmann_json 3 REQUIRED)
hallux_gtest(view_tests
  SOURCES synthetic_log.cpp mesh_cut_test.cpp frame_selection_test.cpp page_test.cpp errors_test.cpp
  LIBS hallux_view nlohmann_json::nlohmann_json LABELS view PREFIX view.)
add_dependencies(view_tests hallux-view)

add_test(NAME view.exe_help COMMAND hallux-view --help)
set_tests_properties(view.exe_help PROPERTIES LABELS view
                     PASS_REGULAR_EXPRESSION "hallux-view.*--toe.*--flat.*--out")

# The browser test needs Debian's python3 (python3-selenium, python3-pil
# live there), chromium and chromium-driver; it skips (exit 77) with a
# message naming what is missing.
find_program(HALLUX_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HALLUX_SYSTEM_PYTHON3)
  find_program(HALLUX_SYSTEM_PYTHON3 python3)
endif()
if(HALLUX_SYSTEM_PYTHON3 AND TARGET hallux-walk)
  add_test(NAME view.browser
           COMMAND ${HALLUX_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                   --walk $<TARGET_FILE:hallux-walk> --view $<TARGET_FILE:hallux-view>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(view.browser PROPERTIES LABELS "view;browser" SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  message(STATUS "test/view: no python3 or hallux-walk: the browser test is not registered")
endif()
