set(res_def IMUALIGN_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
imualign_add_qtest(tst_register_map SOURCES tst_register_map.cpp LIBS imualign::devices LABELS unit TIMEOUT 30)
target_compile_definitions(tst_register_map PRIVATE ${res_def})
imualign_add_qtest(tst_register_codec SOURCES tst_register_codec.cpp LIBS imualign::devices LABELS unit TIMEOUT 60)
