// The default loads fit the default model: every joint has an angle curve (its torque is
// derived), every contact site a force; a name the model lacks is an input error at its
// pointer.
#include <catch2/catch.hpp>

#include "generator/common/InputError.h"
#include "generator/compile/Compiler.h"
#include "loads/src/Loads.h"
#include "tests/loads/LoadsTestFiles.h"
#include "tests/support/Cli.h"

using namespace footmbs::loads;

TEST_CASE("synthetic loads give every revolute joint and every site of the default model a curve", "[model]") {
  const auto model = footmbs::compileAnatomyFile(footmbs::test::sourcePath("anatomy/scott-winter-1993.json"));
  const auto L = readLoadsFile(footmbs::test::sourcePath("loads/stance-synthetic.json"));
  CHECK_NOTHROW(checkAgainstModel(L, model));
  int revolute = 0;
  for (const auto& j : model.joints) {
    if (j.type != footmbs::JointType::Revolute) continue;
    ++revolute;
    INFO(j.name);
    CHECK(L.angle.count(j.name) == 1);
  }
  CHECK(L.torques == TorqueSource::InverseDynamics);
  CHECK(revolute == 8);
  for (const auto& s : model.sites) {
    INFO(s.name);
    CHECK(L.grf.count(s.name) == 1);
  }
  CHECK(model.sites.size() == 7);
}

TEST_CASE("a loads curve for a joint the model lacks is an input error at its pointer", "[model]") {
  const auto model = footmbs::compileAnatomyFile(footmbs::test::sourcePath("anatomy/scott-winter-1993.json"));
  std::string text = footmbs::test::mpLoadsText("zero", {0, 50, 100}, {0, 5, 0});
  text.replace(text.find("\"MP\""), 4, "\"MTP\"");
  const auto L = readLoadsText("other.json", text);
  try {
    checkAgainstModel(L, model);
    FAIL("accepted");
  } catch (const footmbs::InputError& e) {
    CHECK(e.file() == "other.json");
    CHECK(e.where() == "/joints/MTP/angle");
    CHECK(std::string(e.what()).find("no joint of that name") != std::string::npos);
  }
}
