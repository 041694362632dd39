// The thesis's own tree, with its massless helper segments: the verifier reproduces an
// explosion of the kind the thesis saw, names its cause, and shows every join mode.
#include <catch2/catch.hpp>
#include <map>
#include <set>

#include "tests/verify/VerifyRun.h"

using namespace footmbs;
using namespace footmbs::test;

namespace {
bool isHelper(const std::string& b) {
  for (const char* h : {"TT_TCN", "2T_5T", "2T_4T", "2T_3T", "2T_1T"})
    if (b == h) return true;
  return false;
}
}  // namespace

TEST_CASE("thesis variant: an explosion orders of magnitude beyond the bound, with its cause named") {
  const VerifyRun r = runVerify("anatomy/variants/thesis-2006.json", "thesis", kQuick);
  INFO(r.cli.out << r.cli.err);
  REQUIRE(r.cli.status == 1);
  const Json& res = r.results;
  const double bound = res["settings"]["accel_bound"];

  // The explosion: some joint's q'' is at least a thousand times the bound (or not finite).
  const auto implausible = findingsOf(res, "implausible-acceleration");
  REQUIRE(!implausible.empty());
  double worst = 0;
  for (const Json& f : implausible) {
    const Json& peak = f["evidence"]["peak_qddot"];
    worst = std::max(worst, peak.is_number() ? peak.get<double>() : INFINITY);
  }
  CHECK(worst > 1e3 * bound);

  // The cause: a singular hinge at a helper joint, relative to the model's inertia scale,
  // carried by a massless helper body, coaxial with the joint it leads to.
  const auto singular = findingsOf(res, "singular-hinge-inertia");
  REQUIRE(!singular.empty());
  bool helperNamed = false;
  for (const Json& f : singular) {
    INFO(f.dump());
    CHECK(!f["pointer"].get<std::string>().empty());
    if (!f["evidence"].contains("root_cause")) {
      // A victim: its D is not finite because a descendant's is zero; it says which.
      bool names = false;
      for (auto it = f["evidence"].begin(); it != f["evidence"].end(); ++it)
        if (it.key().rfind("caused_by_", 0) == 0) names = true;
      CHECK(names);
      continue;
    }
    CHECK(f["evidence"]["ratio"].get<double>() < 1e-9);
    if (isHelper(f["body"]) && f["cause"].get<std::string>().find("coaxial") != std::string::npos) helperNamed = true;
  }
  CHECK(helperNamed);
  // Each implausible acceleration is explained by one of them, with the load that drives it.
  for (const Json& f : implausible) {
    INFO(f.dump());
    CHECK(isHelper(f["body"]));
    CHECK(!f["load"].get<std::string>().empty());
    CHECK(!f["fix"].get<std::string>().empty());
  }
  // The verdict says it in words.
  const std::string verdict = res["verdict"]["text"];
  CHECK(verdict.find("singular-hinge-inertia") != std::string::npos);
  CHECK(verdict.find("coaxial") != std::string::npos);
}

TEST_CASE("thesis variant: every way of joining the helpers is examined, and only welding is sound") {
  const VerifyRun r = runVerify("anatomy/variants/thesis-2006.json", "thesis-modes", kQuick);
  REQUIRE(r.results.contains("helper_join_modes"));
  std::map<std::string, Json> modes;
  for (const auto& m : r.results["helper_join_modes"]) modes[m["mode"]] = m;
  REQUIRE(modes.size() == 4);
  auto codes = [](const Json& m) {
    std::set<std::string> c;
    for (const auto& f : m["faults"]) c.insert(f["code"]);
    return c;
  };
  // Welded helpers fuse mechanically: the foot is the default foot, no fault, plausible q''.
  CHECK(codes(modes["weld"]).count("singular-hinge-inertia") == 0);
  CHECK(modes["weld"]["engines_agree"] == true);
  CHECK(modes["weld"]["max_abs_qddot"].get<double>() < 1e4);
  // Coaxial helpers: D vanishes up to rounding at the helper joints.
  CHECK(codes(modes["coaxial"]).count("singular-hinge-inertia") == 1);
  CHECK(codes(modes["coaxial"]).count("coaxial-joints") == 1);
  // A zero axis: no motion subspace at all; Simbody cannot even be built.
  CHECK(codes(modes["zero-axis"]).count("zero-axis") == 1);
  CHECK(modes["zero-axis"]["simbody_built"] == false);
  // Own axes: the helpers' own revolutes carry massless bodies whose subtrees do have
  // mass, so they are legitimate degrees of freedom the anatomy does not have; the
  // report shows their hinge inertias.
  CHECK(modes["own-axis"]["hinge_inertia"].size() == 13);
}

TEST_CASE("thesis variant: faults, join modes and report are the same on one thread as on several") {
  // The four join modes run as tasks of their own beside the main checks.
  const VerifyRun one = runVerify("anatomy/variants/thesis-2006.json", "thesis-threads-1", std::string(kQuick) + " --threads 1");
  const VerifyRun many = runVerify("anatomy/variants/thesis-2006.json", "thesis-threads-3", std::string(kQuick) + " --threads 3");
  REQUIRE(one.cli.status == 1);
  REQUIRE(many.cli.status == 1);
  REQUIRE(one.results["helper_join_modes"].size() == 4);
  CHECK(one.results == many.results);
  const auto a = outputFiles(one.dir), b = outputFiles(many.dir);
  REQUIRE(a.size() == b.size());
  for (const auto& [name, bytes] : a) {
    INFO(name);
    CHECK((b.count(name) && b.at(name) == bytes));
  }
}
