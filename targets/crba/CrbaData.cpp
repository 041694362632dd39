#include "targets/crba/CrbaData.h"

#include <stdexcept>

namespace footmbs::crba {

CrbaData::CrbaData(const Model& model)
    : body(model.bodies.size()),
      joint_force(VectorXr::Zero(model.nv)),
      Sf(VectorXr::Zero(model.nv)),
      M(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      rhs(Eigen::VectorXd::Zero(model.nv)),
      llt(model.nv) {
  for (const Joint& j : model.joints)
    if (j.type == JointType::Free && j.parent != kGround)
      throw std::invalid_argument("joint " + j.name + ": a free joint must connect a root body to ground");
}

}  // namespace footmbs::crba
