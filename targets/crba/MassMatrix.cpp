// The Composite Rigid Body Algorithm, RBDA Table 6.2:
//   IC_i = I_i;  for i = n..1: IC_λ(i) += X_λ(i)^T IC_i X_λ(i)
//   for i = 1..n: F = IC_i S_i;  M_ii = S_i^T F;
//                 j = i; while λ(j) != 0: F = X_λ(j)^T F; j = λ(j); M_ji = S_j^T F; M_ij = M_ji^T
// Welded bodies take part like any other, with k = 0 speeds.
#include "targets/crba/Crba.h"
#include "targets/crba/Stages.h"

namespace footmbs::crba {
namespace detail {

void compositeRigidBody(const Model& model, CrbaData& data) {
  const int n = static_cast<int>(model.bodies.size());
  for (BodyState& d : data.body) d.IC = d.I.cast<double>();
  for (int i = n - 1; i >= 0; --i) {
    const int parent = model.joints[model.bodies[i].parent_joint].parent;
    const Mat6d X = data.body[i].X.cast<double>();
    if (parent != kGround) data.body[parent].IC += X.transpose() * data.body[i].IC * X;
  }
  Eigen::MatrixXd& M = data.M;
  M.setZero();
  SixByK F, S_i, S_j;
  for (int i = 0; i < n; ++i) {
    const Joint& ji = model.joints[model.bodies[i].parent_joint];
    if (ji.nv() == 0) continue;
    S_i = data.body[i].joint.S.cast<double>();
    F.noalias() = data.body[i].IC * S_i;
    auto M_ii = M.block(ji.v_index, ji.v_index, ji.nv(), ji.nv());
    M_ii.noalias() = S_i.transpose() * F;
    // S^T (IC S) of a k-speed joint is symmetric only up to rounding; M is so exactly.
    for (int r = 1; r < ji.nv(); ++r)
      for (int c = 0; c < r; ++c) M_ii(r, c) = M_ii(c, r);
    for (int j = i; model.joints[model.bodies[j].parent_joint].parent != kGround;) {
      F = (data.body[j].X.cast<double>().transpose() * F).eval();
      j = model.joints[model.bodies[j].parent_joint].parent;
      const Joint& jj = model.joints[model.bodies[j].parent_joint];
      if (jj.nv() == 0) continue;
      S_j = data.body[j].joint.S.cast<double>();
      M.block(jj.v_index, ji.v_index, jj.nv(), ji.nv()).noalias() = S_j.transpose() * F;
      M.block(ji.v_index, jj.v_index, ji.nv(), jj.nv()) = M.block(jj.v_index, ji.v_index, jj.nv(), ji.nv()).transpose();
    }
  }
}

}  // namespace detail

void massMatrix(const Model& model, CrbaData& data, const State& state, Eigen::MatrixXd& M) {
  detail::checkInputs(model, data, state, nullptr);
  detail::outwardKinematics(model, data, state, nullptr);
  detail::compositeRigidBody(model, data);
  M = data.M;
}

}  // namespace footmbs::crba
