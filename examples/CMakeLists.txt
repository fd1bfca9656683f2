add_subdirectory(catalog)
add_subdirectory(walk_and_grab)
