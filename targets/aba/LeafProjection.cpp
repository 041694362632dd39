#include "targets/aba/LeafProjection.h"

#include <cmath>

#include "targets/aba/AbaModel.h"

namespace footmbs::aba {

bool projectLeaf(const EngineBody& eb, LeafProjection& out) {
  if (!eb.leaf || eb.type != Mobility::Revolute || eb.degenerate) return false;
  const RigidInertia& I = eb.I;
  out.D = I.Io(2, 2);
  if (!(out.D > 0) || !std::isfinite(out.D)) return false;
  out.Dinv = 1.0 / out.D;
  Inertia Ia;
  Ia.setRigid(I);
  Ia.axisColumn(out.Un, out.Uf);  // U, read as the general step reads it
  const double U[6] = {out.Un.x(), out.Un.y(), out.Un.z(), out.Uf.x(), out.Uf.y(), out.Uf.z()};
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      Ia.A[sym(i, j)] -= U[i] * U[j] * out.Dinv;
      Ia.M[sym(i, j)] -= U[3 + i] * U[3 + j] * out.Dinv;
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Ia.H[3 * i + j] -= U[i] * U[3 + j] * out.Dinv;

  // The coefficients by a discrete Fourier transform of X^T Ia X and X^T U over eight
  // angles, exact for polynomials of degree 2 (aliasing starts at degree 6).
  constexpr int kSamples = 8;
  double* K[5][3];
  for (int n = 0; n < 3; ++n) out.Wn[n] = out.Wf[n] = Vec3::Zero();
  for (int n = 0; n < 5; ++n) {
    out.K[n] = Inertia{};
    K[n][0] = out.K[n].A, K[n][1] = out.K[n].H, K[n][2] = out.K[n].M;
  }
  for (int k = 0; k < kSamples; ++k) {
    const double q = 2 * M_PI * k / kSamples;
    Transform X;
    jointRotation(eb.E_J, std::cos(q), std::sin(q), X.E);
    X.r = eb.r;
    Inertia C;
    addTransformedInertia(X, Ia, C);
    const double w[5] = {1.0 / kSamples, 2 * std::cos(q) / kSamples, 2 * std::sin(q) / kSamples,
                         2 * std::cos(2 * q) / kSamples, 2 * std::sin(2 * q) / kSamples};
    Vec3 XUn, XUf;
    X.applyTransposeForce(out.Un, out.Uf, XUn, XUf);
    for (int n = 0; n < 3; ++n) {
      out.Wn[n] += w[n] * XUn;
      out.Wf[n] += w[n] * XUf;
    }
    const double* Cp[3] = {C.A, C.H, C.M};
    const int len[3] = {6, 9, 6};
    for (int n = 0; n < 5; ++n)
      for (int b = 0; b < 3; ++b)
        for (int e = 0; e < len[b]; ++e) K[n][b][e] += w[n] * Cp[b][e];
  }
  for (const Inertia& Kn : out.K)
    if (!Kn.matrix().allFinite()) return false;
  for (int n = 0; n < 3; ++n)
    if (!out.Wn[n].allFinite() || !out.Wf[n].allFinite()) return false;
  return true;
}

}  // namespace footmbs::aba
