#pragma once
// Spatial algebra as Featherstone writes it (RBDA 2008, ch. 2), with 6x6 matrices and
// 6-vectors in Plücker coordinates, angular part first:
//
//   motion  m = [w; v]   v: velocity of the body point at the frame's origin
//   force   f = [n; f]   n: moment about the frame's origin
//   X = rot(E) xlt(r) = [E 0; -E rx E]   motion coordinates of frame B from those of A,
//                                        E = R_AB^T, r = p_AoBo_A
//   forces go from B back to A with X^T, and from A to B with X^-T
//   m x  = [wx 0; vx wx],   m x* = -(m x)^T
//
// This is the reference path's algebra: plain products of fixed-size Eigen types, no
// exploited zeros, so that a reader can check each line against the book.
//
// Precision: a reference is meant to be more accurate than what it checks. On the
// default foot's balanced stance (the verifier's "all" case) loads that alone would
// accelerate a toe at 1e5 rad/s^2 cancel to q'' of order 1, and in double this path and
// the ABA each keep about 8e-11 of rounding relative to that; their independent errors
// add up beyond the verifier's 1e-10 (docs/verify.md). So everything that forms tau - h,
// where the loads cancel (kinematics, loads, RNEA), is computed in extended precision
// (Real, x87 long double: 64-bit mantissa), and the difference from the ABA is then the
// ABA's own rounding. M and its Cholesky stay in double (Mat6d): their rounding scales
// with q'' itself, not with the loads (1e-13 of the ABA's on that case). Inputs (Model,
// State, Loading) are doubles, converted where they enter; results are rounded last.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include "generator/model/Model.h"

namespace footmbs::crba {

using Real = long double;
using Vec3r = Eigen::Matrix<Real, 3, 1>;
using Mat3r = Eigen::Matrix<Real, 3, 3>;
using Vec6 = Eigen::Matrix<Real, 6, 1>;
using Mat6 = Eigen::Matrix<Real, 6, 6>;
using VectorXr = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
using Mat6d = Eigen::Matrix<double, 6, 6>;
// A joint's motion subspace S (6 x k, k = its number of speeds, at most 6), and a 6 x k
// block in double for the CRBA. The column count is dynamic but bounded, so resizing
// never allocates.
using MotionSubspace = Eigen::Matrix<Real, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
using SixByK = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;

// A double input (of the Model, State or Loading) in extended precision.
template <class Derived>
auto real(const Eigen::MatrixBase<Derived>& x) {
  return x.template cast<Real>();
}

// The matrix of r x.
inline Mat3r skew(const Vec3r& r) {
  Mat3r s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

// rot(E) xlt(r): B's motion coordinates from A's (see above).
inline Mat6 plueckerTransform(const Mat3r& E, const Vec3r& r) {
  Mat6 X = Mat6::Zero();
  X.topLeftCorner<3, 3>() = E;
  X.bottomRightCorner<3, 3>() = E;
  X.bottomLeftCorner<3, 3>() = -E * skew(r);
  return X;
}

// m x (for motion vectors).
inline Mat6 crossMotion(const Vec6& m) {
  Mat6 X = Mat6::Zero();
  X.topLeftCorner<3, 3>() = skew(m.head<3>());
  X.bottomRightCorner<3, 3>() = skew(m.head<3>());
  X.bottomLeftCorner<3, 3>() = skew(m.tail<3>());
  return X;
}

// m x* (for force vectors).
inline Mat6 crossForce(const Vec6& m) { return -crossMotion(m).transpose(); }

// Featherstone's mcI: a rigid body of mass m, centre of mass c and rotational inertia
// Ic about the centre, all in the frame B, as a spatial inertia about Bo.
inline Mat6 rigidInertia(Real m, const Vec3r& c, const Mat3r& Ic) {
  const Mat3r C = skew(c);
  Mat6 I;
  I.topLeftCorner<3, 3>() = Ic + m * C * C.transpose();
  I.topRightCorner<3, 3>() = m * C;
  I.bottomLeftCorner<3, 3>() = m * C.transpose();
  I.bottomRightCorner<3, 3>() = m * Mat3r::Identity();
  return I;
}

inline Vec6 spatial(const Vec3r& angular, const Vec3r& linear) {
  Vec6 x;
  x << angular, linear;
  return x;
}

}  // namespace footmbs::crba
