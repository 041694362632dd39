#pragma once
// Small geometric facts about a model that several stages state: the angle between two
// directions and the principal moments of an inertia.
#include "generator/model/Model.h"

namespace footmbs {

// Angle between two directions, rad, from atan2(|a x b|, a . b): accurate for the small
// angles between axis estimates, where acos of the dot product is not.
double angleBetween(const Vec3& a, const Vec3& b);

// Principal moments of a symmetric inertia matrix, ascending.
Vec3 principalMoments(const Mat3& I);

// Distance of point p from the line through `on` with direction `dir` (not necessarily
// unit; 0 length gives the distance to `on`).
double distanceToLine(const Vec3& p, const Vec3& on, const Vec3& dir);

}  // namespace footmbs
