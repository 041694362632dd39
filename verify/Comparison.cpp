#include "verify/Comparison.h"

#include <algorithm>

namespace footmbs::verify {

Json num(double x) {
  if (std::isfinite(x)) return Json(x);
  if (std::isnan(x)) return Json("NaN");
  return Json(x > 0 ? "Inf" : "-Inf");
}

std::string coordinateName(const Model& m, int v) {
  for (const Joint& j : m.joints) {
    if (v < j.v_index || v >= j.v_index + j.nv()) continue;
    if (j.nv() == 1) return j.name;
    static const char* comp[6] = {"wx", "wy", "wz", "vx", "vy", "vz"};
    return j.name + "." + comp[v - j.v_index];
  }
  return "?";
}

void Agreement::add(const DynamicsResult out[kEngines], double at) {
  for (int i = 0; i < m_.nv; ++i) {
    JointAgreement& ja = joints_[i];
    const double a = out[kAba].qddot[i];
    for (int e = 0; e < kEngines; ++e) {
      if (e == kSimbody && !haveSimbody_) continue;
      const double b = out[e].qddot[i];
      if (!std::isfinite(b)) {
        ja.non_finite[e] = true;
        continue;
      }
      if (std::abs(b) > ja.max_abs[e]) {
        ja.max_abs[e] = std::abs(b);
        if (e == kAba) ja.peak_at = at;
      }
      if (e == kAba) continue;
      const double d = std::abs(a - b);
      const double rel = std::isfinite(a) ? d / (1 + std::abs(a)) : INFINITY;
      ja.max_abs_diff[e] = std::max(ja.max_abs_diff[e], d);
      if (rel > ja.max_rel_diff[e] || std::isnan(rel)) {
        ja.max_rel_diff[e] = std::isnan(rel) ? INFINITY : rel;
        ja.worst_at[e] = at;
      }
    }
  }
}

bool Agreement::passes(double tolSimbody, double tolCrba) const {
  for (const JointAgreement& ja : joints_) {
    for (int e = 0; e < kEngines; ++e)
      if (ja.non_finite[e] && (e != kSimbody || haveSimbody_)) return false;
    if (!(ja.max_rel_diff[kCrba] <= tolCrba)) return false;
    if (haveSimbody_ && !(ja.max_rel_diff[kSimbody] <= tolSimbody)) return false;
  }
  return haveSimbody_;
}

double Agreement::worstRel(int e, int* coord) const {
  double w = 0;
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i)
    if (joints_[i].max_rel_diff[e] > w || (joints_[i].non_finite[e] && w < INFINITY)) {
      w = joints_[i].non_finite[e] ? INFINITY : joints_[i].max_rel_diff[e];
      if (coord) *coord = i;
    }
  return w;
}

double Agreement::maxAbsAccel(int* coord) const {
  double w = 0;
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i) {
    const double a = joints_[i].non_finite[kAba] ? INFINITY : joints_[i].max_abs[kAba];
    if (a > w) {
      w = a;
      if (coord) *coord = i;
    }
  }
  return w;
}

Json Agreement::toJson(double tolSimbody, double tolCrba) const {
  Json out = Json::object();
  for (int i = 0; i < m_.nv; ++i) {
    const JointAgreement& ja = joints_[i];
    Json j = Json::object();
    Json maxAbs = Json::object();
    for (int e = 0; e < kEngines; ++e)
      if (e != kSimbody || haveSimbody_) maxAbs[engineName(e)] = ja.non_finite[e] ? num(NAN) : num(ja.max_abs[e]);
    j["max_abs_qddot"] = maxAbs;
    j["peak_at"] = ja.peak_at;
    const double tol[kEngines] = {0, tolCrba, tolSimbody};
    for (int e : {kCrba, kSimbody}) {
      if (e == kSimbody && !haveSimbody_) continue;
      const bool bad = ja.non_finite[e] || ja.non_finite[kAba];
      j[std::string("aba_vs_") + engineName(e)] = {
          {"max_abs_diff", bad ? num(NAN) : num(ja.max_abs_diff[e])},
          {"max_rel_diff", bad ? num(NAN) : num(ja.max_rel_diff[e])},
          {"worst_at", ja.worst_at[e]},
          {"tolerance", tol[e]},
          {"pass", !bad && ja.max_rel_diff[e] <= tol[e]}};
    }
    out[coordinateName(m_, i)] = j;
  }
  return out;
}

}  // namespace footmbs::verify
