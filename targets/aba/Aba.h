#pragma once
// footmbs's own dynamics engine: Featherstone's Articulated Body Algorithm (RBDA 2008,
// ch. 7), and beside it, on the same AbaModel frames, kinematics and load gathering, the
// Recursive Newton-Euler Algorithm (h, inverse dynamics). No Simbody type appears here.
//
// The three paths the verifier compares (docs/verify.md, "What each comparison can
// catch") share only the compiled Model, the Loading and the tissue law
// (generator/model/TissueLaw.h):
//   - this ABA;
//   - the CRBA/RNEA path, q'' = M^-1 (tau - h) (targets/crba/Crba.h): built from the
//     Model body by body, with its own frames, joint transforms, kinematics, station
//     and site placement, load application, T, V and power; nothing of AbaModel,
//     AbaData, Passes.h or Kinematics.h, in double like this engine (the verifier judges
//     their difference against the terms summed, so neither's rounding decides);
//   - Simbody (targets/simbody/).
// So ABA against CRBA catches an error in this engine's AbaModel (fused welds, engine
// frames, central inertias, leaf projections), kinematics, station and tissue loads,
// base motion, passes, T and V. Only Simbody catches a convention that both of our
// paths read the same wrong way (the free joint's speeds, the base motion, V's zero) and
// an error in a hinge inertia D (the CRBA has none). No comparison catches an error in
// the Model, the Loading or the tissue law, which all three take as given. The
// ABA-side RNEA below shares the ABA's kinematics and loads: inverseDynamics() checks
// the ABA's passes, not its frames.
//
// Coordinates (targets/common/Loading.h): a revolute joint has one angle q and rate
// q' = v. A free root (base only) has q = [qw qx qy qz  x y z], the quaternion of R_GB
// and p_GoBo_G, and v = [w_GB_G  v_GBo_G], both in G (Simbody's Free mobilizer). Its
// q'' is v' = [d/dt w_GB_G, d/dt v_GBo_G] (the classical acceleration of Bo in G). The
// quaternion does not move with v directly:
//     d/dt [qw; e] = 1/2 [-w.e ; qw w - e x w]      (w = w_GB_G, e = [qx qy qz])
//     d/dt p_GoBo_G = v_GBo_G
// qdotFromV() applies this, so an integrator steps q with qdot, and should renormalize
// the quaternion now and then; the engine normalizes it before use.
//
// Loads (one Loading for every engine): gravity; tau per coordinate (for a free root:
// [moment about Bo; force] in G); joint springs and dampers tau_j -= k (q - q_rest) + c q'
// when joint_springs; station forces in G; the base wrench on body 0 at its origin in G;
// the sole tissue at each contact site from this engine's own kinematics; a prescribed
// motion of a welded base (body 0 welded to ground moves, at this instant, from its
// q = 0 pose with the given velocity and acceleration).
//
// Numerical trouble is never hidden: a massless terminal body or a zero axis gives a
// hinge inertia D = 0 (reported in hinge_inertia) and non-finite q'', which allFinite()
// detects.
#include <Eigen/Core>

#include "generator/model/Model.h"
#include "targets/aba/AbaModel.h"
#include "targets/common/Loading.h"

namespace footmbs::aba {

// A result sized for the model (qddot nv, hinge_inertia one per Model joint), so that
// forwardDynamics() allocates nothing.
DynamicsResult makeResult(const AbaModel& model);

// Articulated Body Algorithm: q'' for the state and loads, the hinge inertia D_i of every
// revolute joint (NaN for weld and free joints), and T and V (see below). Throws
// std::invalid_argument when the state or loading does not fit the model.
void forwardDynamics(const AbaModel& model, AbaData& data, const State& state, const Loading& loading,
                     DynamicsResult& out);

// q'' alone: forwardDynamics() without the hinge inertias and the energies, the work of
// a forward-dynamics call as RBDL's ForwardDynamics, Pinocchio's aba() and Simbody's
// realize(Acceleration) do it (and as bench/ compares them). qddot is resized to nv if it
// is not; then nothing is allocated.
void accelerations(const AbaModel& model, AbaData& data, const State& state, const Loading& loading,
                   Eigen::VectorXd& qddot);

// h such that M q'' + h = tau: everything in the loading except tau goes into h (gravity,
// velocity products, springs and dampers, station forces, base wrench, tissue, a
// prescribed base motion). loading.tau is ignored.
void biasForces(const AbaModel& model, AbaData& data, const State& state, const Loading& loading, Eigen::VectorXd& h);

// RNEA: the tau for which forwardDynamics(state, loads with that tau) gives qddot.
// The tau of loadsWithoutTau is ignored; all its other loads count.
void inverseDynamics(const AbaModel& model, AbaData& data, const State& state, const Eigen::VectorXd& qddot,
                     const Loading& loadsWithoutTau, Eigen::VectorXd& tau);

// T = 1/2 sum v^T I v with the base at rest (the State carries no base motion).
double kineticEnergy(const AbaModel& model, AbaData& data, const State& state);
// V = -sum m g . p_GoBcm_G (zero at Go) + sum 1/2 k (q - q_rest)^2 when joint_springs.
double potentialEnergy(const AbaModel& model, AbaData& data, const State& state, const Loading& loading);

// Position and velocity in G of a station S fixed in a Model body (base at rest).
void stationKinematics(const AbaModel& model, AbaData& data, const State& state, int body, const Vec3& p_BoS_B,
                       Vec3& p_GoS_G, Vec3& v_GS_G);

// q' from v (see the quaternion kinematics above). qdot is resized to nq.
void qdotFromV(const AbaModel& model, const State& state, Eigen::VectorXd& qdot);

// Power of all non-conservative loads at this instant (torques, dampers, station forces,
// base wrench, tissue), so that d(T + V)/dt = mechanicalPower with V as above. A
// prescribed base motion's power is not included (it comes from outside the model).
double mechanicalPower(const AbaModel& model, AbaData& data, const State& state, const Loading& loading);

// False if any q'' or energy is NaN or infinite. (hinge_inertia is NaN for weld and free
// joints by design; a bad D at a revolute joint always reaches q''.)
bool allFinite(const DynamicsResult& result);

}  // namespace footmbs::aba
