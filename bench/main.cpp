// footmbs_bench: Google Benchmark's usual command line (scripts/bench passes
// --benchmark_repetitions and --benchmark_format=json).
#include <benchmark/benchmark.h>

#include "bench/Registry.h"

int main(int argc, char** argv) {
  footmbs::bench::registerForward();
  footmbs::bench::registerStations();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
