# The operator view driven through its widgets (offscreen), over real
# transports with imualign-sim: a whole simulated run, an abort, the inline
# refusal of serials.
imualign_add_qtest(tst_operator_view SOURCES tst_operator_view.cpp
  LIBS imualign::ui Qt6::Sql LABELS integration TIMEOUT 600 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_operator_view PRIVATE IMUALIGN_SIM="$<TARGET_FILE:imualign-sim>"
  IMUALIGN_MAPS="${PROJECT_SOURCE_DIR}/resources/maps" IMUALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# db_test_support.h: runs made through the store as the db tests make them.
target_include_directories(tst_operator_view PRIVATE ${PROJECT_SOURCE_DIR}/tests/db)
add_dependencies(tst_operator_view imualign-sim)

# Not a test: renders the operator view before, during and after a simulated
# run into PNGs (scripts/screenshots writes docs/screenshots/).
add_executable(render_operator_screenshots render_screenshots.cpp)
target_link_libraries(render_operator_screenshots PRIVATE imualign::ui)
target_compile_definitions(render_operator_screenshots PRIVATE IMUALIGN_SIM="$<TARGET_FILE:imualign-sim>"
  IMUALIGN_VERSION="${PROJECT_VERSION}" IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}"
  IMUALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(render_operator_screenshots PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(render_operator_screenshots imualign-sim)

# Not a test: draws the prompt banner's six mount pictures
# (resources/orientation/*.png, committed; compiled into the ui library) with
# the ui library's drawing program (ui/orientation_drawing.cpp), which also
# draws a two-axis table's poses live in the operator view.
add_executable(render_orientation_pictures render_orientation_pictures.cpp)
target_link_libraries(render_orientation_pictures PRIVATE imualign::ui)
set_target_properties(render_orientation_pictures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# Every text of every view goes through tr() (a pseudo-translation walks the window).
imualign_add_qtest(tst_gui_texts SOURCES tst_gui_texts.cpp LIBS imualign::ui)
# The operator tab in each shipped language (the build's .qm files): nothing
# left in English, nothing cut off at 1280x800.
imualign_add_qtest(tst_gui_languages SOURCES tst_gui_languages.cpp LIBS imualign::ui)
# The station's refusals as codes, worded for the operator (ui/input_text).
imualign_add_qtest(tst_input_text SOURCES tst_input_text.cpp LIBS imualign::ui)

# The engineering view's design calculators with the article's examples, and
# the noise page (Allan plot of a seeded synthetic static capture); offscreen,
# no devices.
imualign_add_qtest(tst_calculators_page SOURCES tst_calculators_page.cpp LIBS imualign::ui)
imualign_add_qtest(tst_noise_page SOURCES tst_noise_page.cpp LIBS imualign::ui)
imualign_add_qtest(tst_design_page SOURCES tst_design_page.cpp LIBS imualign::ui)
target_compile_definitions(tst_design_page PRIVATE IMUALIGN_STATION_DIR="${PROJECT_SOURCE_DIR}/resources/stations")

# Not a test: renders the calculator forms with their examples and the noise
# page with a synthetic capture (scripts/screenshots writes docs/screenshots/).
add_executable(render_calculator_screenshots render_calculator_screenshots.cpp)
target_link_libraries(render_calculator_screenshots PRIVATE imualign::ui)
set_target_properties(render_calculator_screenshots PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# The history view over a real SQLite file of runs recorded by the engine in
# simulated time (history_fixture.h): the table and its filters against SQL,
# the stored matrices as shown, the export, the certificate PDF (pdftotext).
imualign_add_qtest(tst_history_view SOURCES tst_history_view.cpp history_fixture.h
  LIBS imualign::ui imualign::core_sim Qt6::Sql LABELS integration TIMEOUT 300)

# Not a test: the history view over a few simulated runs, into a PNG
# (scripts/screenshots writes docs/screenshots/history.png).
add_executable(render_history_screenshot render_history_screenshot.cpp history_fixture.h)
target_link_libraries(render_history_screenshot PRIVATE imualign::ui imualign::core_sim)
set_target_properties(render_history_screenshot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# The engineering view and the engineer role (offscreen): sign-in against a
# user the real CLI provisioned, the profile viewer, device settings, audit.
imualign_add_qtest(tst_engineering_view SOURCES tst_engineering_view.cpp
  LIBS imualign::ui Qt6::Sql LABELS integration TIMEOUT 300)
target_compile_definitions(tst_engineering_view PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_engineering_view imualign)

# The numbering rule for people: one real simulated run (the CLI), then its
# texts (CLI output, certificates and run report by pdftotext, History, the
# noise page) walked for 0-based slot or step numbers.
imualign_add_qtest(tst_numbering SOURCES tst_numbering.cpp
  LIBS imualign::ui Qt6::Sql LABELS integration TIMEOUT 300 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_numbering PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_numbering imualign imualign-sim)

# Not a test: renders the engineering view's pages into PNGs
# (scripts/screenshots writes docs/screenshots/engineering-*.png).
add_executable(render_engineering_screenshots render_engineering_screenshots.cpp)
target_link_libraries(render_engineering_screenshots PRIVATE imualign::ui)
target_compile_definitions(render_engineering_screenshots PRIVATE
  IMUALIGN_VERSION="${PROJECT_VERSION}" IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}")
set_target_properties(render_engineering_screenshots PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# The thermal views (issue 21), offscreen, fed with the engine's events of a
# seeded thermal run on the virtual rig (thermal_fixture.h): the operator
# view's soak panel and the chamber in its devices panel, the engineering
# view's temperature models page.
imualign_add_qtest(tst_thermal_views SOURCES tst_thermal_views.cpp thermal_fixture.h
  LIBS imualign::ui imualign::core_sim LABELS integration TIMEOUT 120)
target_compile_definitions(tst_thermal_views PRIVATE IMUALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(tst_thermal_views PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)

# Not a test: a simulated thermal run's soak in the operator view (imualign-sim
# serving the chamber) and the temperature models page of a virtual-rig run
# (scripts/screenshots writes docs/screenshots/operator-soak.png, engineering-thermal.png).
add_executable(render_thermal_screenshots render_thermal_screenshots.cpp thermal_fixture.h)
target_link_libraries(render_thermal_screenshots PRIVATE imualign::ui imualign::core_sim)
target_compile_definitions(render_thermal_screenshots PRIVATE IMUALIGN_SIM="$<TARGET_FILE:imualign-sim>"
  IMUALIGN_VERSION="${PROJECT_VERSION}" IMUALIGN_SOURCE_REVISION="${IMUALIGN_SOURCE_REVISION}"
  IMUALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(render_thermal_screenshots PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
set_target_properties(render_thermal_screenshots PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(render_thermal_screenshots imualign-sim)
