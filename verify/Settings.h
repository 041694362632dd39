#pragma once
// Every knob of a verification run. All are recorded in results.json so that a run can
// be repeated exactly; the defaults are what `footmbs verify` uses without options.
#include <cstdint>

#include "generator/common/Json.h"

namespace footmbs::verify {

struct Settings {
  int samples = 1000;              // stance samples, 0 % .. 100 % inclusive
  int random_states = 10000;       // random states over the whole configuration space
  std::uint64_t seed = 1;          // of the random states (std::mt19937_64)
  double accel_bound = 1e4;        // rad/s^2: above this an acceleration is implausible
  // Cross-engine tolerances (the engines issue): |a - b| <= tol * (1 + |a|).
  double tol_simbody = 1e-9;       // ABA vs Simbody
  double tol_crba = 1e-10;         // ABA vs M^-1 (tau - h)
  double tol_energy = 1e-12;       // relative, T and V between engines
  // Static checks.
  double hinge_rel = 1e-9;         // D_i below this fraction of the model's inertia scale is singular
  double massless_rel = 1e-6;      // body mass below this fraction of the total is near-massless
  double triangle_rel = 1e-9;      // relative slack of the triangle inequality
  double cond_max = 1e10;          // condition number of M above this is a fault
  double axis_disagree_deg = 30;   // averaged estimates further apart than this are suspect
  double site_distance = 0.03;     // m: a contact site further than this from its body's geometry
  double min_size = 0.002, max_size = 0.30;   // m: plausible part dimensions for a foot
  // Energy.
  double sim_duration = 1.0;       // s, passive forward simulation (gravity only)
  double sim_step = 1e-3;          // s, fixed-step RK4
  double energy_drift_rel = 1e-6;  // relative energy drift allowed over the simulation
  double power_step = 1e-5;        // s, central difference step of the power balance
  double power_rel = 1e-6;         // relative power-balance residual allowed

  Json toJson() const;
};

}  // namespace footmbs::verify
