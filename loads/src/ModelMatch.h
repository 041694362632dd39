#pragma once
// Loads name joints and sites by name; a model that lacks one of them would silently
// ignore its curve. This check makes that an input error at the curve's pointer.
#include "generator/model/Model.h"
#include "loads/src/StanceLoads.h"

namespace footmbs::loads {

// Throws InputError(loads file, curve pointer, name, rule) for an angle or torque curve
// of a joint the model does not have (or that is not revolute), and for a force or
// penetration curve of a site the model does not have. Model joints without a curve are
// allowed (they stay at angle 0).
void checkAgainstModel(const StanceLoads& loads, const Model& model);

}  // namespace footmbs::loads
