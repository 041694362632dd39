// Forward dynamics per call, each engine through its public entry point, on the default
// foot (without and with the sole tissue) and on random trees of growing size.
// Registered by name so scripts/bench can put every engine and model in one table:
// <engine>/<model>.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench/Registry.h"
#include "bench/Workload.h"
#include "targets/aba/Aba.h"
#include "targets/simbody/SimbodyEngine.h"

namespace footmbs::bench {
namespace {

void sinkResult(const DynamicsResult& r) {
  benchmark::DoNotOptimize(r.qddot.data());
  benchmark::DoNotOptimize(r.kinetic_energy);
  benchmark::ClobberMemory();
}

void setCounters(benchmark::State& st, const Workload& w) {
  st.counters["bodies"] = static_cast<double>(w.model.bodies.size());
  st.counters["dof"] = w.model.nv;
}

// Both of our paths share the model/data split and the signature.
using OurForward = void (*)(const aba::AbaModel&, aba::AbaData&, const State&, const Loading&, DynamicsResult&);

template <OurForward forward>
void ourForward(benchmark::State& st, const Workload& w, const std::vector<Loading>& loads) {
  const aba::AbaModel model(w.model);
  aba::AbaData data(model);
  DynamicsResult out = aba::makeResult(model);
  std::size_t k = 0;
  for (auto _ : st) {
    const std::size_t i = w.index(k++);
    forward(model, data, w.states[i], loads[i], out);
    sinkResult(out);
  }
  setCounters(st, w);
}

void simbodyForward(benchmark::State& st, const Workload& w, const std::vector<Loading>& loads) {
  sim::SimbodyEngine engine(w.model);
  DynamicsResult out;
  std::size_t k = 0;
  for (auto _ : st) {
    const std::size_t i = w.index(k++);
    engine.forward(w.states[i], loads[i], out);
    sinkResult(out);
  }
  setCounters(st, w);
}

}  // namespace

void registerForward() {
  using Fn = void (*)(benchmark::State&, const Workload&, const std::vector<Loading>&);
  const std::pair<const char*, Fn> engines[] = {{"aba", ourForward<aba::forwardDynamics>},
                                                 {"crba", ourForward<aba::crbaForwardDynamics>},
                                                 {"simbody", simbodyForward}};
  for (const auto& [name, fn] : engines) {
    const std::string engine = name;
    registerCase(engine + "/foot", [fn = fn](benchmark::State& st) { fn(st, defaultFoot(), defaultFoot().loads); });
    registerCase(engine + "/foot_tissue",
                 [fn = fn](benchmark::State& st) { fn(st, defaultFoot(), defaultFoot().tissue_loads); });
    for (int n : kTreeSizes)
      registerCase(engine + "/tree" + std::to_string(n),
                   [fn = fn, n](benchmark::State& st) { fn(st, randomTree(n), randomTree(n).loads); });
  }
}

}  // namespace footmbs::bench
