# Tests of lgmd_tune: splits, CMA-ES, space files, objectives, and whole tunes on generated clips.
lgmd_add_test(tune_tests
  SOURCES split_test.cpp cmaes_test.cpp space_test.cpp objective_test.cpp search_test.cpp tune_test.cpp
  LIBS lgmd_tune lgmd_stimulus lgmd_eval lgmd_io)
