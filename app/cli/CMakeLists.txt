# imualign: the headless command-line tool (QtCore only, no widgets).
add_executable(imualign
  main.cpp
  cli_common.cpp
  cmd_budget.cpp
  cmd_requirement.cpp
  cmd_plan.cpp
  cmd_db.cpp
  cmd_db_sync.cpp
  cmd_adev.cpp
  adev_plot.cpp
  cmd_table.cpp
  cmd_record.cpp
  cmd_run.cpp
  cmd_analyze.cpp
  run_table.cpp
  sim_child.cpp
)
# The built-in profiles and the simulated station (its register map comes
# compiled into devices under the same :/imualign prefix).
qt_add_resources(imualign cli_resources
  PREFIX /imualign
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/profiles/default.json
        ${PROJECT_SOURCE_DIR}/resources/profiles/short.json
        ${PROJECT_SOURCE_DIR}/resources/stations/sim.json)
target_compile_definitions(imualign PRIVATE
  IMUALIGN_VERSION="${PROJECT_VERSION}"
  IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")
# QtGui only for adev --plot (QImage/QPainter); never QtWidgets.
target_link_libraries(imualign PRIVATE imualign::core imualign::db imualign::devices Qt6::Core Qt6::Gui)
