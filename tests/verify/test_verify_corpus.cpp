// A corpus of faulty anatomies, each made from the default by one change, each found
// and named: the code, the joint or body, and the input field.
#include <catch2/catch.hpp>

#include "generator/common/Json.h"
#include "tests/verify/VerifyRun.h"

using namespace footmbs;
using namespace footmbs::test;

namespace {

Json readJson(const std::string& path) { return Json::parse(slurp(path)); }

// The default model compiled into a scratch dir, for the cases that edit a model file.
Json defaultModelJson(const std::string& dir) {
  const CliRun c = runCli("compile anatomy/scott-winter-1993.json -o " + shellQuote(dir + "/default.model.json"), "corpus-compile");
  REQUIRE(c.status == 0);
  return readJson(dir + "/default.model.json");
}

int bodyIndex(const Json& model, const std::string& name) {
  for (std::size_t i = 0; i < model["bodies"].size(); ++i)
    if (model["bodies"][i]["name"] == name) return static_cast<int>(i);
  FAIL("no body " << name);
  return -1;
}

int segmentIndex(const Json& anatomy, const std::string& name) {
  for (std::size_t i = 0; i < anatomy["segments"].size(); ++i)
    if (anatomy["segments"][i]["name"] == name) return static_cast<int>(i);
  FAIL("no segment " << name);
  return -1;
}

std::string write(const std::string& dir, const std::string& name, const Json& doc) {
  const std::string path = dir + "/" + name;
  spit(path, doc.dump(1));
  return path;
}

// The singular hinges that are causes, not victims of a singular descendant.
std::vector<Json> rootSingular(const Json& results) {
  std::vector<Json> out;
  for (const Json& f : findingsOf(results, "singular-hinge-inertia")) {
    if (f["evidence"].contains("root_cause")) {
      out.push_back(f);
      continue;
    }
    // A victim names its cause.
    bool names = false;
    for (auto it = f["evidence"].begin(); it != f["evidence"].end(); ++it) names |= it.key() == "caused_by_MP";
    CHECK(names);
  }
  return out;
}

// The findings of `code`; the case must produce at least one and exit 1.
std::vector<Json> expectFault(const VerifyRun& r, const std::string& code) {
  INFO(r.cli.out << r.cli.err);
  CHECK(r.cli.status == 1);
  auto f = findingsOf(r.results, code);
  CHECK(!f.empty());
  return f;
}

}  // namespace

TEST_CASE("corpus: a massless leaf segment") {
  const std::string dir = scratchDir("corpus-massless");
  Json m = defaultModelJson(dir);
  const int toe = bodyIndex(m, "toe1");
  m["bodies"][toe]["mass"] = 0.0;
  m["bodies"][toe]["I_Bcm_B"] = Json::array({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  const VerifyRun r = runVerify(write(dir, "massless.model.json", m), "massless", kQuick);
  const auto f = expectFault(r, "massless-body");
  REQUIRE(f.size() == 1);
  CHECK(f[0]["body"] == "toe1");
  CHECK(f[0]["joint"] == "MP");
  CHECK(f[0]["severity"] == "error");
  CHECK(f[0]["pointer"] == "/bodies/" + std::to_string(toe) + "/mass");
  CHECK(f[0]["input"] == "model");
  const auto s = rootSingular(r.results);
  REQUIRE(s.size() == 1);
  CHECK(s[0]["joint"] == "MP");
  CHECK(s[0]["body"] == "toe1");
}

TEST_CASE("corpus: a near-massless leaf segment (1e-9 kg)") {
  const std::string dir = scratchDir("corpus-nearmassless");
  Json m = defaultModelJson(dir);
  const int toe = bodyIndex(m, "toe1");
  const double scale = 1e-9 / m["bodies"][toe]["mass"].get<double>();
  m["bodies"][toe]["mass"] = 1e-9;
  for (auto& row : m["bodies"][toe]["I_Bcm_B"])
    for (auto& x : row) x = x.get<double>() * scale;
  const VerifyRun r = runVerify(write(dir, "near.model.json", m), "nearmassless", kQuick);
  const auto f = expectFault(r, "near-massless-body");
  REQUIRE(f.size() == 1);
  CHECK(f[0]["body"] == "toe1");
  const auto s = rootSingular(r.results);
  REQUIRE(s.size() == 1);
  CHECK(s[0]["joint"] == "MP");
  // Relative, not absolute: D is far above MuJoCo's 1e-15 and still flagged.
  CHECK(s[0]["evidence"]["D"].get<double>() > 1e-15);
}

TEST_CASE("corpus: an inertia entered in kg cm^2 but declared as kg m^2") {
  const std::string dir = scratchDir("corpus-inertia-unit");
  Json m = defaultModelJson(dir);
  const int b = bodyIndex(m, "met3");
  for (auto& row : m["bodies"][b]["I_Bcm_B"])
    for (auto& x : row) x = x.get<double>() * 1e4;
  const VerifyRun r = runVerify(write(dir, "inertia.model.json", m), "inertia-unit", kQuick);
  const auto f = expectFault(r, "unit-slip");
  REQUIRE(f.size() == 1);
  CHECK(f[0]["body"] == "met3");
  CHECK(f[0]["pointer"] == "/bodies/" + std::to_string(b) + "/I_Bcm_B");
  CHECK(f[0]["cause"].get<std::string>().find("kg cm^2") != std::string::npos);
}

TEST_CASE("corpus: a unit slip in a length") {
  const std::string dir = scratchDir("corpus-length");
  Json a = readJson(sourcePath("anatomy/scott-winter-1993.json"));
  const int s = segmentIndex(a, "calcaneus");
  a["segments"][s]["parts"][0]["length"]["unit"] = "m";   // 8.0 "m": 100 times the calcaneus
  const VerifyRun r = runVerify(write(dir, "length.json", a), "length", kQuick);
  const auto f = expectFault(r, "unit-slip");
  bool named = false;
  for (const Json& x : f) {
    CHECK(x["body"] == "calcaneus");
    if (x["pointer"] == "/segments/" + std::to_string(s) + "/parts/0/length") named = true;
  }
  CHECK(named);
}

TEST_CASE("corpus: an inertia that violates the triangle inequality") {
  const std::string dir = scratchDir("corpus-triangle");
  Json m = defaultModelJson(dir);
  const int b = bodyIndex(m, "talus");
  const double ixx = m["bodies"][b]["I_Bcm_B"][0][0], iyy = m["bodies"][b]["I_Bcm_B"][1][1];
  m["bodies"][b]["I_Bcm_B"] = Json::array({{ixx, 0, 0}, {0, iyy, 0}, {0, 0, 3 * (ixx + iyy)}});
  const VerifyRun r = runVerify(write(dir, "triangle.model.json", m), "triangle", kQuick);
  const auto f = expectFault(r, "inertia-triangle-inequality");
  REQUIRE(f.size() == 1);
  CHECK(f[0]["body"] == "talus");
  CHECK(f[0]["pointer"] == "/bodies/" + std::to_string(b) + "/I_Bcm_B");
}

TEST_CASE("corpus: a pair of axis estimates far apart") {
  const std::string dir = scratchDir("corpus-axis");
  Json a = readJson(sourcePath("anatomy/scott-winter-1993.json"));
  REQUIRE(a["joints"][0]["name"] == "TC");
  // The second TC estimate tilted about 50 degrees (its lateral end raised 6 cm).
  a["joints"][0]["axis"]["average"][1]["segment"]["to"]["xyz"] = Json::array({-0.1, 2.5, -12.1});
  const VerifyRun r = runVerify(write(dir, "axis.json", a), "axis", kQuick);
  const auto f = expectFault(r, "axis-estimates-disagree");
  REQUIRE(f.size() == 1);
  CHECK(f[0]["joint"] == "TC");
  CHECK(f[0]["pointer"].get<std::string>().rfind("/joints/0/axis", 0) == 0);
  CHECK(f[0]["evidence"]["angle_deg"].get<double>() > 30);
  // Nothing else about TC is blamed.
  CHECK(findingsOf(r.results, "singular-hinge-inertia").empty());
}

TEST_CASE("corpus: a contact site on the wrong body") {
  const std::string dir = scratchDir("corpus-site");
  Json a = readJson(sourcePath("anatomy/scott-winter-1993.json"));
  REQUIRE(a["sites"][5]["name"] == "5T");
  a["sites"][5]["body"] = "met1";
  const VerifyRun r = runVerify(write(dir, "site.json", a), "site", kQuick);
  const auto f = expectFault(r, "site-far-from-body");
  REQUIRE(f.size() == 1);
  CHECK(f[0]["body"] == "met1");
  CHECK(f[0]["load"] == "site 5T");
  CHECK(f[0]["pointer"] == "/sites/5/body");
  CHECK(f[0]["fix"].get<std::string>().find("met5") != std::string::npos);
}

TEST_CASE("corpus: a curve under the zero policy ending at a non-zero value (the 93 % jump)") {
  const std::string dir = scratchDir("corpus-jump");
  Json l = readJson(sourcePath("loads/stance-synthetic.json"));
  Json& mp = l["joints"]["MP"]["angle"];
  Json pct = Json::array(), val = Json::array();
  for (std::size_t i = 0; i < mp["percent"].size(); ++i)
    if (mp["percent"][i].get<double>() <= 93.0) {
      pct.push_back(mp["percent"][i]);
      val.push_back(mp["value"][i]);
    }
  mp["percent"] = pct;
  mp["value"] = val;
  mp["outside"] = "zero";
  l["$schema"] = sourcePath("schema/loads.schema.json");
  const std::string loads = write(dir, "jump.json", l);
  const VerifyRun r = runVerify("anatomy/scott-winter-1993.json", "jump", std::string(kQuick) + " --loads " + shellQuote(loads));
  const auto f = expectFault(r, "curve-jump");
  bool at93 = false;
  for (const Json& x : f) {
    if (x["severity"] != "error") continue;
    CHECK(x["joint"] == "MP");
    CHECK(x["input"] == "loads");
    CHECK(x["pointer"] == "/joints/MP/angle");
    if (std::abs(x["evidence"]["percent"].get<double>() - 93.0) < 1e-9) at93 = true;
  }
  CHECK(at93);
}
