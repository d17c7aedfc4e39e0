add_subdirectory(station)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(sim)
