# ui: the operator GUI's widgets (Qt Widgets) over the station session; the
# run and its devices live on a worker thread (RunController).
add_library(ui STATIC
  run_controller.cpp
  operator_view.cpp
  step_list.cpp
  result_tile.cpp
  operator_style.cpp
  main_window.cpp
  live_plot.cpp
  outbox_monitor.cpp
  translations.cpp
  include/imualign/ui/run_controller.h
  include/imualign/ui/operator_view.h
  include/imualign/ui/step_list.h
  include/imualign/ui/result_tile.h
  include/imualign/ui/main_window.h
  include/imualign/ui/live_plot.h
  include/imualign/ui/outbox_monitor.h
  include/imualign/ui/translations.h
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
target_link_libraries(ui PUBLIC imualign::station Qt6::Widgets)
