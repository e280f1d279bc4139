#include "io/tune_problem_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/csv.hpp"
#include "io/embedded_problems.hpp"
#include "io/files.hpp"
#include "io/problem.hpp"
#include "model/errors.hpp"
#include "tune/identified_scenarios.hpp"

namespace gts {

namespace {

struct TuneKey {
  const char* path;
  const char* def;
  const char* unit;
  const char* meaning;
};

const std::vector<TuneKey>& tune_keys() {
  static const std::vector<TuneKey> k = {
      {"name", "file stem", "", "problem name (results/tuning/<name>)"},
      {"description", "\"\"", "", "free text, copied into report.json"},
      {"plant", "required", "",
       "nominal plant, Table I keys (J_m, J_l, c_m, c_l, N0, k_l, k_r, alpha_l, alpha_r): the "
       "law's model"},
      {"initial_state", "paper x0", "",
       "{theta_l, omega_l, theta_m, omega_m}: x(0) of every scenario without its own"},
      {"initial_states", "none", "",
       "a set of starts: every scenario (plant) is run from each, metrics are worst cases over "
       "plants × starts; list items: {name, theta_l, omega_l, theta_m, omega_m} (a start), "
       "{generate: gap_edges} (at rest at r with θ = -α_l and θ = α_r: gap_left, gap_right), "
       "{generate: perturb, of: NAME, position: d, velocity: v} (NAME with θ_l ± d and θ_m ± N0 d, "
       "and with ω_l ± v and ω_m ± N0 v: NAME_pos_plus/minus, NAME_vel_plus/minus)"},
      {"window", "[settling limit, t_final]", "s",
       "[t_a, t_b] of the window_error metric (max |r - y| over the window, exact on the dense "
       "output)"},
      {"error_time", "t_final", "s", "time t of the error_at metric |r - y(t)|"},
      {"rest_tol", "1e-6", "rad",
       "band of the time_to_rest metric (last time |y - y(t_final)| > rest_tol)"},
      {"reference", "{type: step, value: 2}", "rad",
       "constant reference r: a step at t = 0 (type step, value)"},
      {"simulation", "t_final 10", "",
       "t_final [s] and DOPRI5 options (rtol, atol, output_dt, ...) of every evaluation, as in gts "
       "simulate"},
      {"law", "fl", "", "fl (law derived from (14)-(16)) | fl_printed ((17) as printed)"},
      {"settling_band", "0.02", "rad", "band |y - r| of the settling time"},
      {"tail_window", "3", "s", "tail [t_final - tail_window, t_final] of the tail_motion metric"},
      {"contact_stiffness", "[0.01, 1]", "-",
       "[lo, hi]: contact stiffnesses N of contact_decay_rate, as fractions of each scenario's "
       "max(k_l, k_r)"},
      {"design", "required", "", "the design variables: poles (groups) and log10_rho, with bounds"},
      {"design.poles", "required", "", "list of pole groups adding up to 4 poles"},
      {"design.poles[].type", "required", "",
       "real: (s + a)^multiplicity | complex: s² + 2ζω_n s + ω_n²"},
      {"design.poles[].multiplicity", "1", "-", "real groups: number of coincident poles at -a"},
      {"design.poles[].rate", "required (real)", "1/s",
       "[lo, hi] bounds of a (the pole is -a), or one number (fixed)"},
      {"design.poles[].omega_n", "required (complex)", "rad/s",
       "[lo, hi] bounds of ω_n, or one number"},
      {"design.poles[].zeta", "required (complex)", "-",
       "[lo, hi] bounds of ζ (ζ ≥ 1 gives two real poles), or one number"},
      {"design.log10_rho", "[-1, 4]", "-",
       "[lo, hi] bounds of log10 ϱ (soft degree of (3) in the law), or one number"},
      {"design.initial", "box centre", "",
       "starting values of every variable (poles' rate/omega_n/zeta in order, then log10_rho)"},
      {"objective", "required", "",
       "metric: weight — minimise Σ weight·metric (worst case over scenarios); metrics: "
       "steady_state_error_worst [rad], final_error [rad], torque_peak [N·m], overshoot [%], iae "
       "[rad·s]; nlopt only: window_error [rad], error_at [rad], time_to_rest [s], "
       "rest_time_constant [s] (1/rest_decay_rate)"},
      {"constraints", "none", "",
       "metric: {max: L} or {min: L}, optionally with starts: [names] (only those initial_states); "
       "or {vs_baseline: f, at_least: L, starts: [...]}: at most max(L, f × the baseline design's "
       "value) from each start (nlopt only); a metric may carry a list of such limits; metrics: "
       "the objective's, settling_time [s], tail_motion [rad], impacts [-] (nlopt only), "
       "rest_decay_rate [1/s] (min), contact_decay_rate [1/s] (min; no hunting: the loop at rest "
       "stays stable, decaying at least at L, against every contact stiffness of "
       "contact_stiffness)"},
      {"scenarios", "one: nominal", "",
       "list of true plants and initial states; metrics are worst cases over them"},
      {"scenarios[].name", "scenario<i>", "", "label in report.json"},
      {"scenarios[].plant", "nominal", "", "full plant of this scenario (all nine keys)"},
      {"scenarios[].plant_scale", "none", "-",
       "factors on nominal parameters, e.g. {alpha_l: 2, alpha_r: 2, k_l: 0.8}"},
      {"scenarios[].initial_state", "problem's", "", "x(0) of this scenario"},
      {"robust", "none", "",
       "robust scenarios drawn from an identification, instead of scenarios:"},
      {"robust.from_identification", "required", "",
       "a report.json of gts identify (path relative to the working directory): its plant and the "
       "covariance of its free parameters"},
      {"robust.scenarios", "4", "-",
       "plants drawn on the boundary of the 95 % confidence region of the estimate (plus the "
       "identified plant itself, scenario 'identified')"},
      {"robust.seed", "1", "-", "seed of the draw"},
      {"solver", "nlopt defaults", "", "solver and its options"},
      {"solver.name", "nlopt", "",
       "nlopt (global + local, derivative-free, DOPRI5) | ipopt (forward-sensitivity gradients, "
       "RK4)"},
      {"solver.seed", "1", "-", "random seed (NLopt's generator, Ipopt's multistart points)"},
      {"solver.feasibility_tol", "0.001", "-",
       "a constraint counts as met within this fraction of its limit"},
      {"solver.theta_grid", "41", "-",
       "points of the equilibrium grid over each gap (rest analysis)"},
      {"solver.global_algorithm", "GN_ISRES", "",
       "NLopt global stage (GN_ISRES; GN_DIRECT_L, GN_CRS2_LM run inside AUGLAG)"},
      {"solver.local_algorithm", "LN_COBYLA", "",
       "NLopt local stage (LN_COBYLA; LN_BOBYQA runs inside AUGLAG; LD_SLSQP, LD_MMA, LD_CCSAQ: "
       "gradient-based, on Ipopt's smooth program with its forward-sensitivity derivatives, rk4_dt "
       "and sample_dt)"},
      {"solver.global_max_evals", "1500", "-", "evaluations of the global stage (0: skip it)"},
      {"solver.local_max_evals", "1500", "-", "evaluations of the local stage"},
      {"solver.population", "0", "-", "ISRES/CRS population (0: NLopt's default)"},
      {"solver.xtol_rel", "1e-7", "-", "local stage: relative tolerance on the unit-box variables"},
      {"solver.ftol_rel", "1e-9", "-", "local stage: relative tolerance on the objective"},
      {"solver.multistart", "4", "-",
       "Ipopt: starting points (first: design.initial or the box centre)"},
      {"solver.max_iter", "150", "-", "Ipopt: iterations per start"},
      {"solver.tol", "1e-7", "-", "Ipopt: convergence tolerance"},
      {"solver.rk4_dt", "0.001", "s", "Ipopt: RK4 step of the sensitivity simulation"},
      {"solver.sample_dt", "0.005", "s",
       "Ipopt and the smooth NLopt stages: spacing of the per-sample constraints"},
      {"solver.band_margin", "0.001", "-",
       "smooth program: the settling rows bound |y - r| at the samples by band × (1 - "
       "band_margin), keeping the response between samples inside the band the adaptive check "
       "applies"},
      {"solver.print_level", "0", "-",
       "Ipopt: its own iteration output on stdout (5: per iteration)"},
      {"solver.mu_strategy", "monotone", "",
       "Ipopt: barrier parameter update, monotone | adaptive"},
      {"solver.mu_init", "1e-4", "-", "Ipopt: initial barrier parameter"},
      {"solver.trust_radius", "0", "-",
       "Ipopt: > 0: each start is a sequence of Ipopt solves with the design boxed to ± this (unit "
       "box) around the current point, the box grown when it binds and shrunk when a solve does "
       "not improve (0: one solve on the whole box)"},
      {"solver.trust_inner_iter", "30", "-",
       "Ipopt: iterations per trust-region subproblem (solver.max_iter: per start, in all)"},
      {"solver.ipopt_global", "false", "",
       "Ipopt: the first start is the best point of NLopt's global stage (global_algorithm, "
       "global_max_evals, seed)"},
      {"solver.hessian", "limited_memory", "",
       "Ipopt: Hessian of the Lagrangian, exact_fd (central differences of the exact "
       "forward-sensitivity gradient, 2n gradient runs per iteration) | limited_memory (L-BFGS)"},
      {"solver.screen_points", "0", "-",
       "quasi-random (Halton, seeded shift) screening of the design box with this many simulations "
       "(0: none): Ipopt starts from its best distinct points; NLopt (with local_starts > 1) adds "
       "them to its global stage's"},
      {"solver.polish_algorithm", "none", "",
       "NLopt: after the local stage, a gradient-based run (LD_SLSQP, LD_MMA, LD_CCSAQ) on the "
       "smooth program from the best feasible design (none: no polish)"},
      {"solver.local_starts", "1", "-",
       "NLopt: local runs, each from one of the best distinct points of the global stage and "
       "screening"},
      {"solver.eval_output_dt", "0 (none, or simulation.output_dt for iae, overshoot, tail_motion)",
       "s",
       "output grid of the DOPRI5 evaluations while tuning; the window, settling and rest metrics "
       "and the torque peak are exact on the dense output and need none"},
      {"pareto", "disabled", "", "ε-constraint sweep on the torque peak"},
      {"pareto.enabled", "false", "",
       "run the ε-constraint sweep on the torque peak (also: --pareto)"},
      {"pareto.levels", "15", "-", "number of torque-peak limits"},
      {"pareto.torque_min", "payoff table", "N·m",
       "smallest limit (default: the front's left end, the least torque peak meeting the other "
       "constraints)"},
      {"pareto.torque_max", "payoff table", "N·m",
       "largest limit (default: the front's right end, the torque peak of the optimum without a "
       "torque limit)"},
      {"pareto.log_spacing", "true", "", "geometric (true) or even spacing of the limits"},
      {"pareto.metric", "torque_peak", "",
       "the ε-constrained metric, the front's x axis: torque_peak, or any metric with an upper "
       "limit (e.g. rest_time_constant: accuracy at rest against the time to get there)"},
      {"pareto.local_max_evals", "600", "-",
       "local-stage budget of each level of the two warm-started sweeps (the payoff runs use "
       "solver.*)"},
      {"baseline", "the paper's", "", "the design compared against in reports and plots"},
      {"baseline.rho", "20", "-", "ϱ of the design compared against (the paper's)"},
      {"baseline.poles", "[-3,-3,-3,-3]", "1/s", "its poles (as controller.poles of gts simulate)"},
  };
  return k;
}

std::vector<std::string> keys_of(const std::string& section) {
  std::vector<std::string> out;
  const std::string pre = section.empty() ? "" : section + ".";
  for (const auto& k : tune_keys()) {
    std::string p = k.path;
    if (p.rfind(pre, 0) != 0) continue;
    p = p.substr(pre.size());
    if (p.find('.') != std::string::npos || p.find('[') != std::string::npos) continue;
    out.push_back(p);
  }
  return out;
}

void check(const YNode& n, const std::string& section) {
  n.check_keys(keys_of(section));
  std::set<std::string> seen;
  for (const auto& kv : n.node) {
    const std::string k = n.key_name(kv.first);
    if (!seen.insert(k).second) {
      YNode dup{kv.first, n.file, n.path.empty() ? k : n.path + "." + k};
      dup.fail("key '" + k + "' appears twice");
    }
  }
}

// [lo, hi] or a single number (fixed variable).
Bounds read_bounds(const YNode& n) {
  if (n.is_seq()) {
    const std::vector<double> v = n.as_double_list();
    if (v.size() != 2) n.fail("expected [lo, hi] or one number");
    if (v[0] > v[1])
      n.fail("lower bound " + format_shortest(v[0]) + " above upper bound " +
             format_shortest(v[1]));
    return {v[0], v[1]};
  }
  const double v = n.as_double();
  return {v, v};
}

PoleGroup read_group(const YNode& n) {
  if (!n.is_map()) n.fail("expected a mapping {type: real|complex, ...}");
  PoleGroup g;
  if (!n.has("type")) n.fail("missing required key 'type' (real or complex)");
  const std::string type = n.child("type").as_string();
  if (type == "real") {
    n.check_keys({"type", "multiplicity", "rate"});
    g.kind = PoleGroup::Kind::real;
    long m = 1;
    n.get("multiplicity", m);
    if (m < 1 || m > 4) n.child("multiplicity").fail("got " + std::to_string(m) + ": must be 1..4");
    g.multiplicity = int(m);
    if (!n.has("rate")) n.fail("missing required key 'rate' ([lo, hi] of a, pole -a)");
    g.rate = read_bounds(n.child("rate"));
    if (!(g.rate.lo > 0))
      n.child("rate").fail("must be > 0 (the pole -a is in the left half-plane)");
  } else if (type == "complex") {
    n.check_keys({"type", "omega_n", "zeta"});
    g.kind = PoleGroup::Kind::complex;
    if (!n.has("omega_n") || !n.has("zeta")) n.fail("complex groups need omega_n and zeta");
    g.omega_n = read_bounds(n.child("omega_n"));
    g.zeta = read_bounds(n.child("zeta"));
    if (!(g.omega_n.lo > 0)) n.child("omega_n").fail("must be > 0");
    if (!(g.zeta.lo > 0)) n.child("zeta").fail("must be > 0 (A_c Hurwitz)");
  } else {
    n.child("type").fail("got '" + type + "': expected real or complex");
  }
  return g;
}

double read_positive(const YNode& n, const std::string& what) {
  const double v = n.as_double();
  if (!(v > 0)) n.fail("got " + format_shortest(v) + ": " + what + " must be > 0");
  return v;
}

PlantParams scaled_plant(const PlantParams& nominal, const YNode& n) {
  if (!n.is_map()) n.fail("expected a mapping of factors, e.g. {alpha_l: 2}");
  PlantParams p = nominal;
  for (const auto& kv : n.node) {
    const std::string k = n.key_name(kv.first);
    const int i = plant_param_index(k);
    if (i < 0) n.child(k).fail("unknown plant parameter '" + k + "'");
    plant_param(p, i) *= read_positive(n.child(k), "a scale factor");
  }
  validate(p, n.file + ": " + n.path);
  return p;
}

// robust.from_identification: the identified plant and plants on its 95 % boundary.
std::vector<std::pair<std::string, PlantParams>> identified_scenarios(const YNode& n) {
  check(n, "robust");
  if (!n.has("from_identification"))
    n.fail("missing required key 'from_identification' (a gts identify report.json)");
  const YNode fn = n.child("from_identification");
  const std::string file = fn.as_string();
  long count = 4, seed = 1;
  n.get("scenarios", count);
  n.get("seed", seed);
  if (count < 1 || count > 1000) n.child("scenarios").fail("must be in 1..1000");
  if (seed < 0) n.child("seed").fail("must be >= 0");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(file, "identification report"));
  } catch (const nlohmann::json::exception& e) {
    fn.fail(file + ": not a JSON report of gts identify (" + e.what() + ")");
  }
  auto need = [&](const nlohmann::json& o, const char* k) -> const nlohmann::json& {
    if (!o.is_object() || !o.contains(k))
      fn.fail(file + ": no '" + k + "' (not a gts identify report.json?)");
    return o.at(k);
  };
  if (need(j, "status").get<std::string>() != "ok")
    fn.fail(file + ": the identification ended with status '" + j["status"].get<std::string>() +
            "': its covariance is no uncertainty to design against");
  IdentifiedUncertainty u;
  const nlohmann::json& pl = need(j, "plant");
  for (int i = 0; i < kNumPlantParams; ++i) {
    const std::string& nm = plant_param_names()[size_t(i)];
    const nlohmann::json& v = need(pl, nm.c_str());
    if (!v.is_number()) fn.fail(file + ": plant." + nm + " is not a number");
    plant_param(u.plant, i) = v.get<double>();
  }
  for (int i = kNumPlantParams; i < kNumAllPlantParams; ++i) {  // the optional extension
    const std::string& nm = plant_param_names()[size_t(i)];
    if (!pl.contains(nm)) continue;
    if (!pl[nm].is_number()) fn.fail(file + ": plant." + nm + " is not a number");
    plant_param(u.plant, i) = pl[nm].get<double>();
  }
  validate(u.plant, file + ": plant");
  const nlohmann::json& corr = need(j, "correlation");
  const nlohmann::json& names = need(corr, "names");
  const nlohmann::json& mat = need(corr, "matrix");
  const nlohmann::json& est = need(j, "estimates");
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string nm = names[i].get<std::string>();
    const nlohmann::json& e = need(need(est, nm.c_str()), "std");
    if (!e.is_number() || !(e.get<double>() > 0) || !std::isfinite(e.get<double>()))
      fn.fail(file + ": estimates." + nm + ".std is not a positive number");
    u.names.push_back(nm);
    u.std.push_back(e.get<double>());
    if (!mat.is_array() || mat.size() != names.size() || mat[i].size() != names.size())
      fn.fail(file + ": correlation.matrix is not " + std::to_string(names.size()) + " x " +
              std::to_string(names.size()));
    std::vector<double> row;
    for (const auto& c : mat[i]) row.push_back(c.get<double>());
    u.corr.push_back(row);
  }
  std::vector<std::pair<std::string, PlantParams>> out{{"identified", u.plant}};
  try {
    int k = 0;
    for (const PlantParams& p : identified_plants(u, int(count), (unsigned long)seed, file))
      out.emplace_back("ci95_" + std::to_string(++k), p);
  } catch (const InputError& e) {
    fn.fail(e.what());
  }
  return out;
}

// initial_states: a list of named starts and generators (see the key table).
std::vector<std::pair<std::string, PlantState<double>>> read_initial_states(
    const YNode& n, const PlantState<double>& x0, double r, const PlantParams& pl) {
  if (!n.is_seq() || n.size() == 0) n.fail("expected a non-empty list of starts and generators");
  std::vector<std::pair<std::string, PlantState<double>>> out;
  auto add = [&](const YNode& at, const std::string& name, const PlantState<double>& x) {
    for (const auto& o : out)
      if (o.first == name) at.fail("initial state '" + name + "' appears twice");
    out.emplace_back(name, x);
  };
  for (size_t i = 0; i < n.size(); ++i) {
    const YNode e = n.at(i);
    if (!e.is_map())
      e.fail("expected {name, theta_l, omega_l, theta_m, omega_m} or {generate: ...}");
    if (!e.has("generate")) {
      e.check_keys({"name", "theta_l", "omega_l", "theta_m", "omega_m"});
      if (!e.has("name")) e.fail("missing required key 'name'");
      const std::string name = e.child("name").as_string();
      // The state keys of initial_state, read by the simulate parser from a copy without name.
      YAML::Node copy(YAML::NodeType::Map);
      for (const char* k : {"theta_l", "omega_l", "theta_m", "omega_m"}) {
        if (!e.has(k))
          e.fail(std::string("missing required key '") + k + "' of start '" + name + "'");
        copy[k] = e.node[k];
      }
      add(e, name, parse_initial_state(YNode{copy, e.file, e.path}));
      continue;
    }
    const std::string g = e.child("generate").as_string();
    if (g == "gap_edges") {
      e.check_keys({"generate"});
      // At rest at the reference, the motor on either edge of the gap: θ = -α_l, θ = α_r.
      add(e, "gap_left", PlantState<double>{r, 0.0, pl.N0 * r - pl.alpha_l, 0.0});
      add(e, "gap_right", PlantState<double>{r, 0.0, pl.N0 * r + pl.alpha_r, 0.0});
    } else if (g == "perturb") {
      e.check_keys({"generate", "of", "position", "velocity"});
      std::string of;
      PlantState<double> base = x0;
      if (e.has("of")) {
        of = e.child("of").as_string();
        bool found = false;
        for (const auto& o : out)
          if (o.first == of) {
            base = o.second;
            found = true;
          }
        if (!found) e.child("of").fail("no earlier initial state named '" + of + "'");
      } else {
        of = "x0";
      }
      // Position: the load and the motor moved together (θ kept); velocity likewise.
      if (e.has("position")) {
        const double d = read_positive(e.child("position"), "position");
        add(e, of + "_pos_plus",
            PlantState<double>{base[0] + d, base[1], base[2] + pl.N0 * d, base[3]});
        add(e, of + "_pos_minus",
            PlantState<double>{base[0] - d, base[1], base[2] - pl.N0 * d, base[3]});
      }
      if (e.has("velocity")) {
        const double v = read_positive(e.child("velocity"), "velocity");
        add(e, of + "_vel_plus",
            PlantState<double>{base[0], base[1] + v, base[2], base[3] + pl.N0 * v});
        add(e, of + "_vel_minus",
            PlantState<double>{base[0], base[1] - v, base[2], base[3] - pl.N0 * v});
      }
      if (!e.has("position") && !e.has("velocity"))
        e.fail("perturb: give position and/or velocity");
    } else {
      e.child("generate").fail("got '" + g + "': expected gap_edges or perturb");
    }
  }
  return out;
}

}  // namespace

TuneProblem parse_tune_problem(const YNode& root, const std::string& file_stem) {
  check(root, "");
  TuneProblem p;
  p.name = problem_name(root, file_stem);
  root.get("description", p.description);
  if (!root.has("plant")) root.fail("missing required block 'plant'");
  p.plant = parse_plant(root.child("plant"));
  const PlantState<double> x0 = parse_initial_state(root.child("initial_state"));
  if (root.has("reference")) {
    const YNode ref = root.child("reference");
    const Reference r = parse_reference(ref, ".");
    if (r.type != Reference::Type::step || r.time != 0.0)
      ref.fail("tuning needs a constant reference: type step at time 0");
    p.reference = r.value;
  }
  SimulationProblem sp;
  parse_simulation(root.child("simulation"), sp);
  if (sp.method != IntegrationMethod::dopri5)
    root.child("simulation").child("method").fail("tuning evaluates designs with auto or dopri5");
  p.t_final = sp.t_final;
  p.integrator = sp.integrator;
  if (root.has("law")) {
    const std::string law = root.child("law").as_string();
    if (law == "fl")
      p.law = ControllerType::fl;
    else if (law == "fl_printed")
      p.law = ControllerType::fl_printed;
    else
      root.child("law").fail("got '" + law + "': expected fl or fl_printed");
  }
  if (root.has("settling_band"))
    p.settling_band = read_positive(root.child("settling_band"), "settling_band");
  if (root.has("tail_window"))
    p.tail_window = read_positive(root.child("tail_window"), "tail_window");
  if (root.has("window")) {
    const YNode w = root.child("window");
    const std::vector<double> v = w.as_double_list();
    if (v.size() != 2 || !(v[0] >= 0) || !(v[1] > v[0]) || !std::isfinite(v[1]))
      w.fail("expected [t_a, t_b] with 0 <= t_a < t_b (seconds)");
    p.window = std::array<double, 2>{v[0], v[1]};
  }
  if (root.has("error_time")) p.error_time = root.child("error_time").as_double();
  if (root.has("rest_tol")) p.rest_tol = read_positive(root.child("rest_tol"), "rest_tol");
  if (root.has("contact_stiffness")) {
    const YNode cs = root.child("contact_stiffness");
    const std::vector<double> v = cs.as_double_list();
    if (v.size() != 2 || !(v[0] > 0) || !(v[1] > v[0]) || !std::isfinite(v[1]))
      cs.fail("expected [lo, hi] with 0 < lo < hi (fractions of max(k_l, k_r))");
    p.contact_lo = v[0];
    p.contact_hi = v[1];
  }

  // design
  if (!root.has("design")) root.fail("missing required block 'design'");
  const YNode d = root.child("design");
  check(d, "design");
  if (!d.has("poles") || !d.child("poles").is_seq())
    d.fail("design.poles: a list of pole groups is required");
  std::vector<PoleGroup> groups;
  const YNode gl = d.child("poles");
  for (size_t i = 0; i < gl.size(); ++i) groups.push_back(read_group(gl.at(i)));
  Bounds lr{-1.0, 4.0};
  if (d.has("log10_rho")) lr = read_bounds(d.child("log10_rho"));
  try {
    p.design = DesignSpace(groups, lr, d.file + ": design");
  } catch (const InputError& e) {
    d.fail(e.what());
  }
  if (d.has("initial")) {
    const std::vector<double> v = d.child("initial").as_double_list();
    if (v.size() != p.design.variables().size())
      d.child("initial").fail("expected " + std::to_string(p.design.variables().size()) +
                              " values (one per design variable)");
    p.initial_values = v;
  }

  // objective
  if (!root.has("objective")) root.fail("missing required block 'objective'");
  const YNode ob = root.child("objective");
  if (!ob.is_map()) ob.fail("expected a mapping metric: weight");
  for (const auto& kv : ob.node) {
    const std::string k = ob.key_name(kv.first);
    const auto m = tune_metric_from_string(k);
    if (!m) ob.child(k).fail("unknown metric '" + k + "'");
    p.objective.push_back({*m, read_positive(ob.child(k), "a weight")});
  }

  // constraints
  if (root.has("constraints")) {
    const YNode cs = root.child("constraints");
    if (!cs.is_map()) cs.fail("expected a mapping metric: {max: L} or {min: L}");
    for (const auto& kv : cs.node) {
      const std::string k = cs.key_name(kv.first);
      const YNode ck = cs.child(k);
      if (!ck.defined()) continue;  // removed with --set constraints.<metric>=~
      const auto m = tune_metric_from_string(k);
      if (!m) ck.fail("unknown metric '" + k + "'");
      // One limit, or a list of them (e.g. one per group of starts).
      std::vector<YNode> specs;
      if (ck.is_seq()) {
        if (ck.size() == 0) ck.fail("expected a non-empty list of limits");
        for (size_t j = 0; j < ck.size(); ++j) specs.push_back(ck.at(j));
      } else {
        specs.push_back(ck);
      }
      for (const YNode& c : specs) {
        if (!c.is_map()) c.fail("expected {max: L}, {min: L} or {vs_baseline: f}");
        c.check_keys({"max", "min", "vs_baseline", "at_least", "starts"});
        if (int(c.has("max")) + int(c.has("min")) + int(c.has("vs_baseline")) != 1)
          c.fail("give exactly one of max, min or vs_baseline");
        Constraint cn;
        cn.metric = *m;
        cn.upper = !c.has("min");
        if (c.has("vs_baseline"))
          cn.vs_baseline = read_positive(c.child("vs_baseline"), "vs_baseline");
        else
          cn.limit = c.child(cn.upper ? "max" : "min").as_double();
        if (c.has("at_least")) {
          if (!c.has("vs_baseline")) c.child("at_least").fail("at_least goes with vs_baseline");
          cn.at_least = read_positive(c.child("at_least"), "at_least");
        }
        if (c.has("starts")) {
          const YNode st = c.child("starts");
          if (!st.is_seq() || st.size() == 0)
            st.fail("expected a non-empty list of initial_states names");
          for (size_t j = 0; j < st.size(); ++j) cn.starts.push_back(st.at(j).as_string());
        }
        p.constraints.push_back(cn);
      }
    }
  }

  // initial states (a set of starts) and scenarios (plants): plants × starts
  std::vector<std::pair<std::string, PlantState<double>>> starts;
  if (root.has("initial_states"))
    starts = read_initial_states(root.child("initial_states"), x0, p.reference, p.plant);
  if (root.has("robust")) {
    if (root.has("scenarios")) root.child("robust").fail("give scenarios or robust, not both");
    for (const auto& [name, plant] : identified_scenarios(root.child("robust"))) {
      Scenario sc;
      sc.name = name;
      sc.plant = plant;
      sc.x0 = x0;
      p.scenarios.push_back(sc);
    }
  } else if (root.has("scenarios")) {
    const YNode sl = root.child("scenarios");
    if (!sl.is_seq() || sl.size() == 0) sl.fail("expected a non-empty list of scenarios");
    for (size_t i = 0; i < sl.size(); ++i) {
      const YNode s = sl.at(i);
      if (!s.is_map()) s.fail("expected a mapping {name, plant | plant_scale, initial_state}");
      check(s, "scenarios[]");
      Scenario sc;
      sc.name = "scenario" + std::to_string(i);
      s.get("name", sc.name);
      sc.plant = p.plant;
      if (s.has("plant") && s.has("plant_scale")) s.fail("give plant or plant_scale, not both");
      if (s.has("plant")) sc.plant = parse_plant(s.child("plant"));
      if (s.has("plant_scale")) sc.plant = scaled_plant(p.plant, s.child("plant_scale"));
      if (s.has("initial_state") && !starts.empty())
        s.child("initial_state")
            .fail(
                "give the scenario's own initial_state or the problem's initial_states, not both");
      sc.x0 = s.has("initial_state") ? parse_initial_state(s.child("initial_state")) : x0;
      p.scenarios.push_back(sc);
    }
  } else {
    Scenario sc;
    sc.name = "nominal";
    sc.plant = p.plant;
    sc.x0 = x0;
    p.scenarios.push_back(sc);
  }
  if (!starts.empty()) {
    const std::vector<Scenario> plants = p.scenarios;
    p.scenarios.clear();
    for (const Scenario& pl : plants)
      for (const auto& [nm, xs] : starts) {
        Scenario sc = pl;
        sc.name = plants.size() == 1 ? nm : pl.name + "/" + nm;
        sc.start = nm;
        sc.x0 = xs;
        p.scenarios.push_back(sc);
      }
  }

  // solver
  if (root.has("solver")) {
    const YNode s = root.child("solver");
    check(s, "solver");
    SolverOptions& o = p.solver;
    if (s.has("name")) {
      const std::string nm = s.child("name").as_string();
      if (nm == "nlopt")
        o.solver = SolverKind::nlopt;
      else if (nm == "ipopt")
        o.solver = SolverKind::ipopt;
      else
        s.child("name").fail("got '" + nm + "': expected nlopt or ipopt");
    }
    long seed = long(o.seed);
    s.get("seed", seed);
    if (seed < 0) s.child("seed").fail("must be >= 0");
    o.seed = (unsigned long)seed;
    s.get("feasibility_tol", o.feasibility_tol);
    s.get("theta_grid", o.theta_grid);
    s.get("global_algorithm", o.global.algorithm);
    s.get("local_algorithm", o.local.algorithm);
    s.get("global_max_evals", o.global.max_evals);
    s.get("local_max_evals", o.local.max_evals);
    s.get("population", o.global.population);
    s.get("xtol_rel", o.local.xtol_rel);
    s.get("ftol_rel", o.local.ftol_rel);
    s.get("multistart", o.ipopt.multistart);
    s.get("max_iter", o.ipopt.max_iter);
    s.get("tol", o.ipopt.tol);
    s.get("rk4_dt", o.smooth.rk4_dt);
    s.get("sample_dt", o.smooth.sample_dt);
    s.get("print_level", o.print_level);
    s.get("mu_strategy", o.ipopt.mu_strategy);
    if (o.ipopt.mu_strategy != "monotone" && o.ipopt.mu_strategy != "adaptive")
      s.child("mu_strategy")
          .fail("got '" + o.ipopt.mu_strategy + "': expected monotone or adaptive");
    s.get("hessian", o.ipopt.hessian);
    if (o.ipopt.hessian != "exact_fd" && o.ipopt.hessian != "limited_memory")
      s.child("hessian").fail("got '" + o.ipopt.hessian + "': expected exact_fd or limited_memory");
    s.get("mu_init", o.ipopt.mu_init);
    if (!(o.ipopt.mu_init > 0)) s.child("mu_init").fail("must be > 0");
    s.get("trust_radius", o.trust.radius);
    if (!(o.trust.radius >= 0 && o.trust.radius <= 1))
      s.child("trust_radius").fail("must be in [0, 1]");
    s.get("trust_inner_iter", o.trust.inner_iter);
    if (o.trust.inner_iter < 1) s.child("trust_inner_iter").fail("must be >= 1");
    s.get("ipopt_global", o.ipopt.from_global);
    s.get("screen_points", o.screen.points);
    if (o.screen.points < 0) s.child("screen_points").fail("must be >= 0");
    s.get("local_starts", o.local.starts);
    if (o.local.starts < 1) s.child("local_starts").fail("must be >= 1");
    s.get("polish_algorithm", o.polish.algorithm);
    s.get("band_margin", o.smooth.band_margin);
    s.get("eval_output_dt", o.eval_output_dt);
    if (!(o.eval_output_dt >= 0) || !std::isfinite(o.eval_output_dt))
      s.child("eval_output_dt").fail("must be >= 0 s");
    if (!(o.smooth.band_margin >= 0 && o.smooth.band_margin < 0.5))
      s.child("band_margin").fail("must be in [0, 0.5)");
  }
  if (root.has("pareto")) {
    const YNode s = root.child("pareto");
    check(s, "pareto");
    s.get("enabled", p.pareto.enabled);
    s.get("levels", p.pareto.levels);
    if (s.has("torque_min")) p.pareto.torque_min = s.child("torque_min").as_double();
    if (s.has("torque_max")) p.pareto.torque_max = s.child("torque_max").as_double();
    s.get("log_spacing", p.pareto.log_spacing);
    if (s.has("metric")) {
      const std::string mn = s.child("metric").as_string();
      const auto m = tune_metric_from_string(mn);
      if (!m || larger_is_better(*m) || *m == TuneMetric::settling_time ||
          *m == TuneMetric::impacts)
        s.child("metric").fail("got '" + mn +
                               "': expected a metric with an upper limit that is also an objective "
                               "(torque_peak, rest_time_constant, window_error, ...)");
      p.pareto.metric = *m;
    }
    s.get("local_max_evals", p.pareto.local_max_evals);
    if (p.pareto.local_max_evals < 1) s.child("local_max_evals").fail("must be >= 1");
  }
  if (root.has("baseline")) {
    const YNode s = root.child("baseline");
    check(s, "baseline");
    if (s.has("rho")) p.baseline_rho = read_positive(s.child("rho"), "baseline.rho");
    if (s.has("poles")) {
      p.baseline_poles = parse_pole_list(s.child("poles"));
      place_poles(p.baseline_poles, s.file + ": baseline.poles");
    }
  }
  validate(p, root.file);
  return p;
}

TuneProblemFile load_tune_problem_text(const std::string& text, const std::string& name,
                                       const std::vector<std::string>& overrides) {
  std::string stem = std::filesystem::path(name).stem().string();
  if (name.rfind("embedded:", 0) == 0) stem = name.substr(9);
  const YNode root = load_yaml_with_overrides(text, name, overrides);
  TuneProblemFile f;
  f.problem = parse_tune_problem(root, stem);
  f.source = name;
  return f;
}

TuneProblemFile load_tune_problem(const std::string& path,
                                  const std::vector<std::string>& overrides) {
  if (path.rfind("embedded:", 0) == 0)
    return load_tune_problem_text(embedded_problem(path.substr(9)), path, overrides);
  return load_tune_problem_text(read_text_file(path, "tuning problem file"), path, overrides);
}

std::string plant_override_from_file(const std::string& path) {
  const YNode root =
      load_yaml_with_overrides(read_text_file(path, "plant file (--plant)"), path, {});
  if (!root.is_map() || !root.has("plant")) root.fail("--plant " + path + ": no 'plant:' block");
  const PlantParams pl = parse_plant(root.child("plant"));
  std::ostringstream os;
  os << "plant={";
  for (int i = 0; i < kNumAllPlantParams; ++i)
    if (plant_param_listed(pl, i))
      os << (i ? ", " : "") << plant_param_names()[size_t(i)] << ": "
         << format_shortest(plant_param(pl, i));
  os << "}";
  return os.str();
}

std::string tune_problem_keys_help() {
  std::ostringstream os;
  os << "Keys of a tuning problem file (problems/tune_*.yaml):\n";
  for (const auto& k : tune_keys()) {
    os << "  " << k.path << "  [default " << k.def;
    if (*k.unit) os << "; " << k.unit;
    os << "]\n      " << k.meaning << "\n";
  }
  return os.str();
}

}  // namespace gts
