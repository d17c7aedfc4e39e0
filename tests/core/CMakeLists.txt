# Qt Test units of core (AUTOMOC for the Q_OBJECT test classes).
set(CMAKE_AUTOMOC ON)

imualign_add_qtest(tst_allan_estimators SOURCES tst_allan_estimators.cpp LIBS imualign::core)
target_compile_definitions(tst_allan_estimators PRIVATE IMUALIGN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
imualign_add_qtest(tst_allan_confidence SOURCES tst_allan_confidence.cpp LIBS imualign::core)
imualign_add_qtest(tst_allan_taus SOURCES tst_allan_taus.cpp LIBS imualign::core)
imualign_add_qtest(tst_allan_io SOURCES tst_allan_io.cpp LIBS imualign::core)
imualign_add_qtest(tst_allan_noise SOURCES tst_allan_noise.cpp LIBS imualign::core)
