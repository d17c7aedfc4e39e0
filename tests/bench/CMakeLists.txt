# Benchmarks: executables, not CTest tests (the machines are shared and noisy;
# benches print ratios measured within one run). Build: cmake --build build --target <name>
add_executable(bench_estimation bench_estimation.cpp)
target_link_libraries(bench_estimation PRIVATE imualign::core)
