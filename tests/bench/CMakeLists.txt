# bench_allan: Allan engine speed/memory/precision (issue 3); run by hand, not a CTest test.
add_executable(bench_allan bench_allan.cpp)
target_link_libraries(bench_allan PRIVATE imualign::core)
set_target_properties(bench_allan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
