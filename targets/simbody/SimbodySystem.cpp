#include "targets/simbody/SimbodySystem.h"

#include <cmath>
#include <stdexcept>

#include "targets/simbody/SimbodyEngine.h"

namespace footmbs::sim {

namespace {

SimTK::Vec3 toSimTK(const Vec3& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

// Mass properties about the body origin, as Simbody's Body::Rigid wants them. Simbody
// checks inertias only in debug builds, so the physical validity check is ours.
SimTK::MassProperties massAboutOrigin(const Body& b) {
  if (!std::isfinite(b.mass) || b.mass < 0)
    throw SimbodyBuildError("", b.name, "body " + b.name + ": mass " + std::to_string(b.mass) + " is not a finite value >= 0");
  const Mat3& I = b.I_Bcm_B;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(I(r, c)))
        throw SimbodyBuildError("", b.name, "body " + b.name + ": I_Bcm_B has a non-finite entry");
  if (!b.p_BoBcm_B.allFinite())
    throw SimbodyBuildError("", b.name, "body " + b.name + ": p_BoBcm_B has a non-finite entry");
  // Symmetrize: the model's matrix is symmetric up to rounding of its derivation.
  const SimTK::SymMat33 I_Bcm_B(I(0, 0), 0.5 * (I(1, 0) + I(0, 1)), I(1, 1), 0.5 * (I(2, 0) + I(0, 2)),
                                0.5 * (I(2, 1) + I(1, 2)), I(2, 2));
  if (!SimTK::Inertia::isValidInertiaMatrix(I_Bcm_B))
    throw SimbodyBuildError("", b.name,
                            "body " + b.name + ": I_Bcm_B is not a physical inertia (not positive semi-definite or violates the triangle inequality)");
  const SimTK::Vec3 p_BoBcm_B = toSimTK(b.p_BoBcm_B);
  const SimTK::Inertia I_Bo_B = SimTK::Inertia(I_Bcm_B).shiftFromMassCenter(p_BoBcm_B, b.mass);
  return SimTK::MassProperties(b.mass, p_BoBcm_B, I_Bo_B);
}

// Pin turns about the common z of F and M; both frames carry the axis as their z so
// that X_FM(0) = identity and the child's frame is parallel to the parent's at q = 0.
SimTK::Rotation axisFrame(const Joint& jt) {
  const Vec3& a = jt.axis_P;
  if (jt.degenerate_axis || !a.allFinite() || !(a.norm() > 0))
    throw SimbodyBuildError(jt.name, "",
                            "joint " + jt.name + ": revolute axis is zero or not finite; Simbody cannot build a Pin about it");
  return SimTK::Rotation(SimTK::UnitVec3(toSimTK(a)), SimTK::ZAxis);
}

// The base a prescribed motion drives is body 0 welded to ground (the leg).
void requireWeldedBase(const Model& m) {
  if (m.bodies.empty() || m.joints[m.bodies[0].parent_joint].type != JointType::Weld ||
      m.joints[m.bodies[0].parent_joint].parent != kGround)
    throw std::invalid_argument("prescribed base motion needs body 0 welded to ground (model " + m.name + ")");
}

}  // namespace

std::unique_ptr<SimbodySystem> buildSimbodySystem(const Model& m, bool prescribedBase) {
  auto sys = std::make_unique<SimbodySystem>();
  if (prescribedBase) requireWeldedBase(m);
  const int baseJoint = prescribedBase ? m.bodies[0].parent_joint : -1;
  const Vec3 p_GoBase_G = prescribedBase ? m.joints[baseJoint].p_PoJo_P : Vec3::Zero();
  sys->gravity = SimTK::Force::Gravity(sys->forces, sys->matter, SimTK::UnitVec3(0, 0, 1), 0.0);

  const std::size_t nb = m.bodies.size();
  sys->bodies.resize(nb);
  sys->springs.resize(m.joints.size());
  sys->dampers.resize(m.joints.size());
  for (std::size_t b = 0; b < nb; ++b) {
    const Body& body = m.bodies[b];
    const int ji = body.parent_joint;
    const Joint& jt = m.joints[ji];
    // With a moving base everything else on ground rides on it too, like on a moving
    // ground: its joint point is then measured from the base origin.
    const bool onMovingBase = prescribedBase && jt.parent == kGround && ji != baseJoint;
    SimTK::MobilizedBody& parent = onMovingBase             ? sys->bodies[0]
                                   : jt.parent == kGround ? sys->matter.updGround()
                                                          : sys->bodies[jt.parent];
    const SimTK::Body::Rigid rigid(massAboutOrigin(body));
    const SimTK::Vec3 p_PoJo_P = toSimTK(onMovingBase ? Vec3(jt.p_PoJo_P - p_GoBase_G) : jt.p_PoJo_P);
    if (ji == baseJoint) {
      sys->bodies[b] = SimTK::MobilizedBody::Free(parent, SimTK::Transform(p_PoJo_P), rigid, SimTK::Transform());
      sys->prescribedBase = sys->bodies[b];
      continue;
    }
    switch (jt.type) {
      case JointType::Revolute: {
        const SimTK::Rotation R_PF = axisFrame(jt);
        sys->bodies[b] = SimTK::MobilizedBody::Pin(parent, SimTK::Transform(R_PF, p_PoJo_P), rigid,
                                                   SimTK::Transform(R_PF, SimTK::Vec3(0)));
        if (jt.stiffness != 0)
          sys->springs[ji] = SimTK::Force::MobilityLinearSpring(sys->forces, sys->bodies[b], SimTK::MobilizerUIndex(0),
                                                                jt.stiffness, jt.q_rest);
        if (jt.damping != 0)
          sys->dampers[ji] =
              SimTK::Force::MobilityLinearDamper(sys->forces, sys->bodies[b], SimTK::MobilizerUIndex(0), jt.damping);
        break;
      }
      case JointType::Weld:
        sys->bodies[b] = SimTK::MobilizedBody::Weld(parent, SimTK::Transform(p_PoJo_P), rigid, SimTK::Transform());
        break;
      case JointType::Free:
        // q's translation is p_GoBo_G itself (Loading.h), so F sits at the ground origin.
        if (jt.parent != kGround || onMovingBase)
          throw SimbodyBuildError(jt.name, body.name, "joint " + jt.name + ": a free joint must hang from ground");
        sys->bodies[b] = SimTK::MobilizedBody::Free(parent, SimTK::Transform(), rigid, SimTK::Transform());
        break;
    }
  }

  sys->loads = new LoadingForce(m, sys->bodies, sys->firstU);
  SimTK::Force::Custom(sys->forces, sys->loads);  // takes ownership

  sys->state = sys->system.realizeTopology();
  sys->system.realize(sys->state, SimTK::Stage::Model);
  sys->firstQ.assign(m.joints.size(), -1);
  sys->firstU.assign(m.joints.size(), -1);
  for (std::size_t b = 0; b < nb; ++b) {
    const int ji = m.bodies[b].parent_joint;
    if (ji == baseJoint) continue;
    sys->firstQ[ji] = sys->bodies[b].getFirstQIndex(sys->state);
    sys->firstU[ji] = sys->bodies[b].getFirstUIndex(sys->state);
  }
  return sys;
}

}  // namespace footmbs::sim
