# db: the production results store (QtSql; SQLite on the station, PostgreSQL for the line).
add_library(db STATIC
  records.cpp
  sqlite_store.cpp
  sqlite_queries.cpp
  exports.cpp
  export_text.cpp
  sqlite_recovery.cpp
  run_sink.cpp
  store_queries.cpp
  outbox.cpp
  side_connection.cpp
  side_connection.h
  central_config.cpp
  postgres_store.cpp
  replicator.cpp
  sqlite_details.cpp
  sqlite_runs.cpp
  passwords.cpp
  station_audit.cpp
  unit_checks.cpp
  unit_checks.h
  thermal_records.cpp
  thermal_records.h
  thermal_exports.cpp
)
add_library(imualign::db ALIAS db)
target_include_directories(db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Qt6::Sql is public: the outbox payload (outbox.h) carries QSqlRecord rows.
target_link_libraries(db PUBLIC imualign::core Qt6::Core Qt6::Sql Eigen3::Eigen)
# Schema migrations live in resources/db/ and are compiled in.
qt_add_resources(db db_migrations
  PREFIX /imualign/db
  BASE ${PROJECT_SOURCE_DIR}/resources/db
  FILES ${PROJECT_SOURCE_DIR}/resources/db/sqlite/0001_initial.sql
        ${PROJECT_SOURCE_DIR}/resources/db/sqlite/0002_outbox.sql
        ${PROJECT_SOURCE_DIR}/resources/db/sqlite/0003_users.sql
        ${PROJECT_SOURCE_DIR}/resources/db/sqlite/0004_unit_checks.sql
        ${PROJECT_SOURCE_DIR}/resources/db/sqlite/0005_thermal.sql
        ${PROJECT_SOURCE_DIR}/resources/db/sqlite/0006_chamber_times.sql
        ${PROJECT_SOURCE_DIR}/resources/db/postgres/0001_initial.sql
        ${PROJECT_SOURCE_DIR}/resources/db/postgres/0002_unit_checks.sql
        ${PROJECT_SOURCE_DIR}/resources/db/postgres/0003_thermal.sql
        ${PROJECT_SOURCE_DIR}/resources/db/postgres/0004_chamber_times.sql)
