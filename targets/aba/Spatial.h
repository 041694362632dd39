#pragma once
// Spatial (6D) algebra in Featherstone's notation (Rigid Body Dynamics Algorithms, 2008,
// ch. 2), kept as pairs of 3-vectors and 3x3 blocks so that every operation is a short,
// fixed-size, allocation-free expression.
//
//   motion vector  m = [w; v]   w angular, v linear velocity of the body point at the
//                               frame's origin (Plücker coordinates)
//   force vector   f = [n; f]   n moment about the frame's origin, f force
//   X_CP = rot(E) xlt(r)        C's coordinates from P's: E rotates P coordinates into
//                               C coordinates, r is Co measured from Po in P coordinates.
//   inertia        I = [A H; H^T M]   (A, M symmetric): maps motion to force.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace footmbs::aba {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline Mat3 skew(const Vec3& r) {
  Mat3 s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

// m x_m s  (Featherstone's crm): derivative of a motion vector s moving with velocity m.
inline void crossMotion(const Vec3& w, const Vec3& v, const Vec3& sw, const Vec3& sv, Vec3& ow, Vec3& ov) {
  ow = w.cross(sw);
  ov = w.cross(sv) + v.cross(sw);
}

// m x_f f  (Featherstone's crf).
inline void crossForce(const Vec3& w, const Vec3& v, const Vec3& fn, const Vec3& ff, Vec3& on, Vec3& of) {
  on = w.cross(fn) + v.cross(ff);
  of = w.cross(ff);
}

// A Plücker transform X_CP for motion vectors (from P coordinates to C coordinates).
struct Transform {
  Mat3 E = Mat3::Identity();
  Vec3 r = Vec3::Zero();

  // X m: a motion vector given in P, returned in C.
  void applyMotion(const Vec3& w, const Vec3& v, Vec3& ow, Vec3& ov) const {
    ow.noalias() = E * w;
    ov.noalias() = E * (v - r.cross(w));
  }
  // X^T f (= X* inverse): a force given in C, returned in P.
  void applyTransposeForce(const Vec3& n, const Vec3& f, Vec3& on, Vec3& of) const {
    of.noalias() = E.transpose() * f;
    on.noalias() = E.transpose() * n;
    on += r.cross(of);
  }
};

// A symmetric spatial inertia (rigid or articulated) in block form.
struct Inertia {
  Mat3 A = Mat3::Zero();   // angular-angular (symmetric)
  Mat3 H = Mat3::Zero();   // angular-linear
  Mat3 M = Mat3::Zero();   // linear-linear (symmetric)

  void setZero() {
    A.setZero();
    H.setZero();
    M.setZero();
  }
  // I m
  void apply(const Vec3& w, const Vec3& v, Vec3& n, Vec3& f) const {
    n.noalias() = A * w;
    n.noalias() += H * v;
    f.noalias() = H.transpose() * w;
    f.noalias() += M * v;
  }
  Inertia& operator+=(const Inertia& o) {
    A += o.A;
    H += o.H;
    M += o.M;
    return *this;
  }
};

// A rigid body's inertia about its frame's origin: mass m, first moment h = m c (c the
// centre of mass) and rotational inertia Io about the origin. Ten numbers instead of the
// full 6x6, because I m of a rigid body needs only these.
struct RigidInertia {
  double m = 0;
  Vec3 h = Vec3::Zero();
  Mat3 Io = Mat3::Zero();

  // From the mass, the centre of mass c and the inertia about the centre Ic (all in the
  // same frame): the parallel-axis (Steiner) shift to the origin happens here, once.
  static RigidInertia fromCentre(double mass, const Vec3& c, const Mat3& Ic) {
    RigidInertia I;
    I.m = mass;
    I.h = mass * c;
    I.Io = Ic + mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    return I;
  }
  // I m = [Io w + h x v;  m v - h x w]
  void apply(const Vec3& w, const Vec3& v, Vec3& n, Vec3& f) const {
    n.noalias() = Io * w;
    n += h.cross(v);
    f = m * v - h.cross(w);
  }
  Inertia toInertia() const {
    Inertia I;
    I.A = Io;
    I.H = skew(h);
    I.M = m * Mat3::Identity();
    return I;
  }
  // The same body seen from frame P, when X_CP maps P to this body's frame C: the sum of
  // two rigid inertias in one frame is the inertia of the welded pair.
  RigidInertia expressedInParent(const Mat3& R_PC, const Vec3& p_PoCo_P) const {
    RigidInertia out;
    out.m = m;
    const Vec3 c_C = m > 0 ? Vec3(h / m) : Vec3::Zero();
    const Vec3 c_P = p_PoCo_P + R_PC * c_C;
    const Mat3 Icm_C = Io - m * (c_C.squaredNorm() * Mat3::Identity() - c_C * c_C.transpose());
    return fromCentre(m, c_P, R_PC * Icm_C * R_PC.transpose());
  }
  RigidInertia& operator+=(const RigidInertia& o) {
    m += o.m;
    h += o.h;
    Io += o.Io;
    return *this;
  }
};

// The shift of an inertia (already in P's axes, about Co) to Po, added to out
// (Featherstone eq. 2.66 in block form, rx the cross-product matrix of r = p_PoCo_P):
//   M' = M,  H' = H + rx M,  A' = A + rx H^T - H rx - rx M rx.
// Every rx product is a column (or row) of cross products.
inline void addShiftedInertia(const Vec3& r, const Mat3& A, const Mat3& H, const Mat3& M, Inertia& out) {
  Mat3 N, K, S;
  for (int c = 0; c < 3; ++c) N.col(c) = r.cross(M.col(c));                          // rx M
  for (int k = 0; k < 3; ++k) K.col(k) = r.cross(H.row(k).transpose());              // rx H^T
  for (int i = 0; i < 3; ++i) S.row(i) = r.cross(N.row(i).transpose()).transpose();  // -rx M rx
  out.M += M;
  out.H += H + N;
  out.A += A + K + K.transpose() + S;
}

// X^T I X: an inertia given in C, expressed in P and added to out. Rotation first (into
// P's axes at Co), then the shift from Co to Po.
inline void addTransformedInertia(const Transform& X, const Inertia& I, Inertia& out) {
  const Mat3 ET = X.E.transpose();
  const Mat3 A1 = ET * I.A * X.E;
  const Mat3 H1 = ET * I.H * X.E;
  const Mat3 M1 = ET * I.M * X.E;
  addShiftedInertia(X.r, A1, H1, M1, out);
}

// The ABA's inward step for a revolute joint with S = e_z: the projected inertia
// Ia = IA - U U^T / D, whose row and column 2 (the axis) are zero, transformed by X^T Ia X
// and added to out. Only Ia's 15 non-zero entries are formed, and the rotation uses
// rows 0 and 1 of E alone where Ia's zero row allows: E^T A E = sum_ab A_ab e_a e_b^T.
inline void addProjectedInertia(const Transform& X, const Inertia& IA, const Vec3& Un, const Vec3& Uf, double Dinv,
                                Inertia& out) {
  const Vec3 gn = Un * Dinv, gf = Uf * Dinv;
  const double a00 = IA.A(0, 0) - gn[0] * Un[0], a01 = IA.A(0, 1) - gn[0] * Un[1], a11 = IA.A(1, 1) - gn[1] * Un[1];
  const Vec3 h0 = IA.H.row(0).transpose() - gn[0] * Uf, h1 = IA.H.row(1).transpose() - gn[1] * Uf;
  Mat3 Mb = IA.M;
  Mb.noalias() -= gf * Uf.transpose();
  const Vec3 e0 = X.E.row(0).transpose(), e1 = X.E.row(1).transpose();
  const Vec3 u0 = a00 * e0 + a01 * e1, u1 = a01 * e0 + a11 * e1;
  Mat3 A1;
  A1.noalias() = e0 * u0.transpose();
  A1.noalias() += e1 * u1.transpose();
  Mat3 P;                       // E^T Hb: only Hb's rows 0 and 1 are non-zero
  P.noalias() = e0 * h0.transpose();
  P.noalias() += e1 * h1.transpose();
  Mat3 H1, T, M1;
  H1.noalias() = P * X.E;
  T.noalias() = Mb * X.E;
  M1.noalias() = X.E.transpose() * T;
  addShiftedInertia(X.r, A1, H1, M1, out);
}

}  // namespace footmbs::aba
