// The AbaModel's view of the Model (targets/aba/AbaModel.h): each engine body's inertia
// about its centre of mass, which the bias force uses (Kinematics.h), is the same
// inertia as the one about its origin; and the engine frames put every Model body's
// stations where the Model's own chain of joints does.
#include <catch2/catch.hpp>
#include <random>
#include <string>

#include "generator/compile/Compiler.h"
#include "targets/aba/Aba.h"
#include "targets/aba/AbaModel.h"
#include "tests/support/RandomTree.h"

using namespace footmbs;

namespace {

// Every engine body's CentralInertia is its RigidInertia about the centre of mass.
void checkCentres(const aba::AbaModel& am, const std::string& name) {
  INFO(name);
  for (int i = 0; i < am.size(); ++i) {
    INFO("engine body " << i);
    const aba::EngineBody& eb = am.bodies()[i];
    const aba::CentralInertia& C = am.centralInertias()[i];
    CHECK(C.m == eb.I.m);
    const double scale = std::max(1.0, eb.I.Io.norm());
    CHECK((eb.I.h - C.m * C.p_EoBcm_E).norm() <= 1e-15 * std::max(1.0, eb.I.h.norm()));
    const aba::RigidInertia back = aba::RigidInertia::fromCentre(C.m, C.p_EoBcm_E, C.I_Bcm_E);
    CHECK((back.Io - eb.I.Io).norm() <= 1e-14 * scale);
  }
}

// Each Model body's centre of mass and a station of it, in G at a random state, by the
// engine's kinematics against the Model's own chain of joints (test::naivePoses).
double worstPlacement(const Model& model, std::mt19937_64& rng) {
  const aba::AbaModel am(model);
  aba::AbaData data(am);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  double worst = 0;
  for (int k = 0; k < 10; ++k) {
    const State s = test::randomState(model, rng);
    const std::vector<test::Pose> poses = test::naivePoses(model, s);
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      const Body& body = model.bodies[b];
      for (const Vec3& p_BoS_B : {body.p_BoBcm_B, Vec3(u(rng), u(rng), u(rng))}) {
        const test::Pose& P = poses[b];
        const Vec3 want = P.p_GoBo_G + P.R_GB * p_BoS_B;
        Vec3 p_GoS_G, v_GS_G;
        aba::stationKinematics(am, data, s, static_cast<int>(b), p_BoS_B, p_GoS_G, v_GS_G);
        worst = std::max(worst, (p_GoS_G - want).norm() / std::max(1.0, want.norm()));
      }
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("AbaModel: inertias about the centre of mass, stations where the Model puts them") {
  std::mt19937_64 rng(7);
  const Model foot = compileAnatomyFile("anatomy/scott-winter-1993.json");
  checkCentres(aba::AbaModel(foot), "Scott & Winter foot");
  CHECK(worstPlacement(foot, rng) <= 1e-14);
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    test::RandomTreeOptions o;
    o.bodies = 1 + static_cast<int>(seed % 25);
    o.free_base = seed % 3 == 0;
    o.welds = seed % 2 == 0;
    const Model m = test::randomTree(7000 + seed, o);
    checkCentres(aba::AbaModel(m), "random tree " + std::to_string(seed));
    INFO("random tree " << seed);
    CHECK(worstPlacement(m, rng) <= 1e-13);
  }
}
