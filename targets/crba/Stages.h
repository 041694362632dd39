#pragma once
// The stages the public calls of targets/crba/Crba.h are made of, internal to this path.
// Each works on the CrbaData of one call; the order is: checkInputs, outwardKinematics,
// then any of the others.
#include <Eigen/Core>

#include "generator/model/Model.h"
#include "targets/common/Loading.h"
#include "targets/crba/CrbaData.h"

namespace footmbs::crba::detail {

// Throws std::invalid_argument if the state (and loading, if given) or the data do not
// fit the model.
void checkInputs(const Model& model, const CrbaData& data, const State& state, const Loading* loading);

// Every body's joint motion, X_λ(i), pose in G, rigid inertia, v_i and c_i, outward from
// ground. Ground moves as `base` prescribes (nullptr, or not prescribed: at rest).
void outwardKinematics(const Model& model, CrbaData& data, const State& state, const BaseMotion* base);

// After outwardKinematics: a station's position and velocity in G.
void stationPoint(const CrbaData& data, int body, const Vec3r& p_BoS_B, Vec3r& p_GoS_G, Vec3r& v_GS_G);

// After outwardKinematics: each body's applied force f_x (station forces, base wrench,
// tissue), and data.joint_force = tau (if withTau) - k (q - q_rest) - c q' (if
// joint_springs) per speed.
void applyLoads(const Model& model, CrbaData& data, const State& state, const Loading& loading, bool withTau);

// After outwardKinematics: composite inertias and data.M (RBDA Table 6.2).
void compositeRigidBody(const Model& model, CrbaData& data);

// After outwardKinematics and applyLoads: data.Sf = S_i^T f_i for every speed (RBDA
// Table 5.1), the joint forces that give qddot (nullptr: zero) against inertia, gravity,
// the velocity products and f_x; data.joint_force is not in it.
void newtonEuler(const Model& model, CrbaData& data, const Eigen::VectorXd* qddot, const Vec3& gravity_G);

// After outwardKinematics: T, and V as in Crba.h.
Real kineticFromKinematics(const CrbaData& data);
Real potentialFromKinematics(const Model& model, const CrbaData& data, const State& state, const Loading& loading);

}  // namespace footmbs::crba::detail
