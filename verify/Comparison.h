#pragma once
// Running maxima of the differences between engines, per joint: the numbers behind every
// agreement table. The metric is the engines issue's: |a - b| / (1 + |a|), with a the ABA.
#include <cmath>
#include <string>
#include <vector>

#include "generator/common/Json.h"
#include "verify/EngineSet.h"

namespace footmbs::verify {

struct JointAgreement {
  double max_abs[kEngines] = {0, 0, 0};     // max |q''| per engine
  double max_abs_diff[kEngines] = {0, 0, 0};   // vs the ABA (index kAba unused)
  double max_rel_diff[kEngines] = {0, 0, 0};   // |a - b| / (1 + |a|)
  double worst_at[kEngines] = {0, 0, 0};       // sample position (percent or state index) of the max rel diff
  double peak_at = 0;                           // where the ABA's |q''| peaks
  bool non_finite[kEngines] = {false, false, false};
};

class Agreement {
public:
  Agreement(const Model& m, bool haveSimbody) : m_(m), joints_(m.nv), haveSimbody_(haveSimbody) {}

  // Adds one evaluation at position `at`.
  void add(const DynamicsResult out[kEngines], double at);

  bool passes(double tolSimbody, double tolCrba) const;
  const std::vector<JointAgreement>& joints() const { return joints_; }
  // Largest relative difference over joints for engine e, and the coordinate index.
  double worstRel(int e, int* coord = nullptr) const;
  double maxAbsAccel(int* coord = nullptr) const;
  Json toJson(double tolSimbody, double tolCrba) const;

private:
  const Model& m_;
  std::vector<JointAgreement> joints_;
  bool haveSimbody_;
};

// Name of mobility (coordinate) i: the joint name, with a component suffix for a free joint.
std::string coordinateName(const Model& m, int vIndex);

// JSON cannot hold NaN or Inf: they become strings so that results stay valid JSON and
// the fault stays visible.
Json num(double x);

}  // namespace footmbs::verify
