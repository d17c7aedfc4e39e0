imualign_add_qtest(tst_table_model SOURCES tst_table_model.cpp LIBS imualign::core LABELS unit TIMEOUT 30)
