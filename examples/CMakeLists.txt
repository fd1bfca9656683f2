add_subdirectory(catalog)
add_subdirectory(walk_and_grab)
add_subdirectory(fetch_cup)
