lgmd_add_test(core_tests
  SOURCES detector_layers_test.cpp detector_properties_test.cpp params_test.cpp no_allocation_test.cpp
  LIBS lgmd_core)
lgmd_add_test(core_integer_tests SOURCES integer_detector_test.cpp integer_format_test.cpp integer_tolerance_test.cpp LIBS lgmd_core)
lgmd_add_test(core_fast_path_tests SOURCES fast_path_test.cpp rounding_bound_test.cpp LIBS lgmd_core)

# Every clone of the dispatching build, each alone (core/CMakeLists.txt): the same tests, prefixed with the
# instruction set; they skip on a CPU that lacks it.
foreach(arch x86-64 x86-64-v3)
  string(REPLACE "-" "_" id ${arch})
  if(TARGET lgmd_core_${id})
    set(name core_fast_path_tests_${id})
    add_executable(${name} fast_path_test.cpp rounding_bound_test.cpp)
    target_link_libraries(${name} PRIVATE lgmd_core_${id} GTest::gtest GTest::gtest_main lgmd_warnings)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE LGMD_TEST_ARCH="${arch}")
    gtest_discover_tests(${name} TEST_PREFIX "${arch}/" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()
