#include "verify/Lint.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "loads/src/StanceLoads.h"
#include "targets/aba/Aba.h"
#include "targets/crba/Crba.h"

namespace footmbs::verify {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// Where a finding points: into the anatomy file (through the model's provenance) when
// the model was compiled from one, else into the compiled model file itself.
struct Locator {
  const Model& m;
  bool modelInput;
  const char* input() const { return modelInput ? "model" : "anatomy"; }
  static std::string pick(const std::map<std::string, std::vector<std::string>>& d, const std::string& key,
                          const std::string& prefer) {
    auto it = d.find(key);
    if (it == d.end() || it->second.empty()) return "";
    if (!prefer.empty())
      for (const std::string& p : it->second)
        if (p.find(prefer) != std::string::npos) return p;
    return it->second.front();
  }
  std::string body(const Body& b, const std::string& field, const std::string& prefer = "") const {
    if (modelInput) return "/bodies/" + std::to_string(&b - &m.bodies[0]) + "/" + field;
    return pick(b.derived_from, field, prefer);
  }
  std::string joint(const Joint& j, const std::string& field, const std::string& prefer = "") const {
    if (modelInput) return "/joints/" + std::to_string(&j - &m.joints[0]) + "/" + field;
    return pick(j.derived_from, field, prefer);
  }
  std::string site(const ContactSite& c, const std::string& field, const std::string& prefer = "") const {
    if (modelInput) return "/sites/" + std::to_string(&c - &m.sites[0]) + "/" + field;
    return pick(c.derived_from, field, prefer);
  }
};

Vec3 principalMoments(const Mat3& I) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(I, Eigen::EigenvaluesOnly);
  return es.eigenvalues();  // ascending
}

bool isAncestor(const Model& m, int ancestor, int body) {
  for (int b = body; b != kGround; b = m.joints[m.bodies[b].parent_joint].parent)
    if (b == ancestor) return true;
  return false;
}

// Joint point and axis in G at q = 0 (all bodies have identity orientation there).
void jointLineAtZero(const Model& m, const std::vector<Vec3>& p_GoBo_G, const Joint& j, Vec3& p_GoJo_G, Vec3& axis_G) {
  p_GoJo_G = (j.parent == kGround ? Vec3::Zero() : p_GoBo_G[j.parent]) + j.p_PoJo_P;
  axis_G = j.axis_P;
}

void checkInertias(const Model& m, const Locator& loc, const Settings& s, double totalMass, LintResult& r) {
  for (const Body& b : m.bodies) {
    const Vec3 lam = principalMoments(b.I_Bcm_B);
    const double scale = std::max(lam.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
    const std::string ptr = loc.body(b, "I_Bcm_B", "/inertia");
    if (lam[0] < -s.triangle_rel * scale) {
      Finding f{"negative-inertia", Severity::Error, m.joints[b.parent_joint].name, b.name, "", ptr, loc.input()};
      f.message = "body " + b.name + " has a negative principal moment of inertia (" + fmt(lam[0]) + " kg m^2)";
      f.cause = "a sign error or a wrong parallel-axis shift in the input inertia";
      f.fix = "check the sign and the reference point of the inertia at " + (ptr.empty() ? "the body's parts" : ptr);
      f.evidence = {{"I1", lam[0]}, {"I2", lam[1]}, {"I3", lam[2]}};
      r.findings.push_back(f);
    } else if (lam[0] + lam[1] < lam[2] * (1 - s.triangle_rel)) {
      Finding f{"inertia-triangle-inequality", Severity::Error, m.joints[b.parent_joint].name, b.name, "", ptr, loc.input()};
      f.message = "body " + b.name + ": principal moments " + fmt(lam[0]) + " + " + fmt(lam[1]) + " < " + fmt(lam[2]) +
                  " kg m^2 violate the triangle inequality, so no real mass distribution has this inertia";
      f.cause = "an inertia component mistyped, or moments taken about different points";
      f.fix = "re-derive the inertia from the part's geometry, or correct the entered components";
      f.evidence = {{"I1", lam[0]}, {"I2", lam[1]}, {"I3", lam[2]}, {"slack", lam[0] + lam[1] - lam[2]}};
      r.findings.push_back(f);
    }
    // A unit slip in an inertia shows as a radius of gyration no foot bone can have.
    if (b.mass > s.massless_rel * totalMass && lam[2] > 0) {
      const double k = std::sqrt(lam[2] / b.mass);
      if (k > s.max_size || k < s.min_size / 10) {
        Finding f{"unit-slip", Severity::Error, m.joints[b.parent_joint].name, b.name, "", ptr, loc.input()};
        f.message = "body " + b.name + " has a radius of gyration of " + fmt(k) + " m (" + fmt(k / 0.03) +
                    " times a typical foot bone's 3 cm)";
        f.cause = k > s.max_size ? "an inertia entered in kg cm^2 (or g, mm) but declared as kg m^2"
                                 : "an inertia entered in kg m^2 but declared in a smaller unit";
        f.fix = "check the declared unit of the inertia at " + (ptr.empty() ? "the body's parts" : ptr);
        f.evidence = {{"radius_of_gyration", k}, {"I3", lam[2]}, {"mass", b.mass}};
        r.findings.push_back(f);
      }
    }
  }
}

void checkMasses(const Model& m, const Locator& loc, const Settings& s, double totalMass, LintResult& r) {
  for (std::size_t bi = 0; bi < m.bodies.size(); ++bi) {
    const Body& b = m.bodies[bi];
    const Joint& pj = m.joints[b.parent_joint];
    if (pj.type == JointType::Weld && pj.parent == kGround) continue;  // the fixed base may be massless
    if (b.mass > s.massless_rel * totalMass) continue;
    const double sub = subtreeMass(m, static_cast<int>(bi));
    const bool terminal = sub <= s.massless_rel * totalMass;
    Finding f{b.mass == 0 ? "massless-body" : "near-massless-body",
              terminal && pj.type != JointType::Weld ? Severity::Error : Severity::Warning,
              pj.name, b.name, "", loc.body(b, "mass", "/segments/"), loc.input()};
    f.message = "body " + b.name + " has mass " + fmt(b.mass) + " kg (" + fmt(b.mass / totalMass) + " of the model)" +
                (terminal ? " and so has its whole subtree: nothing resists motion about joint " + pj.name
                          : "; its subtree carries " + fmt(sub) + " kg");
    f.cause = terminal ? "a moving segment with no mass: its hinge inertia is zero and any load on it gives an unbounded acceleration"
                       : "a massless connector segment (as the thesis's helpers); harmless only while its joint is not coaxial with the next";
    f.fix = terminal ? "give the segment its mass (a part or a mass-block share), or weld it to its parent"
                     : "weld it and let the compiler fuse it into its parent";
    f.evidence = {{"mass", b.mass}, {"subtree_mass", sub}, {"total_mass", totalMass}};
    r.findings.push_back(f);
  }
}

// For a singular hinge: which body or joint makes D vanish, and which input made it.
void explainSingularHinge(const Model& m, const Locator& loc, int ji, const Settings& s, double totalMass, Finding& f) {
  const Joint& j = m.joints[ji];
  const int c = j.child;
  const double sub = subtreeMass(m, c);
  f.body = m.bodies[c].name;
  if (j.degenerate_axis || j.axis_P.norm() == 0) {
    f.cause = "joint " + j.name + " has a zero axis: its motion subspace S is zero, so D = S^T I^A S = 0";
    f.fix = "give joint " + j.name + " a real axis, or make it a weld";
    f.pointer = loc.joint(j, "axis_P");
    return;
  }
  if (sub <= s.massless_rel * totalMass) {
    f.cause = "the subtree of " + m.bodies[c].name + " carried by joint " + j.name + " is massless (" + fmt(sub) + " kg)";
    f.fix = "give " + m.bodies[c].name + " its mass or weld joint " + j.name;
    f.pointer = loc.body(m.bodies[c], "mass", "/segments/");
    return;
  }
  // Otherwise look for a descendant revolute on the same line reached through massless
  // bodies: its articulation removes exactly the inertia this joint would move.
  const auto p_GoBo_G = m.bodyOriginsAtZero();
  Vec3 pi, ai;
  jointLineAtZero(m, p_GoBo_G, j, pi, ai);
  for (std::size_t k = 0; k < m.joints.size(); ++k) {
    const Joint& jk = m.joints[k];
    if (static_cast<int>(k) == ji || jk.type != JointType::Revolute || jk.parent == kGround) continue;
    if (!isAncestor(m, c, jk.parent)) continue;
    bool masslessPath = true;
    for (int b = jk.parent; b != j.parent; b = m.joints[m.bodies[b].parent_joint].parent)
      if (m.bodies[b].mass > s.massless_rel * totalMass) masslessPath = false;
    Vec3 pk, ak;
    jointLineAtZero(m, p_GoBo_G, jk, pk, ak);
    const bool parallel = ai.cross(ak).norm() < 1e-6;
    const double off = (pk - pi).cross(ai).norm();
    if (masslessPath && parallel && off < 1e-6) {
      f.cause = "joint " + j.name + " is coaxial with joint " + jk.name + " and only massless bodies lie between them (" +
                m.bodies[c].name + "): both turn the same subtree about the same line, so D of " + j.name +
                " is zero up to rounding";
      f.fix = "weld the massless body " + m.bodies[c].name + " (or give joint " + j.name + " its own axis)";
      f.pointer = loc.joint(j, "axis_P");
      f.evidence["coaxial_with_" + jk.name] = 1;
      return;
    }
  }
  f.cause = "the articulated inertia of " + m.bodies[c].name + " about the axis of " + j.name + " is negligible";
  f.fix = "check the masses and inertias of the subtree of " + m.bodies[c].name;
  f.pointer = loc.body(m.bodies[c], "I_Bcm_B");
}

void checkHingeAndConditioning(const Model& m, const Locator& loc, const Settings& s, double totalMass, LintResult& r) {
  aba::AbaModel am(m);
  aba::AbaData ad(am);
  DynamicsResult out = aba::makeResult(am);
  State st = State::zero(m);
  Loading none;
  none.gravity_G = Vec3::Zero();
  none.joint_springs = false;

  Eigen::MatrixXd M(m.nv, m.nv);
  crba::CrbaData cd(m);
  crba::massMatrix(m, cd, st, M);
  r.inertia_scale = m.nv > 0 ? M.diagonal().cwiseAbs().maxCoeff() : 0;

  // D depends on the configuration; probe q = 0 and a fixed set of random poses.
  std::vector<double> Dmin(m.joints.size(), kInf);
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int probe = 0; probe < 17; ++probe) {
    if (probe > 0)
      for (const Joint& j : m.joints)
        if (j.type == JointType::Revolute) st.q[j.q_index] = angle(rng);
    aba::forwardDynamics(am, ad, st, none, out);
    for (std::size_t j = 0; j < m.joints.size(); ++j) {
      const double D = out.hinge_inertia.size() ? out.hinge_inertia[j] : std::nan("");
      if (m.joints[j].type != JointType::Revolute) continue;
      if (!std::isfinite(D)) Dmin[j] = std::min(Dmin[j], D == D ? D : -kInf);
      else Dmin[j] = std::min(Dmin[j], std::abs(D));
    }
  }
  // A joint whose own D is fine can still come out non-finite when a descendant's D is
  // zero: the inward pass divides by it. Such joints are victims, not causes.
  auto singularDescendant = [&](std::size_t j) -> int {
    for (std::size_t k = 0; k < m.joints.size(); ++k) {
      const Joint& jk = m.joints[k];
      if (k == j || jk.type != JointType::Revolute || jk.parent == kGround) continue;
      if (!isAncestor(m, m.joints[j].child, jk.parent)) continue;
      if (std::isfinite(Dmin[k]) && Dmin[k] <= s.hinge_rel * r.inertia_scale) return static_cast<int>(k);
    }
    return -1;
  };
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const Joint& jt = m.joints[j];
    if (jt.type != JointType::Revolute) continue;
    HingeRow row{jt.name, Dmin[j], M(jt.v_index, jt.v_index), Dmin[j] / r.inertia_scale};
    r.hinge.push_back(row);
    if (std::isfinite(Dmin[j]) && Dmin[j] > s.hinge_rel * r.inertia_scale) continue;
    Finding f{"singular-hinge-inertia", Severity::Error, jt.name, "", "", "", loc.input()};
    f.message = "joint " + jt.name + " has hinge inertia D = " + fmt(Dmin[j]) + " kg m^2, " + fmt(row.ratio) +
                " of the model's inertia scale " + fmt(r.inertia_scale) + " kg m^2: any load gives q'' ~ load / D";
    f.evidence = {{"D", Dmin[j]}, {"inertia_scale", r.inertia_scale}, {"ratio", row.ratio}, {"M_ii", row.M_ii}};
    const int victimOf = std::isfinite(Dmin[j]) ? -1 : singularDescendant(j);
    if (victimOf >= 0) {
      const Joint& root = m.joints[victimOf];
      f.body = m.bodies[root.child].name;
      f.cause = "not its own fault: the hinge inertia of descendant joint " + root.name + " is " + fmt(Dmin[victimOf]) +
                " and the inward pass divides by it, which poisons every articulated inertia above it";
      f.fix = "mend joint " + root.name + " (see its finding)";
      f.pointer = loc.joint(root, "axis_P");
      f.evidence["caused_by_" + root.name] = 1;
    } else {
      explainSingularHinge(m, loc, static_cast<int>(j), s, totalMass, f);
      f.evidence["root_cause"] = 1;
    }
    r.findings.push_back(f);
  }

  if (m.nv > 0) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M, Eigen::EigenvaluesOnly);
    const double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
    r.mass_condition = lo > 0 ? hi / lo : kInf;
    if (!(r.mass_condition <= s.cond_max)) {
      Finding f{"ill-conditioned-mass-matrix", Severity::Error, "", "", "", "", loc.input()};
      f.message = "the joint-space mass matrix at q = 0 has condition number " + fmt(r.mass_condition) +
                  " (eigenvalues " + fmt(lo) + " .. " + fmt(hi) + " kg m^2)";
      f.cause = "some combination of joint motions moves (almost) no mass";
      f.fix = "see the singular-hinge-inertia and massless-body findings for the joint and body";
      f.evidence = {{"condition", r.mass_condition}, {"lambda_min", lo}, {"lambda_max", hi}};
      r.findings.push_back(f);
    }
  }
}

void checkAxes(const Model& m, const Locator& loc, const Settings& s, double totalMass, LintResult& r) {
  const auto p_GoBo_G = m.bodyOriginsAtZero();
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    const Joint& j = m.joints[i];
    if (j.type != JointType::Revolute) continue;
    if (j.degenerate_axis || j.axis_P.norm() < 0.5) {
      Finding f{"zero-axis", Severity::Error, j.name, m.bodies[j.child].name, "", loc.joint(j, "axis_P"),
                loc.input()};
      f.message = "joint " + j.name + " has an axis of length " + fmt(j.axis_P.norm());
      f.cause = "a revolute joint without a direction: it moves nothing and its hinge inertia is zero";
      f.fix = "give the joint an axis, or make it a weld";
      f.evidence = {{"axis_length", j.axis_P.norm()}};
      r.findings.push_back(f);
    }
    if (j.estimates.size() >= 2) {
      const double deg = j.estimate_angle * 180.0 / M_PI;
      if (deg > s.axis_disagree_deg) {
        Finding f{"axis-estimates-disagree", Severity::Error, j.name, "", "", loc.joint(j, "axis_P"),
                  loc.input()};
        f.message = "the " + std::to_string(j.estimates.size()) + " estimates averaged into the axis of " + j.name +
                    " are " + fmt(deg) + " deg apart (allowed " + fmt(s.axis_disagree_deg) + " deg)";
        f.cause = "one estimate is in another frame, has a sign or component slip, or describes another axis";
        f.fix = "compare the estimates' sources and re-measure the outlier";
        f.evidence = {{"angle_deg", deg}};
        r.findings.push_back(f);
      }
    }
    // Joints whose motions coincide: an ancestor revolute on the same line reached
    // through massless bodies only.
    if (j.parent == kGround) continue;
    Vec3 pj, aj;
    jointLineAtZero(m, p_GoBo_G, j, pj, aj);
    for (std::size_t k = 0; k < m.joints.size(); ++k) {
      const Joint& a = m.joints[k];
      if (k == i || a.type != JointType::Revolute || !isAncestor(m, a.child, j.parent)) continue;
      bool massless = true;
      for (int b = j.parent; b != a.parent; b = m.joints[m.bodies[b].parent_joint].parent)
        if (m.bodies[b].mass > s.massless_rel * totalMass) massless = false;
      if (!massless) continue;
      Vec3 pa, aa;
      jointLineAtZero(m, p_GoBo_G, a, pa, aa);
      if (aa.norm() < 0.5 || aj.norm() < 0.5) continue;
      if (aa.cross(aj).norm() < 1e-6 && (pj - pa).cross(aa).norm() < 1e-6) {
        Finding f{"coaxial-joints", Severity::Error, a.name, m.bodies[a.child].name, "", loc.joint(a, "axis_P"),
                  loc.input()};
        f.message = "joints " + a.name + " and " + j.name + " turn about the same line and only massless bodies lie between them: their motions coincide";
        f.cause = "a massless connector segment jointed about the same axis as the next joint";
        f.fix = "weld " + m.bodies[a.child].name + " to its parent, or give joint " + a.name + " its own axis";
        f.evidence = {{"angle_between_axes", std::asin(std::min(1.0, aa.cross(aj).norm()))}, {"line_offset", (pj - pa).cross(aa).norm()}};
        r.findings.push_back(f);
      }
    }
  }
}

void checkSizesAndSites(const Model& m, const Locator& loc, const Settings& s, LintResult& r) {
  for (const Body& b : m.bodies) {
    for (std::size_t p = 0; p < b.parts.size(); ++p) {
      const Part& part = b.parts[p];
      if (part.kind == "point_mass") continue;
      const int dims = part.kind == "hollow_cylinder" ? 2 : 3;   // cylinder: length, r_outer (r_inner may be small)
      for (int d = 0; d < dims; ++d) {
        const double x = part.size[d] * (part.kind == "hollow_cylinder" && d == 1 ? 2.0 : 1.0);
        if (x >= s.min_size && x <= s.max_size) continue;
        const char* names[3] = {"length", part.kind == "hollow_cylinder" ? "outer diameter" : "width", "height"};
        const char* fields[3] = {"/length", part.kind == "hollow_cylinder" ? "/outer_radius" : "/width", "/height"};
        Finding f{"unit-slip", Severity::Error, m.joints[b.parent_joint].name, b.name, "",
                  loc.modelInput ? loc.body(b, "parts/" + std::to_string(p) + "/size") : loc.body(b, "I_Bcm_B", fields[d]),
                  loc.input()};
        f.message = "part \"" + part.name + "\" of " + b.name + " has " + names[d] + " " + fmt(x) + " m, outside the " +
                    fmt(s.min_size) + " .. " + fmt(s.max_size) + " m plausible for a foot segment";
        f.cause = x > s.max_size ? "a length entered in mm or cm but declared in a larger unit"
                                 : "a length entered in m or cm but declared in a smaller unit";
        f.fix = "check the declared unit of the part's dimensions";
        f.evidence = {{"size", x}, {"factor_to_limit", x > s.max_size ? x / s.max_size : s.min_size / x}};
        r.findings.push_back(f);
      }
    }
  }
  for (const Joint& j : m.joints) {
    if (j.parent == kGround) continue;
    if (j.p_PoJo_P.norm() > s.max_size) {
      Finding f{"unit-slip", Severity::Error, j.name, m.bodies[j.child].name, "", loc.joint(j, "p_PoJo_P"),
                loc.input()};
      f.message = "joint " + j.name + " lies " + fmt(j.p_PoJo_P.norm()) + " m from the origin of " + m.bodies[j.parent].name;
      f.cause = "a joint position entered in a smaller unit than declared";
      f.fix = "check the declared length unit of the joint positions";
      f.evidence = {{"distance", j.p_PoJo_P.norm()}};
      r.findings.push_back(f);
    }
  }
  for (const ContactSite& site : m.sites) {
    const double d = distanceToBodyGeometry(m.bodies[site.body], site.p_BoS_B);
    if (d <= s.site_distance) continue;
    // Name the body the site is closest to: usually the one it was meant for.
    const auto p_GoBo_G = m.bodyOriginsAtZero();
    const Vec3 p_GoS_G = p_GoBo_G[site.body] + site.p_BoS_B;
    int best = site.body;
    double bestD = d;
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
      if (m.bodies[b].parts.empty()) continue;
      const double db = distanceToBodyGeometry(m.bodies[b], p_GoS_G - p_GoBo_G[b]);
      if (db < bestD) {
        bestD = db;
        best = static_cast<int>(b);
      }
    }
    Finding f{"site-far-from-body", Severity::Error, "", m.bodies[site.body].name, "site " + site.name,
              "/sites/" + std::to_string(&site - &m.sites[0]) + "/body", loc.input()};
    // Both files list the sites in the same order and name a site's body in its entry.
    f.message = "contact site " + site.name + " is " + fmt(d) + " m from the geometry of its body " +
                m.bodies[site.body].name + (best != site.body ? "; it lies " + fmt(bestD) + " m from " + m.bodies[best].name : "");
    f.cause = best != site.body ? "the site is attached to the wrong body" : "the site point is misplaced or in the wrong unit";
    f.fix = best != site.body ? "attach site " + site.name + " to " + m.bodies[best].name : "check the site's position";
    f.evidence = {{"distance", d}, {"distance_to_nearest_body", bestD}};
    r.findings.push_back(f);
  }
}

}  // namespace

std::string firstPointer(const std::map<std::string, std::vector<std::string>>& derived, const std::string& key) {
  auto it = derived.find(key);
  if (it == derived.end() || it->second.empty()) return "";
  return it->second.front();
}

std::vector<int> childrenOf(const Model& m, int body) {
  std::vector<int> c;
  for (const Joint& j : m.joints)
    if (j.parent == body) c.push_back(j.child);
  return c;
}

double subtreeMass(const Model& m, int body) {
  double sum = 0;
  for (std::size_t b = 0; b < m.bodies.size(); ++b)
    if (isAncestor(m, body, static_cast<int>(b))) sum += m.bodies[b].mass;
  return sum;
}

double distanceToBodyGeometry(const Body& body, const Vec3& p_BoX_B) {
  double best = body.parts.empty() ? (p_BoX_B - body.p_BoBcm_B).norm() : kInf;
  for (const Part& p : body.parts) {
    Vec3 half = Vec3::Zero();
    if (p.kind == "cuboid") half = 0.5 * p.size;
    else if (p.kind == "hollow_cylinder") half = Vec3(0.5 * p.size[0], p.size[1], p.size[1]);
    const Vec3 local = p.R_BP.transpose() * (p_BoX_B - p.p_BoPcm_B);
    const Vec3 outside = (local.cwiseAbs() - half).cwiseMax(0.0);
    best = std::min(best, outside.norm());
  }
  return best;
}

LintResult lintModel(const Model& m, const Settings& s, bool modelInput) {
  const Locator loc{m, modelInput};
  LintResult r;
  for (const Body& b : m.bodies) r.total_mass += b.mass;
  checkInertias(m, loc, s, r.total_mass, r);
  checkMasses(m, loc, s, r.total_mass, r);
  checkHingeAndConditioning(m, loc, s, r.total_mass, r);
  checkAxes(m, loc, s, r.total_mass, r);
  checkSizesAndSites(m, loc, s, r);
  sortFindings(r.findings);
  return r;
}

std::vector<Finding> lintLoads(const loads::StanceLoads& l, const Model& m, const Settings& s) {
  std::vector<Finding> out;
  for (const loads::CurveJump& jmp : l.jumps()) {
    const bool isJoint = m.jointIndex(jmp.owner) >= 0;
    Finding f{"curve-jump", jmp.derivative_only ? Severity::Warning : Severity::Error, isJoint ? jmp.owner : "", "",
              jmp.quantity + " curve of " + jmp.owner, jmp.curve_pointer, "loads"};
    f.message = "the " + jmp.quantity + " curve of " + jmp.owner + (jmp.derivative_only ? " has a kink" : " jumps") +
                " at " + fmt(jmp.percent) + " % of stance by " + fmt(jmp.size) + " " + jmp.unit +
                " (its outside-support policy meets a support edge that does not match it)";
    f.cause = jmp.derivative_only ? "the curve reaches its support edge with a non-zero slope"
                                  : "the curve's support ends at a non-zero value and the policy returns 0 outside it; "
                                    "the derivatives there are Dirac-like and q'' spikes (the thesis's jump at 93 %)";
    f.fix = "extend the curve's support to cover 0-100 % or use the \"hold\" policy";
    f.evidence = {{"percent", jmp.percent}, {"size", jmp.size}};
    out.push_back(f);
  }
  sortFindings(out);
  (void)s;
  return out;
}

}  // namespace footmbs::verify
