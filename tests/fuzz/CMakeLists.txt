# The fuzz targets are built by clang with libFuzzer, outside the main (g++)
# build; CTest runs each for a bounded, seeded session (short: CI's time is
# shared; IMUALIGN_FUZZ_SECONDS=600 ctest -L fuzz runs longer sessions by hand).
add_test(NAME fuzz_frame_decoder
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work 15)
set_tests_properties(fuzz_frame_decoder PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 300)

# The JSON loaders (station, profile, register map, run manifest): one
# binary, a 10 s session per loader, seeded from tests/fuzz/corpus and resources/.
add_test(NAME fuzz_json_loaders
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_loaders.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-loaders 10)
set_tests_properties(fuzz_json_loaders PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 600)

# The Allan sample reader (issue 17): text, raw float64, .npy and gzip input.
add_test(NAME fuzz_adev_reader
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-adev 15 fuzz_adev_reader)
set_tests_properties(fuzz_adev_reader PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 600)
