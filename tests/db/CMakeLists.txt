imualign_add_qtest(tst_sqlite_store SOURCES tst_sqlite_store.cpp LIBS imualign::db Qt6::Sql LABELS unit)
