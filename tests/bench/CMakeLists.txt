# Benchmarks: executables in <build>/bin, not CTest tests.
add_executable(bench_table bench_table.cpp)
target_link_libraries(bench_table PRIVATE imualign::devices Qt6::Core)
