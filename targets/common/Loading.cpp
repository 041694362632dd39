#include "targets/common/Loading.h"

namespace footmbs {

State State::zero(const Model& m) {
  State s;
  s.q = Eigen::VectorXd::Zero(m.nq);
  s.v = Eigen::VectorXd::Zero(m.nv);
  for (const Joint& j : m.joints)
    if (j.type == JointType::Free) s.q[j.q_index] = 1.0;  // identity quaternion
  return s;
}

}  // namespace footmbs
