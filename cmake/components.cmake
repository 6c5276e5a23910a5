# lgmd_add_component(DIR): add_subdirectory for a component folder. Components land one by one from
# parallel work, so a folder that is not in this checkout yet is skipped with a notice, not an error.
function(lgmd_add_component dir)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  else()
    message(STATUS "lgmd: component ${dir}/ not in this checkout, skipped")
  endif()
endfunction()
