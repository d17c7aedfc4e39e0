# station: a calibration run wired on a station (files checked, store, the
# simulator child, table, readers, recordings, engine), shared by `imualign
# run` and imualign-gui. QtCore only: no widgets, no console.
add_library(station STATIC
  station_session.cpp
  station_sink.cpp
  sim_child.cpp
)
add_library(imualign::station ALIAS station)
target_include_directories(station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(station PUBLIC imualign::core imualign::devices imualign::db Qt6::Core)
# The built-in profiles and the simulated station (its register map comes
# compiled into devices under the same :/imualign prefix).
qt_add_resources(station station_resources
  PREFIX /imualign
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/profiles/default.json
        ${PROJECT_SOURCE_DIR}/resources/profiles/short.json
        ${PROJECT_SOURCE_DIR}/resources/profiles/two-axis.json
        ${PROJECT_SOURCE_DIR}/resources/profiles/thermal.json
        ${PROJECT_SOURCE_DIR}/resources/stations/sim.json)
