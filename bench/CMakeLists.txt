# Google Benchmark targets: `cmake --build build --target bench_core && build/bin/bench_core`.
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE lgmd_core benchmark::benchmark lgmd_warnings)

# This machine's limits (memory bandwidth, peak add/mul rate) for docs/performance.md.
add_executable(bench_machine bench_machine.cpp)
target_link_libraries(bench_machine PRIVATE lgmd_warnings)
target_compile_options(bench_machine PRIVATE -Wno-psabi)

# Whole-process baselines for script/bench: the same model written the way a user would (not part of the product).
if(TARGET lgmd_io)
  add_executable(baseline_naive baseline_naive.cpp)
  target_link_libraries(baseline_naive PRIVATE lgmd_io lgmd_core lgmd_warnings)
  # The core alone on a clip's frames in memory, to set against the whole process (the CLI's own cost).
  add_executable(bench_clip bench_clip.cpp)
  target_link_libraries(bench_clip PRIVATE lgmd_io lgmd_core lgmd_warnings)
  if(TARGET lgmd)
    add_test(NAME BenchClip.TimesTheCoreOnAClipAndRefusesBadInput
             COMMAND ${PROJECT_SOURCE_DIR}/tests/bench/bench_clip_test.sh $<TARGET_FILE:bench_clip> $<TARGET_FILE:lgmd>)
  endif()
  add_executable(baseline_opencv baseline_opencv.cpp)
  target_include_directories(baseline_opencv SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
  target_link_libraries(baseline_opencv PRIVATE lgmd_io lgmd_core ${OPENCV_core_LIBRARY} ${OPENCV_imgproc_LIBRARY}
                                                lgmd_warnings)
endif()

# Simulator: one rendered camera frame and whole 60 s closed-loop flights.
if(TARGET lgmd_sim)
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE lgmd_sim benchmark::benchmark lgmd_warnings)
endif()
