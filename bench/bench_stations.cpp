// The sole's contact loads per call on the default foot: position and velocity of all 7
// contact sites from the ABA target's station kinematics, then the tissue law at each.
#include <benchmark/benchmark.h>

#include "bench/Registry.h"
#include "bench/Workload.h"
#include "generator/model/TissueLaw.h"
#include "targets/aba/Aba.h"

namespace footmbs::bench {
namespace {

void stationsAndTissue(benchmark::State& st, const Workload& w) {
  const aba::AbaModel model(w.model);
  aba::AbaData data(model);
  const std::vector<ContactSite>& sites = w.model.sites;
  std::size_t k = 0;
  for (auto _ : st) {
    const std::size_t i = w.index(k++);
    const State& s = w.states[i];
    const TissueContact& tissue = w.tissue_loads[i].tissue;
    double total = 0;
    for (std::size_t c = 0; c < sites.size(); ++c) {
      Vec3 p_GoS_G, v_GS_G;
      aba::stationKinematics(model, data, s, sites[c].body, sites[c].p_BoS_B, p_GoS_G, v_GS_G);
      const double delta = p_GoS_G.z() - tissue.ground_z + tissue.offset[c];
      total += tissueForce(sites[c], delta, v_GS_G.z() + tissue.offset_rate[c]);
    }
    benchmark::DoNotOptimize(total);
  }
  st.counters["sites"] = static_cast<double>(sites.size());
}

}  // namespace

void registerStations() {
  registerCase("stations_tissue/foot", [](benchmark::State& st) { stationsAndTissue(st, defaultFoot()); });
}

}  // namespace footmbs::bench
