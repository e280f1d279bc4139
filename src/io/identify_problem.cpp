#include "io/identify_problem.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "io/files.hpp"
#include "io/problem.hpp"
#include "model/errors.hpp"

namespace gts {

namespace {

std::string format_num(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

struct IdKey {
  const char* path;
  const char* def;
  const char* unit;
  const char* meaning;
};

// The `identify:` keys (the parser's allowed lists come from here, and --help prints it).
const std::vector<IdKey>& id_keys() {
  static const std::vector<IdKey> k = {
      {"logs", "logs or synthetic", "",
       "list of log CSVs (t,tau,theta_m,theta_l[,omega_m,omega_l]) fitted together"},
      {"synthetic.problem", "", "",
       "instead of logs: a gts simulate problem (or embedded:NAME) logged by its sensor: block"},
      {"synthetic.validate", "none", "",
       "--set overrides (list) of the same problem for a held-out log, e.g. [sensor.seed=1001]"},
      {"synthetic.monte_carlo", "0", "-",
       "refit the log for sensor seeds 1..N: spread of the estimates vs their std"},
      {"synthetic.monte_carlo_first_seed", "1", "-",
       "the Monte Carlo's seeds are first..first+N-1 (a large study split into gts batch jobs)"},
      {"validate", "[]", "", "held-out logs: only their fit % is computed"},
      {"columns.<col>", "by name, SI", "",
       "col = t, tau, theta_m, theta_l, omega_m, omega_l: a CSV column name, or {column, unit, "
       "scale, counts_per_rev}: SI value = raw · unit factor · scale (CLI: --column)"},
      {"columns.<col>.unit", "SI", "",
       "t: s, ms, us, ns; theta: rad, deg, rev, counts; omega: rad/s, deg/s, rpm, rev/s, "
       "counts/s; tau: N*m, mN*m, A (with scale = K_t [N·m/A])"},
      {"columns.<col>.scale", "1", "-",
       "a fixed number multiplying the value (after the unit); tau: or K_t (the plant parameter, "
       "given or free)"},
      {"columns.<col>.counts_per_rev", "", "-", "encoder counts per revolution (unit counts)"},
      {"sensors", "both", "",
       "both (motor and load encoders) or motor_only (no theta_l column needed; residuals on "
       "the motor side only; parameters the rank test finds unidentifiable are flagged, exit 3)"},
      {"free", "required", "",
       "parameters to identify: a list of names, or name: {initial, lower, upper}"},
      {"free.<name>.initial", "auto", "SI",
       "number, 'auto' (equation-error fit) or 'plant' (the plant: value)"},
      {"free.<name>.lower", "physical", "SI",
       "lower bound (0 for c, alpha; 1e-6·initial for J, N0, k)"},
      {"free.<name>.upper", "none", "SI",
       "upper bound (J_m, J_l, N0, k_l, k_r: 1000 × the plant: value; alpha_r: max measured theta, "
       "alpha_l: max −theta)"},
      {"model", "smooth", "",
       "final model: smooth (continuation in rho ends on T_s (3), hard (2) checked) or "
       "hard_events (continuation until rho.events_switch, then the hard deadzone (2) "
       "itself, event-located mode-locked RK4: needed for stiff gears)"},
      {"input_hold", "auto", "",
       "torque between samples: linear (continuous signal), cubic (continuous signal, the "
       "cubic through four samples: for torques with ringing near the log rate), zoh (held "
       "command) or auto (from the data: runs of equal torque samples → zoh, else the linear "
       "and zoh fits compared by −2 ln L of their residuals, the zoh fit started from the "
       "linear one's estimates (≈ 1.3× the time); report.json input_hold_choice)"},
      {"compare_coulomb", "auto", "",
       "also fit without Coulomb friction (T_cm = T_cl = 0) and keep the model with the smaller "
       "BIC: true, false or auto (on when T_cm or T_cl is free; twice the time); report.json "
       "coulomb_comparison"},
      {"use_speeds", "false", "",
       "also fit the log's speeds: true (omega_m and omega_l), omega_l or omega_m alone; a "
       "requested column missing → exit 2. Only for speeds measured independently of the "
       "encoders; with a noisy torque prefer omega_l unless the speeds are nearly exact (README: "
       "an accurate omega_m then mostly measures the model's own error)"},
      {"segment_time", "auto", "s",
       "multiple-shooting segment length (auto: torque-noise drift = encoder noise)"},
      {"substeps", "auto", "-",
       "RK4 steps per log interval (auto: omega_max·h ≤ 0.25 at 1.5× the stiffness)"},
      {"noise.theta_m", "auto", "rad",
       "motor encoder noise std (auto: from the data, refined by the residuals)"},
      {"noise.theta_l", "auto", "rad", "load encoder noise std"},
      {"noise.omega_m", "auto", "rad/s", "omega_m noise std (use_speeds)"},
      {"noise.omega_l", "auto", "rad/s", "omega_l noise std (use_speeds)"},
      {"noise.torque", "auto", "N·m",
       "additive torque-noise std (auto: from third differences of tau)"},
      {"noise.torque_relative", "auto", "-", "multiplicative torque-noise std"},
      {"noise.reweight", "true", "", "re-estimate the encoder noise from the fit's residuals"},
      {"loss.type", "none", "", "robust loss on the measurement residuals: none, huber, cauchy"},
      {"loss.scale", "3", "noise std", "scale of the robust loss"},
      {"rho.initial", "auto", "1/(N·m)",
       "first soft degree (auto: corner ≤ gap and softening error ≤ 0.1 RMS tau)"},
      {"rho.factor", "10", "-", "growth of rho per continuation stage"},
      {"rho.max_stages", "8", "-", "continuation stages at most"},
      {"rho.mismatch_tol", "0.1", "std errors",
       "stop hardening when ‖r_smooth − r_hard‖/σ is below this"},
      {"rho.events_switch", "10", "std errors",
       "model: hard_events: leave the continuation for the hard model below this mismatch"},
      {"solver.max_iterations", "100", "-", "Levenberg–Marquardt iterations per stage"},
      {"solver.function_tolerance", "1e-10", "-", "Ceres function tolerance"},
      {"solver.stage_function_tolerance", "1e-7", "-",
       "function tolerance of the continuation stages before the final solve"},
      {"solver.parameter_tolerance", "1e-10", "-", "Ceres parameter tolerance"},
      {"solver.settle_tolerance", "1e-6", "-",
       "hard_events final stage: stop once every free parameter moved less than this, "
       "relative, over settle_window iterations (0: off)"},
      {"solver.settle_window", "10", "-", "successful iterations of the settle rule"},
      {"solver.threads", "1", "-", "threads of the Jacobian evaluation"},
      {"covariance", "robust", "",
       "standard errors from the robust (cluster sandwich), the model covariance, max (per "
       "parameter the larger of the two, with the robust correlation: a hedge against the "
       "sandwich's small-sample bias) or bootstrap: the linearised parametric bootstrap that "
       "simulates the encoders' quantisation"},
      {"bootstrap.samples", "200", "-", "covariance: bootstrap: samples (≥ 10)"},
      {"bootstrap.seed", "1", "-", "covariance: bootstrap: seed of the samples' generators"},
      {"bootstrap.quantum_theta_m", "estimated", "rad",
       "motor encoder count (0: not quantised); estimated from the log's steps when absent"},
      {"bootstrap.quantum_theta_l", "estimated", "rad", "load encoder count, likewise"},
      {"cluster_segments", "4", "-", "consecutive segments per cluster of the sandwich"},
      {"identifiability.rcond", "1e-10", "-",
       "relative eigenvalue below which a direction is unidentifiable"},
      {"identifiability.max_relative_std", "0.5", "-",
       "relative std above which a direction is unidentifiable"},
  };
  return k;
}

void check_unique_keys(const YNode& n) {
  std::set<std::string> seen;
  for (const auto& kv : n.node) {
    const std::string k = n.key_name(kv.first);
    if (!seen.insert(k).second) n.child(k).fail("key '" + k + "' appears twice");
  }
}

void check(const YNode& n, std::initializer_list<const char*> keys) {
  n.check_keys(keys);
  check_unique_keys(n);
}

bool is_auto(const YNode& n) { return n.node.IsScalar() && n.node.Scalar() == "auto"; }

// A number or 'auto' (→ `automatic`).
double number_or_auto(const YNode& n, double automatic) {
  if (!n.defined() || is_auto(n)) return automatic;
  return n.as_double();
}

double positive(const YNode& n, double automatic) {
  const double v = number_or_auto(n, automatic);
  if (n.defined() && !is_auto(n) && !(v > 0)) n.fail("got " + format_num(v) + ": must be > 0");
  return v;
}

std::vector<std::string> string_list(const YNode& n) {
  std::vector<std::string> out;
  if (!n.defined()) return out;
  if (n.node.IsScalar()) return {n.as_string()};
  if (!n.is_seq()) n.fail("expected a list of file names");
  for (size_t i = 0; i < n.size(); ++i) out.push_back(n.at(i).as_string());
  return out;
}

int param_index(const YNode& where, const std::string& name) {
  const int i = plant_param_index(name);
  if (i < 0) {
    std::string all;
    for (const auto& n : plant_param_names()) all += (all.empty() ? "" : ", ") + n;
    where.fail("'" + name + "' is not a plant parameter (one of " + all + ")");
  }
  return i;
}

}  // namespace

std::vector<std::string> parse_free_list(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream ss(csv);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    if (a == std::string::npos) continue;
    item = item.substr(a, b - a + 1);
    if (plant_param_index(item) < 0) {
      std::string all;
      for (const auto& n : plant_param_names()) all += (all.empty() ? "" : ", ") + n;
      throw InputError("--free: '" + item + "' is not a plant parameter (one of " + all + ")");
    }
    if (std::find(out.begin(), out.end(), item) != out.end())
      throw InputError("--free " + csv + ": '" + item + "' appears twice");
    out.push_back(item);
  }
  if (out.empty())
    throw InputError("--free: no parameter named (e.g. --free k_l,k_r,alpha_l,alpha_r)");
  return out;
}

namespace {

// identify.logs | identify.synthetic, and identify.validate.
void parse_log_sources(const YNode& id, const std::string& base_dir, IdentifyProblem& pb) {
  const YNode logs = id.child("logs");
  const YNode syn = id.child("synthetic");
  if (logs.defined() == syn.defined())
    id.fail("give exactly one of 'logs' (log CSV files) and 'synthetic' (a simulated experiment)");
  if (logs.defined()) {
    for (const auto& f : string_list(logs)) pb.logs.push_back(resolve_path(base_dir, f));
    if (pb.logs.empty()) logs.fail("no log given");
  } else {
    check(syn, {"problem", "validate", "monte_carlo", "monte_carlo_first_seed"});
    SyntheticExperiment se;
    if (!syn.has("problem")) syn.fail("missing key 'problem' (a gts simulate problem file)");
    se.problem = syn.child("problem").as_string();
    if (se.problem.rfind("embedded:", 0) != 0) se.problem = resolve_path(base_dir, se.problem);
    if (syn.has("validate")) {
      se.has_validate = true;
      se.validate_set = string_list(syn.child("validate"));
    }
    if (syn.has("monte_carlo")) {
      const long v = syn.child("monte_carlo").as_long();
      if (v < 0 || v > 10000) syn.child("monte_carlo").fail("must be in 0..10000");
      se.monte_carlo = int(v);
    }
    if (syn.has("monte_carlo_first_seed")) {
      const long v = syn.child("monte_carlo_first_seed").as_long();
      if (v < 1 || v > 1000000000L) syn.child("monte_carlo_first_seed").fail("must be in 1..1e9");
      se.monte_carlo_first_seed = v;
    }
    pb.synthetic = se;
  }
  for (const auto& f : string_list(id.child("validate")))
    pb.validate.push_back(resolve_path(base_dir, f));
}

// identify.columns and identify.sensors (io/log_columns.hpp).
void parse_columns(const YNode& id, IdentifyProblem& pb) {
  LogReadOptions& ro = pb.columns;
  ro.where = id.file + ": identify.columns";
  if (id.has("sensors")) {
    const std::string v = id.child("sensors").as_string();
    if (v == "motor_only")
      ro.motor_only = true;
    else if (v != "both")
      id.child("sensors").fail("got '" + v + "': expected both or motor_only");
  }
  const YNode cols = id.child("columns");
  if (!cols.defined()) return;
  if (!cols.is_map()) cols.fail("expected a mapping: log column → {column, unit, scale}");
  check(cols, {"t", "tau", "theta_m", "theta_l", "omega_m", "omega_l"});
  for (const auto& kv : cols.node) {
    const std::string model = cols.key_name(kv.first);
    const YNode n = cols.child(model);
    if (ro.motor_only && model == "theta_l")
      n.fail("identify.sensors is motor_only: there is no load encoder column to map");
    LogColumnSpec c;
    if (n.node.IsScalar()) {
      c.column = n.as_string();
    } else {
      if (!n.is_map())
        n.fail("expected a CSV column name or {column, unit, scale, counts_per_rev}");
      check(n, {"column", "unit", "scale", "counts_per_rev"});
      if (!n.has("column")) n.fail("missing key 'column' (the CSV header name)");
      c.column = n.child("column").as_string();
      n.get("unit", c.unit);
      if (n.has("scale")) {
        const YNode sc = n.child("scale");
        double v = 0;
        if (model == "tau" && sc.node.IsScalar() && sc.node.Scalar() == "K_t") {
          c.scale_is_K_t = true;  // τ = K_t·u + tau_bias in the model (checked below)
          v = 1.0;
        } else {
          try {
            v = sc.node.as<double>();
          } catch (const YAML::Exception&) {
            sc.fail("got '" + (sc.node.IsScalar() ? sc.node.Scalar() : std::string("?")) +
                    "': scale must be a number (or, for tau, K_t: the plant's torque constant, "
                    "given in plant or free)");
          }
        }
        if (!std::isfinite(v) || v == 0)
          sc.fail("got " + format_num(v) + ": must be a finite, non-zero number");
        if (model == "t" && !(v > 0))
          sc.fail("got " + format_num(v) + ": time's scale must be > 0");
        c.scale = v;
      }
      if (n.has("counts_per_rev")) {
        c.counts_per_rev = n.child("counts_per_rev").as_double();
        if (!(c.counts_per_rev > 0)) n.child("counts_per_rev").fail("must be > 0");
      }
      if (c.unit == "A" && !n.has("scale"))
        n.child("unit").fail("a current needs scale: the torque constant K_t [N·m/A], a number");
    }
    if (c.column.empty()) n.fail("empty CSV column name");
    const YNode u = n.is_map() ? n.child("unit") : n;
    const std::string uwhere = u.file + ":" + std::to_string(u.line()) + ": " + u.path;
    c.factor = log_unit_factor(model, c.unit, c.counts_per_rev, uwhere) * c.scale;
    for (const auto& [other, spec] : ro.columns)
      if (spec.column == c.column)
        n.fail("CSV column '" + c.column + "' is already mapped to " + other);
    ro.columns[model] = c;
  }
}

// identify.free: a list of names or a mapping name → {initial, lower, upper}.
void parse_free_parameters(const YNode& id, IdentifyOptions& o) {
  const YNode free = id.child("free");
  if (!free.defined()) id.fail("missing key 'free' (parameters to identify)");
  std::set<int> seen;
  auto add_free = [&](const YNode& where, const std::string& name, const YNode& spec) {
    FreeParameter f;
    f.index = param_index(where, name);
    if (!seen.insert(f.index).second) where.fail("'" + name + "' is listed twice");
    if (spec.defined()) {
      if (!spec.is_map()) spec.fail("expected {initial, lower, upper} or {}");
      check(spec, {"initial", "lower", "upper"});
      const YNode ini = spec.child("initial");
      if (ini.defined() && ini.node.IsScalar() && ini.node.Scalar() == "plant")
        f.initial = plant_param(o.plant, f.index);
      else if (ini.defined() && !is_auto(ini))
        f.initial = ini.as_double();
      if (spec.has("lower")) f.lower = spec.child("lower").as_double();
      if (spec.has("upper")) f.upper = spec.child("upper").as_double();
      if (std::isfinite(f.lower) && std::isfinite(f.upper) && !(f.lower < f.upper))
        spec.fail("lower bound " + format_num(f.lower) + " is not below upper bound " +
                  format_num(f.upper));
      if (f.initial && std::isfinite(f.lower) && *f.initial < f.lower)
        spec.child("initial").fail("initial guess " + format_num(*f.initial) +
                                   " is below the lower bound " + format_num(f.lower));
      if (f.initial && std::isfinite(f.upper) && *f.initial > f.upper)
        spec.child("initial").fail("initial guess " + format_num(*f.initial) +
                                   " is above the upper bound " + format_num(f.upper));
    }
    o.free.push_back(f);
  };
  if (free.is_seq()) {
    for (size_t i = 0; i < free.size(); ++i) add_free(free.at(i), free.at(i).as_string(), YNode{});
  } else if (free.is_map()) {
    check_unique_keys(free);
    for (const auto& kv : free.node) {
      const std::string name = free.key_name(kv.first);
      add_free(free.child(name), name, free.child(name));
    }
  } else {
    free.fail("expected a list of parameter names or a mapping name → {initial, lower, upper}");
  }
  if (o.free.empty()) free.fail("no free parameter");
}

// identify.compare_coulomb: auto (the default) → on when T_cm or T_cl is free.
void parse_compare_coulomb(const YNode& id, IdentifyOptions& o) {
  bool coulomb_free = false, other_free = false;
  for (const auto& f : o.free)
    (f.index == kTcm || f.index == kTcl ? coulomb_free : other_free) = true;
  const std::string v =
      id.has("compare_coulomb") ? id.child("compare_coulomb").as_string() : "auto";
  if (v == "auto") {
    o.compare_coulomb = coulomb_free && other_free;
    return;
  }
  if (v != "true" && v != "false")
    id.child("compare_coulomb").fail("got '" + v + "': expected true, false or auto");
  o.compare_coulomb = v == "true";
  if (o.compare_coulomb && !coulomb_free)
    id.child("compare_coulomb")
        .fail(
            "true: needs T_cm or T_cl in identify.free (the model without Coulomb friction "
            "fixes them at 0)");
  if (o.compare_coulomb && !other_free)
    id.child("compare_coulomb")
        .fail(
            "true: the model without Coulomb friction would have no free parameter (free "
            "more, or compare_coulomb: false)");
}

// identify.model, input_hold, use_speeds, segment_time, substeps.
void parse_model_keys(const YNode& id, IdentifyProblem& pb, IdentifyOptions& o) {
  if (id.has("model")) {
    const std::string m = id.child("model").as_string();
    if (m == "smooth")
      o.model = IdentifyModel::smooth;
    else if (m == "hard_events")
      o.model = IdentifyModel::hard_events;
    else
      id.child("model").fail("got '" + m + "': expected smooth or hard_events");
  }
  if (id.has("input_hold")) {
    const std::string h = id.child("input_hold").as_string();
    o.hold_auto = false;
    if (h == "linear")
      o.hold = InputHold::linear;
    else if (h == "zoh")
      o.hold = InputHold::zoh;
    else if (h == "cubic")
      o.hold = InputHold::cubic;
    else if (h == "auto")
      o.hold_auto = true;
    else
      id.child("input_hold").fail("got '" + h + "': expected linear, cubic, zoh or auto");
  } else {
    o.hold = InputHold::linear;
    o.hold_auto = true;
  }
  if (id.has("use_speeds")) {
    const YNode n = id.child("use_speeds");
    const std::string v = n.node.IsScalar() ? n.node.Scalar() : "";
    if (v == "omega_m" || v == "omega_l") {
      pb.use_omega_m = v == "omega_m";
      pb.use_omega_l = v == "omega_l";
    } else {
      bool both = false;
      try {
        if (!n.node.IsScalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
        both = n.node.as<bool>();
      } catch (const YAML::Exception&) {
        n.fail("got '" + v + "': expected true, false, omega_m or omega_l");
      }
      pb.use_omega_m = pb.use_omega_l = both;
    }
  }
  o.segment_time = number_or_auto(id.child("segment_time"), 0.0);
  if (id.has("segment_time") && !is_auto(id.child("segment_time")) && !(o.segment_time > 0))
    id.child("segment_time").fail("must be > 0 s or auto");
  {
    const YNode n = id.child("substeps");
    if (n.defined() && !is_auto(n)) {
      const long v = n.as_long();
      if (v < 1 || v > 1000) n.fail("got " + std::to_string(v) + ": must be in 1..1000 or auto");
      o.substeps = int(v);
    }
  }
}

// identify.noise: the sensors' noise and the torque noise, and reweighting.
void parse_noise(const YNode& id, IdentifyOptions& o) {
  if (id.has("noise")) {
    const YNode n = id.child("noise");
    check(n, {"theta_m", "theta_l", "omega_m", "omega_l", "torque", "torque_relative", "reweight"});
    o.noise_theta_m = positive(n.child("theta_m"), 0.0);
    o.noise_theta_l = positive(n.child("theta_l"), 0.0);
    o.noise_omega_m = positive(n.child("omega_m"), 0.0);
    o.noise_omega_l = positive(n.child("omega_l"), 0.0);
    const YNode t = n.child("torque"), tr = n.child("torque_relative");
    const bool t_auto = !t.defined() || is_auto(t), tr_auto = !tr.defined() || is_auto(tr);
    if (t_auto != tr_auto) n.fail("give both torque and torque_relative, or neither (auto)");
    if (!t_auto) {
      o.torque_noise = t.as_double();
      o.torque_noise_relative = tr.as_double();
      if (o.torque_noise < 0) t.fail("must be ≥ 0 N·m");
      if (o.torque_noise_relative < 0) tr.fail("must be ≥ 0");
    }
    n.get("reweight", o.reweight);
  }
}

// identify.loss and identify.rho (the continuation in ϱ).
void parse_loss_and_rho(const YNode& id, IdentifyOptions& o) {
  if (id.has("loss")) {
    const YNode n = id.child("loss");
    check(n, {"type", "scale"});
    std::string t = "none";
    n.get("type", t);
    if (t == "none")
      o.loss = LossType::none;
    else if (t == "huber")
      o.loss = LossType::huber;
    else if (t == "cauchy")
      o.loss = LossType::cauchy;
    else
      n.child("type").fail("got '" + t + "': expected none, huber or cauchy");
    o.loss_scale = positive(n.child("scale"), o.loss_scale);
  }
  if (id.has("rho")) {
    const YNode n = id.child("rho");
    check(n, {"initial", "factor", "max_stages", "mismatch_tol", "events_switch"});
    o.rho_initial = positive(n.child("initial"), 0.0);
    o.rho_factor = positive(n.child("factor"), o.rho_factor);
    if (!(o.rho_factor > 1)) n.child("factor").fail("must be > 1");
    if (n.has("max_stages")) {
      const long v = n.child("max_stages").as_long();
      if (v < 1 || v > 30) n.child("max_stages").fail("must be in 1..30");
      o.max_rho_stages = int(v);
    }
    o.mismatch_tol = positive(n.child("mismatch_tol"), o.mismatch_tol);
    o.events_switch = positive(n.child("events_switch"), o.events_switch);
  }
}

// identify.solver: Ceres' budget and tolerances, the settle rule, threads.
void parse_solver(const YNode& id, IdentifyOptions& o) {
  if (id.has("solver")) {
    const YNode n = id.child("solver");
    check(n, {"max_iterations", "function_tolerance", "stage_function_tolerance",
              "parameter_tolerance", "threads", "settle_tolerance", "settle_window"});
    if (n.has("max_iterations")) {
      const long v = n.child("max_iterations").as_long();
      if (v < 1) n.child("max_iterations").fail("must be ≥ 1");
      o.max_iterations = int(v);
    }
    o.function_tolerance = positive(n.child("function_tolerance"), o.function_tolerance);
    o.stage_function_tolerance =
        positive(n.child("stage_function_tolerance"), o.stage_function_tolerance);
    o.parameter_tolerance = positive(n.child("parameter_tolerance"), o.parameter_tolerance);
    if (n.has("settle_tolerance")) {
      const double v = n.child("settle_tolerance").as_double();
      if (!(v >= 0.0) || !std::isfinite(v))
        n.child("settle_tolerance").fail("must be a number ≥ 0");
      o.settle_tolerance = v;
    }
    if (n.has("settle_window")) {
      const long v = n.child("settle_window").as_long();
      if (v < 1 || v > 10000) n.child("settle_window").fail("must be in 1..10000");
      o.settle_window = int(v);
    }
    if (n.has("threads")) {
      const long v = n.child("threads").as_long();
      if (v < 1 || v > 64) n.child("threads").fail("must be in 1..64");
      o.threads = int(v);
    }
  }
}

// identify.covariance, cluster_segments, identifiability.
void parse_uncertainty_keys(const YNode& id, IdentifyOptions& o) {
  if (id.has("covariance")) {
    const std::string c = id.child("covariance").as_string();
    if (c == "robust")
      o.covariance = CovarianceKind::robust;
    else if (c == "model")
      o.covariance = CovarianceKind::model;
    else if (c == "bootstrap")
      o.covariance = CovarianceKind::bootstrap;
    else if (c == "max")
      o.covariance = CovarianceKind::max;
    else
      id.child("covariance").fail("got '" + c + "': expected robust, model, bootstrap or max");
  }
  if (id.has("bootstrap")) {
    const YNode n = id.child("bootstrap");
    check(n, {"samples", "seed", "quantum_theta_m", "quantum_theta_l"});
    if (n.has("samples")) {
      const long v = n.child("samples").as_long();
      if (v < 10 || v > 100000)
        n.child("samples").fail("got " + std::to_string(v) +
                                ": must be in 10..100000 (its 2.5 % and 97.5 % quantiles)");
      o.bootstrap.samples = int(v);
    }
    if (n.has("seed")) {
      const long v = n.child("seed").as_long();
      if (v < 0) n.child("seed").fail("got " + std::to_string(v) + ": must be ≥ 0");
      o.bootstrap.seed = std::uint64_t(v);
    }
    for (const char* k : {"quantum_theta_m", "quantum_theta_l"})
      if (n.has(k)) {
        const double v = n.child(k).as_double();
        if (!std::isfinite(v) || v < 0)
          n.child(k).fail("must be ≥ 0 rad (0: not quantised; leave out to estimate it)");
        (k[14] == 'm' ? o.bootstrap.quantum_theta_m : o.bootstrap.quantum_theta_l) = v;
      }
  }
  if (id.has("cluster_segments")) {
    const long v = id.child("cluster_segments").as_long();
    if (v < 1) id.child("cluster_segments").fail("must be ≥ 1");
    o.cluster_segments = int(v);
  }
  if (id.has("identifiability")) {
    const YNode n = id.child("identifiability");
    check(n, {"rcond", "max_relative_std"});
    o.identifiability_rcond = positive(n.child("rcond"), o.identifiability_rcond);
    o.max_relative_std = positive(n.child("max_relative_std"), o.max_relative_std);
  }
}

}  // namespace

IdentifyProblem parse_identify_problem(const YNode& root, const std::string& file_stem,
                                       const std::string& base_dir) {
  IdentifyProblem pb;
  check(root, {"name", "description", "plant", "identify"});
  pb.name = problem_name(root, file_stem);
  root.get("description", pb.description);
  pb.base_dir = base_dir;
  if (!root.has("plant")) root.fail("missing block 'plant' (the nine plant parameters)");
  IdentifyOptions& o = pb.options;
  o.plant = parse_plant(root.child("plant"));
  const YNode id = root.child("identify");
  if (!id.defined()) root.fail("missing block 'identify' (logs and free parameters)");
  check(id, {"logs",
             "synthetic",
             "validate",
             "columns",
             "sensors",
             "free",
             "model",
             "input_hold",
             "compare_coulomb",
             "use_speeds",
             "segment_time",
             "substeps",
             "noise",
             "loss",
             "rho",
             "solver",
             "covariance",
             "bootstrap",
             "cluster_segments",
             "identifiability"});

  parse_log_sources(id, base_dir, pb);
  parse_columns(id, pb);
  parse_free_parameters(id, o);
  parse_model_keys(id, pb, o);
  parse_compare_coulomb(id, o);
  parse_noise(id, o);
  parse_loss_and_rho(id, o);
  parse_solver(id, o);
  parse_uncertainty_keys(id, o);
  // `scale: K_t` reads the current as it is: the plant's K_t must then be known or fitted.
  const auto tau = pb.columns.columns.find("tau");
  if (tau != pb.columns.columns.end() && tau->second.scale_is_K_t) {
    bool k_t_free = false;
    for (const auto& f : o.free) k_t_free |= f.index == plant_param_index("K_t");
    if (!k_t_free && !root.child("plant").has("K_t"))
      id.child("columns").child("tau").child("scale").fail(
          "K_t: the torque is plant.K_t · current + plant.tau_bias, so give plant.K_t (the "
          "nominal value, N·m/A) or free it (identify.free: K_t)");
  }
  return pb;
}

IdentifyProblem load_identify_problem(const std::string& path,
                                      const std::vector<std::string>& overrides) {
  const std::string text = read_text_file(path, "problem");
  const YNode root = load_yaml_with_overrides(text, path, overrides);
  std::filesystem::path p(path);
  IdentifyProblem pb = parse_identify_problem(
      root, p.stem().string(), p.parent_path().empty() ? "." : p.parent_path().string());
  pb.source = path;
  return pb;
}

std::string identify_keys_help() {
  std::ostringstream os;
  os << "Problem-file keys of gts identify (top level: name, description, plant, identify):\n"
     << "  plant.<J_m|J_l|c_m|c_l|N0|k_l|k_r|alpha_l|alpha_r>   all nine, SI units (see gts "
        "simulate --help)\n"
     << "  plant.<T_cm|T_cl|coulomb_speed|delta|K_t|tau_bias>   optional (issue 16: Coulomb "
        "friction, load-encoder offset, logged torque tau = K_t u + tau_bias)\n";
  for (const auto& k : id_keys()) {
    std::string left = std::string("  identify.") + k.path;
    if (left.size() < 44) left.resize(44, ' ');
    os << left << " " << k.def;
    if (*k.unit) os << " [" << k.unit << "]";
    os << "  " << k.meaning << "\n";
  }
  return os.str();
}

}  // namespace gts
