#pragma once
// States over the whole configuration space, to catch what the gait curves never visit.
#include <random>

#include "targets/common/Loading.h"

namespace footmbs::verify {

// q in +-pi (unit quaternion for a free joint), q' in +-10 rad/s, tau in +-5 N m, up to
// three station forces of up to 1000 N at points within 5 cm of a body's centre of mass,
// the model's gravity.
void randomStateAndLoading(const Model& m, std::mt19937_64& rng, State& s, Loading& l);

}  // namespace footmbs::verify
