#pragma once
// OpenSim walking data (.mot) to stance loads: angles of the ankle (TC), subtalar (TCN)
// and MTP (MP) joints from inverse kinematics, and the vertical ground reaction force
// spread over the 7 contact sites.
//
// Stance phases: maximal intervals in which the vertical force (lab Y, up) exceeds the
// threshold, with both crossings inside the data (crossing times interpolated linearly
// between samples). Intervals shorter than kMinImportStance are flicker around the
// threshold, not stances. A stance is usable when the IK file covers it.
//
// Spreading the force (the "COP rule"): the centre of pressure (COP) is expressed
// relative to the foot as its progression along the walking direction since heel strike,
//   u(t) = d (p_x(t) - p_x(t0)) + v_belt (t - t0),
// where d = +-1 is the walking direction along lab X (the sign of the propulsive
// horizontal force in the second half of stance) and v_belt the belt speed. On a treadmill
// the foot rides backwards on the belt; from heel-off on the COP stays under the
// metatarsal heads, which move with the belt, so v_belt is the lab COP's backward speed
// over 55-85 % of stance (least squares; 0 when the COP moves forward there, as
// over ground). s = u / u(t1) in [0, 1] is the COP's fraction of its heel-to-toe-off
// travel. The force is split by the lever rule between three stations along the foot:
// the heel (TCN) at s = 0, the metatarsal heads at s = kMetatarsalHeadFraction and the
// first toe (MP) at s = 1. That keeps the total force and the COP position along the
// foot. The metatarsal-head share goes to 1T-5T and 2T in proportion to the peak forces
// of thesis Table 4.5.1 (medio-lateral COP is not used).
#include <string>
#include <vector>

#include "loads/src/StanceLoads.h"

namespace footmbs::loads {

constexpr double kMinImportStance = 0.1;           // s
constexpr double kMetatarsalHeadFraction = 0.7;    // of the COP's heel-to-toe-off travel

struct MotImportOptions {
  char side = 'r';           // 'r' or 'l'
  double threshold_N = 20;   // vertical force that means contact
  int stance = 1;            // 1-based among the usable stances
  int points = 101;          // support points per output curve, uniform in %
};

struct StancePhase {
  double t0 = 0, t1 = 0;     // heel strike, toe-off, s
  bool usable = false;       // covered by the IK data
};

struct MotImportResult {
  StanceLoads loads;                  // SI; angles written back in deg
  std::vector<StancePhase> phases;    // every complete stance in the GRF file
  int chosen = -1;                    // index into phases
  double walking_direction = 1, belt_speed = 0, cop_travel = 0;  // -, m/s, m (relative to the foot)
  std::string report;                 // lines for the user: phases, ranges, peaks
};

// Complete stance phases (rise and fall both inside the data).
std::vector<StancePhase> detectStances(const std::vector<double>& t, const std::vector<double>& f, double threshold);

// Throws InputError naming the file and line for anything it cannot use.
MotImportResult importMot(const std::string& ikPath, const std::string& grfPath, const MotImportOptions& opt);

}  // namespace footmbs::loads
