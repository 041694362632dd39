#pragma once
// Pieces shared by the ABA, CRBA and RNEA (internal to targets/aba).
#include "targets/aba/AbaModel.h"
#include "targets/common/Loading.h"

namespace footmbs::aba {

// Throws std::invalid_argument if the state (and loading, if given) does not fit.
void checkInputs(const AbaModel& model, const State& state, const Loading* loading);

// Featherstone's first outward pass, positions and velocities: X_i(q), R_GE, p_GoEo_G,
// v_i and c_i = v_i x S q'. The base F0 moves with base->prescribed velocity, if any.
void kinematics(const AbaModel& model, AbaData& data, const State& state, const BaseMotion* base);

// Apparent acceleration of F0 (the -g of Featherstone's gravity trick, plus a prescribed
// base acceleration): every body's a_i is then its true acceleration minus gravity.
void baseAcceleration(AbaData& data, const Loading& loading);

// After kinematics(): the external forces on each engine body in its frame (xn, xf) and
// each revolute joint's torque (tau), springs and dampers included. withTau = false
// leaves loading.tau out (RNEA).
void gatherLoads(const AbaModel& model, AbaData& data, const State& state, const Loading& loading, bool withTau);

// After kinematics(): a station's position and velocity in G.
void stationPoint(const AbaModel& model, const AbaData& data, int engine, const Vec3& p_EoS_E, Vec3& p_GoS_G,
                  Vec3& v_GS_G);

// After kinematics(): T (the base's own T counts when the base moves) and V.
double kineticFromKinematics(const AbaModel& model, const AbaData& data);
double baseKinetic(const AbaModel& model, const AbaData& data);  // the moving base's own T
double potentialFromKinematics(const AbaModel& model, const AbaData& data, const State& state, const Loading& loading);

// The free root's rotation R_GB from its (normalized) quaternion.
Mat3 freeRotation(const State& state, int qi);

}  // namespace footmbs::aba
