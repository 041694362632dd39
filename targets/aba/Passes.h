#pragma once
// Pieces shared by the ABA and its RNEA (internal to targets/aba).
#include "targets/aba/AbaModel.h"
#include "targets/aba/EnergyTerms.h"
#include "targets/aba/Kinematics.h"
#include "targets/common/Loading.h"

namespace footmbs::aba {

// Throws std::invalid_argument if the state (and loading, if given) does not fit.
void checkInputs(const AbaModel& model, const State& state, const Loading* loading);

// out = makeResult(model) unless it is already sized for the model.
void sizeResult(const AbaModel& model, DynamicsResult& out);

}  // namespace footmbs::aba
