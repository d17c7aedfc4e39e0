imualign_add_qtest(tst_sqlite_store SOURCES tst_sqlite_store.cpp LIBS imualign::db Qt6::Sql LABELS unit)

add_executable(db_crash_writer db_crash_writer.cpp)
target_link_libraries(db_crash_writer PRIVATE imualign::db Qt6::Sql)
set_target_properties(db_crash_writer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
imualign_add_qtest(tst_db_crash SOURCES tst_db_crash.cpp LIBS imualign::db Qt6::Sql LABELS integration)
target_compile_definitions(tst_db_crash PRIVATE DB_CRASH_WRITER="$<TARGET_FILE:db_crash_writer>")
add_dependencies(tst_db_crash db_crash_writer)
imualign_add_qtest(tst_db_migrations SOURCES tst_db_migrations.cpp LIBS imualign::db Qt6::Sql LABELS unit)
target_compile_definitions(tst_db_migrations PRIVATE IMUALIGN_DB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
imualign_add_qtest(tst_db_exports SOURCES tst_db_exports.cpp LIBS imualign::db Qt6::Sql LABELS unit)
imualign_add_qtest(tst_run_details SOURCES tst_run_details.cpp LIBS imualign::db Qt6::Sql LABELS unit)
imualign_add_qtest(tst_run_list SOURCES tst_run_list.cpp LIBS imualign::db Qt6::Sql LABELS unit)

# Central PostgreSQL database (issue 8): a real server, started by scripts/test
# (scripts/pg-throwaway) and handed over in IMUALIGN_TEST_PG_*; the tests fail
# without it. They take turns (RESOURCE_LOCK): one of them stops and restarts it.
find_package(Qt6 REQUIRED COMPONENTS Network)  # the test's TCP proxy ("the network")
add_executable(central_station central_station.cpp)
target_link_libraries(central_station PRIVATE imualign::db)
set_target_properties(central_station PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
imualign_add_qtest(tst_central_store SOURCES tst_central_store.cpp LIBS imualign::db LABELS integration
                   RESOURCE_LOCK central_pg TIMEOUT 300)
imualign_add_qtest(tst_central_replication SOURCES tst_central_replication.cpp LIBS imualign::db Qt6::Network
                   LABELS integration RESOURCE_LOCK central_pg TIMEOUT 600)
foreach(t tst_central_store tst_central_replication)
  target_compile_definitions(${t} PRIVATE CENTRAL_STATION="$<TARGET_FILE:central_station>"
    IMUALIGN_CLI="$<TARGET_FILE:imualign>" PG_THROWAWAY="${PROJECT_SOURCE_DIR}/scripts/pg-throwaway")
  add_dependencies(${t} central_station imualign)
endforeach()

# Simulated calibrations on several stations replicating to the central server.
imualign_add_qtest(tst_central_line SOURCES tst_central_line.cpp LIBS imualign::db LABELS integration
                   RESOURCE_LOCK "central_pg;modbus_transports" TIMEOUT 600)
target_compile_definitions(tst_central_line PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>"
  IMUALIGN_STATIONS="${PROJECT_SOURCE_DIR}/resources/stations")
add_dependencies(tst_central_line imualign imualign-sim)

# The station's users (password hashes) and audit log (issue 9).
imualign_add_qtest(tst_station_audit SOURCES tst_station_audit.cpp LIBS imualign::db Qt6::Sql LABELS unit)

# The records of a thermal run (issue 21, schema 5): store, hash, exports, stats.
imualign_add_qtest(tst_thermal_records SOURCES tst_thermal_records.cpp LIBS imualign::db Qt6::Sql LABELS unit)
