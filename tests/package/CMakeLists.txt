# The Debian package (issue 20, docs/install.md): tst_package_build makes it
# from this build with cpack and runs lintian; tst_package_run extracts it and
# runs a simulated calibration with the build and source trees hidden. Two
# tests so that only the run takes the transports' turn.
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME tst_package_build COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tst_package.sh build ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${work})
add_test(NAME tst_package_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tst_package.sh run ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${work})
set_tests_properties(tst_package_build PROPERTIES LABELS integration TIMEOUT 300 FIXTURES_SETUP debian_package)
set_tests_properties(tst_package_run PROPERTIES LABELS integration TIMEOUT 300
                     FIXTURES_REQUIRED debian_package RESOURCE_LOCK modbus_transports)
