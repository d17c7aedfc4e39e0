# ui: the operator GUI's widgets (Qt Widgets) over the station session; the
# run and its devices live on a worker thread (RunController).
add_library(ui STATIC
  run_controller.cpp
  operator_view.cpp
  step_list.cpp
  result_tile.cpp
  operator_style.cpp
  main_window.cpp
  engineer_session.cpp
  sign_in_dialog.cpp
  engineering_view.cpp
  engineering_style.cpp
  profile_page.cpp
  station_page.cpp
  station_json.cpp
  audit_page.cpp
  translations.cpp
  include/imualign/ui/run_controller.h
  include/imualign/ui/operator_view.h
  include/imualign/ui/step_list.h
  include/imualign/ui/result_tile.h
  include/imualign/ui/main_window.h
  include/imualign/ui/engineer_session.h
  include/imualign/ui/sign_in_dialog.h
  include/imualign/ui/engineering_view.h
  include/imualign/ui/engineering_style.h
  include/imualign/ui/profile_page.h
  include/imualign/ui/station_page.h
  include/imualign/ui/audit_page.h
  include/imualign/ui/translations.h
)
add_library(imualign::ui ALIAS ui)
target_include_directories(ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ui PUBLIC imualign::station Qt6::Widgets)
# The device-settings page lists the system's serial ports.
target_link_libraries(ui PRIVATE Qt6::SerialPort)
