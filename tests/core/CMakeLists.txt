lgmd_add_test(core_tests
  SOURCES detector_layers_test.cpp detector_properties_test.cpp params_test.cpp no_allocation_test.cpp
  LIBS lgmd_core)
