#include "loads/src/MotImport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "generator/common/FileIO.h"
#include "generator/common/InputError.h"
#include "loads/src/LoadsJson.h"
#include "loads/src/MotFile.h"

namespace footmbs::loads {

namespace {

// Thesis Table 4.5.1 peak forces of the metatarsal-head sites: their share of the
// metatarsal-head load.
const std::pair<const char*, double> kHeadShares[] = {
    {"1T", 37.43}, {"2T", 146.70}, {"3T", 165.40}, {"4T", 154.96}, {"5T", 180.25}};

double lerp(const std::vector<double>& t, const std::vector<double>& y, double x) {
  auto it = std::upper_bound(t.begin(), t.end(), x);
  std::size_t i = it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
  i = std::min(i, t.size() - 2);
  const double w = (x - t[i]) / (t[i + 1] - t[i]);
  return y[i] + w * (y[i + 1] - y[i]);
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

std::string baseName(const std::string& p) { return std::filesystem::path(p).filename().string(); }

}  // namespace

std::vector<StancePhase> detectStances(const std::vector<double>& t, const std::vector<double>& f, double thr) {
  std::vector<StancePhase> out;
  bool open = false;
  double rise = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const bool was = f[i - 1] > thr, is = f[i] > thr;
    if (was == is) continue;
    const double tc = t[i - 1] + (thr - f[i - 1]) / (f[i] - f[i - 1]) * (t[i] - t[i - 1]);
    if (is) {
      open = true;
      rise = tc;
    } else if (open) {
      open = false;
      if (tc - rise >= kMinImportStance) out.push_back({rise, tc, false});
    }
  }
  return out;
}

MotImportResult importMot(const std::string& ikPath, const std::string& grfPath, const MotImportOptions& opt) {
  const std::string cmd = "footmbs loads import-mot";
  if (opt.side != 'r' && opt.side != 'l')
    throw InputError(cmd, "--side", std::string(1, opt.side), "must be r or l");
  if (!(opt.threshold_N > 0) || !std::isfinite(opt.threshold_N))
    throw InputError(cmd, "--threshold", fmt("%g", opt.threshold_N), "must be a force > 0 N");
  if (opt.points < 4 || opt.points > static_cast<int>(kMaxKnots))
    throw InputError(cmd, "--points", std::to_string(opt.points),
                     "must lie in [4, " + std::to_string(kMaxKnots) + "]");
  if (opt.stance < 1) throw InputError(cmd, "--stance", std::to_string(opt.stance), "must be >= 1");

  const std::string ikText = readInputFile(ikPath), grfText = readInputFile(grfPath);
  const MotTable ik = readMotText(ikPath, ikText), grf = readMotText(grfPath, grfText);
  const std::string s(1, opt.side);
  if (!ik.in_degrees)
    throw InputError(ikPath, "1", "", "the header does not say whether angles are in degrees (inDegrees=yes|no)");
  const double toDeg = *ik.in_degrees ? 1.0 : 180.0 / M_PI;
  const std::pair<const char*, std::string> angleCols[] = {
      {"TC", "ankle_angle_" + s}, {"TCN", "subtalar_angle_" + s}, {"MP", "mtp_angle_" + s}};
  std::vector<std::size_t> angleIdx;
  for (const auto& [joint, col] : angleCols) angleIdx.push_back(ik.require(col, std::string("angle of joint ") + joint));

  // Right-foot plates are named "ground_force_*" or "r_ground_force_*", left "l_ground_force_*".
  std::string prefix = opt.side == 'l' ? "l_ground_force_" : "r_ground_force_";
  if (opt.side == 'r' && grf.find(prefix + "vy") == std::string::npos) prefix = "ground_force_";
  const auto& F = grf.columns[grf.require(prefix + "vy", "vertical force, Y up")];
  const auto& Fx = grf.columns[grf.require(prefix + "vx", "horizontal force along the walking axis X")];
  const auto& Px = grf.columns[grf.require(prefix + "px", "centre of pressure along X")];
  const auto& tg = grf.time();

  MotImportResult R;
  R.phases = detectStances(tg, F, opt.threshold_N);
  std::vector<int> usable;
  for (std::size_t i = 0; i < R.phases.size(); ++i) {
    auto& p = R.phases[i];
    p.usable = p.t0 >= ik.time().front() && p.t1 <= ik.time().back();
    if (p.usable) usable.push_back(static_cast<int>(i));
  }
  std::string& rep = R.report;
  rep += fmt("%g", static_cast<double>(R.phases.size())) + " complete stance phase(s) of the " +
         (opt.side == 'r' ? "right" : "left") + " foot in " + baseName(grfPath) + fmt(" (vertical force > %g N):\n", opt.threshold_N);
  for (std::size_t i = 0, u = 0; i < R.phases.size(); ++i) {
    const auto& p = R.phases[i];
    rep += p.usable ? fmt("  stance %g: ", static_cast<double>(++u)) : std::string("  (no IK)  ");
    rep += fmt("%.3f-%.3f s (%.3f s)", p.t0, p.t1, p.t1 - p.t0);
    if (!p.usable) rep += fmt(", outside the IK data %g-%g s", ik.time().front(), ik.time().back());
    rep += "\n";
  }
  if (usable.empty())
    throw InputError(grfPath, "", "", "no complete stance phase above " + fmt("%g", opt.threshold_N) +
                                          " N lies within the IK data's time range");
  if (opt.stance > static_cast<int>(usable.size()))
    throw InputError(cmd, "--stance", std::to_string(opt.stance),
                     "there are only " + std::to_string(usable.size()) + " usable stance phases");
  R.chosen = usable[opt.stance - 1];
  const double t0 = R.phases[R.chosen].t0, t1 = R.phases[R.chosen].t1, T = t1 - t0;

  // Walking direction and belt speed (see the header).
  double impulse = 0, sw = 0, st = 0, sp = 0, stt = 0, stp = 0;
  for (std::size_t i = 0; i < tg.size(); ++i) {
    const double tau = (tg[i] - t0) / T;
    if (tau >= 0.5 && tau <= 1) impulse += Fx[i];
    if (tau >= 0.55 && tau <= 0.85) {
      sw += 1, st += tg[i], sp += Px[i], stt += tg[i] * tg[i], stp += tg[i] * Px[i];
    }
  }
  R.walking_direction = impulse < 0 ? -1 : 1;
  const double denom = sw * stt - st * st;
  const double slope = sw >= 2 && denom > 0 ? (sw * stp - st * sp) / denom : 0;
  R.belt_speed = std::max(0.0, -R.walking_direction * slope);
  const double p0 = lerp(tg, Px, t0);
  const auto progression = [&](double t) { return R.walking_direction * (lerp(tg, Px, t) - p0) + R.belt_speed * (t - t0); };
  R.cop_travel = progression(t1);
  if (!(R.cop_travel > 0))
    throw InputError(grfPath, std::to_string(grf.row_line.back()), fmt("%.4g m", R.cop_travel),
                     "the centre of pressure does not travel from heel to toe relative to the foot in this stance; "
                     "the force cannot be spread over the sites");

  // Uniform grid in %, the IK angles through a not-a-knot spline in time.
  const int N = opt.points;
  std::vector<double> pct(N), tk(N);
  for (int k = 0; k < N; ++k) {
    pct[k] = 100.0 * k / (N - 1);
    tk[k] = k == N - 1 ? t1 : t0 + pct[k] / 100.0 * T;
  }
  StanceLoads& L = R.loads;
  const std::string ikName = baseName(ikPath), grfName = baseName(grfPath);
  const std::string span = fmt("t %.4f-%.4f s", t0, t1);
  for (std::size_t a = 0; a < 3; ++a) {
    const auto& col = ik.columns[angleIdx[a]];
    const CubicSpline inTime(ik.time(), col);
    std::vector<double> deg(N);
    for (int k = 0; k < N; ++k) deg[k] = inTime.value(tk[k]) * toDeg;
    const std::string joint = angleCols[a].first;
    L.angle.emplace(joint, makeCurve("/joints/" + joint + "/angle", joint, "angle", "deg", Outside::Hold, pct, deg,
                                     angleCols[a].second + " of " + ikName + ", " + span +
                                         ", not-a-knot spline in time resampled at " + std::to_string(N) + " points"));
  }
  std::map<std::string, std::vector<double>> share;
  for (const char* site : {"TCN", "1T", "2T", "3T", "4T", "5T", "MP"}) share[site].assign(N, 0.0);
  double headTotal = 0;
  for (const auto& h : kHeadShares) headTotal += h.second;
  for (int k = 0; k < N; ++k) {
    const double f = lerp(tg, F, tk[k]);
    const double sfrac = std::clamp(progression(tk[k]) / R.cop_travel, 0.0, 1.0);
    const double m = kMetatarsalHeadFraction;
    const double heel = sfrac <= m ? 1 - sfrac / m : 0;
    const double toe = sfrac <= m ? 0 : (sfrac - m) / (1 - m);
    share["TCN"][k] = heel * f;
    share["MP"][k] = toe * f;
    for (const auto& h : kHeadShares) share[h.first][k] = (1 - heel - toe) * f * h.second / headTotal;
  }
  for (const auto& [site, v] : share)
    L.grf.emplace(site, makeCurve("/sites/" + site + "/grf", site, "grf", "N", Outside::Zero, pct, v,
                                  prefix + "vy of " + grfName + ", " + span + ", spread by the COP rule"));

  L.name = ikName + " stance " + std::to_string(opt.stance) + " (" + (opt.side == 'r' ? "right" : "left") + " foot)";
  L.synthetic = false;
  L.duration_s = T;
  L.description =
      "Measured loads imported from OpenSim files: stance " + std::to_string(opt.stance) + fmt(" (%.4f-%.4f s", t0, t1) +
      fmt(", vertical force above %g N)", opt.threshold_N) + " of the " + (opt.side == 'r' ? "right" : "left") +
      " foot. Angles of TC (ankle), TCN (subtalar) and MP (mtp) from inverse kinematics; no joint torques. The "
      "vertical force is spread over the sites by the centre-of-pressure rule of docs/loads.md (heel at 0, "
      "metatarsal heads at " + fmt("%g", kMetatarsalHeadFraction) + fmt(", first toe at 1 of the COP travel; walking direction %+g X", R.walking_direction) +
      fmt(", belt speed %.4f m/s, COP travel relative to the foot %.4f m).", R.belt_speed, R.cop_travel);
  L.sources = {ikName + " (FNV-1a " + fnv1a64Hex(ikText) + ")", grfName + " (FNV-1a " + fnv1a64Hex(grfText) + ")"};

  // What the user checks the import against: angle ranges and the force's double hump.
  rep += "using stance " + std::to_string(opt.stance) + fmt(": %.3f-%.3f s\n", t0, t1);
  for (const auto& [joint, col] : angleCols) {
    const auto& y = L.angle.at(joint).spline.values();
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    rep += "  " + col + " (" + joint + "): " + fmt("%.1f to %.1f deg\n", *lo * 180 / M_PI, *hi * 180 / M_PI);
  }
  double peak1 = 0, peak2 = 0, tp1 = t0, tp2 = t1;
  for (std::size_t i = 0; i < tg.size(); ++i) {
    if (tg[i] < t0 || tg[i] > t1) continue;
    if (tg[i] < t0 + T / 2 && F[i] > peak1) peak1 = F[i], tp1 = tg[i];
    if (tg[i] >= t0 + T / 2 && F[i] > peak2) peak2 = F[i], tp2 = tg[i];
  }
  double dip = peak1;
  for (std::size_t i = 0; i < tg.size(); ++i)
    if (tg[i] > tp1 && tg[i] < tp2) dip = std::min(dip, F[i]);
  rep += fmt("  vertical force: peaks %.0f N and %.0f N, mid-stance dip %.0f N\n", peak1, peak2, dip);
  rep += fmt("  walking direction %+g X, belt speed %.3f m/s, COP travel relative to the foot %.3f m\n",
             R.walking_direction, R.belt_speed, R.cop_travel);
  return R;
}

}  // namespace footmbs::loads
