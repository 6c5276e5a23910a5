# Google Benchmark targets: `cmake --build build --target bench_core && build/bin/bench_core`.
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE lgmd_core benchmark::benchmark lgmd_warnings)
