add_subdirectory(station)
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(gui)
