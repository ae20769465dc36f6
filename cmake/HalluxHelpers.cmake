# hallux_warnings(target): the project's warning set, applied to its own code only.
function(hallux_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wnon-virtual-dtor -Wno-unused-parameter)
endfunction()

# hallux_add_component_dirs(): add_subdirectory() every sub-folder that has a
# CMakeLists.txt and is not named in HALLUX_SKIP (one library or program each).
function(hallux_add_component_dirs)
  file(GLOB sub_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(dir ${sub_dirs})
    get_filename_component(dir_name ${dir} NAME)
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir_name IN_LIST HALLUX_SKIP)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
