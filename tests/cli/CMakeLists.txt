imualign_add_qtest(tst_cli_table SOURCES tst_cli_table.cpp LIBS imualign::devices LABELS integration TIMEOUT 120 RESOURCE_LOCK modbus_transports)
target_compile_definitions(tst_cli_table PRIVATE IMUALIGN_CLI="$<TARGET_FILE:imualign>")
add_dependencies(tst_cli_table imualign)
