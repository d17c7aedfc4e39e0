# db: the production results store (QtSql; SQLite on the station).
add_library(db STATIC
  records.cpp
  sqlite_store.cpp
  sqlite_queries.cpp
  exports.cpp
  run_sink.cpp
)
add_library(imualign::db ALIAS db)
target_include_directories(db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(db PUBLIC imualign::core Qt6::Core Eigen3::Eigen PRIVATE Qt6::Sql)
# Schema migrations live in resources/db/ and are compiled in.
qt_add_resources(db db_migrations
  PREFIX /imualign/db
  BASE ${PROJECT_SOURCE_DIR}/resources/db
  FILES ${PROJECT_SOURCE_DIR}/resources/db/sqlite/0001_initial.sql)
