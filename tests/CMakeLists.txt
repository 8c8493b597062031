add_subdirectory(common)
add_subdirectory(worlds)
add_subdirectory(planner)
