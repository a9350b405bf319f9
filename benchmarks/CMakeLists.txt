find_package(benchmark REQUIRED)
add_executable(bench_energy energy_benchmark.cpp)
target_link_libraries(bench_energy PRIVATE landergait_core benchmark::benchmark)
landergait_warnings(bench_energy)
