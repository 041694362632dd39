#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "targets/aba/Aba.h"
#include "generator/model/TissueLaw.h"
#include "targets/aba/Passes.h"
#include "targets/aba/SinCos.h"

namespace footmbs::aba {

void checkInputs(const AbaModel& model, const State& state, const Loading* loading) {
  const Model& m = model.model();
  if (state.q.size() != m.nq || state.v.size() != m.nv)
    throw std::invalid_argument("state has " + std::to_string(state.q.size()) + " q and " +
                                std::to_string(state.v.size()) + " v; the model needs " + std::to_string(m.nq) +
                                " and " + std::to_string(m.nv));
  if (!loading) return;
  if (loading->tau.size() != 0 && loading->tau.size() != m.nv)
    throw std::invalid_argument("loading has " + std::to_string(loading->tau.size()) + " tau; the model needs 0 or " +
                                std::to_string(m.nv));
  for (const StationForce& f : loading->station_forces)
    if (f.body < 0 || f.body >= static_cast<int>(m.bodies.size()))
      throw std::invalid_argument("station force on body " + std::to_string(f.body) + ": no such body");
  const auto nsites = static_cast<std::size_t>(m.sites.size());
  if (loading->tissue.enabled && ((!loading->tissue.offset.empty() && loading->tissue.offset.size() != nsites) ||
                                  (!loading->tissue.offset_rate.empty() && loading->tissue.offset_rate.size() != nsites)))
    throw std::invalid_argument("tissue offsets must be empty or one per site");
  if (loading->base_motion.prescribed && !model.weldedBase())
    throw std::invalid_argument("a prescribed base motion needs body 0 welded to ground");
}

Mat3 freeRotation(const State& state, int qi) {
  const Eigen::Quaterniond quat(state.q[qi], state.q[qi + 1], state.q[qi + 2], state.q[qi + 3]);
  return quat.normalized().toRotationMatrix();
}

void kinematics(const AbaModel& model, AbaData& data, const State& state, const BaseMotion* base) {
  const bool moving = base && base->prescribed;
  data.base_w = moving ? base->w_GB_G : Vec3::Zero();
  data.base_v = moving ? base->v_GBo_G : Vec3::Zero();
  const auto& bodies = model.bodies();
  const int n = model.size();
  // All angles first: independent iterations the CPU overlaps.
  for (int i = 0; i < n; ++i)
    if (bodies[i].type == Mobility::Revolute) sinCos(state.q[bodies[i].qi], data.body[i].sin_q, data.body[i].cos_q);
  for (int i = 0; i < n; ++i) {
    const EngineBody& eb = bodies[i];
    BodyScratch& d = data.body[i];
    const int p = eb.parent;
    const Mat3& R_Gp = p < 0 ? Mat3::Identity() : data.body[p].R_GE;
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
    if (eb.degenerate) {
      d.X.E = eb.E_J;
    } else {
      const double c = d.cos_q, s = d.sin_q;
      // E = Rz(q)^T E_J: the child turns about the joint frame's z.
      d.X.E.row(0) = c * eb.E_J.row(0) + s * eb.E_J.row(1);
      d.X.E.row(1) = c * eb.E_J.row(1) - s * eb.E_J.row(0);
      d.X.E.row(2) = eb.E_J.row(2);
    }
    d.X.r = eb.r;
    d.R_GE.noalias() = R_Gp * d.X.E.transpose();
    d.p_GoEo_G.noalias() = p_Gp + R_Gp * eb.r;
    const Vec3& pw = p < 0 ? data.base_w : data.body[p].w;
    const Vec3& pv = p < 0 ? data.base_v : data.body[p].v;
    d.X.applyMotion(pw, pv, d.w, d.v);
    if (eb.degenerate) {
      d.cw.setZero();
      d.cv.setZero();
      continue;
    }
    d.w.z() += qd;
    // c = v x (e_z q'), since e_z x e_z = 0 the joint's own rate drops out.
    d.cw = Vec3(d.w.y() * qd, -d.w.x() * qd, 0);
    d.cv = Vec3(d.v.y() * qd, -d.v.x() * qd, 0);
  }
}

void baseAcceleration(AbaData& data, const Loading& loading) {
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

void stationPoint(const AbaModel& model, const AbaData& data, int engine, const Vec3& p_EoS_E, Vec3& p_GoS_G,
                  Vec3& v_GS_G) {
  if (engine < 0) {
    p_GoS_G = model.baseOrigin() + p_EoS_E;
    v_GS_G = data.base_v + data.base_w.cross(p_EoS_E);
    return;
  }
  const BodyScratch& d = data.body[engine];
  p_GoS_G.noalias() = d.p_GoEo_G + d.R_GE * p_EoS_E;
  v_GS_G.noalias() = d.R_GE * (d.v + d.w.cross(p_EoS_E));
}

namespace {
void addStationForce(AbaData& data, int engine, const Vec3& p_EoS_E, const Vec3& f_G) {
  if (engine < 0) return;  // carried by the base
  BodyScratch& d = data.body[engine];
  const Vec3 f_E = d.R_GE.transpose() * f_G;
  d.xf += f_E;
  d.xn += p_EoS_E.cross(f_E);
}
}  // namespace

void gatherLoads(const AbaModel& model, AbaData& data, const State& state, const Loading& loading, bool withTau) {
  const auto& bodies = model.bodies();
  const bool tau = withTau && loading.tau.size() != 0;
  for (int i = 0; i < model.size(); ++i) {
    const EngineBody& eb = bodies[i];
    BodyScratch& d = data.body[i];
    d.xn.setZero();
    d.xf.setZero();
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
    const Vec3 f_E = d.R_GE.transpose() * loading.base_force_G;
    d.xf += f_E;
    d.xn += d.R_GE.transpose() * loading.base_moment_G + p_EoBo_E.cross(f_E);
  }
  for (const StationForce& f : loading.station_forces)
    addStationForce(data, model.placement(f.body).engine, model.stationInEngine(f.body, f.p_BoS_B), f.f_G);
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
    addStationForce(data, engine, p_EoS_E, Vec3(0, 0, -tissueForce(m.sites[s], delta, rate)));
  }
}

void qdotFromV(const AbaModel& model, const State& state, Eigen::VectorXd& qdot) {
  qdot.resize(model.model().nq);
  for (const EngineBody& eb : model.bodies()) {
    if (eb.type == Mobility::Revolute) {
      qdot[eb.qi] = state.v[eb.vi];
      continue;
    }
    const double qw = state.q[eb.qi];
    const Vec3 e = state.q.segment<3>(eb.qi + 1);
    const Vec3 w = state.v.segment<3>(eb.vi);
    qdot[eb.qi] = -0.5 * w.dot(e);
    qdot.segment<3>(eb.qi + 1) = 0.5 * (qw * w - e.cross(w));
    qdot.segment<3>(eb.qi + 4) = state.v.segment<3>(eb.vi + 3);
  }
}

}  // namespace footmbs::aba
