// The default model with the default loads: the engines agree at every sample, no fault,
// exit 0; and the same run twice gives the same bytes.
#include <catch2/catch.hpp>

#include "tests/verify/VerifyRun.h"

using namespace footmbs;
using namespace footmbs::test;

TEST_CASE("default anatomy and loads: the engines agree everywhere and no fault is found") {
  const VerifyRun r = runVerify("anatomy/scott-winter-1993.json", "default");
  INFO(r.cli.out << r.cli.err);
  REQUIRE(r.cli.status == 0);
  const Json& res = r.results;
  CHECK(res["settings"]["samples"] == 1000);
  CHECK(res["settings"]["random_states"] == 10000);
  CHECK(res["verdict"]["engines_agree"] == true);
  CHECK(res["verdict"]["errors"] == 0);
  CHECK(res["engines"]["simbody"]["built"] == true);
  // Every case, every joint, both comparisons, within the engines issue's tolerances.
  for (auto c = res["stance"]["cases"].begin(); c != res["stance"]["cases"].end(); ++c) {
    INFO(c.key());
    CHECK(c.value()["pass"] == true);
    for (auto j = c.value()["joints"].begin(); j != c.value()["joints"].end(); ++j) {
      INFO(j.key());
      CHECK(j.value()["aba_vs_simbody"]["max_rel_diff"].get<double>() <= 1e-9);
      CHECK(j.value()["aba_vs_crba"]["max_rel_diff"].get<double>() <= 1e-10);
    }
  }
  CHECK(res["random_states"]["pass"] == true);
  CHECK(res["random_states"]["energy_rel_diff_simbody"]["T"].get<double>() <= 1e-12);
  CHECK(res["random_states"]["energy_rel_diff_simbody"]["V"].get<double>() <= 1e-12);
  CHECK(res["energy"]["stance_energy_rel_diff"]["simbody"]["T"].get<double>() <= 1e-12);
  CHECK(res["energy"]["simulation"]["pass"] == true);
  for (const auto& f : res["findings"]) CHECK(f["severity"] != "error");
  // The balanced default loads make the `all` case follow the target spline: q'' stays
  // well inside the plausibility bound everywhere.
  for (auto j = res["stance"]["cases"]["all"]["joints"].begin(); j != res["stance"]["cases"]["all"]["joints"].end(); ++j)
    CHECK(j.value()["max_abs_qddot"]["aba"].get<double>() < 1e4);
}

TEST_CASE("the same verification twice gives byte-identical results and report") {
  const VerifyRun a = runVerify("anatomy/scott-winter-1993.json", "det-a", kQuick);
  const VerifyRun b = runVerify("anatomy/scott-winter-1993.json", "det-b", kQuick);
  REQUIRE(a.cli.status == 0);
  REQUIRE(b.cli.status == 0);
  // The output directory name is part of nothing that is written.
  CHECK(slurp(a.dir + "/results.json") == slurp(b.dir + "/results.json"));
  CHECK(slurp(a.dir + "/report.md") == slurp(b.dir + "/report.md"));
  CHECK(slurp(a.dir + "/fig-qddot-MP.svg") == slurp(b.dir + "/fig-qddot-MP.svg"));
}

TEST_CASE("the number of threads changes no byte of the output") {
  // Stance cases, random states and the passive simulation run side by side, each in
  // its own engines, and are merged in a fixed order; the gnuplot figures are drawn by
  // several processes. None of it may show in the results.
  const VerifyRun one = runVerify("anatomy/scott-winter-1993.json", "threads-1", std::string(kQuick) + " --threads 1");
  REQUIRE(one.cli.status == 0);
  const auto expected = outputFiles(one.dir);
  CHECK(expected.size() == 2 + 1 + 2 * 8 + 2);   // results, report, model drawing, 2 per joint, energy, hinge
  for (const char* threads : {"2", "3", "8"}) {
    const VerifyRun r = runVerify("anatomy/scott-winter-1993.json", std::string("threads-") + threads,
                                  std::string(kQuick) + " --threads " + threads);
    INFO("threads " << threads);
    REQUIRE(r.cli.status == 0);
    const auto files = outputFiles(r.dir);
    REQUIRE(files.size() == expected.size());
    for (const auto& [name, bytes] : expected) {
      INFO(name);
      CHECK(files.count(name) == 1);
      CHECK((files.count(name) && files.at(name) == bytes));
    }
  }
}

TEST_CASE("results.json records every setting and the input hashes") {
  const VerifyRun r = runVerify("anatomy/scott-winter-1993.json", "settings", "--samples 11 --random-states 7 --seed 42 --accel-bound 5000");
  REQUIRE(r.cli.status == 0);
  const Json& s = r.results["settings"];
  CHECK(s["samples"] == 11);
  CHECK(s["random_states"] == 7);
  CHECK(s["seed"] == 42);
  CHECK(s["accel_bound"] == 5000.0);
  CHECK(r.results["stance"]["percent"].size() == 11);
  CHECK(r.results["inputs"]["model"]["fnv1a64"].get<std::string>().size() == 16);
  CHECK(r.results["inputs"]["loads"]["fnv1a64"].get<std::string>().size() == 16);
  CHECK(r.results["inputs"]["model"]["kind"] == "anatomy");
}
