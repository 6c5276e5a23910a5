# lgmd_warnings: the warning set every target of ours links against.
add_library(lgmd_warnings INTERFACE)
target_compile_options(lgmd_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wformat=2)
if(LGMD_WERROR)
  target_compile_options(lgmd_warnings INTERFACE -Werror)
endif()
# The core also runs on a single-precision FPU, where a silent promotion to double is slow.
add_library(lgmd_core_warnings INTERFACE)
target_link_libraries(lgmd_core_warnings INTERFACE lgmd_warnings)
target_compile_options(lgmd_core_warnings INTERFACE -Wdouble-promotion)
