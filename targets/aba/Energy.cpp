#include "targets/aba/Aba.h"
#include "targets/aba/Passes.h"

namespace footmbs::aba {

double baseKinetic(const AbaModel& model, const AbaData& data) {
  Vec3 n, f;
  model.baseInertia().apply(data.base_w, data.base_v, n, f);
  return 0.5 * (data.base_w.dot(n) + data.base_v.dot(f));
}

double kineticFromKinematics(const AbaModel& model, const AbaData& data) {
  double T = 0;
  Vec3 n, f;
  for (int i = 0; i < model.size(); ++i) {
    const BodyScratch& d = data.body[i];
    model.bodies()[i].I.apply(d.w, d.v, n, f);
    T += d.w.dot(n) + d.v.dot(f);
  }
  return 0.5 * T + baseKinetic(model, data);
}

double potentialFromKinematics(const AbaModel& model, const AbaData& data, const State& state, const Loading& loading) {
  const Vec3& g = loading.gravity_G;
  // m p_GoBcm_G = m p_GoEo_G + R_GE h, with h = m c the first moment in E.
  const RigidInertia& base = model.baseInertia();
  double V = -g.dot(base.m * model.baseOrigin() + base.h);
  for (int i = 0; i < model.size(); ++i) {
    const BodyScratch& d = data.body[i];
    const RigidInertia& I = model.bodies()[i].I;
    V -= g.dot(I.m * d.p_GoEo_G + d.R_GE * I.h);
  }
  if (loading.joint_springs)
    for (const EngineBody& eb : model.bodies())
      if (eb.type == Mobility::Revolute) {
        const double dq = state.q[eb.qi] - eb.q_rest;
        V += 0.5 * eb.stiffness * dq * dq;
      }
  return V;
}

double kineticEnergy(const AbaModel& model, AbaData& data, const State& state) {
  checkInputs(model, state, nullptr);
  kinematics(model, data, state, nullptr);
  return kineticFromKinematics(model, data);
}

double potentialEnergy(const AbaModel& model, AbaData& data, const State& state, const Loading& loading) {
  checkInputs(model, state, nullptr);
  kinematics(model, data, state, nullptr);
  return potentialFromKinematics(model, data, state, loading);
}

double mechanicalPower(const AbaModel& model, AbaData& data, const State& state, const Loading& loading) {
  checkInputs(model, state, &loading);
  kinematics(model, data, state, &loading.base_motion);
  // Springs are in V, so only tau and the dampers count among the joint loads; every
  // applied force (station, base wrench, tissue, a free root's tau) is in xn/xf.
  Loading noSprings = loading;
  noSprings.joint_springs = false;
  gatherLoads(model, data, state, noSprings, true);
  double P = 0;
  for (int i = 0; i < model.size(); ++i) {
    const EngineBody& eb = model.bodies()[i];
    const BodyScratch& d = data.body[i];
    P += d.w.dot(d.xn) + d.v.dot(d.xf);
    if (eb.type != Mobility::Revolute) continue;
    const double qd = state.v[eb.vi];
    P += d.tau * qd;
    if (loading.joint_springs) P -= eb.damping * qd * qd;
  }
  return P;
}

}  // namespace footmbs::aba
