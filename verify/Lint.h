#pragma once
// Static model checks (`footmbs lint`, and the first stage of `footmbs verify`): what
// can be said about a model before any load is applied. Each check is relative to the
// model's own scales, because an absolute threshold (MuJoCo's 1e-15, Drake's Cholesky of
// D) lets the D ~ 1e-17 kg m^2 of a coaxial massless helper pass.
#include <vector>

#include "generator/model/Model.h"
#include "verify/Finding.h"
#include "verify/Settings.h"

namespace footmbs::loads {
struct StanceLoads;
}

namespace footmbs::verify {

// Per-joint hinge inertia analysis, kept for the report.
struct HingeRow {
  std::string joint;
  double D_min = 0;        // smallest D_i over the probed configurations, kg m^2
  double M_ii = 0;         // joint-space mass matrix diagonal at q = 0, kg m^2
  double ratio = 0;        // D_min / inertia scale
};

struct LintResult {
  std::vector<Finding> findings;
  std::vector<HingeRow> hinge;
  double inertia_scale = 0;     // max_i M_ii at q = 0, kg m^2
  double mass_condition = 0;    // condition number of M at q = 0 (Inf if singular)
  double total_mass = 0;
};

// modelInput: the model was read from a compiled model file, so findings point into
// that file; otherwise they point into the anatomy through the model's provenance.
LintResult lintModel(const Model& model, const Settings& settings, bool modelInput = false);
std::vector<Finding> lintLoads(const loads::StanceLoads& loads, const Model& model, const Settings& settings);

// Geometry helpers shared with fault isolation.
double distanceToBodyGeometry(const Body& body, const Vec3& p_BoX_B);
std::vector<int> childrenOf(const Model& model, int body);       // direct children
double subtreeMass(const Model& model, int body);
// The input pointer for a derived quantity of a body/joint/site, or "" if untracked.
std::string firstPointer(const std::map<std::string, std::vector<std::string>>& derived, const std::string& key);

}  // namespace footmbs::verify
