// `footmbs loads import-mot` and `footmbs loads check` end to end: stance phases on
// stdout, byte-identical outputs, exit 2 with one line and nothing written on bad input.
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/loads/LoadsTestFiles.h"
#include "tests/loads/MotTestFiles.h"
#include "tests/support/Cli.h"

namespace ft = footmbs::test;
using ft::shellQuote;

TEST_CASE("cli import-mot: writes a loads file, prints the phases, same bytes twice", "[cli]") {
  const std::string dir = ft::scratchDir("loads-cli");
  ft::spit(dir + "/ik.mot", ft::ikText());
  ft::spit(dir + "/grf.mot", ft::grfText());
  const std::string args = "loads import-mot " + shellQuote(dir + "/ik.mot") + " " + shellQuote(dir + "/grf.mot");
  const auto a = ft::runCli(args + " -o " + shellQuote(dir + "/a.json"), "a");
  INFO(a.err);
  REQUIRE(a.status == 0);
  CHECK(a.out.find("stance 1: 0.50") != std::string::npos);
  CHECK(a.out.find("stance 2: 1.80") != std::string::npos);
  const auto b = ft::runCli(args + " -o " + shellQuote(dir + "/b.json"), "b");
  REQUIRE(b.status == 0);
  CHECK(ft::slurp(dir + "/a.json") == ft::slurp(dir + "/b.json"));
  CHECK(ft::slurp(dir + "/a.json").find("\"synthetic\": false") != std::string::npos);
  // The written file passes the loads reader, and its forces start and end at zero: no
  // jump anywhere (the stance is widened to where the designed force is 0).
  const auto c = ft::runCli("loads check " + shellQuote(dir + "/a.json"), "c");
  INFO(c.out);
  CHECK(c.status == 0);
  CHECK(c.out.find("no value jumps") != std::string::npos);
  CHECK(c.out.find("JUMP") == std::string::npos);
}

TEST_CASE("cli import-mot: bad input exits 2 with one line and writes nothing", "[cli][bad]") {
  const std::string dir = ft::scratchDir("loads-cli-bad");
  std::string ik = ft::ikText();
  ik.replace(ik.find("nRows=301"), 9, "nRows=302");
  ft::spit(dir + "/ik.mot", ik);
  ft::spit(dir + "/grf.mot", ft::grfText());
  ft::spit(dir + "/old.json", "keep me");
  const auto r = ft::runCli("loads import-mot " + shellQuote(dir + "/ik.mot") + " " + shellQuote(dir + "/grf.mot") +
                            " -o " + shellQuote(dir + "/old.json"));
  CHECK(r.status == 2);
  CHECK(ft::lineCount(r.err) == 1);
  CHECK(r.err.find(dir + "/ik.mot:3: 302: declares 302 rows but the file has 301") == 0);
  CHECK(ft::slurp(dir + "/old.json") == "keep me");
  ft::spit(dir + "/ik.mot", ft::ikText());
  const auto s = ft::runCli("loads import-mot " + shellQuote(dir + "/ik.mot") + " " + shellQuote(dir + "/grf.mot") +
                            " --stance 5 -o " + shellQuote(dir + "/new.json"));
  CHECK(s.status == 2);
  CHECK(ft::lineCount(s.err) == 1);
  CHECK(s.err.find("--stance") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/new.json"));
  const auto u = ft::runCli("loads import-mot " + shellQuote(dir + "/ik.mot") + " -o x.json");
  CHECK(u.status == 2);  // missing GRF argument: a usage error
}

TEST_CASE("cli loads check: the default loads have no jumps; a zero-policy edge is one", "[cli]") {
  const auto ok = ft::runCli("loads check loads/stance-synthetic.json", "ok");
  INFO(ok.out << ok.err);
  CHECK(ok.status == 0);
  CHECK(ok.out.find("no value jumps") != std::string::npos);
  const std::string dir = ft::scratchDir("loads-cli-check");
  ft::spit(dir + "/mp.json", ft::mpLoadsText("zero", {20, 40, 60, 80, 93}, {0, 2, 6, 11, 15}));
  const auto j = ft::runCli("loads check " + shellQuote(dir + "/mp.json"), "j");
  CHECK(j.status == 1);
  CHECK(j.out.find("JUMP: /joints/MP/angle (MP angle): value jumps by -0.261799 rad at 93 %") != std::string::npos);
  ft::spit(dir + "/bad.json", "{\"$schema\": 1}");
  const auto b = ft::runCli("loads check " + shellQuote(dir + "/bad.json"), "b");
  CHECK(b.status == 2);
  CHECK(b.err == dir + "/bad.json:/$schema: 1: expected a string\n");
}
