imualign_add_qtest(tst_recording SOURCES tst_recording.cpp LIBS imualign::devices LABELS unit)
