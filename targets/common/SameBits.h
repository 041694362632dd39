#pragma once
// Whether two vectors hold the same doubles bit for bit (NaNs and signed zeros
// included): the test for reusing work done on one state for another, where equal
// values with different bits (0 and -0) could still give different results.
#include <Eigen/Core>
#include <cstring>

namespace footmbs {

inline bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  // An empty vector's data() may be null, which memcmp must not be given.
  return a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace footmbs
