// The ABA's inline sin/cos (targets/aba/SinCos.h) against libm: the engine's rotations
// are only as good as these two numbers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "targets/aba/SinCos.h"

using footmbs::aba::sinCos;
using footmbs::aba::sinCosBatch;

namespace {

// Largest absolute difference from std::sin/std::cos over the angles, in units of 2^-52.
double worstError(const std::vector<double>& angles) {
  double worst = 0;
  for (double q : angles) {
    double s, c;
    sinCos(q, s, c);
    worst = std::max({worst, std::abs(s - std::sin(q)), std::abs(c - std::cos(q))});
  }
  return worst / std::numeric_limits<double>::epsilon();
}

// The same through the batch form: the same numbers as the scalar form, one by one.
bool batchMatchesScalar(const std::vector<double>& angles) {
  std::vector<double> s(angles.size()), c(angles.size());
  sinCosBatch(angles.data(), static_cast<int>(angles.size()), s.data(), c.data());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    double si, ci;
    sinCos(angles[i], si, ci);
    // NaN compares unequal to itself: both must then be NaN.
    if (!(s[i] == si || (std::isnan(s[i]) && std::isnan(si)))) return false;
    if (!(c[i] == ci || (std::isnan(c[i]) && std::isnan(ci)))) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("sinCos matches libm to an ulp or two over joint angles and beyond") {
  std::vector<double> angles;
  for (int i = -40000; i <= 40000; ++i) angles.push_back(i * 1e-4);  // +-4 rad, dense
  // Each side of every quadrant edge k pi/4 up to |k| = 64, where the reduction switches.
  for (int k = -64; k <= 64; ++k)
    for (double d : {-1e-9, -1e-15, 0.0, 1e-15, 1e-9}) angles.push_back(k * M_PI / 4 + d);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> wide(-1e6, 1e6);
  for (int i = 0; i < 20000; ++i) angles.push_back(wide(rng));
  CHECK(worstError(angles) <= 1.0);
  CHECK(batchMatchesScalar(angles));
}

TEST_CASE("sinCos keeps s^2 + c^2 = 1 and the signs of the quadrant") {
  for (double q = -10; q <= 10; q += 0.37) {
    double s, c;
    sinCos(q, s, c);
    CHECK(std::abs(s * s + c * c - 1) <= 4 * std::numeric_limits<double>::epsilon());
    CHECK((s >= 0) == (std::sin(q) >= 0));
    CHECK((c >= 0) == (std::cos(q) >= 0));
  }
}

TEST_CASE("sinCos falls back to libm for huge and non-finite angles") {
  for (double q : {1e6, -3e7, 1e300}) {
    double s, c;
    sinCos(q, s, c);
    CHECK(s == std::sin(q));
    CHECK(c == std::cos(q));
  }
  double s, c;
  sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
  sinCos(std::numeric_limits<double>::infinity(), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
  // In a batch, the out-of-range angles among ordinary ones.
  CHECK(batchMatchesScalar({0.5, 1e6, std::numeric_limits<double>::quiet_NaN(), -2.0, -1e300,
                            std::numeric_limits<double>::infinity(), 3.0}));
}
