#include "generator/model/Geometry.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace footmbs {

double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

Vec3 principalMoments(const Mat3& I) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(I, Eigen::EigenvaluesOnly);
  return eig.eigenvalues();
}

double distanceToLine(const Vec3& p, const Vec3& on, const Vec3& dir) {
  const double n = dir.norm();
  if (!(n > 0)) return (p - on).norm();
  return (p - on).cross(dir).norm() / n;
}

}  // namespace footmbs
