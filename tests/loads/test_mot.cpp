// OpenSim .mot reading and import: stance detection, angles, the COP rule, bad input by
// FILE:LINE(:COL); and the real subject01 files when ../shared is present.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "generator/common/InputError.h"
#include "loads/src/Loads.h"
#include "tests/loads/LoadsTestFiles.h"
#include "tests/loads/MotTestFiles.h"
#include "tests/support/Cli.h"

using namespace footmbs::loads;
namespace ft = footmbs::test;

namespace {

struct Files {
  std::string dir, ik, grf;
};

const Files& files() {
  static const Files f = [] {
    Files f;
    f.dir = ft::scratchDir("loads-mot");
    f.ik = f.dir + "/ik.mot";
    f.grf = f.dir + "/grf.mot";
    ft::spit(f.ik, ft::ikText());
    ft::spit(f.grf, ft::grfText());
    return f;
  }();
  return f;
}

// Crossing of the half-sine force with the threshold: the designed heel strike and toe-off.
std::pair<double, double> crossing(const ft::DesignStance& s, double thr) {
  const double d = std::asin(thr / ft::kForceAmp) / M_PI * (s.te - s.ts);
  return {s.ts + d, s.te - d};
}

template <class F>
void expectError(F&& f, const std::string& file, const std::string& where, const std::string& rulePart) {
  try {
    f();
    FAIL("accepted");
  } catch (const footmbs::InputError& e) {
    INFO(e.what());
    CHECK(e.file() == file);
    CHECK(e.where() == where);
    CHECK(std::string(e.what()).find(rulePart) != std::string::npos);
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

}  // namespace

TEST_CASE("mot reader: both header styles, labels, rows, degrees", "[mot]") {
  const auto ik = readMotText("ik.mot", ft::ikText());
  CHECK(ik.in_degrees == std::optional<bool>(true));
  CHECK(ik.labels.size() == 7);
  CHECK(ik.rows() == 301);
  CHECK(ik.labels_line == 11);
  CHECK(ik.row_line.front() == 12);
  CHECK(ik.columns[ik.find("mtp_angle_r")][150] == Approx(30));
  const auto grf = readMotText("grf.mot", ft::grfText());
  CHECK(grf.labels.front() == "time");
  CHECK(grf.labels.size() == 7);  // the header's trailing tabs add no labels
  CHECK(grf.rows() == 4001);
  CHECK_FALSE(grf.in_degrees.has_value());
}

TEST_CASE("stance detection: complete phases above the threshold, flicker and cut-off phases left out", "[mot]") {
  const auto grf = readMotText("grf.mot", ft::grfText());
  const auto phases = detectStances(grf.time(), grf.columns[grf.find("ground_force_vy")], 20);
  REQUIRE(phases.size() == 3);  // not the 20 ms blip
  for (std::size_t i = 0; i < 3; ++i) {
    const auto [t0, t1] = crossing(ft::kRightStances[i], 20);
    CHECK(phases[i].t0 == Approx(t0).margin(1e-6));
    CHECK(phases[i].t1 == Approx(t1).margin(1e-6));
  }
  // A force that starts or ends above the threshold is no complete stance.
  CHECK(detectStances({0, 1, 2, 3}, {100, 100, 0, 0}, 20).empty());
  CHECK(detectStances({0, 1, 2, 3}, {0, 0, 100, 100}, 20).empty());
  const auto one = detectStances({0, 1, 2, 3}, {0, 100, 100, 0}, 20);
  REQUIRE(one.size() == 1);
  CHECK(one[0].t0 == Approx(0.2));
  CHECK(one[0].t1 == Approx(2.8));
}

TEST_CASE("import: angles, duration, total force and its spread by the COP rule", "[mot][import]") {
  const auto& f = files();
  MotImportOptions opt;
  const auto R = importMot(f.ik, f.grf, opt);
  REQUIRE(R.phases.size() == 3);
  CHECK(R.phases[0].usable);
  CHECK(R.phases[1].usable);
  CHECK_FALSE(R.phases[2].usable);  // 3.1-3.9 s lies beyond the IK data (0-3 s)
  CHECK(R.chosen == 0);
  const double t0 = R.phases[0].t0, t1 = R.phases[0].t1, T = t1 - t0;
  const StanceLoads& L = R.loads;
  CHECK(L.duration_s == Approx(T));
  CHECK_FALSE(L.synthetic);
  CHECK(L.torque.empty());
  CHECK(R.walking_direction == 1);
  CHECK(R.belt_speed == Approx(ft::kBelt).epsilon(1e-6));
  const auto& ds = ft::kRightStances[0];
  const auto tauD = [&](double t) { return (t - ds.ts) / (ds.te - ds.ts); };
  const double u1 = ft::copFoot(tauD(t1)) - ft::copFoot(tauD(t0));
  CHECK(R.cop_travel == Approx(u1).epsilon(1e-6));
  const double r = M_PI / 180;
  for (int k = 0; k <= 100; ++k) {
    const double p = k, t = t0 + p / 100 * T;
    const auto s = sample(L, p);
    INFO("at " << p << " %");
    CHECK(s.q.at("TC") == Approx(ft::ankleDeg(t) * r).margin(1e-6));
    CHECK(s.q.at("TCN") == Approx(ft::subtalarDeg(t) * r).margin(1e-6));
    CHECK(s.q.at("MP") == Approx(ft::mtpDeg(t) * r).margin(1e-6));
    // The MTP angle is linear in time: its rate is exact.
    CHECK(s.qdot.at("MP") == Approx(20 * r).margin(1e-6));
    double total = 0;
    for (const auto& [site, v] : s.grf) total += v;
    const double F = ft::force(ft::kRightStances, t);
    CHECK(total == Approx(F).margin(0.01));
    // Lever rule between heel (0), metatarsal heads (0.7) and toe (1).
    const double sf = std::clamp((ft::copFoot(tauD(t)) - ft::copFoot(tauD(t0))) / u1, 0.0, 1.0);
    const double heel = sf < 0.7 ? 1 - sf / 0.7 : 0, toe = sf > 0.7 ? (sf - 0.7) / 0.3 : 0;
    CHECK(s.grf.at("TCN") == Approx(heel * F).margin(0.02));
    CHECK(s.grf.at("MP") == Approx(toe * F).margin(0.02));
    CHECK(s.grf.at("5T") == Approx((1 - heel - toe) * F * 180.25 / 684.74).margin(0.02));
    CHECK(s.grf.at("1T") == Approx((1 - heel - toe) * F * 37.43 / 684.74).margin(0.02));
  }
  // Policies: angles hold, forces are zero off the ground, so the threshold force at
  // heel strike and toe-off shows up as jumps at the stance boundaries only.
  for (const auto& j : L.jumps()) {
    CHECK(j.quantity == "grf");
    CHECK(j.at_stance_boundary);
  }
  CHECK(R.report.find("stance 1: ") != std::string::npos);
  CHECK(R.report.find("(no IK)") != std::string::npos);
}

TEST_CASE("import: --stance picks another phase, --side l reads the l_ columns", "[mot][import]") {
  const auto& f = files();
  MotImportOptions opt;
  opt.stance = 2;
  const auto R2 = importMot(f.ik, f.grf, opt);
  CHECK(R2.chosen == 1);
  CHECK(R2.loads.duration_s == Approx(R2.phases[1].t1 - R2.phases[1].t0));
  opt.stance = 1;
  opt.side = 'l';
  const auto L = importMot(f.ik, f.grf, opt);
  REQUIRE(L.phases.size() == 1);
  const auto [t0, t1] = crossing(ft::kLeftStances[0], 20);
  CHECK(L.phases[0].t0 == Approx(t0).margin(1e-6));
  CHECK(L.phases[0].t1 == Approx(t1).margin(1e-6));
  CHECK(sample(L.loads, 50).q.at("TC") == Approx(-ft::ankleDeg((t0 + t1) / 2) * M_PI / 180).margin(1e-6));
  opt.side = 'r';
  opt.threshold_N = 650;  // closer to the peak: shorter stances
  const auto H = importMot(f.ik, f.grf, opt);
  const auto [h0, h1] = crossing(ft::kRightStances[0], 650);
  CHECK(H.phases[0].t0 == Approx(h0).margin(1e-5));
  CHECK(H.phases[0].t1 == Approx(h1).margin(1e-5));
}

TEST_CASE("import: the same inputs give byte-identical loads files", "[mot][import]") {
  const auto& f = files();
  const auto a = loadsToText(importMot(f.ik, f.grf, {}).loads, "../schema/loads.schema.json");
  const auto b = loadsToText(importMot(f.ik, f.grf, {}).loads, "../schema/loads.schema.json");
  CHECK(a == b);
  // And what is written reads back as a valid loads file with the same samples.
  const auto R = readLoadsText("imported.json", a);
  CHECK(sample(R, 42).q.at("TC") == Approx(sample(importMot(f.ik, f.grf, {}).loads, 42).q.at("TC")).margin(1e-9));
}

TEST_CASE("bad .mot input: FILE:LINE or FILE:LINE:COL, value and rule", "[mot][bad]") {
  const std::string ik = ft::ikText(), grf = ft::grfText();
  const auto swap = [](std::string s, const std::string& a, const std::string& b) {
    const auto at = s.find(a);
    REQUIRE(at != std::string::npos);
    return s.replace(at, a.size(), b);
  };
  expectError([&] { readMotText("x.mot", "Coordinates\nnRows=1\n"); }, "x.mot", "2", "endheader");
  // Row 1 of the IK data is line 12; its second value starts after 6 spaces + 12 chars + tab.
  const std::string row1 = "      " + ft::num(0.0) + "\t" + ft::num(ft::ankleDeg(0));
  expectError([&] { readMotText("x.mot", swap(ik, row1, "      " + ft::num(0.0) + "\tabc")); }, "x.mot", "12:20",
              "not a number");
  expectError([&] { readMotText("x.mot", swap(ik, row1, "      " + ft::num(0.0) + "\tnan")); }, "x.mot", "12:20",
              "not a finite number");
  expectError([&] { readMotText("x.mot", swap(ik, "nRows=301", "nRows=300")); }, "x.mot", "3", "declares 300 rows");
  expectError([&] { readMotText("x.mot", swap(ik, "nColumns=7", "nColumns=8")); }, "x.mot", "4", "declares 8 columns");
  expectError([&] { readMotText("x.mot", swap(ik, "nRows=301", "nRows=many")); }, "x.mot", "3", "non-negative integer");
  expectError([&] { readMotText("x.mot", swap(ik, "time\t", "tijd\t")); }, "x.mot", "11:1", "first column must be \"time\"");
  expectError([&] { readMotText("x.mot", swap(ik, "\tankle_angle_l", "\tankle_angle_r")); }, "x.mot", "11:49",
              "duplicate column label");
  // A row that stops early: line 13 has only the time.
  const std::string row2start = "      " + ft::num(0.01) + "\t";
  const auto at = ik.find(row2start);
  const auto eol = ik.find('\n', at);
  std::string shortRow = ik;
  shortRow.replace(at, eol - at, "      " + ft::num(0.01));
  expectError([&] { readMotText("x.mot", shortRow); }, "x.mot", "13:19", "1 values but 7 column labels");
  expectError([&] { readMotText("x.mot", swap(ik, "      " + ft::num(0.01) + "\t", "      " + ft::num(0.0) + "\t")); },
              "x.mot", "13:1", "time must increase strictly");
  expectError([&] { readMotText("x.mot", swap(grf, "datarows 4001", "datarows 4000")); }, "x.mot", "3", "declares 4000 rows");

  const auto& f = files();
  const std::string dir = ft::scratchDir("loads-mot-bad");
  ft::spit(dir + "/nodeg.mot", ft::ikText(false));
  expectError([&] { importMot(dir + "/nodeg.mot", f.grf, {}); }, dir + "/nodeg.mot", "1", "degrees");
  ft::spit(dir + "/nomtp.mot", swap(ik, "mtp_angle_r", "mtp_angle_x"));
  expectError([&] { importMot(dir + "/nomtp.mot", f.grf, {}); }, dir + "/nomtp.mot", "11", "no column \"mtp_angle_r\"");
  MotImportOptions opt;
  opt.threshold_N = 5000;
  expectError([&] { importMot(f.ik, f.grf, opt); }, f.grf, "", "no complete stance phase");
  opt = {};
  opt.stance = 3;
  expectError([&] { importMot(f.ik, f.grf, opt); }, "footmbs loads import-mot", "--stance", "only 2 usable");
  opt = {};
  opt.side = 'x';
  expectError([&] { importMot(f.ik, f.grf, opt); }, "footmbs loads import-mot", "--side", "r or l");
  opt = {};
  opt.threshold_N = -1;
  expectError([&] { importMot(f.ik, f.grf, opt); }, "footmbs loads import-mot", "--threshold", "> 0 N");
  expectError([&] { importMot(dir + "/missing.mot", f.grf, {}); }, dir + "/missing.mot", "", "");
}

TEST_CASE("real subject01 files: stance phases, angle ranges and force peaks of the data README", "[mot][real]") {
  const std::string dir = ft::sharedPath("data/opensim-subject01");
  if (!std::filesystem::exists(dir + "/subject01_walk1_grf.mot")) {
    WARN("skipped: " << dir << " is not present");
    return;
  }
  const auto R = importMot(dir + "/subject01_walk1_ik.mot", dir + "/subject01_walk1_grf.mot", {});
  INFO(R.report);
  const double expected[3][2] = {{0.618, 1.409}, {1.852, 2.634}, {3.077, 3.841}};
  std::vector<StancePhase> usable;
  for (const auto& p : R.phases)
    if (p.usable) usable.push_back(p);
  REQUIRE(usable.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(usable[i].t0 == Approx(expected[i][0]).margin(0.002));
    CHECK(usable[i].t1 == Approx(expected[i][1]).margin(0.002));
  }
  const StanceLoads& L = R.loads;
  const auto range = [&](const char* j) { return footmbs::test::angleRangeDeg(L, j); };
  CHECK(range("TC").first == Approx(-4.4).margin(0.1));
  CHECK(range("TC").second == Approx(16.2).margin(0.1));
  CHECK(range("TCN").first == Approx(-7.3).margin(0.1));
  CHECK(range("TCN").second == Approx(12.6).margin(0.1));
  // The sum over the sites is the measured vertical force: its double hump.
  double p1 = 0, p2 = 0, a1 = 0, a2 = 0;
  std::vector<double> total;
  for (int k = 0; k <= 1000; ++k) {
    double F = 0;
    for (const auto& [site, c] : L.grf) F += c.evalPercent(k / 10.0).value;
    total.push_back(F);
    if (k < 500 && F > p1) p1 = F, a1 = k;
    if (k >= 500 && F > p2) p2 = F, a2 = k;
  }
  double dip = 1e9;
  for (int k = static_cast<int>(a1); k <= a2; ++k) dip = std::min(dip, total[k]);
  CHECK(p1 == Approx(766).margin(5));
  CHECK(p2 == Approx(769).margin(5));
  CHECK(dip == Approx(593).margin(5));
  CHECK(R.report.find("peaks 766 N and 769 N, mid-stance dip 593 N") != std::string::npos);
  // A treadmill: the belt carries the foot back by most of the lab COP's travel.
  CHECK(R.belt_speed > 0.5);
  CHECK(R.cop_travel > 0.1);
  CHECK(R.cop_travel < 0.3);
}
