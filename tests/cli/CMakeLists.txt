# CLI tests run the built binary (path passed at compile time).
set(CMAKE_AUTOMOC ON)
imualign_add_qtest(tst_cli_adev SOURCES tst_cli_adev.cpp LIBS Qt6::Core LABELS integration)
target_compile_definitions(tst_cli_adev PRIVATE IMUALIGN_BINARY="$<TARGET_FILE:imualign>")
add_dependencies(tst_cli_adev imualign)
