#include "verify/Verify.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <sstream>

#include "loads/src/StanceLoads.h"
#include "verify/Comparison.h"
#include "verify/Energy.h"
#include "verify/Isolation.h"
#include "verify/Lint.h"
#include "verify/Parallel.h"
#include "verify/RandomStates.h"
#include "verify/StanceCases.h"

namespace footmbs::verify {

namespace {

constexpr const char* kResultsFormat = "footmbs-results/1";

std::string fmt(double v, int precision = 3) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "Inf" : "-Inf");
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

// Every k-th sample is kept for the plots so that results.json stays small.
int decimation(int samples) { return std::max(1, (samples - 1 + 199) / 200); }

struct CaseRun {
  LoadCase c;
  Agreement agreement;
  Json series;   // per coordinate, per engine, decimated
};

Json coordinateList(const Model& m) {
  Json c = Json::array();
  for (int i = 0; i < m.nv; ++i) c.push_back(coordinateName(m, i));
  return c;
}

Json modelSummary(const Model& m) {
  double total = 0;
  for (const Body& b : m.bodies) total += b.mass;
  Json bodies = Json::array();
  for (const Body& b : m.bodies) bodies.push_back(b.name);
  Json joints = Json::array();
  for (const Joint& j : m.joints) joints.push_back({{"name", j.name}, {"type", toString(j.type)}});
  return {{"name", m.name}, {"bodies", bodies}, {"joints", joints}, {"total_mass", total}, {"nq", m.nq}, {"nv", m.nv},
          {"sites", static_cast<int>(m.sites.size())}};
}

// Explains an implausible acceleration at coordinate `coord` from the static findings.
Finding implausible(const Model& m, int coord, double peak, double at, const std::string& load,
                    const std::vector<Finding>& lint) {
  Finding f{"implausible-acceleration", Severity::Error, coordinateName(m, coord), "", load, "", "anatomy"};
  f.message = "q'' of " + f.joint + " reaches " + fmt(peak) + " rad/s^2 at " + fmt(at) + " % of stance under " +
              (load.empty() ? "the loads" : load);
  f.evidence = {{"peak_qddot", peak}, {"percent", at}};
  // The cause is the singular hinge nearest this joint: its own, else any other.
  // Prefer this joint's own singular hinge when it is a root cause, else the first root
  // cause anywhere (a singular descendant poisons its ancestors' accelerations too).
  const Finding* best = nullptr;
  for (const Finding& l : lint)
    if (l.code == "singular-hinge-inertia" && l.evidence.count("root_cause") && (best == nullptr || l.joint == f.joint))
      best = &l;
  if (!best)
    for (const Finding& l : lint)
      if (l.code == "singular-hinge-inertia" && (best == nullptr || l.joint == f.joint)) best = &l;
  if (!best)
    for (const Finding& l : lint)
      if (l.severity == Severity::Error && (l.code == "massless-body" || l.code == "near-massless-body" ||
                                            l.code == "zero-axis" || l.code == "coaxial-joints"))
        best = &l;
  if (best) {
    f.body = best->body;
    f.pointer = best->pointer;
    f.cause = (best->joint == f.joint ? "" : "joint " + best->joint + ": ") + best->cause;
    f.fix = best->fix;
    f.evidence["hinge_D"] = best->evidence.count("D") ? best->evidence.at("D") : NAN;
  } else {
    f.cause = "no static fault explains it: the load itself is large for the segment's inertia";
    f.fix = "check the load curve's units and magnitude";
  }
  return f;
}

// The stance load cases over every sample, in one engine set: agreement per case, the
// decimated series for the plots, the energy comparison and the power balance.
struct StanceRun {
  std::vector<CaseRun> runs;
  Json percents = Json::array();
  Json target = Json::object();
  Json energySeries = Json::object();
  double maxEnergyRel[2] = {0, 0};   // T, V: simbody vs aba
  double maxEnergyRelCrba[2] = {0, 0};
  PowerBalance power;
};

void runStance(EngineSet& es, const loads::StanceLoads& loads, const Settings& st, StanceRun& sr) {
  const Model& m = es.model();
  DynamicsResult out[kEngines];
  for (auto& o : out) o = aba::makeResult(es.abaModel());
  const int every = decimation(st.samples);
  for (int k = 0; k < st.samples; ++k) {
    const double pct = st.samples == 1 ? 0.0 : 100.0 * k / (st.samples - 1);
    const loads::Sample sample = loads::sample(loads, pct);
    const bool keep = k % every == 0 || k == st.samples - 1;
    if (keep) {
      sr.percents.push_back(pct);
      const Eigen::VectorXd t = targetQddot(m, sample);
      for (int i = 0; i < m.nv; ++i) sr.target[coordinateName(m, i)].push_back(num(t[i]));
    }
    for (CaseRun& run : sr.runs) {
      State s;
      Loading l;
      buildCase(m, sample, run.c, s, l);
      es.run(s, l, out);
      run.agreement.add(out, pct);
      if (keep)
        for (int i = 0; i < m.nv; ++i)
          for (int e = 0; e < kEngines; ++e)
            if (e != kSimbody || es.hasSimbody())
              run.series[coordinateName(m, i)][engineName(e)].push_back(num(out[e].qddot[i]));
      if (run.c == LoadCase::All) {
        for (int e : {kCrba, kSimbody}) {
          if (e == kSimbody && !es.hasSimbody()) continue;
          double* dst = e == kSimbody ? sr.maxEnergyRel : sr.maxEnergyRelCrba;
          const double dT = std::abs(out[e].kinetic_energy - out[kAba].kinetic_energy) /
                            std::max(std::abs(out[kAba].kinetic_energy), 1e-12);
          const double dV = std::abs(out[e].potential_energy - out[kAba].potential_energy) /
                            std::max(std::abs(out[kAba].potential_energy), 1e-12);
          dst[0] = std::max(dst[0], std::isfinite(dT) ? dT : INFINITY);
          dst[1] = std::max(dst[1], std::isfinite(dV) ? dV : INFINITY);
        }
        if (keep)
          for (int e = 0; e < kEngines; ++e)
            if (e != kSimbody || es.hasSimbody()) {
              sr.energySeries[engineName(e)]["T"].push_back(num(out[e].kinetic_energy));
              sr.energySeries[engineName(e)]["V"].push_back(num(out[e].potential_energy));
            }
        // The power balance is a finite-difference check; a tenth of the samples is plenty.
        if (k % (10 * every) == 0)
          for (int e = 0; e < kEngines; ++e) {
            if (e == kSimbody && !es.hasSimbody()) continue;
            const double res = powerResidual(es, e, s, l, st.power_step, 1e-6);
            if (!(res <= sr.power.max_rel_residual[e])) {
              sr.power.max_rel_residual[e] = std::isfinite(res) ? res : INFINITY;
              sr.power.worst_at[e] = pct;
            }
          }
      }
    }
  }
}

// The random states, in one engine set.
struct RandomRun {
  Agreement agreement;
  double eT = 0, eV = 0;   // T, V: simbody vs aba, relative
};

void runRandom(EngineSet& es, const Settings& st, RandomRun& rr) {
  const Model& m = es.model();
  DynamicsResult out[kEngines];
  for (auto& o : out) o = aba::makeResult(es.abaModel());
  std::mt19937_64 rng(st.seed);
  for (int k = 0; k < st.random_states; ++k) {
    State s;
    Loading l;
    randomStateAndLoading(m, rng, s, l);
    es.run(s, l, out);
    rr.agreement.add(out, k);
    if (es.hasSimbody()) {
      rr.eT = std::max(rr.eT, std::abs(out[kSimbody].kinetic_energy - out[kAba].kinetic_energy) /
                                  std::max(std::abs(out[kAba].kinetic_energy), 1e-12));
      rr.eV = std::max(rr.eV, std::abs(out[kSimbody].potential_energy - out[kAba].potential_energy) /
                                  std::max(std::abs(out[kAba].potential_energy), 1e-12));
    }
  }
}

// One way of joining the thesis's helper segments: its faults, hinge inertias and
// largest acceleration.
// `ves` is the variant's engine set (null without loads).
Json helperJoinMode(const std::string& mode, const Model& vm, EngineSet* ves, const loads::StanceLoads* loads,
                    const Settings& st) {
  LintResult vl = lintModel(vm, st);
  Json codes = Json::array();
  for (const Finding& f : vl.findings)
    if (f.severity == Severity::Error) codes.push_back({{"code", f.code}, {"joint", f.joint}, {"body", f.body},
                                                        {"message", f.message}, {"cause", f.cause}});
  double peak = 0;
  std::string peakJoint;
  bool built = true;
  bool agreeMode = true;
  if (loads && ves) {
    built = ves->hasSimbody();
    DynamicsResult vo[kEngines];
    for (auto& o : vo) o = aba::makeResult(ves->abaModel());
    Agreement ag(vm, built);
    for (int k = 0; k <= 100; ++k) {
      State s;
      Loading l;
      buildCase(vm, loads::sample(*loads, k), LoadCase::All, s, l);
      ves->run(s, l, vo);
      ag.add(vo, k);
    }
    int coord = 0;
    peak = ag.maxAbsAccel(&coord);
    peakJoint = vm.nv ? coordinateName(vm, coord) : "";
    agreeMode = ag.passes(st.tol_simbody, st.tol_crba);
  }
  Json hinge = Json::array();
  for (const HingeRow& row : vl.hinge) hinge.push_back({{"joint", row.joint}, {"D_min", num(row.D_min)}, {"ratio", num(row.ratio)}});
  return {{"mode", mode}, {"bodies", static_cast<int>(vm.bodies.size())},
          {"max_abs_qddot", num(peak)}, {"at_joint", peakJoint}, {"simbody_built", built},
          {"engines_agree", agreeMode}, {"faults", codes}, {"hinge_inertia", hinge}};
}

std::string verdictText(const Json& r) {
  std::ostringstream s;
  const bool agree = r["verdict"]["engines_agree"];
  const int errors = r["verdict"]["errors"];
  s << (agree ? "The engines agree: " : "The engines DISAGREE: ");
  s << "ABA, CRBA/RNEA" << (r["engines"]["simbody"]["built"].get<bool>() ? " and Simbody" : " (Simbody could not be built)");
  s << " over " << r["settings"]["samples"].get<int>() << " stance samples x " << kLoadCases << " load cases and "
    << r["settings"]["random_states"].get<int>() << " random states; the worst difference is "
    << r["verdict"]["worst"]["what"].get<std::string>() << ". ";
  if (errors == 0) {
    s << "No fault was found.";
  } else {
    s << errors << " fault" << (errors == 1 ? "" : "s") << " found";
    // An explosion first, with its root cause; then the rest in their stable order.
    const Json* worst = nullptr;
    double peak = -1;
    for (const auto& f : r["findings"])
      if (f["code"] == "implausible-acceleration") {
        const Json& p = f["evidence"]["peak_qddot"];
        const double v = p.is_number() ? p.get<double>() : INFINITY;
        if (v > peak) {
          peak = v;
          worst = &f;
        }
      }
    if (worst)
      s << ". The accelerations explode: " << (*worst)["message"].get<std::string>() << "; cause: "
        << (*worst)["cause"].get<std::string>() << " (body " << (*worst)["body"].get<std::string>() << ", input "
        << (*worst)["pointer"].get<std::string>() << "). Fix: " << (*worst)["fix"].get<std::string>() << ". Also";
    s << ":";
    std::vector<const Json*> ordered;
    for (const char* first : {"singular-hinge-inertia", ""})
      for (const auto& f : r["findings"]) {
        if (f["severity"] != "error" || f["code"] == "implausible-acceleration") continue;
        const bool isFirst = f["code"] == "singular-hinge-inertia" && f["evidence"].contains("root_cause");
        if ((std::string(first).empty()) != !isFirst) continue;
        ordered.push_back(&f);
      }
    int listed = 0;
    for (const Json* fp : ordered) {
      const Json& f = *fp;
      if (listed++ == 4) {
        s << " ...";
        break;
      }
      s << " [" << f["code"].get<std::string>() << "] " << f["message"].get<std::string>();
      if (!f["cause"].get<std::string>().empty()) s << " — cause: " << f["cause"].get<std::string>();
      if (!f["pointer"].get<std::string>().empty()) s << " (input " << f["pointer"].get<std::string>() << ")";
      s << ";";
    }
  }
  return s.str();
}

}  // namespace

Json runVerification(const VerifyInput& in, const Settings& st) {
  const Model& m = *in.model;
  Json r = Json::object();
  r["format"] = kResultsFormat;
  r["inputs"] = {{"model", {{"file", in.input_file}, {"kind", in.input_kind}, {"fnv1a64", in.input_hash}}},
                 {"loads", {{"file", in.loads_file}, {"fnv1a64", in.loads_hash}, {"name", in.loads ? in.loads->name : ""}}}};
  r["settings"] = st.toJson();
  r["model"] = modelSummary(m);
  r["coordinates"] = coordinateList(m);

  // 1. Static checks.
  LintResult lint = lintModel(m, st, in.input_kind == "model");
  std::vector<Finding> findings = lint.findings;
  if (in.loads) {
    auto lf = lintLoads(*in.loads, m, st);
    findings.insert(findings.end(), lf.begin(), lf.end());
  }
  Json hinge = Json::array();
  for (const HingeRow& h : lint.hinge)
    hinge.push_back({{"joint", h.joint}, {"D_min", num(h.D_min)}, {"M_ii", num(h.M_ii)}, {"ratio", num(h.ratio)}});
  r["lint"] = {{"hinge_inertia", hinge},
               {"inertia_scale", num(lint.inertia_scale)},
               {"mass_matrix_condition", num(lint.mass_condition)},
               {"total_mass", lint.total_mass}};

  EngineSet es(m);
  r["engines"] = {{"aba", {{"built", true}}},
                  {"crba", {{"built", true}}},
                  {"simbody", {{"built", es.hasSimbody()}, {"error", es.simbodyError()}}}};
  if (!es.hasSimbody()) {
    Finding f{"engine-build-failed", Severity::Error, "", "", "", "", "model"};
    f.message = "Simbody could not be built from the model: " + es.simbodyError();
    f.cause = "the model has a feature no physical mechanism has (e.g. a zero joint axis)";
    f.fix = "see the other findings for the joint";
    findings.push_back(f);
  }

  // 2.-4. Stance cases, random states and the passive simulation are independent: each
  // runs in its own engine set, side by side (verify/Parallel.h), and is merged below
  // in a fixed order. The helper join modes (thesis anatomy only) join them.
  const bool haveLoads = in.loads != nullptr;
  StanceRun stance;
  for (int c = 0; c < kLoadCases; ++c)
    stance.runs.push_back({static_cast<LoadCase>(c), Agreement(m, es.hasSimbody()), Json::object()});
  RandomRun random{Agreement(m, es.hasSimbody())};
  State s0 = State::zero(m);
  if (haveLoads) {
    Loading unused;
    buildCase(m, loads::sample(*in.loads, 0.0), LoadCase::Gravity, s0, unused);
  }
  Json simulation;
  bool simOk = true;
  std::string simWhy;
  std::vector<Json> modes(in.helper_variants.size());
  {
    // The engine sets are built here, one after the other, so that the threads only
    // ever run engines, each its own.
    EngineSet simEngines(m), randomEngines(m);
    std::vector<std::unique_ptr<EngineSet>> modeEngines;
    for (const auto& variant : in.helper_variants)
      modeEngines.push_back(in.loads ? std::make_unique<EngineSet>(variant.second) : nullptr);
    // Longest first: the simulation (with Simbody's reference integrator), the random
    // states, the stance cases, then the join modes.
    std::vector<std::function<void()>> tasks;
    tasks.push_back([&] { simulation = passiveSimulation(simEngines, s0, st, &simOk, &simWhy); });
    tasks.push_back([&] { runRandom(randomEngines, st, random); });
    if (haveLoads) tasks.push_back([&] { runStance(es, *in.loads, st, stance); });
    for (std::size_t i = 0; i < in.helper_variants.size(); ++i)
      tasks.push_back([&, i] {
        modes[i] = helperJoinMode(in.helper_variants[i].first, in.helper_variants[i].second, modeEngines[i].get(), in.loads, st);
      });
    runTasks(tasks, in.threads);
  }
  const std::vector<CaseRun>& runs = stance.runs;
  Json cases = Json::object();
  bool agree = es.hasSimbody();
  double worstRel = 0;
  std::string worstWhat = "none";
  for (const CaseRun& run : runs) {
    const bool pass = run.agreement.passes(st.tol_simbody, st.tol_crba);
    if (haveLoads) agree = agree && pass;
    cases[toString(run.c)] = {{"description", describe(run.c)},
                              {"pass", pass},
                              {"joints", run.agreement.toJson(st.tol_simbody, st.tol_crba)},
                              {"series", run.series}};
    for (int e : {kSimbody, kCrba}) {
      int coord = 0;
      const double w = run.agreement.worstRel(e, &coord);
      if (w > worstRel) {
        worstRel = w;
        worstWhat = fmt(w) + " (relative, ABA vs " + std::string(engineName(e)) + ") at " + coordinateName(m, coord) +
                    " in the " + toString(run.c) + " case at " + fmt(run.agreement.joints()[coord].worst_at[e]) + " %";
      }
    }
  }
  r["stance"] = {{"available", haveLoads}, {"percent", stance.percents}, {"target_qddot", stance.target}, {"cases", cases},
                 {"energy", stance.energySeries}};

  // Implausible accelerations, explained from the static findings.
  if (haveLoads) {
    for (int i = 0; i < m.nv; ++i) {
      // The single-load cases are unbalanced by construction (a GRF alone on a leg-fixed
      // foot accelerates it hard); only loads that belong together, and gravity and the
      // velocity terms alone, must stay plausible.
      const JointAgreement* worst = nullptr;
      for (LoadCase c : {LoadCase::All, LoadCase::Gravity, LoadCase::Velocity}) {
        const JointAgreement& ja = runs[static_cast<int>(c)].agreement.joints()[i];
        const double a = ja.non_finite[kAba] ? INFINITY : ja.max_abs[kAba];
        if (a > st.accel_bound && (!worst || a > worst->max_abs[kAba] || ja.non_finite[kAba])) worst = &ja;
      }
      if (!worst) continue;
      const JointAgreement& all = *worst;
      const double peak = all.non_finite[kAba] ? INFINITY : all.max_abs[kAba];
      std::string load;
      for (const CaseRun& run : runs) {
        if (run.c == LoadCase::All) continue;
        const JointAgreement& ja = run.agreement.joints()[i];
        if (ja.non_finite[kAba] || ja.max_abs[kAba] > st.accel_bound) load += (load.empty() ? "" : ", ") + std::string(toString(run.c));
      }
      findings.push_back(implausible(m, i, peak, all.peak_at, load.empty() ? "all loads together" : load, lint.findings));
    }
  }

  // 3. Random states.
  {
    const Agreement& ag = random.agreement;
    const bool pass = ag.passes(st.tol_simbody, st.tol_crba);
    agree = agree && pass;
    for (int e : {kSimbody, kCrba}) {
      int coord = 0;
      const double w = ag.worstRel(e, &coord);
      if (w > worstRel) {
        worstRel = w;
        worstWhat = fmt(w) + " (relative, ABA vs " + std::string(engineName(e)) + ") at " + coordinateName(m, coord) +
                    " in random state " + fmt(ag.joints()[coord].worst_at[e], 6);
      }
    }
    r["random_states"] = {{"count", st.random_states},
                          {"pass", pass},
                          {"joints", ag.toJson(st.tol_simbody, st.tol_crba)},
                          {"energy_rel_diff_simbody", {{"T", num(random.eT)}, {"V", num(random.eV)}}}};
  }

  // 4. Energy.
  {
    Json e = Json::object();
    const double* maxEnergyRel = stance.maxEnergyRel;
    const PowerBalance& power = stance.power;
    e["stance_energy_rel_diff"] = {{"simbody", {{"T", num(maxEnergyRel[0])}, {"V", num(maxEnergyRel[1])}}},
                                   {"crba", {{"T", num(stance.maxEnergyRelCrba[0])}, {"V", num(stance.maxEnergyRelCrba[1])}}},
                                   {"tolerance", st.tol_energy}};
    Json pb = Json::object();
    for (int k = 0; k < kEngines; ++k)
      if (k != kSimbody || es.hasSimbody())
        pb[engineName(k)] = {{"max_rel_residual", num(power.max_rel_residual[k])}, {"worst_at", power.worst_at[k]},
                             {"pass", power.max_rel_residual[k] <= st.power_rel}};
    e["power_balance"] = pb;
    e["simulation"] = simulation;
    e["simulation"]["pass"] = simOk;
    r["energy"] = e;
    const bool energyAgree = haveLoads ? (maxEnergyRel[0] <= st.tol_energy && maxEnergyRel[1] <= st.tol_energy) : true;
    if (!energyAgree) agree = false;
    if (!simOk) {
      Finding f{"simulation-energy-drift", Severity::Error, "", "", "gravity", "", "model"};
      f.message = "the passive 1 s simulation fails: " + simWhy;
      f.cause = "accelerations too large for the step, or an engine inconsistent with its own energy";
      f.fix = "see the hinge-inertia findings; a singular hinge makes the motion unbounded";
      findings.push_back(f);
    }
  }

  // 5. Isolation of a disagreement: the smallest failing case.
  if (!agree && haveLoads && es.hasSimbody()) {
    const JointAgreement* worst = nullptr;
    double w = -1;
    for (const JointAgreement& ja : runs[static_cast<int>(LoadCase::All)].agreement.joints())
      if (ja.max_rel_diff[kSimbody] > w) {
        w = ja.max_rel_diff[kSimbody];
        worst = &ja;
      }
    if (worst) r["isolation"] = bisectDisagreement(m, loads::sample(*in.loads, worst->worst_at[kSimbody]), st);
  }
  if (!agree) {
    Finding f{"engines-disagree", Severity::Error, "", "", "", "", "model"};
    f.message = "the engines disagree beyond tolerance: " + worstWhat;
    f.cause = "either an engine is wrong or the model is singular so that rounding dominates";
    f.fix = "see the isolation section for the smallest failing case";
    if (r.contains("isolation") && r["isolation"].value("reproduced", false)) {
      f.joint = r["isolation"]["worst_joint"];
      f.message += "; smallest failing case: bodies " + r["isolation"]["bodies"].dump() + ", loads " +
                   r["isolation"]["loads"].dump();
    }
    findings.push_back(f);
  }

  // The thesis's helper segments, joined each possible way.
  if (!in.helper_variants.empty()) r["helper_join_modes"] = modes;

  sortFindings(findings);
  Json jf = Json::array();
  int errors = 0;
  for (const Finding& f : findings) {
    jf.push_back(f.toJson());
    errors += f.severity == Severity::Error;
  }
  r["findings"] = jf;
  r["verdict"] = {{"engines_agree", agree},
                  {"errors", errors},
                  {"worst", {{"rel_diff", num(worstRel)}, {"what", worstWhat}}},
                  {"exit_status", (agree && errors == 0) ? 0 : 1}};
  r["verdict"]["text"] = verdictText(r);
  return r;
}

int exitStatus(const Json& results) { return results.at("verdict").at("exit_status").get<int>(); }

}  // namespace footmbs::verify
