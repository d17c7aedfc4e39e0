imualign_add_qtest(tst_cli_calculators SOURCES tst_cli_calculators.cpp LIBS Qt6::Core LABELS integration)
target_compile_definitions(tst_cli_calculators PRIVATE
  IMUALIGN_CLI="$<TARGET_FILE:imualign>"
  IMUALIGN_EXAMPLES="${PROJECT_SOURCE_DIR}/resources/examples")
add_dependencies(tst_cli_calculators imualign)

imualign_add_qtest(tst_cli_db SOURCES tst_cli_db.cpp LIBS imualign::db Qt6::Sql LABELS integration)
target_compile_definitions(tst_cli_db PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_cli_db imualign)

imualign_add_qtest(tst_cli_adev SOURCES tst_cli_adev.cpp LIBS imualign::devices Qt6::Core LABELS integration)
target_compile_definitions(tst_cli_adev PRIVATE IMUALIGN_BINARY="$<TARGET_FILE:imualign>")
add_dependencies(tst_cli_adev imualign)

imualign_add_qtest(tst_cli_table SOURCES tst_cli_table.cpp LIBS imualign::devices_sim imualign::devices LABELS integration TIMEOUT 120 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_table PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_cli_table imualign)

imualign_add_qtest(tst_cli_record SOURCES tst_cli_record.cpp LIBS imualign::devices LABELS integration TIMEOUT 120 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_record PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>" IMUALIGN_SIM="$<TARGET_FILE:imualign-sim>")
add_dependencies(tst_cli_record imualign imualign-sim)

# Whole simulated calibrations over real transports: a few minutes.
imualign_add_qtest(tst_cli_run SOURCES tst_cli_run.cpp LIBS imualign::db Qt6::Sql LABELS integration TIMEOUT 900 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_run PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>"
  IMUALIGN_PROFILES="${PROJECT_SOURCE_DIR}/resources/profiles")
add_dependencies(tst_cli_run imualign imualign-sim)
# The simulated two-axis station over the real transports (issue 19).
imualign_add_qtest(tst_cli_run_two_axis SOURCES tst_cli_run_two_axis.cpp LIBS Qt6::Core LABELS integration TIMEOUT 300 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_run_two_axis PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>" IMUALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_cli_run_two_axis imualign imualign-sim)

# A thermal profile (issue 21): refused without a chamber or beyond it (exit 2);
# on the simulated thermal station the chamber is served and identified; over
# the real transports a three-set-point run (tests/cli/data/thermal-short.json)
# passes, and a chamber alarm mid-run aborts it (pymodbus reads the simulator back).
imualign_add_qtest(tst_cli_run_thermal SOURCES tst_cli_run_thermal.cpp LIBS imualign::devices Qt6::Sql LABELS integration TIMEOUT 240 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_run_thermal PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>" IMUALIGN_SIM="$<TARGET_FILE:imualign-sim>"
  IMUALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tst_cli_run_thermal imualign imualign-sim)

# Certificates and run reports of a simulated run, read back with pdftotext (poppler-utils).
imualign_add_qtest(tst_cli_report SOURCES tst_cli_report.cpp LIBS imualign::db Qt6::Sql LABELS integration TIMEOUT 600 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_report PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_cli_report imualign imualign-sim)

# The station's users (issue 9): add, passwd, list; passwords on stdin.
imualign_add_qtest(tst_cli_db_user SOURCES tst_cli_db_user.cpp LIBS imualign::db Qt6::Sql LABELS integration)
target_compile_definitions(tst_cli_db_user PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_cli_db_user imualign)

# Records that cannot lie (issue 17): the certificate's canonical text, a
# certificate PDF with hostile ids read back by poppler, the station's id rule.
imualign_add_qtest(tst_records SOURCES tst_records.cpp LIBS imualign::report imualign::station Qt6::Gui LABELS unit)
# A thermal unit's certificate (issue 21): its canonical text and PDF (plots, tables) read back by poppler.
imualign_add_qtest(tst_thermal_certificate SOURCES tst_thermal_certificate.cpp LIBS imualign::report imualign::db Qt6::Gui Qt6::Sql LABELS unit)
# A run SIGKILLed half way: analyze, db check/history, recovery; SIGTERM at start; bad input files.
imualign_add_qtest(tst_cli_records SOURCES tst_cli_records.cpp LIBS imualign::db Qt6::Sql LABELS integration TIMEOUT 300 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_records PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>"
  IMUALIGN_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
add_dependencies(tst_cli_records imualign imualign-sim)
# A human-paced operator at a real station (issue 15): 120 s at a prompt, the
# JSON prompt events, an early end's units, a text IMU off its declared rate.
# The 120 s wait is its own CTest entry, outside modbus_transports: the test is
# idle while it waits, so it overlaps the transport tests that take turns
# instead of lengthening their queue (the critical path of scripts/test), and
# it starts first (COST).
imualign_add_qtest(tst_cli_prompt SOURCES tst_cli_prompt.cpp LIBS imualign::devices LABELS integration TIMEOUT 600 RESOURCE_LOCK modbus_transports
  ENV IMUALIGN_TEST_SKIP_OPERATOR_WAIT=1)
add_test(NAME tst_cli_prompt_wait COMMAND tst_cli_prompt operatorWaits120sAtThePrompt_runPasses)
set_tests_properties(tst_cli_prompt_wait PROPERTIES LABELS integration TIMEOUT 600 COST 1000
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
target_compile_definitions(tst_cli_prompt PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>" IMUALIGN_SIM="$<TARGET_FILE:imualign-sim>"
  IMUALIGN_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
add_dependencies(tst_cli_prompt imualign imualign-sim)
# A full disk (issue 17): the run manifest and a whole run's recordings on a
# tmpfs that fills, in a private mount namespace (unshare -rm).
imualign_add_qtest(tst_disk_full SOURCES tst_disk_full.cpp LIBS imualign::devices Qt6::Sql LABELS integration TIMEOUT 300 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_disk_full PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_disk_full imualign imualign-sim)
# Hostile text end to end (issue 17): one simulated run with hostile serials,
# station id and operator; every export and report read back by python's json
# and csv, gcc and pdftotext.
imualign_add_qtest(tst_cli_hostile SOURCES tst_cli_hostile.cpp LIBS Qt6::Core LABELS integration TIMEOUT 600 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_hostile PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>"
  IMUALIGN_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
add_dependencies(tst_cli_hostile imualign imualign-sim)
# `imualign analyze` of a thermal run (issues 21, 17): a run made by the engine
# on the virtual rig in simulated time, recorded by the station's sink, then
# recomputed by the executable; complete and as a SIGKILL after its first set
# point leaves it. No transports: a few seconds.
imualign_add_qtest(tst_cli_analyze_thermal SOURCES tst_cli_analyze_thermal.cpp
  LIBS imualign::station imualign::core_sim imualign::db imualign::devices Qt6::Sql LABELS integration TIMEOUT 120)
target_compile_definitions(tst_cli_analyze_thermal PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>"
  IMUALIGN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(tst_cli_analyze_thermal imualign)
