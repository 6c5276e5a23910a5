lgmd_add_test(core_tests
  SOURCES detector_layers_test.cpp detector_properties_test.cpp params_test.cpp no_allocation_test.cpp models_test.cpp
          decision_test.cpp lplc2_test.cpp
  LIBS lgmd_core)
lgmd_add_test(core_integer_tests SOURCES integer_detector_test.cpp integer_format_test.cpp integer_tolerance_test.cpp
                                    integer_exact_test.cpp LIBS lgmd_core)
lgmd_add_test(core_fast_path_tests SOURCES fast_path_test.cpp rounding_bound_test.cpp halves_test.cpp LIBS lgmd_core)
# The core's own arithmetic helpers (core/src/inhibition_kernel.hpp, dsp.hpp), tested where they are defined.
lgmd_add_test(core_arithmetic_tests SOURCES fused_arithmetic_test.cpp dsp_test.cpp LIBS lgmd_core)
target_include_directories(core_arithmetic_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)

# Every version of the dispatching build, each alone (core/CMakeLists.txt): the same tests, prefixed with the
# instruction set; they skip on a CPU that lacks it.
foreach(arch x86-64 x86-64-v3)
  string(REPLACE "-" "_" id ${arch})
  if(TARGET lgmd_core_${id})
    lgmd_add_test(core_fast_path_tests_${id} SOURCES fast_path_test.cpp rounding_bound_test.cpp halves_test.cpp LIBS lgmd_core_${id}
                  DEFINES LGMD_TEST_ARCH="${arch}" PREFIX "${arch}/")
    lgmd_add_test(core_model_kernel_tests_${id} SOURCES model_kernels_test.cpp LIBS lgmd_core_${id}
                  DEFINES LGMD_TEST_ARCH="${arch}" PREFIX "${arch}/")
    target_include_directories(core_model_kernel_tests_${id} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  endif()
endforeach()
# The models' fast kernels on random inputs against the loops they stand for.
lgmd_add_test(core_model_kernel_tests SOURCES model_kernels_test.cpp LIBS lgmd_core)
target_include_directories(core_model_kernel_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# The models' fast paths against their reference loops, on generated frames and on the clips (read through io/).
if(TARGET lgmd_io)
  lgmd_add_test(core_model_fast_path_tests SOURCES model_fast_path_test.cpp LIBS lgmd_core lgmd_io)
endif()
