// q'' = M^-1 (tau - h): M by CRBA, h by RNEA at q'' = 0, both after one outward pass,
// then a Cholesky (LLT) solve.
#include <cmath>
#include <limits>

#include "targets/crba/Crba.h"
#include "targets/crba/Stages.h"

namespace footmbs::crba {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// After the input checks: q'' into qddot (sized nv), the kinematics left in data.
void solveAccelerations(const Model& model, CrbaData& data, const State& state, const Loading& loading,
                        Eigen::VectorXd& qddot) {
  detail::outwardKinematics(model, data, state, &loading.base_motion);
  detail::compositeRigidBody(model, data);
  detail::applyLoads(model, data, state, loading, true);
  detail::newtonEuler(model, data, nullptr, loading.gravity_G);
  data.rhs = (data.joint_force - data.Sf).cast<double>();
  data.llt.compute(data.M);
  if (data.llt.info() != Eigen::Success) {
    qddot.setConstant(kNaN);  // M not positive definite: a massless tip or a zero axis
    return;
  }
  qddot = data.rhs;
  data.llt.solveInPlace(qddot);
}

}  // namespace

DynamicsResult makeResult(const Model& model) {
  DynamicsResult r;
  r.qddot = Eigen::VectorXd::Zero(model.nv);
  r.hinge_inertia = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(model.joints.size()), kNaN);
  return r;
}

void forwardDynamics(const Model& model, CrbaData& data, const State& state, const Loading& loading,
                     DynamicsResult& out) {
  detail::checkInputs(model, data, state, &loading);
  if (out.qddot.size() != model.nv || out.hinge_inertia.size() != static_cast<Eigen::Index>(model.joints.size()))
    out = makeResult(model);
  solveAccelerations(model, data, state, loading, out.qddot);
  out.hinge_inertia.setConstant(kNaN);
  out.kinetic_energy = static_cast<double>(detail::kineticFromKinematics(data));
  out.potential_energy = static_cast<double>(detail::potentialFromKinematics(model, data, state, loading));
}

void accelerations(const Model& model, CrbaData& data, const State& state, const Loading& loading,
                   Eigen::VectorXd& qddot) {
  detail::checkInputs(model, data, state, &loading);
  if (qddot.size() != model.nv) qddot = Eigen::VectorXd::Zero(model.nv);
  solveAccelerations(model, data, state, loading, qddot);
}

}  // namespace footmbs::crba
