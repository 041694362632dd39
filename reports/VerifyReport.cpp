#include "reports/VerifyReport.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <future>
#include <sstream>
#include <thread>

#include "generator/common/FileIO.h"
#include "generator/model/ModelJson.h"
#include "reports/Figures.h"
#include "reports/MarkdownTable.h"
#include "reports/ModelDrawing.h"
#include "reports/ModelTables.h"
#include "reports/NumberFormat.h"
#include "reports/Plot.h"
#include "reports/Published.h"

namespace footmbs::report {

namespace {

// A results number, which may be a string for NaN/Inf.
double val(const Json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "Inf") return INFINITY;
    if (s == "-Inf") return -INFINITY;
  }
  return NAN;
}
std::string g(const Json& j) { return general(val(j)); }
std::string passFail(bool ok) { return ok ? "pass" : "**FAIL**"; }

std::vector<double> series(const Json& arr) {
  std::vector<double> v;
  for (const auto& x : arr) v.push_back(val(x));
  return v;
}

std::string figureName(const std::string& kind, const std::string& coord) {
  std::string s = "fig-" + kind + "-";
  for (char c : coord) s += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return s + ".svg";
}

struct Figure {
  std::string file;
  std::string svg;
};

// The report's figures: the model drawing directly, the plots as gnuplot jobs that are
// drawn together in one gnuplot process (its start-up costs more than a figure).
struct FigureJobs {
  std::vector<Figure> figures;          // svg empty for a plot until drawn
  std::vector<std::size_t> plotIndex;   // figures[plotIndex[k]] is drawn by jobs[k]
  std::vector<GnuplotJob> jobs;

  void add(const std::string& file, GnuplotJob job) {
    plotIndex.push_back(figures.size());
    figures.push_back({file, ""});
    jobs.push_back(std::move(job));
  }
  std::vector<Figure> draw() {
    std::vector<std::string> svgs = runGnuplotJobs(jobs);
    for (std::size_t k = 0; k < svgs.size(); ++k) figures[plotIndex[k]].svg = std::move(svgs[k]);
    return std::move(figures);
  }
};

Model embeddedModel(const Json& r) { return modelFromJson("results.json", r.at("model_compiled")); }

std::string findingsTable(const Json& r) {
  MarkdownTable t;
  t.column("severity").column("code").column("joint").column("body").column("load").column("input").column("evidence")
      .column("likely cause").column("suggested fix");
  for (const auto& f : r["findings"]) {
    std::string ev;
    for (auto it = f["evidence"].begin(); it != f["evidence"].end(); ++it)
      ev += (ev.empty() ? "" : ", ") + it.key() + " = " + g(it.value());
    std::string input = f["pointer"].get<std::string>();
    if (!input.empty()) input = "`" + input + "` (" + f["input"].get<std::string>() + ")";
    t.row({f["severity"], "`" + f["code"].get<std::string>() + "`", escapeText(f["joint"]), escapeText(f["body"]),
           escapeText(f["load"]), input, ev, escapeText(f["message"].get<std::string>() + ". " + f["cause"].get<std::string>()),
           escapeText(f["fix"])});
  }
  return t.str();
}

std::string agreementTable(const Json& cases, const Json& coords, bool simbody) {
  MarkdownTable t;
  t.column("case").column("joint").column("max abs q'' ABA (rad/s^2)", Align::Right);
  if (simbody)
    t.column("max abs diff Simbody (rad/s^2)", Align::Right).column("rel. diff Simbody", Align::Right).column("Simbody");
  t.column("max abs diff CRBA (rad/s^2)", Align::Right).column("rel. diff CRBA", Align::Right).column("CRBA");
  for (auto c = cases.begin(); c != cases.end(); ++c) {
    for (const auto& coord : coords) {
      const Json& j = c.value()["joints"][coord.get<std::string>()];
      std::vector<std::string> row = {c.key(), coord, g(j["max_abs_qddot"]["aba"])};
      if (simbody) {
        const Json& s = j["aba_vs_simbody"];
        row.insert(row.end(), {g(s["max_abs_diff"]), g(s["max_rel_diff"]), passFail(s["pass"])});
      }
      const Json& k = j["aba_vs_crba"];
      row.insert(row.end(), {g(k["max_abs_diff"]), g(k["max_rel_diff"]), passFail(k["pass"])});
      t.row(row);
    }
  }
  return t.str();
}

}  // namespace

static std::vector<Figure> buildFigures(const Json& r, const Model& m) {
  FigureJobs figs;
  figs.figures.push_back({"model.svg", modelDrawingSvg(m)});
  const Json& stance = r["stance"];
  const bool simbody = r["engines"]["simbody"]["built"];
  if (stance["available"]) {
    const std::vector<double> pct = series(stance["percent"]);
    for (const auto& c : r["coordinates"]) {
      const std::string coord = c;
      const Json& all = stance["cases"]["all"]["series"][coord];
      std::vector<Series> curves;
      curves.push_back({"ABA", {}, series(all["aba"])});
      curves.push_back({"CRBA/RNEA", {}, series(all["crba"])});
      if (simbody) curves.push_back({"Simbody", {}, series(all["simbody"])});
      if (stance["target_qddot"].contains(coord)) curves.push_back({"target spline q̈", {}, series(stance["target_qddot"][coord])});
      figs.add(figureName("qddot", coord), linePlotJob(stanceAccelerationPlot(coord, pct, curves)));
      std::vector<Series> split;
      for (const char* cs : {"gravity", "velocity", "torques", "grf", "tissue", "all"})
        split.push_back({cs, pct, series(stance["cases"][cs]["series"][coord]["aba"])});
      figs.add(figureName("split", coord), linePlotJob(loadComponentPlot(coord, split)));
    }
  }
  const Json& sim = r["energy"]["simulation"];
  std::vector<Series> energies;
  for (auto e = sim["engines"].begin(); e != sim["engines"].end(); ++e)
    energies.push_back({"T + V, " + e.key(), series(sim["t"]), series(e.value()["energy"])});
  figs.add("fig-energy.svg", linePlotJob(energyPlot(energies)));
  std::vector<std::string> joints;
  std::vector<double> D;
  for (const auto& h : r["lint"]["hinge_inertia"]) {
    joints.push_back(h["joint"]);
    D.push_back(val(h["D_min"]));
  }
  figs.add("fig-hinge.svg", barPlotJob(hingeInertiaBars(joints, D)));
  return figs.draw();
}

std::string verifyReportMarkdown(const Json& r) {
  const Model m = embeddedModel(r);
  std::ostringstream md;
  const bool simbody = r["engines"]["simbody"]["built"];
  md << "# footmbs verification: " << escapeText(m.name) << "\n\n";
  md << "## Verdict\n\n" << escapeText(r["verdict"]["text"]) << "\n\n";
  md << "Exit status " << r["verdict"]["exit_status"].get<int>() << ". Inputs: model `" << r["inputs"]["model"]["file"].get<std::string>()
     << "` (" << r["inputs"]["model"]["kind"].get<std::string>() << ", FNV-1a " << r["inputs"]["model"]["fnv1a64"].get<std::string>()
     << "), loads `" << r["inputs"]["loads"]["file"].get<std::string>() << "` (FNV-1a "
     << r["inputs"]["loads"]["fnv1a64"].get<std::string>() << ").\n\n";

  md << "## Faults\n\n";
  if (r["findings"].empty()) md << "None.\n\n";
  else md << findingsTable(r) << "\n";

  // The thesis's published values travel in results.json when the input was an anatomy
  // that carries them, so the report can set ours beside theirs.
  PublishedValues published;
  const bool havePublished = r.contains("published") && r["published"].is_object();
  if (havePublished) published = publishedValuesFromAnatomy("results.json", Json{{"published", r["published"]}});
  md << "## The model\n\n![The compiled model in three views](model.svg)\n\n"
     << modelSection(m, havePublished ? &published : nullptr) << "\n";

  md << "## Agreement\n\nTolerances: ABA vs Simbody |a - b| <= " << g(r["settings"]["tol_simbody"])
     << " (1 + |a|), ABA vs CRBA/RNEA <= " << g(r["settings"]["tol_crba"]) << " (1 + |a|); the relative difference is |a - b| / (1 + |a|).\n\n";
  if (r["stance"]["available"]) {
    md << "### Stance load cases (" << r["settings"]["samples"].get<int>() << " samples)\n\n";
    for (auto c = r["stance"]["cases"].begin(); c != r["stance"]["cases"].end(); ++c)
      md << "- `" << c.key() << "`: " << c.value()["description"].get<std::string>() << "\n";
    md << "\n" << agreementTable(r["stance"]["cases"], r["coordinates"], simbody) << "\n";
  }
  md << "### Random states (" << r["random_states"]["count"].get<int>() << ")\n\n";
  {
    Json wrapped = Json::object();
    wrapped["random"] = r["random_states"];
    md << agreementTable(wrapped, r["coordinates"], simbody) << "\n";
  }
  md << "### Energy and power balance\n\n";
  {
    MarkdownTable t;
    t.column("check").column("engine").column("value", Align::Right).column("tolerance", Align::Right).column("result");
    const Json& e = r["energy"];
    for (const char* eng : {"simbody", "crba"}) {
      if (!e["stance_energy_rel_diff"].contains(eng) || (std::string(eng) == "simbody" && !simbody)) continue;
      for (const char* q : {"T", "V"}) {
        const double v = val(e["stance_energy_rel_diff"][eng][q]);
        t.row({std::string(q) + " vs ABA, relative, over stance", eng, general(v), g(e["stance_energy_rel_diff"]["tolerance"]),
               passFail(v <= val(e["stance_energy_rel_diff"]["tolerance"]))});
      }
    }
    for (auto p = e["power_balance"].begin(); p != e["power_balance"].end(); ++p)
      t.row({"power balance |dE/dt - P| / |P|, all loads", p.key(), g(p.value()["max_rel_residual"]),
             g(r["settings"]["power_rel"]), passFail(p.value()["pass"])});
    for (auto s = e["simulation"]["engines"].begin(); s != e["simulation"]["engines"].end(); ++s)
      t.row({"energy drift, passive " + g(e["simulation"]["duration"]) + " s, RK4 " + g(e["simulation"]["step"]) + " s", s.key(),
             g(s.value()["rel_drift"]), g(r["settings"]["energy_drift_rel"]), passFail(s.value()["pass"])});
    if (e["simulation"].contains("max_abs_dq_aba_simbody"))
      t.row({"max abs q difference, same integrator (rad)", "simbody", g(e["simulation"]["max_abs_dq_aba_simbody"]), "-", "-"});
    t.row({"max abs q difference, same integrator (rad)", "crba", g(e["simulation"]["max_abs_dq_aba_crba"]), "-", "-"});
    if (e["simulation"].contains("simbody_integrator") && e["simulation"]["simbody_integrator"].contains("max_abs_dq_vs_aba_rk4"))
      t.row({"max abs q difference, Simbody's own integrator vs ABA + RK4 (rad)", "simbody",
             g(e["simulation"]["simbody_integrator"]["max_abs_dq_vs_aba_rk4"]), "-", "-"});
    md << t.str() << "\n![Energy over the passive simulation](fig-energy.svg)\n\n";
  }

  md << "## Hinge inertias\n\nD = S^T I^A S of each joint from the ABA's inward pass (smallest over 17 poses), "
        "against the model's inertia scale (largest diagonal of M, " << g(r["lint"]["inertia_scale"]) << " kg m^2). "
        "The joint-space mass matrix's condition number at q = 0 is " << g(r["lint"]["mass_matrix_condition"]) << ".\n\n";
  {
    MarkdownTable t;
    t.column("joint").column("D (kg m^2)", Align::Right).column("M_ii (kg m^2)", Align::Right).column("D / scale", Align::Right);
    for (const auto& h : r["lint"]["hinge_inertia"]) t.row({h["joint"], g(h["D_min"]), g(h["M_ii"]), g(h["ratio"])});
    md << t.str() << "\n![Hinge inertia per joint](fig-hinge.svg)\n\n";
  }

  if (r.contains("helper_join_modes")) {
    md << "## The thesis's helper segments, joined each way\n\n";
    MarkdownTable t;
    t.column("join mode").column("bodies", Align::Right).column("max abs q'' (rad/s^2)", Align::Right).column("at")
        .column("engines agree").column("faults (why)");
    for (const auto& mode : r["helper_join_modes"]) {
      std::string faults;
      for (const auto& f : mode["faults"])
        faults += (faults.empty() ? "" : "; ") + f["code"].get<std::string>() + " " + f["joint"].get<std::string>() + ": " +
                  f["cause"].get<std::string>();
      t.row({mode["mode"], std::to_string(mode["bodies"].get<int>()), g(mode["max_abs_qddot"]), mode["at_joint"],
             mode["engines_agree"] ? "yes" : "no", escapeText(faults.empty() ? "none" : faults)});
    }
    md << t.str() << "\n";
  }
  if (r.contains("isolation") && r["isolation"].value("reproduced", false)) {
    const Json& iso = r["isolation"];
    md << "## Smallest failing case\n\nAt " << g(iso["percent"]) << " % of stance the disagreement survives with only the loads "
       << iso["loads"].dump() << " and the bodies " << iso["bodies"].dump() << "; the worst joint is "
       << iso["worst_joint"].get<std::string>() << " (relative difference " << g(iso["worst_rel_diff"]) << ").\n\n";
  }
  if (r.contains("baseline")) {
    md << "## Against the baseline `" << r["baseline"]["file"].get<std::string>() << "`\n\n";
    MarkdownTable t;
    t.column("case").column("joint").column("max abs q'' before", Align::Right).column("after", Align::Right).column("change", Align::Right);
    for (auto c = r["baseline"]["cases"].begin(); c != r["baseline"]["cases"].end(); ++c)
      for (auto j = c.value().begin(); j != c.value().end(); ++j)
        t.row({c.key(), j.key(), g(j.value()["before"]), g(j.value()["after"]), g(j.value()["change"])});
    md << t.str() << "\n";
  }
  if (r["stance"]["available"]) {
    md << "## Accelerations over stance\n\nPer joint: q'' under all loads from each engine with the target spline's q'' "
          "(as the thesis's Fig. 5.3.3-5.3.6), then the split by load component (ABA).\n\n";
    for (const auto& c : r["coordinates"]) {
      const std::string coord = c;
      md << "### " << escapeText(coord) << "\n\n![q'' of " << escapeText(coord) << " over stance](" << figureName("qddot", coord)
         << ")\n\n![q'' of " << escapeText(coord) << " by load component](" << figureName("split", coord) << ")\n\n";
    }
  }
  md << "## Settings\n\n";
  {
    MarkdownTable t;
    t.column("setting").column("value", Align::Right);
    for (auto s = r["settings"].begin(); s != r["settings"].end(); ++s) t.row({s.key(), s.value().dump()});
    md << t.str();
  }
  // The build that computed the results (results of earlier versions have none).
  if (r.contains("build") && r["build"].is_object()) {
    const Json& b = r["build"];
    md << "\nComputed by footmbs " << escapeText(b["footmbs"]) << ", commit `" << b["commit"].get<std::string>() << "` ("
       << escapeText(b["build_type"]) << ", " << escapeText(b["compiler"]) << ")";
    const char* sep = ", with ";
    for (auto l = b["libraries"].begin(); l != b["libraries"].end(); ++l, sep = ", ")
      md << sep << escapeText(l.key()) << " " << escapeText(l.value());
    md << ".\n";
  }
  return md.str();
}

// Every figure written at once: each atomic write ends in an fsync, and the file system
// commits concurrent fsyncs together instead of one after the other. Returns when all
// are written; the first failure (in figure order) is rethrown.
static void writeFigures(const std::vector<Figure>& figs, const std::string& dir) {
  std::vector<std::exception_ptr> errors(figs.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < figs.size();) {
      try {
        writeFileAtomic(dir + "/" + figs[k].file, figs[k].svg);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> writers;
  for (std::size_t t = 1; t < std::min<std::size_t>(figs.size(), 16); ++t) writers.emplace_back(work);
  work();
  for (std::thread& t : writers) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

void writeVerifyReport(const Json& r, const std::string& dir, const std::string& reportPath) {
  // The Markdown text is composed while gnuplot draws the figures (it reads the
  // results only); the report itself is written after its figures.
  std::future<std::string> markdown = std::async(std::launch::async, [&r] { return verifyReportMarkdown(r); });
  const Model m = embeddedModel(r);
  std::vector<Figure> figs;
  try {
    figs = buildFigures(r, m);
  } catch (...) {
    markdown.wait();
    throw;
  }
  writeFigures(figs, dir);
  writeFileAtomic(reportPath.empty() ? dir + "/report.md" : reportPath, markdown.get());
}

}  // namespace footmbs::report
