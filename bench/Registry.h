#pragma once
// One place where every benchmark gets the same run settings, so the table's rows are
// comparable (same repetitions policy, same time unit).
#include <benchmark/benchmark.h>

#include <functional>
#include <string>

namespace footmbs::bench {

// Random tree sizes of the scaling rows.
inline constexpr int kTreeSizes[] = {20, 40, 80};

inline void registerCase(const std::string& name, std::function<void(benchmark::State&)> fn) {
  benchmark::RegisterBenchmark(name.c_str(), [fn](benchmark::State& st) { fn(st); })->Unit(benchmark::kNanosecond);
}

void registerForward();
void registerStations();

}  // namespace footmbs::bench
