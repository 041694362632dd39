#pragma once
// Featherstone's first outward pass (positions, velocities, velocity-product
// accelerations) and the gathering of the loads, shared by the ABA, CRBA and RNEA.
// Defined inline so that aba::forwardDynamics can compile them into its own
// instruction-set variants (targets/aba/Aba.cpp); every other caller gets the plain copy.
#include <Eigen/Geometry>
#include <cmath>

#include "generator/model/TissueLaw.h"
#include "targets/aba/AbaModel.h"
#include "targets/aba/SinCos.h"
#include "targets/common/Loading.h"

namespace footmbs::aba {

// The free root's rotation R_GB from its (normalized) quaternion.
inline Mat3 freeRotation(const State& state, int qi) {
  const Eigen::Quaterniond quat(state.q[qi], state.q[qi + 1], state.q[qi + 2], state.q[qi + 3]);
  return quat.normalized().toRotationMatrix();
}

// X_i(q), R_GE, p_GoEo_G, v_i and c_i = v_i x S q'. The base F0 moves with
// base->prescribed velocity, if any.
inline void kinematics(const AbaModel& model, AbaData& data, const State& state, const BaseMotion* base) {
  const bool moving = base && base->prescribed;
  data.base_w = moving ? base->w_GB_G : Vec3::Zero();
  data.base_v = moving ? base->v_GBo_G : Vec3::Zero();
  const auto& bodies = model.bodies();
  const int n = model.size();
  // All angles first, in one branch-free batch the compiler vectorizes.
  for (int i = 0; i < n; ++i) data.angle[i] = bodies[i].type == Mobility::Revolute ? state.q[bodies[i].qi] : 0.0;
  sinCosBatch(data.angle.data(), n, data.sin_angle.data(), data.cos_angle.data());
  for (int i = 0; i < n; ++i) {
    const EngineBody& eb = bodies[i];
    BodyScratch& d = data.body[i];
    const int p = eb.parent;
    const Mat3& R_Gp = p < 0 ? data.base_R : data.body[p].R_GE;
    const Vec3& p_Gp = p < 0 ? model.baseOrigin() : data.body[p].p_GoEo_G;
    if (eb.type == Mobility::Free) {
      const Mat3 R_GB = freeRotation(state, eb.qi);
      const Vec3 p_GoBo_G = state.q.segment<3>(eb.qi + 4);
      d.X.E = R_GB.transpose();
      d.X.r = p_GoBo_G - model.baseOrigin();
      d.R_GE = R_GB;
      d.p_GoEo_G = p_GoBo_G;
      // The free root's speeds are absolute (in G), whatever the base does.
      d.w.noalias() = d.X.E * state.v.segment<3>(eb.vi);
      d.v.noalias() = d.X.E * state.v.segment<3>(eb.vi + 3);
      d.cw.setZero();
      d.cv.setZero();
      continue;
    }
    const double qd = state.v[eb.vi];
    const Mat3& EJ = eb.E_J;
    Mat3& E = d.X.E;
    if (eb.degenerate) {
      E = EJ;
    } else {
      const double c = data.cos_angle[i], s = data.sin_angle[i];
      // E = Rz(q)^T E_J: the child turns about the joint frame's z.
#pragma GCC unroll 3
      for (int k = 0; k < 3; ++k) {
        E(0, k) = c * EJ(0, k) + s * EJ(1, k);
        E(1, k) = c * EJ(1, k) - s * EJ(0, k);
        E(2, k) = EJ(2, k);
      }
    }
    d.X.r = eb.r;
    // R_GE = R_Gp E^T: column j is R_Gp times row j of E.
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j)
#pragma GCC unroll 3
      for (int k = 0; k < 3; ++k) d.R_GE(k, j) = R_Gp(k, 0) * E(j, 0) + R_Gp(k, 1) * E(j, 1) + R_Gp(k, 2) * E(j, 2);
    d.p_GoEo_G = plus(p_Gp, times(R_Gp, eb.r));
    const Vec3& pw = p < 0 ? data.base_w : data.body[p].w;
    const Vec3& pv = p < 0 ? data.base_v : data.body[p].v;
    d.X.applyMotion(pw, pv, d.w, d.v);
    if (eb.degenerate) {
      d.cw.setZero();
      d.cv.setZero();
      continue;
    }
    d.w[2] += qd;
    // c = v x (e_z q'), since e_z x e_z = 0 the joint's own rate drops out.
    d.cw = Vec3(d.w[1] * qd, -d.w[0] * qd, 0);
    d.cv = Vec3(d.v[1] * qd, -d.v[0] * qd, 0);
  }
}

// Apparent acceleration of F0 (the -g of Featherstone's gravity trick, plus a prescribed
// base acceleration): every body's a_i is then its true acceleration minus gravity.
inline void baseAcceleration(AbaData& data, const Loading& loading) {
  const BaseMotion& b = loading.base_motion;
  if (b.prescribed) {
    // Spatial acceleration: the linear part is the classical one less w x v.
    data.base_aw = b.b_GB_G;
    data.base_av = b.a_GBo_G - b.w_GB_G.cross(b.v_GBo_G) - loading.gravity_G;
  } else {
    data.base_aw.setZero();
    data.base_av = -loading.gravity_G;
  }
}

// After kinematics(): a station's position and velocity in G.
inline void stationPoint(const AbaModel& model, const AbaData& data, int engine, const Vec3& p_EoS_E, Vec3& p_GoS_G,
                  Vec3& v_GS_G) {
  if (engine < 0) {
    p_GoS_G = model.baseOrigin() + p_EoS_E;
    v_GS_G = data.base_v + data.base_w.cross(p_EoS_E);
    return;
  }
  const BodyScratch& d = data.body[engine];
  p_GoS_G = plus(d.p_GoEo_G, times(d.R_GE, p_EoS_E));
  v_GS_G = times(d.R_GE, plus(d.v, cross(d.w, p_EoS_E)));
}

namespace detail {
inline void addStationForce(AbaData& data, int engine, const Vec3& p_EoS_E, const Vec3& f_G) {
  if (engine < 0) return;  // carried by the base
  BodyScratch& d = data.body[engine];
  const Vec3 f_E = transposeTimes(d.R_GE, f_G);
  d.xf = plus(d.xf, f_E);
  d.xn = plus(d.xn, cross(p_EoS_E, f_E));
}
}  // namespace detail

// After kinematics(): the external forces on each engine body in its frame (xn, xf) and
// each revolute joint's torque (tau), springs and dampers included. withTau = false
// leaves loading.tau out (RNEA).
inline void gatherLoads(const AbaModel& model, AbaData& data, const State& state, const Loading& loading, bool withTau) {
  const auto& bodies = model.bodies();
  const bool tau = withTau && loading.tau.size() != 0;
  for (int i = 0; i < model.size(); ++i) {
    const EngineBody& eb = bodies[i];
    BodyScratch& d = data.body[i];
    d.xn = Vec3(0, 0, 0);
    d.xf = Vec3(0, 0, 0);
    if (eb.type == Mobility::Free) {
      d.tau = 0;
      if (tau) {  // generalized force of a free joint = wrench at Bo in G
        d.xn.noalias() = d.R_GE.transpose() * loading.tau.segment<3>(eb.vi);
        d.xf.noalias() = d.R_GE.transpose() * loading.tau.segment<3>(eb.vi + 3);
      }
      continue;
    }
    double t = tau ? loading.tau[eb.vi] : 0.0;
    if (loading.joint_springs) t -= eb.stiffness * (state.q[eb.qi] - eb.q_rest) + eb.damping * state.v[eb.vi];
    d.tau = t;
  }
  const int root = model.rootEngineBody();
  if (root >= 0) {
    const Vec3 p_EoBo_E = model.placement(0).p_EoBo_E;
    BodyScratch& d = data.body[root];
    const Vec3 f_E = transposeTimes(d.R_GE, loading.base_force_G);
    d.xf = plus(d.xf, f_E);
    d.xn = plus(d.xn, plus(transposeTimes(d.R_GE, loading.base_moment_G), cross(p_EoBo_E, f_E)));
  }
  for (const StationForce& f : loading.station_forces)
    detail::addStationForce(data, model.placement(f.body).engine, model.stationInEngine(f.body, f.p_BoS_B), f.f_G);
  if (!loading.tissue.enabled) return;
  const Model& m = model.model();
  for (std::size_t s = 0; s < m.sites.size(); ++s) {
    const int engine = model.placement(m.sites[s].body).engine;
    const Vec3& p_EoS_E = model.siteStations()[s];
    Vec3 p_GoS_G, v_GS_G;
    stationPoint(model, data, engine, p_EoS_E, p_GoS_G, v_GS_G);
    const double delta = p_GoS_G.z() - loading.tissue.ground_z +
                         (loading.tissue.offset.empty() ? 0.0 : loading.tissue.offset[s]);
    const double rate = v_GS_G.z() + (loading.tissue.offset_rate.empty() ? 0.0 : loading.tissue.offset_rate[s]);
    // z of G points down, so the tissue pushes the site along -z.
    detail::addStationForce(data, engine, p_EoS_E, Vec3(0, 0, -tissueForce(m.sites[s], delta, rate)));
  }
}


}  // namespace footmbs::aba
