# Qt Test units of core (AUTOMOC for the Q_OBJECT test classes).
set(CMAKE_AUTOMOC ON)

imualign_add_qtest(tst_allan_estimators SOURCES tst_allan_estimators.cpp LIBS imualign::core)
target_compile_definitions(tst_allan_estimators PRIVATE IMUALIGN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
