# Benchmarks (Google Benchmark). scripts/bench runs footmbs_bench and prints the table.
find_package(benchmark REQUIRED)

add_executable(footmbs_bench
  main.cpp
  Workload.cpp
  bench_forward.cpp
  bench_stations.cpp)
target_link_libraries(footmbs_bench PRIVATE fmbs_aba fmbs_crba fmbs_simbody fmbs_generator fmbs_test_support
  benchmark::benchmark)
