# The operator view driven through its widgets (offscreen), over real
# transports with imualign-sim: a whole simulated run, an abort, the inline
# refusal of serials.
imualign_add_qtest(tst_operator_view SOURCES tst_operator_view.cpp
  LIBS imualign::ui Qt6::Sql LABELS integration TIMEOUT 600 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_operator_view PRIVATE IMUALIGN_SIM="$<TARGET_FILE:imualign-sim>"
  IMUALIGN_MAPS="${PROJECT_SOURCE_DIR}/resources/maps")
add_dependencies(tst_operator_view imualign-sim)

# Not a test: renders the operator view before, during and after a simulated
# run into PNGs (scripts/screenshots writes docs/screenshots/).
add_executable(render_operator_screenshots render_screenshots.cpp)
target_link_libraries(render_operator_screenshots PRIVATE imualign::ui)
target_compile_definitions(render_operator_screenshots PRIVATE IMUALIGN_SIM="$<TARGET_FILE:imualign-sim>"
  IMUALIGN_VERSION="${PROJECT_VERSION}" IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")
set_target_properties(render_operator_screenshots PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(render_operator_screenshots imualign-sim)

# Every text of every view goes through tr() (a pseudo-translation walks the window).
imualign_add_qtest(tst_gui_texts SOURCES tst_gui_texts.cpp LIBS imualign::ui)

# The engineering view and the engineer role (offscreen): sign-in against a
# user the real CLI provisioned, the profile viewer, device settings, audit.
imualign_add_qtest(tst_engineering_view SOURCES tst_engineering_view.cpp
  LIBS imualign::ui Qt6::Sql LABELS integration TIMEOUT 300)
target_compile_definitions(tst_engineering_view PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_engineering_view imualign)

# Not a test: renders the engineering view's pages into PNGs
# (scripts/screenshots writes docs/screenshots/engineering-*.png).
add_executable(render_engineering_screenshots render_engineering_screenshots.cpp)
target_link_libraries(render_engineering_screenshots PRIVATE imualign::ui)
target_compile_definitions(render_engineering_screenshots PRIVATE
  IMUALIGN_VERSION="${PROJECT_VERSION}" IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")
set_target_properties(render_engineering_screenshots PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
