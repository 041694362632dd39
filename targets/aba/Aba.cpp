// The Articulated Body Algorithm, Featherstone RBDA (2008) Table 7.1, in the body
// coordinates of AbaModel's engine frames (S_i = e_z for every revolute joint):
//   pass 1 (outward): v_i, c_i, IA_i = I_i, pA_i = v_i x* I_i v_i - f_i^x
//   pass 2 (inward):  U_i = IA_i S_i, D_i = S_i^T U_i, u_i = tau_i - S_i^T pA_i,
//                     Ia = IA_i - U_i D_i^-1 U_i^T, pa = pA_i + Ia c_i + U_i D_i^-1 u_i,
//                     IA_parent += X^T Ia X, pA_parent += X^T pa
//   pass 3 (outward): a'_i = X a_parent + c_i, q''_i = D_i^-1 (u_i - U_i^T a'_i),
//                     a_i = a'_i + S_i q''_i
// Gravity enters as the apparent acceleration -g of the base (Featherstone 5.3), and a
// free root is solved by its own 6x6 articulated inertia (RBDA ch. 9.3).
#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "targets/aba/Aba.h"
#include "targets/aba/Passes.h"

namespace footmbs::aba {

DynamicsResult makeResult(const AbaModel& model) {
  DynamicsResult r;
  r.qddot = Eigen::VectorXd::Zero(model.model().nv);
  r.hinge_inertia = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(model.model().joints.size()),
                                              std::numeric_limits<double>::quiet_NaN());
  return r;
}

bool allFinite(const DynamicsResult& result) {
  return result.qddot.allFinite() && std::isfinite(result.kinetic_energy) && std::isfinite(result.potential_energy);
}

namespace {

void sizeResult(const AbaModel& model, DynamicsResult& out) {
  if (out.qddot.size() != model.model().nv ||
      out.hinge_inertia.size() != static_cast<Eigen::Index>(model.model().joints.size()))
    out = makeResult(model);
}

// Pass 1, after kinematics(): rigid-body inertias and bias forces. Returns the bodies'
// kinetic energy, since I v is at hand.
double articulatedInit(const AbaModel& model, AbaData& data) {
  Vec3 n, f;
  double twiceT = 0;
  for (int i = 0; i < model.size(); ++i) {
    BodyScratch& d = data.body[i];
    const RigidInertia& I = model.bodies()[i].I;
    d.IA = I.toInertia();
    I.apply(d.w, d.v, n, f);
    twiceT += d.w.dot(n) + d.v.dot(f);
    crossForce(d.w, d.v, n, f, d.pn, d.pf);
    d.pn -= d.xn;
    d.pf -= d.xf;
  }
  return 0.5 * twiceT;
}

// Pass 2.
void articulatedInward(const AbaModel& model, AbaData& data) {
  const auto& bodies = model.bodies();
  for (int i = model.size() - 1; i >= 0; --i) {
    const EngineBody& eb = bodies[i];
    BodyScratch& d = data.body[i];
    if (eb.type == Mobility::Free) continue;  // a root: solved in pass 3
    if (eb.degenerate) {
      d.Un.setZero();
      d.Uf.setZero();
      d.D = 0;
      d.u = d.tau;
    } else {
      d.Un = d.IA.A.col(2);
      d.Uf = d.IA.H.row(2).transpose();   // column 2 of H^T
      d.D = d.IA.A(2, 2);
      d.u = d.tau - d.pn.z();
    }
    d.Dinv = 1.0 / d.D;  // D = 0 (massless tip, zero axis) gives Inf/NaN on purpose
    if (eb.parent < 0) continue;  // the base absorbs whatever reaches it
    // pa = pA + Ia c + U D^-1 u, with Ia c = IA c - U D^-1 (U^T c).
    Vec3 an, af;
    d.IA.apply(d.cw, d.cv, an, af);
    const double Uc = (d.Un.dot(d.cw) + d.Uf.dot(d.cv) - d.u) * d.Dinv;
    const Vec3 pan = d.pn + an - Uc * d.Un;
    const Vec3 paf = d.pf + af - Uc * d.Uf;
    BodyScratch& p = data.body[eb.parent];
    addProjectedInertia(d.X, d.IA, d.Un, d.Uf, d.Dinv, p.IA);
    Vec3 tn, tf;
    d.X.applyTransposeForce(pan, paf, tn, tf);
    p.pn += tn;
    p.pf += tf;
  }
}

// Pass 3.
void articulatedOutward(const AbaModel& model, AbaData& data, const Vec3& gravity_G, DynamicsResult& out) {
  const auto& bodies = model.bodies();
  for (int i = 0; i < model.size(); ++i) {
    const EngineBody& eb = bodies[i];
    BodyScratch& d = data.body[i];
    if (eb.type == Mobility::Free) {
      Eigen::Matrix<double, 6, 6> IA;
      IA << d.IA.A, d.IA.H, d.IA.H.transpose(), d.IA.M;
      Eigen::Matrix<double, 6, 1> p;
      p << d.pn, d.pf;
      const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(IA);
      Eigen::Matrix<double, 6, 1> a = ldlt.solve(-p);
      if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || ldlt.vectorD().minCoeff() <= 0)
        a.setConstant(std::numeric_limits<double>::quiet_NaN());
      d.aw = a.head<3>();
      d.av = a.tail<3>();
      // Back from apparent spatial acceleration in B to v' in G: add gravity, then
      // w x v turns the spatial linear part into the classical acceleration of Bo.
      const Mat3& R = d.R_GE;
      out.qddot.segment<3>(eb.vi).noalias() = R * d.aw;
      out.qddot.segment<3>(eb.vi + 3).noalias() = R * (d.av + d.w.cross(d.v));
      out.qddot.segment<3>(eb.vi + 3) += gravity_G;
      continue;
    }
    const Vec3& paw = eb.parent < 0 ? data.base_aw : data.body[eb.parent].aw;
    const Vec3& pav = eb.parent < 0 ? data.base_av : data.body[eb.parent].av;
    d.X.applyMotion(paw, pav, d.aw, d.av);
    d.aw += d.cw;
    d.av += d.cv;
    d.qdd = (d.u - d.Un.dot(d.aw) - d.Uf.dot(d.av)) * d.Dinv;
    if (!eb.degenerate) d.aw.z() += d.qdd;
    out.qddot[eb.vi] = d.qdd;
    out.hinge_inertia[eb.joint] = d.D;
  }
}

}  // namespace

void forwardDynamics(const AbaModel& model, AbaData& data, const State& state, const Loading& loading,
                     DynamicsResult& out) {
  checkInputs(model, state, &loading);
  sizeResult(model, out);
  kinematics(model, data, state, &loading.base_motion);
  gatherLoads(model, data, state, loading, true);
  baseAcceleration(data, loading);
  const double T = articulatedInit(model, data);
  articulatedInward(model, data);
  articulatedOutward(model, data, loading.gravity_G, out);
  out.kinetic_energy = T + baseKinetic(model, data);
  out.potential_energy = potentialFromKinematics(model, data, state, loading);
}

}  // namespace footmbs::aba
