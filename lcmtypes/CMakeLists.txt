# lcm-gen runs at build time: C++ headers for the build, and a jar of Java
# classes (when a JDK is present) so lcm-spy can decode every channel.
file(GLOB HALLUX_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(headers)
foreach(lcm_file ${HALLUX_LCM_FILES})
  get_filename_component(name ${lcm_file} NAME_WE)
  list(APPEND headers ${gen_dir}/hallux/${name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${headers}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${gen_dir} ${HALLUX_LCM_FILES}
  DEPENDS ${HALLUX_LCM_FILES}
  COMMENT "lcm-gen: C++ message headers")
add_custom_target(hallux_lcmtypes_gen DEPENDS ${headers})

# The generated types, and what every process needs to take them off the bus
# safely: the bounded wire check before decoding, the run id, the peers' loop.
add_library(hallux_lcmtypes STATIC src/wire_cursor.cpp src/wire_layout.cpp src/run_id.cpp
            src/warning_limiter.cpp src/run_follower.cpp src/serve_until_plant_ends.cpp)
add_dependencies(hallux_lcmtypes hallux_lcmtypes_gen)
# SYSTEM: lcm-gen output is not ours to keep -Wpedantic clean.
target_include_directories(hallux_lcmtypes SYSTEM PUBLIC ${gen_dir})
target_include_directories(hallux_lcmtypes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hallux_lcmtypes PUBLIC PkgConfig::LCM)
hallux_warnings(hallux_lcmtypes)

if(Java_FOUND AND LCM_JAR)
  include(UseJava)
  set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(java_stamp ${java_dir}/.generated)
  add_custom_command(
    OUTPUT ${java_stamp}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}
    COMMAND ${LCM_GEN} --java --jpath ${java_dir} ${HALLUX_LCM_FILES}
    COMMAND ${CMAKE_COMMAND} -E touch ${java_stamp}
    DEPENDS ${HALLUX_LCM_FILES}
    COMMENT "lcm-gen: Java message classes")
  set(jar ${CMAKE_BINARY_DIR}/hallux_lcmtypes.jar)
  add_custom_command(
    OUTPUT ${jar}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${java_dir}/classes
            -sourcepath ${java_dir} ${java_dir}/hallux/*.java
    COMMAND ${Java_JAR_EXECUTABLE} cf ${jar} -C ${java_dir}/classes .
    DEPENDS ${java_stamp}
    COMMENT "javac + jar: hallux_lcmtypes.jar for lcm-spy")
  add_custom_target(hallux_lcmtypes_jar ALL DEPENDS ${jar})
else()
  message(STATUS "No JDK or lcm.jar: skipping the lcm-spy jar (install default-jdk-headless liblcm-java)")
endif()
