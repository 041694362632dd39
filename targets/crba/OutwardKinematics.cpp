// The first outward pass of RBDA Tables 5.1 and 6.2, for every Model body in index order
// (parents precede children): X_λ(i) = X_J X_T, v_i = X_λ(i) v_λ(i) + v_J,
// c_i = c_J + v_i x v_J, and beside them each body's pose in G for stations, sites and V.
#include "targets/crba/Stages.h"

namespace footmbs::crba::detail {

void outwardKinematics(const Model& model, CrbaData& data, const State& state, const BaseMotion* base) {
  data.v_ground.setZero();
  data.a_ground.setZero();
  if (base && base->prescribed) {
    // The base is body 0, welded to ground at its joint point, in its q = 0 pose; its
    // motion is given at that point and is taken here to Go, where ground's frame is.
    const Vec3r p_GoF0_G = real(model.joints[model.bodies[0].parent_joint].p_PoJo_P);
    const Vec3r w = real(base->w_GB_G), b = real(base->b_GB_G), v = real(base->v_GBo_G);
    data.v_ground = spatial(w, v - w.cross(p_GoF0_G));
    // d/dt of the velocity of the point at Go: a - b x p - w x v (classical a of F0o).
    data.a_ground = spatial(b, real(base->a_GBo_G) - b.cross(p_GoF0_G) - w.cross(v));
  }
  const Mat3r R_GG = Mat3r::Identity();
  const Vec3r p_GoGo_G = Vec3r::Zero();
  const Vec6 still = Vec6::Zero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& body = model.bodies[i];
    const Joint& joint = model.joints[body.parent_joint];
    BodyState& d = data.body[i];
    jointMotion(joint, state, d.joint);
    d.X = plueckerTransform(d.joint.E, d.joint.r);
    const bool onGround = joint.parent == kGround;
    const BodyState* parent = onGround ? nullptr : &data.body[joint.parent];
    const Mat3r& R_GP = onGround ? R_GG : parent->R_GB;
    d.R_GB = R_GP * d.joint.E.transpose();
    d.p_GoBo_G = (onGround ? p_GoGo_G : parent->p_GoBo_G) + R_GP * d.joint.r;
    const Vec6& v_P = !onGround ? parent->v : joint.type == JointType::Free ? still : data.v_ground;
    d.v = d.X * v_P + d.joint.vJ;
    d.c = d.joint.cJ + crossMotion(d.v) * d.joint.vJ;
    d.I = rigidInertia(body.mass, real(body.p_BoBcm_B), real(body.I_Bcm_B));
  }
}

void stationPoint(const CrbaData& data, int body, const Vec3r& p_BoS_B, Vec3r& p_GoS_G, Vec3r& v_GS_G) {
  const BodyState& d = data.body[body];
  p_GoS_G = d.p_GoBo_G + d.R_GB * p_BoS_B;
  v_GS_G = d.R_GB * (d.v.tail<3>() + d.v.head<3>().cross(p_BoS_B));
}

}  // namespace footmbs::crba::detail
