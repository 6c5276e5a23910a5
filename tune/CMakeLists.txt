# lgmd_tune: fitting the detector's parameters to labelled clips (CMA-ES, stratified splits, reports).
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)

add_library(lgmd_tune STATIC
  src/space.cpp
  src/split.cpp
  src/cmaes.cpp
  src/objective.cpp
  src/clip_cache.cpp
  src/tuner.cpp
  src/cross_validation.cpp
  src/report.cpp
  src/flights.cpp)
target_include_directories(lgmd_tune PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(lgmd_tune PUBLIC lgmd_core lgmd_io lgmd_eval lgmd_stimulus lgmd_sim nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus lgmd_warnings)
# GCC 12 reports false -Wrestrict errors inside std::string concatenation at -O3 (GCC bug 105329).
target_compile_options(lgmd_tune PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
