#pragma once
// Energy checks: the power balance at stance samples, and a passive forward simulation
// in which every engine's q'' goes through the same integrator, with Simbody's own
// integrator as an independent reference.
#include "generator/common/Json.h"
#include "verify/EngineSet.h"
#include "verify/Settings.h"

namespace footmbs::verify {

// One fixed-step RK4 step of engine e's dynamics under a frozen loading.
void rk4Step(EngineSet& es, int engine, const Loading& l, double h, State& s);

// Total mechanical energy T + V of engine e at a state.
double totalEnergy(EngineSet& es, int engine, const State& s, const Loading& l);

// Power of the non-conservative loads (torques, station forces, tissue, dampers, base
// wrench) at a state, from the ABA's kinematics.
double appliedPower(EngineSet& es, const State& s, const Loading& l);

struct PowerBalance {
  double max_rel_residual[kEngines] = {0, 0, 0};
  double worst_at[kEngines] = {0, 0, 0};
};
// |dE/dt - P| / max(|P|, |dE/dt|, floor) at one state, for engine e; dE/dt by a central
// difference of the engine's own trajectory.
double powerResidual(EngineSet& es, int engine, const State& s, const Loading& l, double h, double floor);

// The passive simulation: gravity only, no springs, from `s0` at rest.
Json passiveSimulation(EngineSet& es, const State& s0, const Settings& settings, bool* ok, std::string* why);

}  // namespace footmbs::verify
