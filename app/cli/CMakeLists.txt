# imualign: the headless command-line tool (QtCore only: no QtGui, no widgets).
# The verbs that draw (`report`: PDF pages; `adev --plot`: a PNG) need QtGui,
# whose libraries (X11, EGL, fonts, ...) cost every process about 25 ms to
# load: `imualign` hands those two over to `imualign-render`, the same CLI
# built with QtGui, which it runs in its own place (execv) from
# <prefix>/libexec (render_exec.cpp). Both link the CLI's code once (cli_code).
set(cli_common_sources
  cli_common.cpp
  cmd_budget.cpp
  cmd_requirement.cpp
  cmd_plan.cpp
  cmd_design.cpp
  cmd_db.cpp
  cmd_db_sync.cpp
  cmd_db_user.cpp
  cmd_table.cpp
  cmd_record.cpp
  cmd_run.cpp
  cmd_analyze.cpp
  analyze_thermal.cpp
  unit_table.cpp
)
add_library(cli_code OBJECT ${cli_common_sources})
target_link_libraries(cli_code PUBLIC imualign::core imualign::db imualign::devices imualign::station Qt6::Core)
target_compile_definitions(cli_code PRIVATE
  IMUALIGN_VERSION="${PROJECT_VERSION}"
  IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")

# main.cpp and cmd_adev.cpp differ between the two (IMUALIGN_CLI_RENDER).
add_executable(imualign main.cpp cmd_adev.cpp render_exec.cpp)
add_executable(imualign-render main.cpp cmd_adev.cpp adev_plot.cpp cmd_report.cpp)
foreach(prog imualign imualign-render)
  target_compile_definitions(${prog} PRIVATE
    IMUALIGN_VERSION="${PROJECT_VERSION}"
    IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")
  target_link_libraries(${prog} PRIVATE cli_code imualign::core imualign::db imualign::devices imualign::station Qt6::Core)
endforeach()
target_compile_definitions(imualign PRIVATE IMUALIGN_CLI_RENDER=0)
target_compile_definitions(imualign-render PRIVATE IMUALIGN_CLI_RENDER=1)
target_link_libraries(imualign-render PRIVATE imualign::report Qt6::Gui)
# <build>/libexec, beside <build>/bin: both find <build>/share/imualign as ../share/imualign.
set_target_properties(imualign-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/libexec)
# Whatever builds or runs imualign gets its renderer too.
add_dependencies(imualign imualign-render)
