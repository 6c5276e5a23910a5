lgmd_add_test(control_tests
  SOURCES pid_test.cpp mixer_test.cpp scheduler_test.cpp control_params_test.cpp no_allocation_test.cpp
  LIBS lgmd_control)
