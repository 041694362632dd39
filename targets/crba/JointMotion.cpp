#include "targets/crba/JointMotion.h"

#include <Eigen/Geometry>

namespace footmbs::crba {

void jointMotion(const Joint& joint, const State& state, JointMotion& out) {
  out.cJ.setZero();
  switch (joint.type) {
    case JointType::Revolute: {
      out.r = real(joint.p_PoJo_P);
      out.S.setZero(6, 1);
      const Real length = real(joint.axis_P).norm();
      if (joint.degenerate_axis || length == 0) {
        out.E.setIdentity();
      } else {
        const Vec3r axis = real(joint.axis_P) / length;
        out.E = Eigen::AngleAxis<Real>(state.q[joint.q_index], axis).toRotationMatrix().transpose();
        out.S.col(0).head<3>() = axis;  // E axis = axis: the axis is fixed in both bodies
      }
      break;
    }
    case JointType::Weld:
      out.E.setIdentity();
      out.r = real(joint.p_PoJo_P);
      out.S.setZero(6, 0);
      break;
    case JointType::Free: {
      const int qi = joint.q_index;
      const Eigen::Quaternion<Real> quat(state.q[qi], state.q[qi + 1], state.q[qi + 2], state.q[qi + 3]);
      out.E = quat.normalized().toRotationMatrix().transpose();
      out.r = real(state.q.segment<3>(qi + 4));
      out.S.setZero(6, 6);
      out.S.topLeftCorner<3, 3>() = out.E;
      out.S.bottomRightCorner<3, 3>() = out.E;
      break;
    }
  }
  out.vJ = out.S * real(state.v.segment(joint.v_index, joint.nv()));
  if (joint.type == JointType::Free) {
    // S' q' with S' = -(w x) S (R_GB' = R_GB w x): the angular part w x w vanishes; the
    // linear part is what turns v_GBo_G' into the spatial acceleration at Bo.
    out.cJ.tail<3>() = -out.vJ.head<3>().cross(out.vJ.tail<3>());
  }
}

}  // namespace footmbs::crba
