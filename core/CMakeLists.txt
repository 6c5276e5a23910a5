# lgmd_core: the LGMD network. Dependency-free, no heap per frame, no exceptions, builds for Cortex-M4.
set(lgmd_core_sources
  src/avx512_kernels.cpp
  src/detector.cpp
  src/error.cpp
  src/fast_k.cpp
  src/fast_pass.cpp
  src/integer_detector.cpp
  src/models/dlgmd_detector.cpp
  src/models/horn_detector.cpp
  src/models/lplc2_detector.cpp
  src/models/model_avx512.cpp
  src/models/model_base.cpp
  src/models/model_passes.cpp
  src/models/onoff_detector.cpp
  src/params.cpp
  src/record.cpp
  src/reference_detector.cpp)
function(lgmd_core_library name)
  add_library(${name} STATIC ${lgmd_core_sources})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include> PRIVATE src)
  target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti -ffp-contract=off ${ARGN})
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:lgmd_core_warnings>)
endfunction()
lgmd_core_library(lgmd_core)
# Only the K sum of the fast path may be reassociated: it is used only where it is exact (see fast_k.cpp).
set_source_files_properties(src/fast_k.cpp PROPERTIES COMPILE_OPTIONS "-fassociative-math;-fno-signed-zeros;-fno-trapping-math")
# The fast path's loops start at arbitrary cells of padded rows; peeling them to align one access would run up to
# a vector's worth of cells one at a time per loop, which costs more than unaligned vector accesses do.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE src/fast_pass.cpp src/fast_k.cpp APPEND PROPERTY COMPILE_OPTIONS "--param=vect-max-peeling-for-alignment=0")
endif()
# On x86-64 the fast path carries AVX-512 (with the kernels of avx512_kernels.cpp), AVX2 and baseline versions and
# runs the one the CPU can; the tests build the core once more for each of the other two alone, so that every
# version is checked against the reference on whatever machine runs them (tests/core).
if(LGMD_TESTS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  lgmd_core_library(lgmd_core_x86_64 -march=x86-64 -DLGMD_NO_DISPATCH)
  lgmd_core_library(lgmd_core_x86_64_v3 -march=x86-64-v3 -DLGMD_NO_DISPATCH)
endif()
# The integer path's row loops are short and fixed; unrolled they keep their running sums in registers
# (about 7% fewer instructions per frame on the Cortex-M4, docs/firmware.md).
set_property(SOURCE src/integer_detector.cpp APPEND PROPERTY COMPILE_OPTIONS "-funroll-loops")
