# Thin CLI11 front ends, one folder each.
add_subdirectory(common)
add_subdirectory(bbx-parse)
add_subdirectory(bbx-sim)
add_subdirectory(bbx-calib)
add_subdirectory(bbx-fuse)
add_subdirectory(bbx-event)
add_subdirectory(bbx-nav)
add_subdirectory(bbx-report)
