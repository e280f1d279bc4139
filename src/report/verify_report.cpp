#include "report/verify_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

#include "io/bound_json.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/plot.hpp"
#include "io/report.hpp"
#include "report/verify_units.hpp"

namespace gts {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const DataTable* find_table(const VerificationReport& rep, const std::string& name) {
  for (const auto& t : rep.tables)
    if (t.name == name) return &t;
  return nullptr;
}

int col(const DataTable& t, const std::string& name) {
  for (size_t j = 0; j < t.columns.size(); ++j)
    if (t.columns[j] == name) return int(j);
  return -1;
}

// A copy of `t` with a derived column.
DataTable with_column(
    DataTable t, const std::string& name,
    const std::function<double(const DataTable&, const std::vector<double>&)>& f) {
  const DataTable ref = t;
  t.columns.push_back(name);
  for (auto& r : t.rows) r.push_back(f(ref, r));
  return t;
}

void write_table(const std::string& dir, const DataTable& t, const std::string& what) {
  std::vector<CsvColumn> cols;
  for (size_t j = 0; j < t.columns.size(); ++j) {
    CsvColumn c{t.columns[j], verify_column_unit(t.columns[j])};
    for (const auto& r : t.rows) c.values.push_back(r[j]);
    cols.push_back(c);
  }
  write_csv((fs::path(dir) / (t.name + ".csv")).string(), cols, {what});
}

// Markdown cell: no pipes or newlines.
std::string md(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|')
      o += "\\|";
    else if (c == '\n')
      o += ' ';
    else
      o += c;
  }
  return o;
}

json claim_json(const ClaimRow& r) {
  json n = json::object();
  for (const auto& [k, v] : r.numbers) n[k] = json_number(v);
  return {{"id", r.id},
          {"claim", r.claim},
          {"paper", r.paper},
          {"toolkit", r.toolkit},
          {"verdict", r.verdict},
          {"evidence", r.evidence},
          {"must_hold", r.must_hold},
          {"passed", r.must_hold ? json(r.passed) : json(nullptr)},
          {"numbers", n}};
}

// A finite number rounded to 9 significant digits (keeps verification.json readable), or null.
json num9(double v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return std::strtod(buf, nullptr);
}

json scenario_json(const VerificationScenario& s, const ScenarioOutcome& o) {
  return {{"id", s.id},
          {"plant", s.plant_name},
          {"poles", s.pole_set},
          {"rho", num9(s.rho)},
          {"x0", s.x0_name},
          {"reference", s.reference_name},
          {"status", to_string(o.status)},
          {"message", o.message},
          {"t_reached", num9(o.t_reached)},
          {"y_inf", num9(o.y_inf)},
          {"deviation_inf", num9(o.deviation_inf)},
          {"bound_deviation", num9(o.bound_deviation)},
          {"bound_deviation_posterior", num9(o.bound_deviation_posterior)},
          {"bound_output", num9(o.bound_output)},
          {"paper_22", num9(o.paper_22)},
          {"paper_22_abs_sigma", num9(o.paper_22_abs_sigma)},
          {"ratio_deviation", num9(o.ratio_deviation)},
          {"ratio_output", num9(o.ratio_output)},
          {"violates_deviation", o.violates_deviation},
          {"violates_output", o.violates_output},
          {"violates_paper_22", o.violates_paper_22},
          {"violates_paper_22_abs_sigma", o.violates_paper_22_abs},
          {"sigma_measured_norm_sup", num9(o.sigma_measured_norm_sup)},
          {"sigma_mismatch_derived", num9(o.sigma_mismatch_derived)},
          {"sigma_mismatch_paper", num9(o.sigma_mismatch_paper)},
          {"torque_peak", num9(o.torque_peak)},
          {"theta_min", num9(o.theta_min)},
          {"theta_max", num9(o.theta_max)}};
}

json set_json(const ScenarioSetResult& R) {
  json j;
  std::map<std::string, int> status;
  int viol = 0, checked = 0;
  json arr = json::array();
  for (size_t i = 0; i < R.outcomes.size(); ++i) {
    const auto& o = R.outcomes[i];
    ++status[to_string(o.status)];
    if (o.applicable && o.samples > 0) ++checked;
    viol += o.violates_deviation || o.violates_output;
    arr.push_back(scenario_json(R.scenarios[i], o));
  }
  j["count"] = R.outcomes.size();
  j["checked"] = checked;
  j["violations_of_corrected_bounds"] = viol;
  j["status_counts"] = status;
  j["seconds"] = R.seconds;
  j["scenarios"] = arr;
  return j;
}

// ---- plots ---------------------------------------------------------------------------
// A series of `style` ("lines", "linespoints", "points pointtype 7 pointsize 0.5", ...).
PlotSeries series(const std::string& x, const std::string& y, const std::string& title,
                  const std::string& style, double width, const std::string& color,
                  const std::string& dash = "", const std::string& data = "") {
  return {x, y, title, style, width, color, dash, data};
}

// A panel against the soft degree ϱ, logarithmic in both axes.
PlotPanel rho_panel(const std::string& title, const std::string& ylabel, std::vector<PlotSeries> s,
                    const std::string& key) {
  PlotPanel a;
  a.title = title;
  a.xlabel = "soft degree ϱ [1/(N·m)]";
  a.ylabel = ylabel;
  a.logx = a.logy = true;
  a.series = std::move(s);
  a.key = key;
  return a;
}

PlotSpec figure(const std::string& name, const std::string& title, const std::string& data,
                std::vector<PlotPanel> panels, int width, int height) {
  PlotSpec s{name, title, data, std::move(panels), width, height};
  return s;
}

std::vector<PlotSpec> plots(const VerificationReport& rep, const VerifyInputs& in) {
  std::vector<PlotSpec> out;
  const std::string rho_txt = fmt(in.design.rho);
  {
    PlotPanel a;
    a.title = "wide view (η peaks far from the gap when k_l ≠ k_r)";
    a.xlabel = "θ [rad]";
    a.ylabel = "η [N·m]";
    a.series = {series("theta", "eta", "η(θ)", "lines", 2.0, "#1f77b4"),
                series("theta", "sup_abs_eta", "±sup_θ|η| (toolkit)", "lines", 1.4, "#2ca02c", "2"),
                series("theta", "minus_sup_abs_eta", "", "lines", 1.4, "#2ca02c", "2"),
                series("theta", "paper8_lower_printed", "(8) lower bound as printed", "lines", 1.4,
                       "#d62728", "3"),
                series("theta", "paper8_upper_printed", "(8) upper bound as printed", "lines", 1.4,
                       "#ff7f0e", "3")};
    PlotPanel b = a;
    b.title =
        "zoom on the gap [−α_l, α_r]: the printed lower bound lies above the printed upper bound";
    b.series.erase(b.series.begin() + 1, b.series.begin() + 3);  // ±sup|η| would squash the view
    for (auto& se : b.series) se.data = "eta_vs_theta_zoom.csv";
    b.series.push_back(series("theta", "paper8_lower_repaired", "(8) repaired: η(α_r)", "lines",
                              1.2, "#9467bd", "4", "eta_vs_theta_zoom.csv"));
    b.series.push_back(series("theta", "paper8_upper_repaired", "(8) repaired: η(−α_l)", "lines",
                              1.2, "#8c564b", "4", "eta_vs_theta_zoom.csv"));
    a.key = b.key = "outside right top";
    out.push_back(figure("eta_vs_theta",
                         "Softening error η = Dead − T_s at ϱ = " + rho_txt + " against the bounds",
                         "eta_vs_theta.csv", {a, b}, 950, 850));
  }
  out.push_back(figure(
      "eta_sup_vs_rho", "sup_θ|η| against ϱ: toolkit (exact), (8), ln2/ϱ", "eta_sup_vs_rho.csv",
      {rho_panel(
          "", "[N·m]",
          {series("rho", "sup_abs_eta", "sup_θ|η| (toolkit)", "linespoints", 2.0, "#1f77b4"),
           series("rho", "paper8_max_abs", "max |bound (8)| = max(|η(α_r)|, |η(−α_l)|)", "lines",
                  1.6, "#d62728", "2"),
           series("rho", "ln2_over_rho", "ln2/ϱ (rigorous bound)", "lines", 1.6, "#2ca02c", "3")},
          "bottom left")},
      900, 600));
  out.push_back(
      figure("iota_range", "Range of ι = dT_s/dθ against ϱ; the paper claims k_m ≤ ι ≤ k_M",
             "iota_range_vs_rho.csv",
             {rho_panel("", "ι [N·m/rad]",
                        {series("rho", "iota_sup", "sup_θ ι", "linespoints", 2.0, "#d62728"),
                         series("rho", "iota_inf", "inf_θ ι", "linespoints", 2.0, "#1f77b4"),
                         series("rho", "k_M", "k_M = max(k_l, k_r)", "lines", 1.4, "#555555", "2"),
                         series("rho", "k_m", "k_m = min(k_l, k_r)", "lines", 1.4, "#999999", "2"),
                         series("rho", "k_l_plus_k_r", "k_l + k_r (true upper limit)", "lines", 1.4,
                                "#2ca02c", "3")},
                        "bottom left")},
             900, 600));
  out.push_back(figure(
      "sigma_bound",
      "Modelling error σ of (18): Lemma 1's σ*/ϱ against the true sup and measured values",
      "sigma_bound_vs_rho.csv",
      {rho_panel(
          "", "‖σ‖ [SI]",
          {series("rho", "paper_sigma_star_over_rho_abs", "|σ*|/ϱ (Lemma 1, sign repaired)",
                  "lines", 1.8, "#d62728", "2"),
           series("rho", "corrected_lemma1", "corrected Lemma 1 bound", "lines", 1.8, "#2ca02c"),
           series("rho", "sup_theta_norm_sigma", "sup_θ ‖σ(θ)‖ (exact)", "lines", 1.8, "#1f77b4"),
           series("rho", "sup_t_norm_sigma", "sup_t ‖σ(t)‖ measured on scenarios",
                  "points pointtype 7 pointsize 0.6", 1.0, "#ff7f0e", "",
                  "sigma_measured_scenarios.csv")},
          "bottom left")},
      900, 600));
  {
    PlotPanel a;
    a.title = "|y − y_{lin}| (simulated) against the corrected deviation bound";
    a.xlabel = "corrected bound Σ‖H_i‖₁ sup|σ_i| [rad]";
    a.ylabel = "sup_t |y − y_{lin}| [rad]";
    a.logx = a.logy = true;
    a.series = {series("deviation_bound", "deviation_simulated", "scenarios",
                       "points pointtype 7 pointsize 0.5", 1.0, "#1f77b4"),
                series("deviation_bound", "deviation_bound", "simulated = bound", "lines", 1.4,
                       "#d62728", "2")};
    a.key = "top left";
    PlotPanel b = rho_panel("‖y‖∞ / bound against ϱ", "ratio [-]",
                            {series("rho", "ratio_paper22_abs", "(22) read with |σ*|",
                                    "points pointtype 6 pointsize 0.7", 1.0, "#d62728"),
                             series("rho", "ratio_output", "corrected output bound",
                                    "points pointtype 7 pointsize 0.5", 1.0, "#2ca02c")},
                            "bottom right");
    b.hlines.push_back({1.0, "ratio = 1", "#000000", "2"});
    out.push_back(figure("scenario_bounds",
                         "Scenario set: simulated against bounds (points above 1 violate a bound)",
                         "scenario_bounds.csv", {a, b}, 950, 900));
  }
  out.push_back(figure(
      "steady_state_vs_rho", "Steady state of (23) against ϱ and its torque cost",
      "steady_state_vs_rho.csv",
      {rho_panel("steady-state error (r* − y_{ss})", "[rad]",
                 {series("rho", "worst_equilibrium_error", "worst over the equilibrium set",
                         "linespoints", 2.0, "#1f77b4"),
                  series("rho", "abs_simulated_final_error", "|simulated from x0|", "linespoints",
                         1.4, "#ff7f0e"),
                  series("rho", "deviation_bound", "corrected deviation bound", "lines", 1.6,
                         "#2ca02c", "2")},
                 "top right"),
       rho_panel(
           "torque peak", "max|τ| [N·m]",
           {series("rho", "torque_peak_step", "step from x0", "linespoints", 1.8, "#9467bd"),
            series("rho", "torque_peak_square", "square wave", "linespoints", 1.8, "#8c564b")},
           "top left")},
      950, 900));
  // Claim 8.6: the slowest contact mode against the contact stiffness (below 0: the loop at
  // rest is unstable against such a contact; contact_decay_rate looks from 1 % of max k on).
  for (const DataTable& t : rep.tables) {
    if (t.name != "contact_rate_vs_stiffness" || t.rows.empty()) continue;
    double lo = 0.0;
    for (const auto& r : t.rows)
      if (std::isfinite(r[2])) lo = std::min(lo, r[2]);
    PlotPanel a;
    a.title = "where the loop at rest is closest to hunting (claim 8.6)";
    a.xlabel = "contact stiffness N / max(k_l, k_r) [-]";
    a.ylabel = "slowest decay rate [1/s]";
    a.logx = true;
    a.series = {series("stiffness_fraction", "slowest_decay_rate",
                       "min over the rest points of the gap", "linespoints", 1.8, "#1f77b4")};
    a.hlines.push_back({0.0, "0: below, unstable (hunting predicted)", "#d62728", "2"});
    // The interesting range is around 0: the curve climbs to the fast modes far above it.
    a.yrange = std::make_pair(std::min(1.5 * lo, -0.01), std::max(-3.0 * lo, 0.05));
    a.key = "top left";
    out.push_back(figure("contact_rate_vs_stiffness",
                         "The design at rest against a contact of stiffness N (linearised loop)",
                         "contact_rate_vs_stiffness.csv", {a}, 900, 550));
  }
  return out;
}

// ---- README ----------------------------------------------------------------------------
std::string readme(const VerificationReport& rep, const VerifyInputs& in,
                   const VerifyReportInfo& info, const std::vector<std::string>& pngs) {
  std::ostringstream os;
  const PlantParams& p = in.plant;
  os << "# gts verify — the paper's claims, checked\n\n";
  os << "Produced by `" << info.command << "` (" << fmt(rep.seconds, 3) << " s). Problem `"
     << info.problem_name << "` (" << info.problem_source << ")";
  if (!info.design_source.empty()) os << ", design `" << info.design_source << "`";
  os << ".\n\n";
  os << "**Status: " << (rep.passed() ? "ok" : "FAILED") << "** — "
     << rep.must_hold - rep.must_hold_failed << "/" << rep.must_hold
     << " toolkit checks (must hold) pass. The verdicts on the paper's own claims do not affect "
        "the "
     << "status: a failing paper claim is a finding.\n\n";
  os << "Plant: J_m = " << fmt(p.J_m) << ", J_l = " << fmt(p.J_l) << " kg·m², c_m = " << fmt(p.c_m)
     << ", c_l = " << fmt(p.c_l) << " N·m·s/rad, N0 = " << fmt(p.N0) << ", k_l = " << fmt(p.k_l)
     << ", k_r = " << fmt(p.k_r) << " N·m/rad, α_l = " << fmt(p.alpha_l)
     << ", α_r = " << fmt(p.alpha_r) << " rad. Design: FL law (derived), ϱ = " << fmt(in.design.rho)
     << ", k = [" << fmt(in.design.gains.k[0]) << ", " << fmt(in.design.gains.k[1]) << ", "
     << fmt(in.design.gains.k[2]) << ", " << fmt(in.design.gains.k[3])
     << "], k_g = " << fmt(in.design.gains.k_g) << "; x0 = (" << fmt(in.x0[0]) << ", "
     << fmt(in.x0[1]) << ", " << fmt(in.x0[2]) << ", " << fmt(in.x0[3]) << "); reference "
     << to_string(in.reference.type) << ".\n\n";
  os << "## The paper's claims\n\n| # | claim | paper | toolkit | verdict | evidence "
        "|\n|---|---|---|---|---|---|\n";
  for (const auto& r : rep.rows)
    if (!r.must_hold)
      os << "| " << r.id << " | " << md(r.claim) << " | " << md(r.paper) << " | " << md(r.toolkit)
         << " | **" << md(r.verdict) << "** | " << md(r.evidence) << " |\n";
  os << "\n## Toolkit checks (must hold; `gts verify` exits 3 if one fails)\n\n"
     << "| # | check | toolkit | result | evidence |\n|---|---|---|---|---|\n";
  for (const auto& r : rep.rows)
    if (r.must_hold)
      os << "| " << r.id << " | " << md(r.claim) << " | " << md(r.toolkit) << " | **"
         << (r.passed ? "pass" : "FAIL") << "** | " << md(r.evidence) << " |\n";
  const Theorem4Bound& b = rep.design_bound;
  os << "\n## The corrected bounds (what the toolkit proves and uses)\n\n"
     << "On the hard plant under the derived law, z of (15) obeys ż = A_c z + b k_g r + σ(θ) with\n"
     << "σ = [0, N0η/J_l, −c_l N0η/J_l², (N0η/J_l)(c_l²/J_l² − ι(1/J_m + N0²/J_l))]ᵀ, a function "
        "of θ alone. "
     << "With y_lin the exact linear response from z0 and H_i = [cᵀ(sI − A_c)⁻¹]_i:\n\n"
     << "- |y(t) − y_lin(t)| ≤ Σ_{i=2..4} ‖H_i‖₁ sup_θ|σ_i(θ)|  (deviation bound)\n"
     << "- |y(t)| ≤ ‖cᵀ(sI − A_c)⁻¹b‖₁ |k_g| ‖r‖∞ + sup_t|cᵀe^{A_c t} z0| + deviation bound  "
        "(output bound)\n"
     << "- sup_θ|η| < ln2/ϱ; ι ∈ (0, k_l + k_r); ‖σ(t)‖ ≤ (N0 sup|η|/J_l)√(1 + c_l²/J_l² + G²)\n\n"
     << "For this design: sup|η| = " << fmt(b.sup_eta) << " N·m, ι ∈ [" << fmt(b.iota_inf) << ", "
     << fmt(b.iota_sup) << "] N·m/rad, sup|σ_i| = [" << fmt(b.sigma_sup[1]) << ", "
     << fmt(b.sigma_sup[2]) << ", " << fmt(b.sigma_sup[3]) << "], ‖H_b‖₁ = " << fmt(b.l1_Hb, 10)
     << ", ‖H_i‖₁ = [" << fmt(b.l1_H[0], 10) << ", " << fmt(b.l1_H[1], 10) << ", "
     << fmt(b.l1_H[2], 10) << ", " << fmt(b.l1_H[3], 10)
     << "], sup|y_free| = " << fmt(b.free_response_sup) << " rad: deviation bound **"
     << fmt(b.deviation_bound) << " rad**, output bound **" << fmt(b.output_bound)
     << " rad** (‖r‖∞ = " << fmt(b.r_inf_norm) << "); (22) as printed " << fmt(b.paper_bound_22)
     << " rad, with |σ*| " << fmt(b.paper_bound_22_abs_sigma) << " rad.";
  if (!b.applicable) os << " Not applicable: " << b.not_applicable_reason << ".";
  os << "\n\n## Scenario set\n\n";
  const auto& R = rep.scenarios;
  std::map<std::string, std::map<std::string, int>> by_plant;
  for (size_t i = 0; i < R.outcomes.size(); ++i)
    ++by_plant[R.scenarios[i].plant_name][to_string(R.outcomes[i].status)];
  os << R.outcomes.size() << " scenarios (" << fmt(R.seconds, 3)
     << " s): the derived FL law on the HARD plant, ϱ log-spaced over [1, 1e4], pole sets (−3)⁴ "
        "(paper), −1,−2,−3,−4, "
     << "−2±2i/−3±i, −0.5±3i/−2,−2 (lightly damped), (−8)⁴, Butterworth radius 3; plants Table I, "
        "equal rigidities, "
     << "a 10× wider gap, 100× stiffer gears; the paper's x0 and seeded random x0; step r = 2 and "
        "a ±1 square wave "
     << "(period 10 s). Every scenario is in verification.json; statuses per plant:\n\n| plant | "
        "statuses |\n|---|---|\n";
  for (const auto& [pl, st] : by_plant) {
    os << "| " << pl << " | ";
    bool first = true;
    for (const auto& [s, n] : st) {
      os << (first ? "" : ", ") << n << " " << s;
      first = false;
    }
    os << " |\n";
  }
  os << "\nA scenario stopped by `controller_singular` (ι < 1e-12 k_m in the gap: the law cannot "
        "be evaluated) or "
     << "`step_size_underflow` (the law's torque is so large the integrator cannot follow) is "
        "reported with that "
     << "status; its samples up to the stop are still checked against the bounds.\n\n## Plots\n\n";
  for (const auto& f : pngs) os << "![" << f << "](" << f << ")\n\n";
  os << "Each PNG has its gnuplot script (.gp) and data (.csv) beside it; `gnuplot NAME.gp` in "
        "this folder redraws it.\n\n"
     << "## Files\n\n- `verification.json`: status, every claim and check (with machine-readable "
        "numbers), the design's "
     << "bound, every scenario.\n- `*.csv`: the data behind the plots.\n";
  return os.str();
}

}  // namespace

std::vector<std::string> write_verification_report(const std::string& dir,
                                                   const VerificationReport& rep,
                                                   const VerifyInputs& in,
                                                   const VerifyReportInfo& info) {
  make_dirs(dir);
  std::vector<std::string> written;
  // Data tables, with the derived columns the plots need.
  for (DataTable t : rep.tables) {
    if (t.name == "eta_vs_theta" || t.name == "eta_vs_theta_zoom")
      t = with_column(t, "minus_sup_abs_eta", [](const DataTable& d, const std::vector<double>& r) {
        return -r[size_t(col(d, "sup_abs_eta"))];
      });
    if (t.name == "eta_sup_vs_rho")
      t = with_column(t, "paper8_max_abs", [](const DataTable& d, const std::vector<double>& r) {
        return std::max(std::abs(r[size_t(col(d, "paper8_lower_printed"))]),
                        std::abs(r[size_t(col(d, "paper8_upper_printed"))]));
      });
    if (t.name == "scenario_bounds") {
      auto ratio = [](const char* num, const char* den) {
        return [num, den](const DataTable& d, const std::vector<double>& r) {
          const double a = r[size_t(col(d, num))], b = r[size_t(col(d, den))];
          return b > 0 ? a / b : std::nan("");
        };
      };
      t = with_column(t, "ratio_deviation", ratio("deviation_simulated", "deviation_bound"));
      t = with_column(t, "ratio_output", ratio("y_inf_simulated", "output_bound"));
      t = with_column(t, "ratio_paper22_abs", ratio("y_inf_simulated", "paper22_abs_sigma"));
    }
    if (t.name == "steady_state_vs_rho")
      t = with_column(t, "abs_simulated_final_error",
                      [](const DataTable& d, const std::vector<double>& r) {
                        return std::abs(r[size_t(col(d, "simulated_final_error"))]);
                      });
    write_table(dir, t, "gts verify: " + t.name);
    written.push_back(t.name + ".csv");
  }
  std::vector<std::string> pngs;
  if (info.plots) {
    for (const auto& spec : plots(rep, in)) {
      const PlotOutcome o = write_plot(dir, spec);
      written.push_back(spec.name + ".gp");
      if (o == PlotOutcome::drawn) {
        written.push_back(spec.name + ".png");
        pngs.push_back(spec.name + ".png");
      }
    }
  }
  json j;
  j["status"] = rep.passed() ? "ok" : "failed";
  j["must_hold"] = rep.must_hold;
  j["must_hold_failed"] = rep.must_hold_failed;
  j["seconds"] = rep.seconds;
  j["command"] = info.command;
  j["problem"] = info.problem_name;
  j["problem_source"] = info.problem_source;
  j["design_source"] = info.design_source;
  j["design_bound"] = theorem4_bound_json(rep.design_bound);
  json claims = json::array();
  for (const auto& r : rep.rows) claims.push_back(claim_json(r));
  j["claims"] = claims;
  j["scenario_set"] = set_json(rep.scenarios);
  j["design_set"] = set_json(rep.design_set);
  write_json((fs::path(dir) / "verification.json").string(), j);
  written.push_back("verification.json");
  write_file_atomic((fs::path(dir) / "README.md").string(), readme(rep, in, info, pngs));
  written.push_back("README.md");
  (void)find_table;
  return written;
}

}  // namespace gts
