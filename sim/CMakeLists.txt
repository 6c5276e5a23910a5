# lgmd_sim: the closed-loop quadcopter simulator (dynamics, sensors, ray-cast camera, scenarios, flight).
find_package(tomlplusplus REQUIRED)

# The built-in scenarios are the files under scenarios/ (each under its file name), embedded at build time.
file(GLOB LGMD_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml)
list(SORT LGMD_SCENARIO_FILES)
set(BUILTIN_SCENARIOS "")
foreach(file ${LGMD_SCENARIO_FILES})
  get_filename_component(scenario_name ${file} NAME_WE)
  file(READ ${file} scenario_text)
  string(APPEND BUILTIN_SCENARIOS "    {\"${scenario_name}\", R\"lgmdtoml(${scenario_text})lgmdtoml\"},\n")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LGMD_SCENARIO_FILES})
configure_file(src/builtin_scenarios.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp @ONLY)

add_library(lgmd_sim STATIC
  src/quadcopter.cpp
  src/sensors.cpp
  src/scene.cpp
  src/camera.cpp
  src/camera_simd.cpp
  src/scenario.cpp
  src/command_link.cpp
  src/flight.cpp
  src/native_boards.cpp
  src/trials.cpp
  src/overhead.cpp
  src/photos.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp)
# The camera's images must not depend on the instruction set: no fused multiply-adds in the scalar path or in
# the vector one (whose AVX2 and AVX-512 versions could otherwise contract; camera_simd_kernel.inc).
set_source_files_properties(src/camera.cpp src/camera_simd.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_include_directories(lgmd_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(lgmd_sim PUBLIC lgmd_control lgmd_core PRIVATE lgmd_io tomlplusplus::tomlplusplus $<BUILD_INTERFACE:lgmd_warnings>)
# lgmd_io reads the photographs of `kind = "photo"` textures (through its OpenCV plugin, loaded only then).
# The detector's command travels as a real link frame once the link library is part of the build.
if(TARGET lgmd_link)
  target_link_libraries(lgmd_sim PRIVATE lgmd_link)
  target_compile_definitions(lgmd_sim PRIVATE LGMD_SIM_HAVE_LINK)
endif()
