// The Composite Rigid Body Algorithm, Featherstone RBDA (2008) Table 6.2: composite
// inertias IC_parent += X^T IC_i X, then M_ii = S_i^T IC_i S_i and, walking F = IC_i S_i
// to the root, M_ij = S_j^T F. Together with the RNEA's h it gives the third path
// q'' = M^-1 (tau - h), independent of the ABA's articulated inertias.
#include <cmath>
#include <limits>

#include "targets/aba/Aba.h"
#include "targets/aba/Passes.h"

namespace footmbs::aba {
namespace {

// Column k of a free root's motion subspace in B: the speeds are in G, so S = diag(R^T, R^T).
void freeColumn(const Mat3& R_GB, int k, Vec3& sw, Vec3& sv) {
  sw.setZero();
  sv.setZero();
  if (k < 3) sw = R_GB.row(k).transpose();
  else sv = R_GB.row(k - 3).transpose();
}

// S_j^T F for every speed of body j, written to M(row, vj...) and mirrored.
void projectOnto(const EngineBody& ej, const BodyScratch& dj, const Vec3& Fn, const Vec3& Ff, int row,
                 Eigen::MatrixXd& M) {
  if (ej.type == Mobility::Free) {
    const Vec3 mn = dj.R_GE * Fn, mf = dj.R_GE * Ff;
    for (int k = 0; k < 3; ++k) {
      M(row, ej.vi + k) = M(ej.vi + k, row) = mn[k];
      M(row, ej.vi + 3 + k) = M(ej.vi + 3 + k, row) = mf[k];
    }
    return;
  }
  M(row, ej.vi) = M(ej.vi, row) = ej.degenerate ? 0.0 : Fn.z();
}

}  // namespace

void massMatrix(const AbaModel& model, AbaData& data, const State& state, Eigen::MatrixXd& M) {
  checkInputs(model, state, nullptr);
  kinematics(model, data, state, nullptr, Bias::none);
  const auto& bodies = model.bodies();
  const int n = model.size();
  const int nv = model.model().nv;
  if (M.rows() != nv || M.cols() != nv) M.resize(nv, nv);
  M.setZero();
  for (int i = 0; i < n; ++i) data.body[i].IA.setRigid(bodies[i].I);
  for (int i = n - 1; i >= 0; --i)
    if (bodies[i].parent >= 0) addTransformedInertia(data.body[i].X, data.body[i].IA, data.body[bodies[i].parent].IA);
  for (int i = 0; i < n; ++i) {
    const EngineBody& eb = bodies[i];
    const BodyScratch& d = data.body[i];
    const int ncols = eb.type == Mobility::Free ? 6 : 1;
    for (int k = 0; k < ncols; ++k) {
      Vec3 sw = Vec3::UnitZ(), sv = Vec3::Zero();
      if (eb.type == Mobility::Free) freeColumn(d.R_GE, k, sw, sv);
      else if (eb.degenerate) sw.setZero();
      Vec3 Fn, Ff;
      d.IA.apply(sw, sv, Fn, Ff);
      const int row = eb.vi + k;
      projectOnto(eb, d, Fn, Ff, row, M);
      for (int j = i; bodies[j].parent >= 0;) {
        Vec3 tn, tf;
        data.body[j].X.applyTransposeForce(Fn, Ff, tn, tf);
        Fn = tn;
        Ff = tf;
        j = bodies[j].parent;
        projectOnto(bodies[j], data.body[j], Fn, Ff, row, M);
      }
    }
  }
}

void crbaAccelerations(const AbaModel& model, AbaData& data, const State& state, const Loading& loading,
                       Eigen::VectorXd& qddot) {
  massMatrix(model, data, state, data.M);
  biasForces(model, data, state, loading, data.h);
  data.rhs = -data.h;
  if (loading.tau.size() != 0) data.rhs += loading.tau;
  data.llt.compute(data.M);
  if (data.llt.info() == Eigen::Success) qddot = data.llt.solve(data.rhs);
  else qddot.setConstant(model.model().nv, std::numeric_limits<double>::quiet_NaN());
}

void crbaForwardDynamics(const AbaModel& model, AbaData& data, const State& state, const Loading& loading,
                         DynamicsResult& out) {
  sizeResult(model, out);
  crbaAccelerations(model, data, state, loading, out.qddot);
  out.hinge_inertia.setConstant(std::numeric_limits<double>::quiet_NaN());
  // biasForces() left the kinematics of this state and base motion in data.
  out.kinetic_energy = kineticFromKinematics(model, data);
  out.potential_energy = potentialFromKinematics(model, data, state, loading);
}

}  // namespace footmbs::aba
