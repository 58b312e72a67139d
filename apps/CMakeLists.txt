# Thin CLI11 front ends, one folder each.
foreach(app bbx-parse bbx-sim bbx-calib bbx-fuse)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt)
    add_subdirectory(${app})
  endif()
endforeach()
