#include "verify/Energy.h"

#include <algorithm>
#include <cmath>

#include "generator/model/TissueLaw.h"
#include "targets/simbody/SimbodyEngine.h"
#include "verify/Comparison.h"

namespace footmbs::verify {

namespace {

void derivative(EngineSet& es, int engine, const Loading& l, const State& s, Eigen::VectorXd& qdot,
                Eigen::VectorXd& vdot, DynamicsResult& out) {
  aba::qdotFromV(es.abaModel(), s, qdot);
  es.runOne(engine, s, l, out);
  vdot = out.qddot;
}

void normalizeQuaternions(const Model& m, State& s) {
  for (const Joint& j : m.joints)
    if (j.type == JointType::Free) s.q.segment<4>(j.q_index).normalize();
}

}  // namespace

void rk4Step(EngineSet& es, int engine, const Loading& l, double h, State& s) {
  const Model& m = es.model();
  DynamicsResult out = aba::makeResult(es.abaModel());
  Eigen::VectorXd k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v;
  State t = s;
  derivative(es, engine, l, s, k1q, k1v, out);
  t.q = s.q + 0.5 * h * k1q;
  t.v = s.v + 0.5 * h * k1v;
  derivative(es, engine, l, t, k2q, k2v, out);
  t.q = s.q + 0.5 * h * k2q;
  t.v = s.v + 0.5 * h * k2v;
  derivative(es, engine, l, t, k3q, k3v, out);
  t.q = s.q + h * k3q;
  t.v = s.v + h * k3v;
  derivative(es, engine, l, t, k4q, k4v, out);
  s.q += h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
  s.v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  normalizeQuaternions(m, s);
}

double totalEnergy(EngineSet& es, int engine, const State& s, const Loading& l) {
  DynamicsResult out = aba::makeResult(es.abaModel());
  es.runOne(engine, s, l, out);
  return out.kinetic_energy + out.potential_energy;
}

double appliedPower(EngineSet& es, const State& s, const Loading& l) {
  const Model& m = es.model();
  double P = 0;
  for (const Joint& j : m.joints) {
    if (j.type != JointType::Revolute) continue;
    const double w = s.v[j.v_index];
    if (l.tau.size()) P += l.tau[j.v_index] * w;
    if (l.joint_springs) P -= j.damping * w * w;   // the spring part is in V
  }
  for (const StationForce& f : l.station_forces) {
    Vec3 p, v;
    aba::stationKinematics(es.abaModel(), es.abaData(), s, f.body, f.p_BoS_B, p, v);
    P += f.f_G.dot(v);
  }
  if (l.tissue.enabled) {
    for (std::size_t i = 0; i < m.sites.size(); ++i) {
      const ContactSite& site = m.sites[i];
      Vec3 p, v;
      aba::stationKinematics(es.abaModel(), es.abaData(), s, site.body, site.p_BoS_B, p, v);
      const double off = l.tissue.offset.empty() ? 0 : l.tissue.offset[i];
      const double offRate = l.tissue.offset_rate.empty() ? 0 : l.tissue.offset_rate[i];
      const double F = tissueForce(site, p.z() - l.tissue.ground_z + off, v.z() + offRate);
      P += -F * v.z();
    }
  }
  if (!m.bodies.empty()) {
    // The base wrench acts on the root body at its origin.
    Vec3 p, v;
    aba::stationKinematics(es.abaModel(), es.abaData(), s, 0, Vec3::Zero(), p, v);
    P += l.base_force_G.dot(v);
    // A welded root does not turn; a free root's angular velocity is its first speeds.
    const Joint& root = m.joints[m.bodies[0].parent_joint];
    if (root.type == JointType::Free) P += l.base_moment_G.dot(s.v.segment<3>(root.v_index));
  }
  return P;
}

double powerResidual(EngineSet& es, int engine, const State& s, const Loading& l, double h, double floor) {
  State fwd = s, back = s;
  rk4Step(es, engine, l, h, fwd);
  rk4Step(es, engine, l, -h, back);
  const double dEdt = (totalEnergy(es, engine, fwd, l) - totalEnergy(es, engine, back, l)) / (2 * h);
  const double P = appliedPower(es, s, l);
  return std::abs(dEdt - P) / std::max({std::abs(P), std::abs(dEdt), floor});
}

Json passiveSimulation(EngineSet& es, const State& s0, const Settings& st, bool* ok, std::string* why) {
  const Model& m = es.model();
  Loading l;
  l.gravity_G = m.gravity_G;
  l.joint_springs = false;
  l.tau = Eigen::VectorXd::Zero(m.nv);
  const int steps = static_cast<int>(std::lround(st.sim_duration / st.sim_step));
  const int every = std::max(1, steps / 200);   // samples kept for the plot

  Json out = Json::object();
  out["duration"] = st.sim_duration;
  out["step"] = st.sim_step;
  out["integrator"] = "fixed-step RK4, the same for every engine";
  Json times = Json::array();
  for (int k = 0; k <= steps; k += every) times.push_back(k * st.sim_step);
  out["t"] = times;

  std::vector<std::vector<Eigen::VectorXd>> traj(kEngines);
  *ok = true;
  for (int e = 0; e < kEngines; ++e) {
    if (e == kSimbody && !es.hasSimbody()) continue;
    State s = s0;
    const double E0 = totalEnergy(es, e, s, l);
    double maxDrift = 0, maxT = 0;
    Json energy = Json::array({num(E0)});
    bool finite = std::isfinite(E0);
    traj[e].push_back(s.q);
    for (int k = 1; k <= steps && finite; ++k) {
      rk4Step(es, e, l, st.sim_step, s);
      DynamicsResult r = aba::makeResult(es.abaModel());
      es.runOne(e, s, l, r);
      const double E = r.kinetic_energy + r.potential_energy;
      finite = std::isfinite(E) && s.q.allFinite();
      maxDrift = std::max(maxDrift, std::abs(E - E0));
      maxT = std::max(maxT, r.kinetic_energy);
      if (k % every == 0) energy.push_back(num(E));
      traj[e].push_back(s.q);
    }
    // A run that left the finite numbers stops there; the rest of its curve is NaN.
    while (energy.size() < times.size()) energy.push_back(num(NAN));
    const double rel = maxDrift / std::max(maxT, 1e-12);
    out["engines"][engineName(e)] = {{"energy", energy},
                                     {"E0", num(E0)},
                                     {"max_abs_drift", num(finite ? maxDrift : NAN)},
                                     {"rel_drift", num(finite ? rel : NAN)},
                                     {"max_kinetic", num(maxT)},
                                     {"finite", finite},
                                     {"pass", finite && rel <= st.energy_drift_rel}};
    if (!finite || rel > st.energy_drift_rel) {
      *ok = false;
      *why = std::string(engineName(e)) + (finite ? " drifts in energy" : " left the finite numbers");
    }
  }
  // Trajectories through the same integrator must coincide to rounding.
  auto maxDiff = [&](int a, int b) {
    double d = 0;
    const std::size_t n = std::min(traj[a].size(), traj[b].size());
    if (n == 0) return static_cast<double>(NAN);
    for (std::size_t k = 0; k < n; ++k) d = std::max(d, (traj[a][k] - traj[b][k]).cwiseAbs().maxCoeff());
    return n == traj[a].size() && n == traj[b].size() ? d : static_cast<double>(INFINITY);
  };
  out["max_abs_dq_aba_crba"] = num(maxDiff(kAba, kCrba));
  if (es.hasSimbody()) {
    out["max_abs_dq_aba_simbody"] = num(maxDiff(kAba, kSimbody));
    // Simbody's own variable-step integrator: an independent reference for the RK4.
    // Only for a sane model: on a singular one its error control shrinks the step
    // without end, and the fixed-step runs have already shown the fault.
    if (!*ok) {
      out["simbody_integrator"] = {{"skipped", "the fixed-step simulations already failed"}};
    } else try {
      const auto ref = es.simbody()->simulate(s0, l, st.sim_duration, st.sim_step, 1e-10);
      double d = 0;
      const std::size_t n = std::min(ref.q.size(), traj[kAba].size());
      for (std::size_t k = 0; k < n; ++k) d = std::max(d, (ref.q[k] - traj[kAba][k]).cwiseAbs().maxCoeff());
      out["simbody_integrator"] = {{"integrator", "Simbody RungeKuttaMersonIntegrator, accuracy 1e-10"},
                                   {"max_abs_dq_vs_aba_rk4", num(n == traj[kAba].size() ? d : NAN)}};
    } catch (const std::exception& e) {
      out["simbody_integrator"] = {{"error", e.what()}};
    }
  }
  return out;
}

}  // namespace footmbs::verify
