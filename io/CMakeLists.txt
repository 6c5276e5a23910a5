# lgmd_io: video, image and camera input, Y4M output, parameter files and record formats (host only).
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs videoio)
  find_library(OPENCV_${module}_LIBRARY NAMES opencv_${module} REQUIRED)
  list(APPEND OPENCV_LIBRARIES ${OPENCV_${module}_LIBRARY})
endforeach()
find_package(tomlplusplus REQUIRED)

add_library(lgmd_io STATIC
  src/params_file.cpp
  src/record_format.cpp
  src/frame_source.cpp
  src/y4m.cpp
  src/image_sequence.cpp
  src/yuyv.cpp
  src/opencv_source.cpp
  src/resize.cpp
  src/input_file.cpp
  src/gray.cpp
  src/image_formats.cpp
  src/run_detector.cpp)
target_include_directories(lgmd_io PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE src)
target_include_directories(lgmd_io SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
target_link_libraries(lgmd_io PUBLIC lgmd_core PRIVATE ${OPENCV_LIBRARIES} tomlplusplus::tomlplusplus lgmd_warnings)
