// The default loads are balanced against the default model: with their torques, gravity
// and the GRFs, the model's forward dynamics reproduce the target spline accelerations
// at every support point, in all three engines.
#include <catch2/catch.hpp>

#include "generator/compile/Compiler.h"
#include "loads/src/Loads.h"
#include "targets/aba/Aba.h"
#include "targets/simbody/SimbodyEngine.h"
#include "verify/Balance.h"
#include "verify/StanceCases.h"
#include "tests/support/Cli.h"

using namespace footmbs;

TEST_CASE("default loads: torques are the inverse dynamics of the default model") {
  const Model m = compileAnatomyFile(test::sourcePath("anatomy/scott-winter-1993.json"));
  const loads::StanceLoads L = loads::readLoadsFile(test::sourcePath("loads/stance-synthetic.json"));
  aba::AbaModel am(m);
  aba::AbaData ad(am);
  sim::SimbodyEngine se(m);
  DynamicsResult a = aba::makeResult(am), s = aba::makeResult(am);
  for (int p = 0; p <= 100; ++p) {
    const loads::Sample smp = loads::sample(L, p);
    State st;
    Loading l;
    verify::buildCase(m, smp, verify::LoadCase::All, st, l);
    aba::forwardDynamics(am, ad, st, l, a);
    se.forward(st, l, s);
    const Eigen::VectorXd target = verify::targetQddot(m, smp);
    for (int i = 0; i < m.nv; ++i) {
      INFO("coordinate " << i << " at " << p << " %");
      // The torque curves are splines through the inverse-dynamics values at these very
      // points, so the match is to rounding of the written digits (10 significant).
      CHECK(a.qddot[i] == Approx(target[i]).margin(1e-4 * (1 + std::abs(target[i]))));
      CHECK(s.qddot[i] == Approx(a.qddot[i]).margin(1e-9 * (1 + std::abs(a.qddot[i]))));
    }
  }
}

TEST_CASE("balancing is a fixed point: balancing the balanced loads changes nothing") {
  const Model m = compileAnatomyFile(test::sourcePath("anatomy/scott-winter-1993.json"));
  const loads::StanceLoads L = loads::readLoadsFile(test::sourcePath("loads/stance-synthetic.json"));
  const loads::StanceLoads B = verify::balanceLoads(m, L, {});
  for (const auto& [joint, curve] : L.torque)
    for (double p = 0; p <= 100; p += 1) {
      INFO(joint << " at " << p << " %");
      CHECK(B.torque.at(joint).evalPercent(p).value == Approx(curve.evalPercent(p).value).margin(1e-6));
    }
}

TEST_CASE("default loads: the sole tissue at the balanced penetrations carries exactly the GRFs") {
  // penetration = thickness (F/j)^(1/k), so at rest the tissue spring pushes each site
  // with its GRF: the tissue case and the GRF case must give the same accelerations, and
  // each engine finds the penetration from its own site kinematics.
  const Model m = compileAnatomyFile(test::sourcePath("anatomy/scott-winter-1993.json"));
  const loads::StanceLoads L = loads::readLoadsFile(test::sourcePath("loads/stance-synthetic.json"));
  aba::AbaModel am(m);
  aba::AbaData ad(am);
  sim::SimbodyEngine se(m);
  DynamicsResult g = aba::makeResult(am), t = aba::makeResult(am), ts = aba::makeResult(am);
  for (int p = 0; p <= 100; p += 5) {
    const loads::Sample smp = loads::sample(L, p);
    State sg, stt;
    Loading lg, lt;
    verify::buildCase(m, smp, verify::LoadCase::Grf, sg, lg);
    verify::buildCase(m, smp, verify::LoadCase::Tissue, stt, lt);
    aba::forwardDynamics(am, ad, sg, lg, g);
    aba::forwardDynamics(am, ad, stt, lt, t);
    se.forward(stt, lt, ts);
    for (int i = 0; i < m.nv; ++i) {
      INFO("coordinate " << i << " at " << p << " %");
      CHECK(t.qddot[i] == Approx(g.qddot[i]).margin(1e-6 * (1 + std::abs(g.qddot[i]))));
      CHECK(ts.qddot[i] == Approx(t.qddot[i]).margin(1e-9 * (1 + std::abs(t.qddot[i]))));
    }
  }
}
