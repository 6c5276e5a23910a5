lgmd_add_test(sim_tests
  SOURCES dynamics_test.cpp camera_test.cpp camera_simd_test.cpp scenario_test.cpp sensors_test.cpp flight_test.cpp trials_test.cpp overhead_test.cpp photo_texture_test.cpp
  LIBS lgmd_sim)
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)  # camera_simd_test: camera_trace.hpp
