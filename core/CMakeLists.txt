# lgmd_core: the LGMD network. Dependency-free, no heap per frame, no exceptions, builds for Cortex-M4.
add_library(lgmd_core STATIC
  src/detector.cpp
  src/error.cpp
  src/fast_k.cpp
  src/fast_pass.cpp
  src/integer_detector.cpp
  src/params.cpp
  src/record.cpp
  src/reference_detector.cpp)
target_include_directories(lgmd_core PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE src)
target_compile_options(lgmd_core PRIVATE -fno-exceptions -fno-rtti -ffp-contract=off)
target_link_libraries(lgmd_core PRIVATE lgmd_core_warnings)
# Only the K sum of the fast path may be reassociated: it is used only where it is exact (see fast_k.cpp).
set_source_files_properties(src/fast_k.cpp PROPERTIES COMPILE_OPTIONS "-fassociative-math;-fno-signed-zeros;-fno-trapping-math")
# The fast path's loops start at arbitrary cells of padded rows; peeling them to align one access would run up to
# a vector's worth of cells one at a time per loop, which costs more than unaligned vector accesses do.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE src/fast_pass.cpp src/fast_k.cpp APPEND PROPERTY COMPILE_OPTIONS "--param=vect-max-peeling-for-alignment=0")
endif()
