// `footmbs dynamics` end to end: the printed JSON against the engines called directly,
// and the error contract for bad STATE files (one line FILE:POINTER: VALUE: RULE, exit 2).
#include <catch2/catch.hpp>
#include <cmath>

#include "generator/common/FileIO.h"
#include "generator/compile/Compiler.h"
#include "generator/model/ModelJson.h"
#include "targets/aba/Aba.h"
#include "targets/crba/Crba.h"
#include "targets/simbody/SimbodyEngine.h"
#include "tests/support/Cli.h"
#include "tests/support/RandomTree.h"

using namespace footmbs;
using namespace footmbs::test;

namespace {

bool close(double a, double b) { return std::abs(a - b) <= 1e-14 * (1 + std::abs(b)); }

// Checks one engine's printed entry against a result computed here.
void checkEntry(const Model& m, const nlohmann::ordered_json& e, const DynamicsResult& r, bool hinge) {
  REQUIRE(e.is_object());
  std::vector<std::string> keys;
  for (auto it = e.begin(); it != e.end(); ++it) keys.push_back(it.key());
  if (hinge) CHECK(keys == std::vector<std::string>{"qddot", "kinetic_energy", "potential_energy", "hinge_inertia"});
  else CHECK(keys == std::vector<std::string>{"qddot", "kinetic_energy", "potential_energy"});
  int moving = 0;
  for (const Joint& j : m.joints) {
    if (j.nv() == 0) {
      CHECK_FALSE(e["qddot"].contains(j.name));
      continue;
    }
    ++moving;
    const nlohmann::ordered_json& x = e["qddot"][j.name];
    INFO("joint " << j.name << ": printed " << x.dump() << ", direct " << r.qddot.segment(j.v_index, j.nv()).transpose());
    if (j.nv() == 1) {
      CHECK(close(x.get<double>(), r.qddot[j.v_index]));
    } else {
      REQUIRE(x.size() == static_cast<std::size_t>(j.nv()));
      for (int k = 0; k < j.nv(); ++k) CHECK(close(x[k].get<double>(), r.qddot[j.v_index + k]));
    }
    if (hinge && j.type == JointType::Revolute)
      CHECK(close(e["hinge_inertia"][j.name].get<double>(), r.hinge_inertia[&j - m.joints.data()]));
  }
  CHECK(e["qddot"].size() == static_cast<std::size_t>(moving));
  CHECK(close(e["kinetic_energy"].get<double>(), r.kinetic_energy));
  CHECK(close(e["potential_energy"].get<double>(), r.potential_energy));
}

std::string writeModel(const std::string& dir, Model m) {
  const std::string path = dir + "/model.json";
  if (m.anatomy_file.empty()) m.anatomy_file = "random tree (tests/support/RandomTree.h)";
  if (m.anatomy_hash.empty()) m.anatomy_hash = fnv1a64Hex(m.name);
  spit(path, modelToText(m));
  return path;
}

}  // namespace

TEST_CASE("footmbs dynamics prints each engine's result for a user's STATE file") {
  const std::string dir = scratchDir("dynamics-sw");
  const Model m = compileAnatomyFile(sourcePath("anatomy/scott-winter-1993.json"));
  const std::string model = writeModel(dir, m);
  REQUIRE(m.jointIndex("TC") >= 0);
  REQUIRE(m.jointIndex("MP") >= 0);
  REQUIRE(m.bodyIndex("talus") >= 0);
  spit(dir + "/state.json", R"({"q": {"TC": 0.1, "MP": -0.3}, "qdot": {"TC": 1.5},
    "tau": {"TT": 0.2}, "gravity": [0.5, 0, 9.7],
    "station_forces": [{"body": "talus", "point": [0.01, 0.02, 0.03], "force": [10, -20, 300]}]})");

  // The same state and loads, built here by hand.
  State s = State::zero(m);
  s.q[m.joints[m.jointIndex("TC")].q_index] = 0.1;
  s.q[m.joints[m.jointIndex("MP")].q_index] = -0.3;
  s.v[m.joints[m.jointIndex("TC")].v_index] = 1.5;
  Loading L = Loading::gravityOnly(m);
  L.gravity_G = Vec3(0.5, 0, 9.7);
  L.tau = Eigen::VectorXd::Zero(m.nv);
  L.tau[m.joints[m.jointIndex("TT")].v_index] = 0.2;
  StationForce sf;
  sf.body = m.bodyIndex("talus");
  sf.p_BoS_B = Vec3(0.01, 0.02, 0.03);
  sf.f_G = Vec3(10, -20, 300);
  L.station_forces.push_back(sf);
  const aba::AbaModel am(m);
  aba::AbaData ad(am);
  crba::CrbaData cd(m);
  DynamicsResult ra = aba::makeResult(am), rc = crba::makeResult(m), rs;
  aba::forwardDynamics(am, ad, s, L, ra);
  crba::forwardDynamics(m, cd, s, L, rc);
  sim::SimbodyEngine(m).forward(s, L, rs);

  const CliRun run = runCli("dynamics " + shellQuote(model) + " --state " + shellQuote(dir + "/state.json"));
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(run.err.empty());
  CHECK(lineCount(run.out) == 1);
  const Json out = Json::parse(run.out);
  REQUIRE(out.size() == 1);
  // Engines in the documented order.
  const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(run.out);
  std::vector<std::string> names;
  for (auto it = ordered["engines"].begin(); it != ordered["engines"].end(); ++it) names.push_back(it.key());
  CHECK(names == std::vector<std::string>{"aba", "crba", "simbody"});
  {
    INFO("aba");
    checkEntry(m, ordered["engines"]["aba"], ra, true);
  }
  {
    INFO("crba");
    checkEntry(m, ordered["engines"]["crba"], rc, false);
  }
  {
    INFO("simbody");
    checkEntry(m, ordered["engines"]["simbody"], rs, true);
  }

  SECTION("--engine picks one engine; output is deterministic") {
    const CliRun one = runCli("dynamics " + shellQuote(model) + " --state " + shellQuote(dir + "/state.json") +
                              " --engine simbody");
    REQUIRE(one.status == 0);
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(one.out);
    CHECK(j["engines"].size() == 1);
    checkEntry(m, j["engines"]["simbody"], rs, true);
    const CliRun again = runCli("dynamics " + shellQuote(model) + " --state " + shellQuote(dir + "/state.json"));
    CHECK(again.out == run.out);
    CHECK(runCli("dynamics " + shellQuote(model) + " --state " + shellQuote(dir + "/state.json") + " --engine rbdl")
              .status == 2);
  }
}

TEST_CASE("footmbs dynamics: a free base takes 7 numbers in q and 6 in qdot and tau") {
  const std::string dir = scratchDir("dynamics-free");
  RandomTreeOptions o;
  o.bodies = 3;
  o.free_base = true;
  o.welds = false;
  const Model m = randomTree(31, o);
  REQUIRE(m.joints[0].type == JointType::Free);
  const std::string model = writeModel(dir, m);
  const double c = std::cos(0.3), sn = std::sin(0.3);
  spit(dir + "/state.json", "{\"q\": {\"" + m.joints[0].name + "\": [" + std::to_string(c) + ", 0, " +
                                std::to_string(sn) + ", 0, 0.1, 0.2, 0.3], \"" + m.joints[1].name +
                                "\": 0.4}, \"qdot\": {\"" + m.joints[0].name +
                                "\": [1, 2, 3, 0.1, 0.2, 0.3]}, \"tau\": {\"" + m.joints[0].name +
                                "\": [0, 0, 0.5, 1, 0, 0]}}");
  State s = State::zero(m);
  s.q.segment<7>(0) << std::stod(std::to_string(c)), 0, std::stod(std::to_string(sn)), 0, 0.1, 0.2, 0.3;
  s.q[m.joints[1].q_index] = 0.4;
  s.v.segment<6>(0) << 1, 2, 3, 0.1, 0.2, 0.3;
  Loading L = Loading::gravityOnly(m);
  L.tau = Eigen::VectorXd::Zero(m.nv);
  L.tau.segment<6>(0) << 0, 0, 0.5, 1, 0, 0;
  const aba::AbaModel am(m);
  aba::AbaData ad(am);
  DynamicsResult ra = aba::makeResult(am), rs;
  aba::forwardDynamics(am, ad, s, L, ra);
  sim::SimbodyEngine(m).forward(s, L, rs);
  const CliRun run = runCli("dynamics " + shellQuote(model) + " --state " + shellQuote(dir + "/state.json"));
  INFO(run.err);
  REQUIRE(run.status == 0);
  const nlohmann::ordered_json out = nlohmann::ordered_json::parse(run.out);
  checkEntry(m, out["engines"]["aba"], ra, true);
  checkEntry(m, out["engines"]["simbody"], rs, true);
}

TEST_CASE("footmbs dynamics: non-finite results are null, warned about, exit 1") {
  const std::string dir = scratchDir("dynamics-nan");
  RandomTreeOptions o;
  o.bodies = 1;
  o.welds = false;
  Model m = randomTree(12, o);
  m.bodies[0].mass = 0;  // a massless terminal body on a revolute joint: D = 0
  m.bodies[0].I_Bcm_B.setZero();
  const std::string model = writeModel(dir, m);
  spit(dir + "/state.json", "{\"tau\": {\"" + m.joints[0].name + "\": 1.0}}");
  const CliRun run = runCli("dynamics " + shellQuote(model) + " --state " + shellQuote(dir + "/state.json"));
  CHECK(run.status == 1);
  const Json out = Json::parse(run.out);  // still valid JSON
  for (const char* e : {"aba", "crba", "simbody"}) {
    CHECK(out["engines"][e]["qddot"][m.joints[0].name].is_null());
    CHECK(run.err.find(std::string("warning: ") + e + ":") != std::string::npos);
  }
  CHECK(run.err.find("qddot " + m.joints[0].name) != std::string::npos);
  CHECK(lineCount(run.err) == 3);  // one line per engine
}

TEST_CASE("footmbs dynamics: bad STATE files get one line FILE:POINTER: VALUE: RULE and exit 2") {
  const std::string dir = scratchDir("dynamics-bad");
  const Model m = compileAnatomyFile(sourcePath("anatomy/scott-winter-1993.json"));
  const std::string model = writeModel(dir, m);
  struct Case {
    const char* name;
    std::string text, where;
  };
  const Case cases[] = {
      {"unknown joint", R"({"q": {"XX": 0.1}})", ":/q/XX: "},
      {"wrong type", R"({"q": {"TC": "0.1"}})", ":/q/TC: "},
      {"revolute given an array", R"({"qdot": {"TC": [1, 2]}})", ":/qdot/TC: "},
      {"gravity of wrong length", R"({"gravity": [0, 9.81]})", ":/gravity: "},
      {"unknown body", R"({"station_forces": [{"body": "femur", "point": [0,0,0], "force": [0,0,1]}]})",
       ":/station_forces/0/body: "},
      {"point of wrong length", R"({"station_forces": [{"body": "talus", "point": [0,0], "force": [0,0,1]}]})",
       ":/station_forces/0/point: "},
      {"non-finite (overflow)", R"({"tau": {"TC": 1e999}})", ":"},
      {"unknown key", R"({"q": {}, "torque": {}})", ":/torque: "},
      {"unknown key in a station force", R"({"station_forces": [{"body": "talus", "point": [0,0,0], "force": [0,0,1], "frame": "G"}]})",
       ":/station_forces/0/frame: "},
      {"malformed JSON", R"({"q": {"TC": 0.1,}})", ":1:"},
      {"not an object", R"([1, 2])", ":/: "},
  };
  for (const Case& c : cases) {
    SECTION(c.name) {
      const std::string path = dir + "/state.json";
      spit(path, c.text);
      const CliRun run = runCli("dynamics " + shellQuote(model) + " --state " + shellQuote(path));
      INFO(c.name << ": " << run.err);
      CHECK(run.status == 2);
      CHECK(lineCount(run.err) == 1);
      CHECK(run.err.rfind(path + c.where, 0) == 0);
      CHECK(run.out.empty());
    }
  }
  SECTION("a free joint: array length and unit quaternion") {
    RandomTreeOptions o;
    o.bodies = 2;
    o.free_base = true;
    o.welds = false;
    const Model f = randomTree(8, o);
    const std::string fm = writeModel(dir + "/free", f);
    const std::string path = dir + "/free/state.json";
    spit(path, "{\"q\": {\"" + f.joints[0].name + "\": [1, 0, 0, 0, 0, 0]}}");
    CliRun run = runCli("dynamics " + shellQuote(fm) + " --state " + shellQuote(path));
    CHECK(run.status == 2);
    CHECK(run.err.rfind(path + ":/q/" + f.joints[0].name + ": ", 0) == 0);
    CHECK(run.err.find("7 numbers") != std::string::npos);
    spit(path, "{\"q\": {\"" + f.joints[0].name + "\": [2, 0, 0, 0, 0, 0, 0]}}");
    run = runCli("dynamics " + shellQuote(fm) + " --state " + shellQuote(path));
    CHECK(run.status == 2);
    CHECK(run.err.find("unit norm") != std::string::npos);
    CHECK(lineCount(run.err) == 1);
  }
}
