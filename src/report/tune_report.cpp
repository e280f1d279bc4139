#include "report/tune_report.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "io/csv.hpp"
#include "io/design_file.hpp"
#include "io/files.hpp"
#include "io/plot.hpp"
#include "io/report.hpp"
#include "io/trajectory_io.hpp"

namespace gts {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string num(double v) { return format_shortest(v); }
// Four significant digits, for legends.
std::string short_num(double v) {
  std::ostringstream os;
  os << std::setprecision(4) << v;
  return os.str();
}

std::string poles_yaml(const std::vector<std::complex<double>>& poles) {
  // Real poles as numbers; a conjugate pair once, as {re, im} with im > 0.
  std::ostringstream os;
  os << "[";
  bool first = true;
  for (const auto& z : poles) {
    if (z.imag() < 0) continue;
    os << (first ? "" : ", ");
    first = false;
    if (z.imag() == 0.0)
      os << num(z.real());
    else
      os << "{re: " << num(z.real()) << ", im: " << num(z.imag()) << "}";
  }
  os << "]";
  return os.str();
}

json plant_json(const PlantParams& p) {
  json j;
  for (int i = 0; i < kNumAllPlantParams; ++i)
    if (plant_param_listed(p, i)) j[plant_param_names()[i]] = plant_param(p, i);
  return j;
}

json metrics_of(const DesignEvaluation& e) {
  json j;
  for (int m = 0; m < kNumTuneMetrics; ++m)
    j[to_string(TuneMetric(m))] = json_number(e.worst[size_t(m)]);
  if (!e.settled) j["settling_time"] = nullptr;
  return j;
}

json constraints_of(const TuneProblem& p, const DesignEvaluation& e) {
  json a = json::array();
  for (size_t i = 0; i < p.constraints.size(); ++i) {
    const Constraint& c = p.constraints[i];
    const double margin = i < e.margins.size() ? e.margins[i] : -INFINITY;
    a.push_back({{"metric", to_string(c.metric)},
                 {"kind", c.upper ? "max" : "min"},
                 {"limit", c.limit},
                 {"value", json_number(i < e.constraint_values.size() ? e.constraint_values[i]
                                                                      : e.metric(c.metric))},
                 {"margin", json_number(margin)},
                 {"met", margin >= -constraint_tolerance(p, c)},
                 {"starts", c.starts},
                 {"vs_baseline", c.vs_baseline > 0 ? json(c.vs_baseline) : json(nullptr)}});
  }
  return a;
}

}  // namespace

std::string design_yaml(const TuneProblem& p, const Design& d, const std::string& name,
                        const std::string& comment) {
  const Scenario& s = p.scenarios.front();
  const IntegratorOptions& o = p.integrator;
  std::ostringstream os;
  os << "# " << comment << "\n";
  os << "# Simulate it: gts simulate design.yaml (the controller block can be copied into any\n";
  os << "# gts simulate problem).\n";
  os << "name: " << name << "\n";
  os << "description: \"design tuned by gts tune from " << p.name << "\"\n";
  os << "plant:   # nominal plant: the law's model and the simulated plant\n"
     << plant_yaml(p.plant, "  ");
  os << "initial_state: {theta_l: " << num(s.x0[0]) << ", omega_l: " << num(s.x0[1])
     << ", theta_m: " << num(s.x0[2]) << ", omega_m: " << num(s.x0[3]) << "}\n";
  os << "reference: {type: step, value: " << num(p.reference) << "}\n";
  os << "controller:\n";
  os << "  type: " << to_string(p.law) << "\n";
  os << "  rho: " << num(d.rho) << "\n";
  os << "  poles: " << poles_yaml(d.poles) << "\n";
  os << "  k: [" << num(d.k[0]) << ", " << num(d.k[1]) << ", " << num(d.k[2]) << ", " << num(d.k[3])
     << "]   # coefficients of the pole polynomial (reference; agree with poles)\n";
  os << "  k_g: " << num(d.k_g) << "   # = k1, unit DC gain\n";
  os << "simulation: {t_final: " << num(p.t_final) << ", rtol: " << num(o.rtol)
     << ", atol: " << num(o.atol) << ", output_dt: " << num(o.output_dt)
     << ", h_init: " << num(o.h_init) << ", h_min: " << num(o.h_min);
  if (std::isfinite(o.h_max)) os << ", h_max: " << num(o.h_max);
  os << ", max_steps: " << o.max_steps << ", event_tol: " << num(o.event_tol)
     << ", event_probes: " << o.event_probes << "}\n";
  const std::array<double, 2> w = error_window(p);
  os << "metrics: {settling_band: " << num(p.settling_band) << ", windows: [[" << num(w[0]) << ", "
     << num(w[1]) << "]], error_times: [" << num(p.error_time.value_or(p.t_final))
     << "], rest_tol: " << num(p.rest_tol) << "}\n";
  return os.str();
}

json design_json(const TuneProblem& p, const Design& d) {
  json j;
  j["rho"] = d.rho;
  j["log10_rho"] = std::log10(d.rho);
  json poles = json::array();
  for (const auto& z : d.poles) poles.push_back({{"re", z.real()}, {"im", z.imag()}});
  j["poles"] = poles;
  j["k"] = {d.k[0], d.k[1], d.k[2], d.k[3]};
  j["k_g"] = d.k_g;
  // In the design's variable order (the order of design.initial).
  json vars = json::array();
  const auto& vs = p.design.variables();
  for (size_t i = 0; i < vs.size() && i < d.values.size(); ++i)
    vars.push_back({{"name", vs[i].name},
                    {"value", d.values[i]},
                    {"lo", vs[i].bounds.lo},
                    {"hi", vs[i].bounds.hi}});
  j["variables"] = vars;
  return j;
}

json evaluation_json(const TuneProblem& p, const DesignEvaluation& e, const Theorem4Bound& b) {
  json j;
  j["status"] = to_string(e.status);
  if (!e.message.empty()) j["message"] = e.message;
  j["feasible"] = e.feasible;
  j["objective"] = json_number(e.objective);
  j["metrics"] = metrics_of(e);
  j["constraints"] = constraints_of(p, e);
  j["design"] = design_json(p, e.design);
  json sc = json::array();
  for (size_t i = 0; i < e.scenarios.size(); ++i) {
    const ScenarioEvaluation& s = e.scenarios[i];
    json m = metrics_json(s.metrics, IntegratorStats{}, p.name);
    m.erase("integrator");
    m.erase("problem");
    m["rest_decay_rate"] = json_number(s.rest_decay_rate);
    m["tail_motion"] = json_number(s.tail_motion);
    m["contact_decay_rate"] = json_number(s.contact_decay_rate);
    sc.push_back(
        {{"name", s.name},
         {"plant", plant_json(p.scenarios[i].plant)},
         {"initial_state",
          {p.scenarios[i].x0[0], p.scenarios[i].x0[1], p.scenarios[i].x0[2], p.scenarios[i].x0[3]}},
         {"metrics", m}});
  }
  j["scenarios"] = sc;
  // Theorem 4 (22) on the first scenario's initial state (analysis/theorem4_bounds.hpp):
  // the corrected rigorous bounds and the bound as printed.
  j["theorem4_bound"] = {{"status", to_string(b.status)},
                         {"applicable", b.applicable},
                         {"output_bound", json_number(b.output_bound)},
                         {"deviation_bound", json_number(b.deviation_bound)},
                         {"forced_bound", json_number(b.forced_bound)},
                         {"free_response_sup", json_number(b.free_response_sup)},
                         {"paper_bound_22", json_number(b.paper_bound_22)},
                         {"paper_bound_22_abs_sigma", json_number(b.paper_bound_22_abs_sigma)},
                         {"law_may_be_singular", b.law_may_be_singular}};
  return j;
}

json tune_report_json(const TuneProblem& p, const TuneOutcome& o, const std::string& source) {
  const TuneResult& r = o.result;
  const RestCheck& rest = o.rest;
  json j;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["problem"] = p.name;
  j["description"] = p.description;
  j["source"] = source;
  j["solver"] = {{"name", to_string(p.solver.solver)},
                 {"description", r.solver.solver},
                 {"seed", p.solver.seed},
                 {"status", to_string(r.solver.status)},
                 {"iterations", r.solver.iterations},
                 {"evaluations", r.solver.evaluations},
                 {"gradient_evaluations", r.solver.gradient_evaluations}};
  j["seed"] = p.solver.seed;
  j["iterations"] = r.solver.iterations;
  j["evaluations"] = r.solver.evaluations;
  j["wall_time"] = r.wall_time;
  j["objective"] = json_number(r.best.objective);
  json terms = json::array();
  for (const auto& t : p.objective)
    terms.push_back({{"metric", to_string(t.metric)},
                     {"weight", t.weight},
                     {"value", json_number(r.best.metric(t.metric))}});
  j["objective_terms"] = terms;
  j["metrics"] = metrics_of(r.best);
  j["constraints"] = constraints_of(p, r.best);
  j["design"] = design_json(p, r.best.design);
  j["tuned"] = evaluation_json(p, r.best, o.tuned_bound);
  j["baseline"] = evaluation_json(p, r.baseline, o.baseline_bound);
  j["improvement"] = json_number(r.baseline.objective / r.best.objective);
  j["rest_check"] = {{"scenario", p.scenarios.front().name},
                     {"t_final", rest.t_final},
                     {"status", to_string(rest.status)},
                     {"final_error", json_number(rest.final_error)},
                     {"tail_motion", json_number(rest.tail_motion)},
                     {"limit_cycle", rest.limit_cycle},
                     {"steady_state_error_worst", json_number(rest.steady_state_error_worst)},
                     {"inside_equilibrium_set", rest.inside}};
  return j;
}

namespace {

void write_response(const std::string& dir, const TuneProblem& p, const TuneOutcome& o,
                    bool plots) {
  const Scenario& s = p.scenarios.front();
  const Design& tuned = o.result.best.design;
  const Design& base = o.result.baseline.design;
  write_trajectory_csv((fs::path(dir) / "tuned.csv").string(), o.tuned_response, s.plant);
  write_trajectory_csv((fs::path(dir) / "baseline.csv").string(), o.baseline_response, s.plant);
  if (!plots) return;
  std::ostringstream bl;
  auto short_poles = [](const Design& d) {
    std::ostringstream os;
    for (const auto& z : d.poles)
      if (z.imag() >= 0)
        os << " " << short_num(z.real()) << (z.imag() > 0 ? "±" + short_num(z.imag()) + "i" : "");
    return os.str();
  };
  bl << "baseline (ϱ = " << short_num(base.rho) << ", poles" << short_poles(base) << ")";
  const std::string tl =
      "tuned (ϱ = " + short_num(tuned.rho) + ", poles" + short_poles(tuned) + ")";
  PlotSpec spec{"response",
                "Tuned design against the baseline — " + plot_literal(p.name) + ", scenario " +
                    plot_literal(s.name),
                "tuned.csv",
                {},
                900,
                1000};
  PlotPanel y;
  y.xlabel = "t [s]";
  y.ylabel = "y = θ_l [rad]";
  y.series.push_back({"t", "ref", "reference r", "lines", 1.2, "#555555", "2", ""});
  y.series.push_back(
      {"t", "theta_l", plot_literal(bl.str()), "lines", 1.5, "#ff7f0e", "", "baseline.csv"});
  y.series.push_back({"t", "theta_l", plot_literal(tl), "lines", 1.8, "#1f77b4", "", ""});
  PlotPanel e;
  e.xlabel = "t [s]";
  e.ylabel = "|r − y| [rad] (log)";
  e.logy = true;
  const std::string err = "(abs(column(\"ref\") - column(\"theta_l\")))";
  e.series.push_back({"t", err, "baseline", "lines", 1.5, "#ff7f0e", "", "baseline.csv"});
  e.series.push_back({"t", err, "tuned", "lines", 1.8, "#1f77b4", "", ""});
  e.key = "bottom left";
  PlotPanel tq;
  tq.xlabel = "t [s]";
  tq.ylabel = "τ [N·m]";
  tq.series.push_back({"t", "tau", "baseline", "lines", 1.5, "#ff7f0e", "", "baseline.csv"});
  tq.series.push_back({"t", "tau", "tuned", "lines", 1.8, "#1f77b4", "", ""});
  for (const auto& c : p.constraints)
    if (c.metric == TuneMetric::torque_peak && c.upper && c.applies_to(s)) {  // this start's limit
      const double L = c.limit_for(0);
      tq.hlines.push_back({L, "torque limit ±" + num(L) + " N·m", "#d62728", "2"});
      tq.hlines.push_back({-L, "", "#d62728", "2"});
      tq.yrange = std::make_pair(-1.2 * L, 1.2 * L);
    }
  spec.panels = {y, e, tq};
  write_plot(dir, spec);
}

// The unit of a metric's column in pareto*.csv (tune/tune_problem.hpp, ASCII).
const char* tune_metric_unit(TuneMetric m) {
  switch (m) {
    case TuneMetric::torque_peak:
      return "N*m";
    case TuneMetric::settling_time:
    case TuneMetric::time_to_rest:
    case TuneMetric::rest_time_constant:
      return "s";
    case TuneMetric::overshoot:
      return "%";
    case TuneMetric::iae:
      return "rad*s";
    case TuneMetric::impacts:
      return "1";
    case TuneMetric::rest_decay_rate:
    case TuneMetric::contact_decay_rate:
      return "1/s";
    case TuneMetric::steady_state_error_worst:
    case TuneMetric::final_error:
    case TuneMetric::tail_motion:
    case TuneMetric::window_error:
    case TuneMetric::error_at:
      return "rad";
  }
  return "1";
}

// With several scenarios: |r - y| of both designs in every scenario (scenarios.csv, 1000 samples).
void write_scenario_errors(const std::string& dir, const TuneProblem& p, const TuneOutcome& o,
                           bool plots) {
  if (p.scenarios.size() < 2) return;
  std::vector<CsvColumn> cols{{"t", "s", o.error_times}};
  PlotPanel pt, pb;
  pt.title = "tuned design";
  pb.title = "baseline design";
  for (PlotPanel* pn : {&pt, &pb}) {
    pn->xlabel = "t [s]";
    pn->ylabel = "|r − y| [rad] (log)";
    pn->logy = true;
    pn->key = "outside right top";
  }
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  for (size_t i = 0; i < o.scenario_errors.size(); ++i) {
    const ScenarioErrorCurves& s = o.scenario_errors[i];
    for (int which = 0; which < 2; ++which) {
      CsvColumn c{(which == 0 ? "err_tuned_" : "err_baseline_") + s.name, "rad",
                  which == 0 ? s.tuned : s.baseline};
      (which == 0 ? pt : pb)
          .series.push_back(
              {"t", c.name, plot_literal(s.name), "lines", 1.3, colors[i % 10], "", ""});
      cols.push_back(std::move(c));
    }
  }
  cols.push_back({"worst_tuned", "rad", o.worst_tuned});
  cols.push_back({"worst_baseline", "rad", o.worst_baseline});
  write_csv(
      (fs::path(dir) / "scenarios.csv").string(), cols,
      {"|r - y| of the tuned and the baseline design in every scenario (law on the nominal plant);",
       "worst_*: the largest over the scenarios at each time"});
  if (!plots) return;
  PlotPanel pw;
  pw.title = "worst case over the scenarios";
  pw.xlabel = "t [s]";
  pw.ylabel = "max over scenarios |r − y| [rad] (log)";
  pw.logy = true;
  pw.key = "outside right top";
  pw.series.push_back({"t", "worst_baseline", "baseline", "lines", 1.8, "#ff7f0e", "", ""});
  pw.series.push_back({"t", "worst_tuned", "tuned", "lines", 2.0, "#1f77b4", "", ""});
  PlotSpec spec{
      "scenarios", "Every scenario — " + plot_literal(p.name), "scenarios.csv", {pw, pt, pb}, 1000,
      1200};
  write_plot(dir, spec);
}

// A robust problem (several scenarios): DIR/scenarios/<name>.yaml, one `gts simulate`
// problem per scenario — its true plant as plant:, the nominal plant as law_plant:, the
// tuned controller and the scenario's initial state — whose metrics.json reproduces the
// scenario's metrics in report.json. Returns the file names written.
std::vector<std::string> write_scenario_problems(const std::string& out, const TuneProblem& p,
                                                 const TuneResult& r) {
  std::vector<std::string> names;
  if (p.scenarios.size() < 2) return names;
  const fs::path dir = fs::path(out) / "scenarios";
  make_dirs(dir.string());
  MetricsOptions mo;  // as tune/evaluate.cpp
  mo.settling_band = p.settling_band;
  mo.windows = {error_window(p)};
  mo.error_times = {p.error_time.value_or(p.t_final)};
  mo.rest_tol = p.rest_tol;
  for (const Scenario& s : p.scenarios) {
    std::string stem = s.name;
    for (char& ch : stem)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
        ch = '_';
    const std::string file = stem + ".yaml";
    const std::string text = simulation_problem_yaml(
        scenario_problem(p, s, r.best.design), mo, p.name + "_" + stem,
        "scenario " + s.name + " of " + p.name + ": tuned design, law on the nominal plant",
        {"gts tune " + p.name + " (status " + std::string(to_string(r.status)) + "), scenario " +
             s.name,
         "Recheck: gts simulate scenarios/" + file + " reproduces report.json's",
         "tuned.scenarios[] metrics of this scenario (true plant: plant, law's model: "
         "law_plant)."});
    write_file_atomic((dir / file).string(), text);
    names.push_back("scenarios/" + file);
  }
  return names;
}

}  // namespace

std::vector<std::string> write_tune_outputs(const std::string& dir, const TuneProblem& p,
                                            const TuneOutcome& o, const std::string& source,
                                            bool plots) {
  make_dirs(dir);
  const TuneResult& r = o.result;
  std::ostringstream c;
  c << "gts tune " << p.name << ": status " << to_string(r.status) << ", objective "
    << num(r.best.objective) << " (baseline " << num(r.baseline.objective) << ")";
  write_file_atomic((fs::path(dir) / "design.yaml").string(),
                    design_yaml(p, r.best.design, p.name + "_design", c.str()));
  write_json((fs::path(dir) / "report.json").string(), tune_report_json(p, o, source));
  write_response(dir, p, o, plots);
  write_scenario_errors(dir, p, o, plots);
  return write_scenario_problems(dir, p, r);
}

void write_pareto_outputs(const std::string& dir, const TuneProblem& p, const ParetoOutcome& o,
                          const std::string& source, bool plots) {
  const ParetoResult& r = o.result;
  make_dirs(dir);
  make_dirs((fs::path(dir) / "pareto").string());
  // The front's x axis: the ε-constrained metric (torque_peak unless pareto.metric says otherwise).
  const TuneMetric em = p.pareto.metric;
  const std::string en = to_string(em);
  const std::string lim = em == TuneMetric::torque_peak ? "torque_limit" : en + "_limit";
  const std::string eu = tune_metric_unit(em);
  std::vector<CsvColumn> cols = {{lim, eu},
                                 {en, eu},
                                 {"objective", "1"},
                                 {"steady_state_error_worst", "rad"},
                                 {"settling_time", "s"},
                                 {"feasible", "1"},
                                 {"dominated", "1"},
                                 {"rho", "1/(N*m)"}};
  for (int i = 0; i < 4; ++i) {
    cols.push_back({"pole" + std::to_string(i + 1) + "_re", "1/s"});
    cols.push_back({"pole" + std::to_string(i + 1) + "_im", "1/s"});
  }
  json pts = json::array();
  for (size_t i = 0; i < r.points.size(); ++i) {
    const ParetoPoint& q = r.points[i];
    const DesignEvaluation& e = q.result.best;
    const double vals[8] = {q.torque_limit,
                            e.metric(em),
                            e.objective,
                            e.metric(TuneMetric::steady_state_error_worst),
                            e.metric(TuneMetric::settling_time),
                            e.feasible ? 1.0 : 0.0,
                            q.dominated ? 1.0 : 0.0,
                            e.design.rho};
    for (int k = 0; k < 8; ++k) cols[size_t(k)].values.push_back(vals[k]);
    for (int k = 0; k < 4; ++k) {
      const auto z =
          k < int(e.design.poles.size()) ? e.design.poles[size_t(k)] : std::complex<double>();
      cols[size_t(8 + 2 * k)].values.push_back(z.real());
      cols[size_t(9 + 2 * k)].values.push_back(z.imag());
    }
    std::ostringstream nm;
    nm << "point_" << std::setw(2) << std::setfill('0') << i;
    TuneProblem pi = p;
    pi.constraints.clear();  // as the level was solved: the front's metric at its level
    for (const auto& c : p.constraints)
      if (!(c.metric == em && c.upper)) pi.constraints.push_back(c);
    pi.constraints.push_back(Constraint::bound(em, q.torque_limit, true));
    std::ostringstream cm;
    cm << "Pareto point " << i << " of " << p.name << ": " << en << " ≤ " << num(q.torque_limit)
       << ", status " << to_string(q.result.status) << (q.dominated ? " (dominated)" : "");
    write_file_atomic((fs::path(dir) / "pareto" / (nm.str() + ".yaml")).string(),
                      design_yaml(pi, e.design, p.name + "_" + nm.str(), cm.str()));
    pts.push_back({{"file", "pareto/" + nm.str() + ".yaml"},
                   {lim, q.torque_limit},
                   {"status", to_string(q.result.status)},
                   {"dominated", q.dominated},
                   {"wall_time", q.result.wall_time},
                   {"evaluations", q.result.solver.evaluations},
                   {"result", evaluation_json(pi, e, o.point_bounds[i])}});
  }
  write_csv((fs::path(dir) / "pareto.csv").string(), cols,
            {"Pareto front of " + p.name + ": minimal objective under " + en + " <= " + lim,
             "dominated = 1: dropped from the front (dominated, duplicate or infeasible)"});
  json j;
  j["status"] = to_string(r.status);
  j["problem"] = p.name;
  j["source"] = source;
  j["solver"] = to_string(p.solver.solver);
  j["seed"] = p.solver.seed;
  j["wall_time"] = r.wall_time;
  j["levels"] = r.points.size();
  j["evaluations"] = r.evaluations;
  auto payoff = [&](const TuneResult& t) {
    return json{{"status", to_string(t.status)},       {en, t.best.metric(em)},
                {"objective", t.best.objective},       {"feasible", t.best.feasible},
                {"evaluations", t.solver.evaluations}, {"wall_time", t.wall_time}};
  };
  j["metric"] = en;
  j["payoff"] = {{"least_" + en, payoff(r.min_torque)},
                 {"optimum_of_objective", payoff(r.min_objective)},
                 {"torque_lo", r.torque_lo},
                 {"torque_hi", r.torque_hi}};
  int kept = 0;
  for (const auto& q : r.points) kept += q.dominated ? 0 : 1;
  j["non_dominated"] = kept;
  j["points"] = pts;
  write_json((fs::path(dir) / "report.json").string(), j);
  if (!plots) return;
  // The kept points as their own data file, so the front line joins only them.
  std::vector<CsvColumn> front = {{en, eu}, {"objective", "1"}};
  for (size_t i = 0; i < r.points.size(); ++i)
    if (!r.points[i].dominated) {
      front[0].values.push_back(r.points[i].result.best.metric(em));
      front[1].values.push_back(r.points[i].result.best.objective);
    }
  write_csv((fs::path(dir) / "pareto_front.csv").string(), front);
  if (!r.points.empty()) {
    const DesignEvaluation& b = r.points.front().result.baseline;
    write_csv((fs::path(dir) / "pareto_baseline.csv").string(),
              {{en, eu, {b.metric(em)}}, {"objective", "1", {b.objective}}});
  }
  std::ostringstream cons;
  for (const auto& c : p.constraints)
    if (c.metric != em)
      cons << (cons.tellp() > 0 ? ", " : "") << to_string(c.metric) << (c.upper ? " ≤ " : " ≥ ")
           << short_num(c.limit);
  PlotSpec spec{"pareto", "Pareto front — " + plot_literal(p.name), "pareto.csv", {}, 900, 600};
  PlotPanel pn;
  pn.xlabel = em == TuneMetric::torque_peak          ? "torque peak [N·m]"
              : em == TuneMetric::rest_time_constant ? "rest time constant 1/σ_{rest} [s]"
                                                     : plot_literal(en);
  std::string obj;
  for (const auto& t : p.objective)
    obj += (obj.empty() ? "" : " + ") + std::string(to_string(t.metric));
  pn.ylabel = "objective (" + plot_literal(obj) + ")";
  pn.logx = pn.logy = true;
  pn.series.push_back({en, "objective", "all levels", "points", 1.5, "#aaaaaa", "", ""});
  pn.series.push_back({en, "objective", "front (non-dominated)", "linespoints", 2.0, "#1f77b4", "",
                       "pareto_front.csv"});
  pn.series.push_back({en, "objective", "baseline (paper's design)", "points", 3.0, "#ff7f0e", "",
                       "pareto_baseline.csv"});
  pn.key = "top left";
  pn.title = "against the paper's design (" + plot_literal(cons.str()) + ")";
  // The front itself, on linear axes: it may span only a few per cent in torque.
  PlotPanel zoom;
  zoom.title = "the front (levels and kept points)";
  zoom.xlabel = pn.xlabel;
  zoom.ylabel = pn.ylabel;
  zoom.series.push_back({en, "objective", "all levels", "points", 1.5, "#aaaaaa", "", ""});
  zoom.series.push_back({en, "objective", "front (non-dominated)", "linespoints", 2.0, "#1f77b4",
                         "", "pareto_front.csv"});
  zoom.key = "top right";
  zoom.logx = em != TuneMetric::torque_peak;  // a time constant spans decades
  spec.panels = {pn, zoom};
  spec.height = 1000;
  write_plot(dir, spec);
}

}  // namespace gts
