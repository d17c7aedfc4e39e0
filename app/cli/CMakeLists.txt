# imualign: the headless command-line tool (QtCore only, no widgets).
add_executable(imualign
  main.cpp
  cli_common.cpp
  cmd_budget.cpp
  cmd_requirement.cpp
  cmd_plan.cpp
  cmd_design.cpp
  cmd_db.cpp
  cmd_db_sync.cpp
  cmd_db_user.cpp
  cmd_adev.cpp
  adev_plot.cpp
  cmd_table.cpp
  cmd_record.cpp
  cmd_run.cpp
  cmd_analyze.cpp
  unit_table.cpp
  cmd_report.cpp
)
# The built-in profiles and the simulated station come with imualign::station.
target_compile_definitions(imualign PRIVATE
  IMUALIGN_VERSION="${PROJECT_VERSION}"
  IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")
# QtGui only for adev --plot (QImage/QPainter) and report (imualign::report, QPdfWriter); never QtWidgets.
target_link_libraries(imualign PRIVATE imualign::core imualign::db imualign::devices imualign::station imualign::report
                      Qt6::Core Qt6::Gui)
