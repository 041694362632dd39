#pragma once
// Scott & Winter's (1993) plantar tissue law, shared by every engine because it is part
// of the model's physics, not of any engine's kinematics: each engine computes the
// site's penetration and its rate from its own kinematics and passes them here.
//
//   F = j eps^k + sign(deps/dt) l eps^m |deps/dt|^n,   eps = delta / thickness
//
// The thesis prints the damper as l eps^m |deps/dt|^n; taken literally that term pushes
// the foot out of the ground during unloading too, which injects energy. We give the
// damper the sign of the strain rate so that it always dissipates. The tissue pushes
// only (no adhesion), so the total is clamped at zero; above eps_max = 1 (tissue fully
// compressed) the strain is held at 1 so the power law cannot blow up.
#include <algorithm>
#include <cmath>

#include "generator/model/Model.h"

namespace footmbs {

// Normal force (N, >= 0) pushing the body out of the ground, given the penetration
// delta (m, > 0 into the ground) and its rate (m/s).
inline double tissueForce(const ContactSite& s, double delta, double deltaRate) {
  if (!(delta > 0)) return 0.0;
  const double eps = std::min(delta / s.thickness, 1.0);
  const double epsRate = deltaRate / s.thickness;
  const double spring = s.j * std::pow(eps, s.k);
  const double damper = (epsRate >= 0 ? 1.0 : -1.0) * s.l * std::pow(eps, s.m) * std::pow(std::abs(epsRate), s.n);
  return std::max(0.0, spring + damper);
}

}  // namespace footmbs
