# Google Benchmark suites: measurements, not pass/fail tests (see bench/README.md).
add_executable(eom_bench_dynamics dynamics_bench.cpp)
target_link_libraries(eom_bench_dynamics PRIVATE eom::eom benchmark::benchmark)
target_compile_definitions(eom_bench_dynamics PRIVATE EOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(eom_bench_derive derive_bench.cpp)
target_link_libraries(eom_bench_derive PRIVATE eom::eom benchmark::benchmark)
target_compile_definitions(eom_bench_derive PRIVATE EOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
