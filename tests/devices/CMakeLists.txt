imualign_add_qtest(tst_recording SOURCES tst_recording.cpp LIBS imualign::devices LABELS unit)
imualign_add_qtest(tst_imu_reader SOURCES tst_imu_reader.cpp LIBS imualign::devices util LABELS integration)
