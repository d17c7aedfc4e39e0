foreach(t budget maneuver planner response_fit alignment two_axis)
  imualign_add_qtest(tst_${t} SOURCES tst_${t}.cpp LIBS imualign::core LABELS unit)
endforeach()
