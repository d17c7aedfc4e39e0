foreach(t budget maneuver planner response_fit alignment two_axis imu_frame imu_model table_geometry)
  imualign_add_qtest(tst_${t} SOURCES tst_${t}.cpp LIBS imualign::core LABELS unit)
endforeach()

imualign_add_qtest(tst_allan_estimators SOURCES tst_allan_estimators.cpp LIBS imualign::core)
target_compile_definitions(tst_allan_estimators PRIVATE IMUALIGN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(t allan_confidence allan_taus allan_noise)
  imualign_add_qtest(tst_${t} SOURCES tst_${t}.cpp LIBS imualign::core)
endforeach()
find_package(ZLIB REQUIRED)  # tst_allan_io writes gzip input
find_package(Threads REQUIRED)
imualign_add_qtest(tst_allan_io SOURCES tst_allan_io.cpp LIBS imualign::core ZLIB::ZLIB Threads::Threads)

imualign_add_qtest(tst_table_model SOURCES tst_table_model.cpp LIBS imualign::core_sim imualign::core LABELS unit TIMEOUT 30)

imualign_add_qtest(tst_run_engine SOURCES tst_run_engine.cpp LIBS imualign::core_sim imualign::core LABELS unit TIMEOUT 300)
target_compile_definitions(tst_run_engine PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
imualign_add_qtest(tst_run_engine_two_axis SOURCES tst_run_engine_two_axis.cpp LIBS imualign::core_sim imualign::core LABELS unit TIMEOUT 120)
target_compile_definitions(tst_run_engine_two_axis PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
imualign_add_qtest(tst_run_engine_thermal SOURCES tst_run_engine_thermal.cpp LIBS imualign::core_sim imualign::core LABELS unit TIMEOUT 120)
target_compile_definitions(tst_run_engine_thermal PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
imualign_add_qtest(tst_profile SOURCES tst_profile.cpp LIBS imualign::core Qt6::Core LABELS unit)
target_compile_definitions(tst_profile PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
# A profile's thermal section (issue 21): parsing, the set-point rules, the station's chamber.
imualign_add_qtest(tst_profile_thermal SOURCES tst_profile_thermal.cpp LIBS imualign::core Qt6::Core LABELS unit)
target_compile_definitions(tst_profile_thermal PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
imualign_add_qtest(tst_unit_analysis SOURCES tst_unit_analysis.cpp LIBS imualign::core_sim imualign::core LABELS unit TIMEOUT 120)
target_compile_definitions(tst_unit_analysis PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")

# Records that cannot lie (issue 17): the id rule, the strict input reader,
# the completeness of a run.
imualign_add_qtest(tst_id_text SOURCES tst_id_text.cpp LIBS imualign::core Qt6::Core LABELS unit)
imualign_add_qtest(tst_input_file SOURCES tst_input_file.cpp LIBS imualign::core Qt6::Core LABELS unit)
imualign_add_qtest(tst_run_completeness SOURCES tst_run_completeness.cpp LIBS imualign::core Qt6::Core LABELS unit)
target_compile_definitions(tst_run_completeness PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")

# The data directory rule (core/data_dir.h) in the build tree: the staged
# share/imualign (packaging/), and a compiled-in copy of its own.
imualign_add_qtest(tst_data_dir SOURCES tst_data_dir.cpp LIBS imualign::core Qt6::Core LABELS unit)
target_compile_definitions(tst_data_dir PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
set_source_files_properties(data/data_dir/builtin-short.json PROPERTIES QT_RESOURCE_ALIAS profiles/short.json)
set_source_files_properties(data/data_dir/builtin-only.txt PROPERTIES QT_RESOURCE_ALIAS tests/builtin-only.txt)
qt_add_resources(tst_data_dir tst_data_dir_files PREFIX /imualign
  FILES data/data_dir/builtin-short.json data/data_dir/builtin-only.txt)
add_dependencies(tst_data_dir imualign_data)

# Robust averaging sizing (issue 22): 20 seeded static captures.
imualign_add_qtest(tst_averaging_sizing SOURCES tst_averaging_sizing.cpp LIBS imualign::core_sim imualign::core LABELS unit TIMEOUT 120)
target_compile_definitions(tst_averaging_sizing PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
imualign_add_qtest(tst_profile_design SOURCES tst_profile_design.cpp LIBS imualign::core LABELS unit)
target_compile_definitions(tst_profile_design PRIVATE IMUALIGN_PROFILE_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")

# Calibration over temperature (issue 21): the soak rule, the M(T)/bias(T)
# model, the simulated chamber's physics.
imualign_add_qtest(tst_thermal_model SOURCES tst_thermal_model.cpp LIBS imualign::core LABELS unit TIMEOUT 60)
imualign_add_qtest(tst_thermal_soak SOURCES tst_thermal_soak.cpp LIBS imualign::core_sim imualign::core LABELS unit TIMEOUT 60)
imualign_add_qtest(tst_chamber_model SOURCES tst_chamber_model.cpp LIBS imualign::core_sim imualign::core LABELS unit TIMEOUT 30)
