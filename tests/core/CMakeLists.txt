foreach(t budget maneuver planner response_fit alignment two_axis imu_frame)
  imualign_add_qtest(tst_${t} SOURCES tst_${t}.cpp LIBS imualign::core LABELS unit)
endforeach()
