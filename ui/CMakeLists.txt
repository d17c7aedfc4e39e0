# ui: the operator GUI's widgets (Qt Widgets) over the station session; the
# run and its devices live on a worker thread (RunController).
add_library(ui STATIC
  run_controller.cpp
  operator_view.cpp
  operator_view_layout.cpp
  device_panel.cpp
  step_list.cpp
  result_tile.cpp
  operator_text.cpp
  instruction_band.cpp
  orientation_drawing.cpp
  serial_fields.cpp
  operator_style.cpp
  main_window.cpp
  live_plot.cpp
  outbox_monitor.cpp
  engineer_session.cpp
  sign_in_dialog.cpp
  engineering_view.cpp
  engineering_style.cpp
  profile_page.cpp
  station_page.cpp
  station_json.cpp
  audit_page.cpp
  translations.cpp
  calc_field.cpp
  calc_field.h
  budget_form.cpp
  requirement_form.cpp
  plan_form.cpp
  calculators_page.cpp
  design_page.cpp
  include/imualign/ui/design_page.h
  allan_plot.cpp
  noise_page.cpp
  thermal_page.cpp
  soak_view.cpp
  plot_ticks.h
  include/imualign/ui/thermal_page.h
  include/imualign/ui/soak_view.h
  include/imualign/ui/calculators_page.h
  include/imualign/ui/allan_plot.h
  include/imualign/ui/noise_page.h
  history_view.cpp
  history_files.cpp
  history_style.cpp
  run_list_model.cpp
  run_details_panel.cpp
  run_list_loader.cpp
  step_text.cpp
  input_text.cpp
  include/imualign/ui/run_controller.h
  include/imualign/ui/operator_view.h
  include/imualign/ui/device_panel.h
  include/imualign/ui/step_list.h
  include/imualign/ui/result_tile.h
  include/imualign/ui/operator_text.h
  include/imualign/ui/instruction_band.h
  include/imualign/ui/orientation_drawing.h
  include/imualign/ui/serial_fields.h
  include/imualign/ui/main_window.h
  include/imualign/ui/live_plot.h
  include/imualign/ui/outbox_monitor.h
  include/imualign/ui/engineer_session.h
  include/imualign/ui/sign_in_dialog.h
  include/imualign/ui/engineering_view.h
  include/imualign/ui/engineering_style.h
  include/imualign/ui/profile_page.h
  include/imualign/ui/station_page.h
  include/imualign/ui/audit_page.h
  include/imualign/ui/translations.h
  include/imualign/ui/history_view.h
  include/imualign/ui/history_style.h
  include/imualign/ui/run_list_model.h
  include/imualign/ui/run_details_panel.h
  include/imualign/ui/run_list_loader.h
  include/imualign/ui/step_text.h
  include/imualign/ui/input_text.h
)
# The prompt banner's mount pictures (drawn by tests/ui/render_orientation_pictures).
qt_add_resources(ui ui_orientation
  PREFIX /imualign
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/orientation/plus-x.png
        ${PROJECT_SOURCE_DIR}/resources/orientation/minus-x.png
        ${PROJECT_SOURCE_DIR}/resources/orientation/plus-y.png
        ${PROJECT_SOURCE_DIR}/resources/orientation/minus-y.png
        ${PROJECT_SOURCE_DIR}/resources/orientation/plus-z.png
        ${PROJECT_SOURCE_DIR}/resources/orientation/minus-z.png)
add_library(imualign::ui ALIAS ui)
target_include_directories(ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Every library whose headers ui includes is linked here, not reached by accident
# through another: station (the run session), core (profiles, analysis), db
# (records, the outbox, the audit log), devices (live traces, reader health).
target_link_libraries(ui PUBLIC imualign::station imualign::core imualign::db imualign::devices Qt6::Widgets)
# The planner form's built-in model curves (resources/examples), compiled in.
qt_add_resources(ui ui_example_curves
  PREFIX /imualign
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/examples/adis16485-model-adev.csv
        ${PROJECT_SOURCE_DIR}/resources/examples/poor-gyro-model-adev.csv)
# The history view's certificates and run reports; the thermal page draws the
# certificate's thermal plots (report/thermal_plot.h, in ui's thermal_page.h).
target_link_libraries(ui PUBLIC imualign::report)
# The device-settings page lists the system's serial ports.
target_link_libraries(ui PRIVATE Qt6::SerialPort)

# The GUI's translations (docs/gui.md, "Languages"): ui/translations/*.ts, kept
# current by `cmake --build build --target ui_lupdate` (lupdate over ui's
# sources and gui_main.cpp), compiled by lrelease with every build of ui into
# <build>/share/imualign/translations, where translations.cpp finds them
# (core/data_dir.h) and packaging/CMakeLists.txt installs them from.
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
set(IMUALIGN_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/translations/imualign-gui_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/translations/imualign-gui_zh_CN.ts)
set_source_files_properties(${IMUALIGN_TS_FILES} PROPERTIES OUTPUT_LOCATION ${CMAKE_BINARY_DIR}/share/imualign/translations)
get_target_property(ui_sources ui SOURCES)
qt_add_lupdate(ui TS_FILES ${IMUALIGN_TS_FILES} SOURCES ${ui_sources} gui_main.cpp OPTIONS -locations none -no-ui-lines -no-obsolete)
qt_add_lrelease(ui TS_FILES ${IMUALIGN_TS_FILES} OPTIONS -silent QM_FILES_OUTPUT_VARIABLE IMUALIGN_QM_FILES)

# imualign-gui: the operator's window (Qt Widgets); a thin main over ui.
add_executable(imualign-gui gui_main.cpp)
target_compile_definitions(imualign-gui PRIVATE
  IMUALIGN_VERSION="${PROJECT_VERSION}"
  IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")
target_link_libraries(imualign-gui PRIVATE imualign::ui Qt6::Widgets)
# The GUI's simulated stations start imualign-sim from the same bin/ folder.
add_dependencies(imualign-gui imualign-sim)
