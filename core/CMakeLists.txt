# lgmd_core: the LGMD network. Dependency-free, no heap per frame, no exceptions, builds for Cortex-M4.
add_library(lgmd_core STATIC
  src/detector.cpp
  src/error.cpp
  src/integer_detector.cpp
  src/params.cpp
  src/record.cpp)
target_include_directories(lgmd_core PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE src)
target_compile_options(lgmd_core PRIVATE -fno-exceptions -fno-rtti -ffp-contract=off)
target_link_libraries(lgmd_core PRIVATE lgmd_core_warnings)
