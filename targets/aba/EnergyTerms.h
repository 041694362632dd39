#pragma once
// Kinetic and potential energy from the kinematics pass, inline for the same reason as
// targets/aba/Kinematics.h.
#include "targets/aba/AbaModel.h"
#include "targets/common/Loading.h"

namespace footmbs::aba {

// The moving base's own T.
inline double baseKinetic(const AbaModel& model, const AbaData& data) {
  Vec3 n, f;
  model.baseInertia().apply(data.base_w, data.base_v, n, f);
  return 0.5 * (dot(data.base_w, n) + dot(data.base_v, f));
}

// After kinematics(): T (the base's own T counts when the base moves).
inline double kineticFromKinematics(const AbaModel& model, const AbaData& data) {
  double T = 0;
  Vec3 n, f;
  for (int i = 0; i < model.size(); ++i) {
    const BodyScratch& d = data.body[i];
    model.bodies()[i].I.apply(d.w, d.v, n, f);
    T += dot(d.w, n) + dot(d.v, f);
  }
  return 0.5 * T + baseKinetic(model, data);
}

// After kinematics(): V = -sum m g . p_GoBcm_G + the joint springs' energy.
inline double potentialFromKinematics(const AbaModel& model, const AbaData& data, const State& state, const Loading& loading) {
  const Vec3& g = loading.gravity_G;
  // m p_GoBcm_G = m p_GoEo_G + R_GE h, with h = m c the first moment in E.
  const RigidInertia& base = model.baseInertia();
  double V = -g.dot(base.m * model.baseOrigin() + base.h);
  for (int i = 0; i < model.size(); ++i) {
    const BodyScratch& d = data.body[i];
    const RigidInertia& I = model.bodies()[i].I;
    V -= I.m * dot(g, d.p_GoEo_G) + dot(g, times(d.R_GE, I.h));
  }
  if (loading.joint_springs)
    for (const EngineBody& eb : model.bodies())
      if (eb.type == Mobility::Revolute) {
        const double dq = state.q[eb.qi] - eb.q_rest;
        V += 0.5 * eb.stiffness * dq * dq;
      }
  return V;
}

}  // namespace footmbs::aba
