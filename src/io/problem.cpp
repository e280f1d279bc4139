#include "io/problem.hpp"

#include <cassert>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "io/csv.hpp"
#include "io/embedded_problems.hpp"
#include "io/files.hpp"
#include "model/errors.hpp"

namespace gts {

namespace {

std::string num_text(double v) { return format_shortest(v); }

// Strict key check of a block against the table (plus duplicate keys, which yaml-cpp
// keeps silently).
void check_block(const YNode& n, const std::string& section, const std::string& variant = "") {
  n.check_keys(keys_under(section, variant));
  std::set<std::string> seen;
  for (const auto& kv : n.node) {
    const std::string k = n.key_name(kv.first);
    if (!seen.insert(k).second) {
      YNode dup{kv.first, n.file, n.path.empty() ? k : n.path + "." + k};
      dup.fail("key '" + k + "' appears twice");
    }
  }
}

const KeyDoc& doc(const std::string& section, const std::string& key) {
  const KeyDoc* d = find_key(section + "." + key);
  assert(d && "key missing from problem_keys()");
  return *d;
}

void check_rule(const YNode& n, const KeyDoc& d, double v) {
  const std::string unit = (*d.unit && std::string(d.unit) != "-") ? std::string(" ") + d.unit : "";
  const std::string got = "got " + num_text(v) + unit + ": ";
  switch (d.rule) {
    case KeyRule::any:
      return;
    case KeyRule::positive:
      if (!(v > 0)) n.fail(got + "must be > 0");
      return;
    case KeyRule::nonnegative:
      if (!(v >= 0)) n.fail(got + "must be >= 0");
      return;
    case KeyRule::fraction:
      if (!(v > 0 && v <= 1)) n.fail(got + "must be in (0, 1]");
      return;
    case KeyRule::unit_closed:
      if (!(v >= 0 && v <= 1)) n.fail(got + "must be in [0, 1]");
      return;
  }
}

// Reads block.key into `out` when present (else leaves the default), checking the rule.
void read_number(const YNode& block, const std::string& section, const char* key, double& out) {
  const KeyDoc& d = doc(section, key);
  if (!block.has(key)) return;
  const YNode c = block.child(key);
  out = c.as_double();
  check_rule(c, d, out);
}

void read_integer(const YNode& block, const std::string& section, const char* key, long& out) {
  const KeyDoc& d = doc(section, key);
  if (!block.has(key)) return;
  const YNode c = block.child(key);
  out = c.as_long();
  check_rule(c, d, double(out));
}

double require_number(const YNode& block, const std::string& section, const char* key) {
  if (!block.has(key)) block.fail("missing required key '" + std::string(key) + "'");
  double v = 0;
  read_number(block, section, key, v);
  return v;
}

std::string read_choice(const YNode& block, const std::string& section, const char* key,
                        const std::vector<std::string>& choices, const std::string& def) {
  (void)doc(section, key);
  if (!block.has(key)) return def;
  const YNode c = block.child(key);
  const std::string s = c.as_string();
  for (const auto& ch : choices)
    if (s == ch) return s;
  std::string list;
  for (const auto& ch : choices) list += (list.empty() ? "" : ", ") + ch;
  c.fail("unknown value '" + s + "' (choose one of: " + list + ")");
}

// Position prefix "file:line: path" of a node, as YNode::fail writes it.
std::string where_of(const YNode& n) {
  std::string s = n.file;
  if (n.line() > 0) s += ":" + std::to_string(n.line());
  return s + ": " + (n.path.empty() ? std::string("(top level)") : n.path);
}

// An optional block: undefined/null → defaults; otherwise must be a mapping.
bool block_present(const YNode& n) {
  if (!n.defined()) return false;
  if (!n.is_map()) n.fail("expected a mapping of keys");
  return true;
}

// Clears the source marks of a subtree (values set by --set have no line in the file).
YAML::Node without_marks(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return YAML::Node(n.Scalar());
    case YAML::NodeType::Sequence: {
      YAML::Node s(YAML::NodeType::Sequence);
      for (const auto& x : n) s.push_back(without_marks(x));
      return s;
    }
    case YAML::NodeType::Map: {
      YAML::Node m(YAML::NodeType::Map);
      for (const auto& kv : n) m[YAML::Node(kv.first.Scalar())] = without_marks(kv.second);
      return m;
    }
    case YAML::NodeType::Null:
      return YAML::Node(YAML::NodeType::Null);
    default:
      return YAML::Node();
  }
}

std::string override_path(const std::string& a) {
  const auto eq = a.find('=');
  return eq == std::string::npos ? a : a.substr(0, eq);
}

}  // namespace

// ---- blocks -----------------------------------------------------------------------------

PlantParams parse_plant(const YNode& node) {
  if (!node.defined()) node.fail("missing required block (the nine plant parameters)");
  check_block(node, "plant");
  PlantParams p;
  for (int i = 0; i < kNumPlantParams; ++i) {
    const std::string& name = plant_param_names()[i];
    plant_param(p, i) = require_number(node, "plant", name.c_str());
  }
  for (int i = kNumPlantParams; i < kNumAllPlantParams; ++i)  // the optional extension
    read_number(node, "plant", plant_param_names()[i].c_str(), plant_param(p, i));
  validate(p, where_of(node));  // backstop: same rules as the library
  return p;
}

PlantParams parse_law_plant(const YNode& node, const PlantParams& plant) {
  PlantParams p = plant;
  if (!block_present(node)) return p;
  check_block(node, "plant");  // the same keys, the same rules
  for (int i = 0; i < kNumAllPlantParams; ++i) {
    const std::string& name = plant_param_names()[i];
    read_number(node, "plant", name.c_str(), plant_param(p, i));
  }
  validate(p, where_of(node));
  return p;
}

PlantModel parse_plant_model(const YNode& node, double default_rho) {
  PlantModel m;
  m.rho = default_rho;
  if (!block_present(node)) return m;
  check_block(node, "plant_model");
  const std::string kind = read_choice(node, "plant_model", "deadzone", {"hard", "smooth"}, "hard");
  m.kind = kind == "smooth" ? DeadzoneKind::smooth : DeadzoneKind::hard;
  read_number(node, "plant_model", "rho", m.rho);
  if (m.kind == DeadzoneKind::hard && node.has("rho"))
    node.child("rho").fail("rho is only used with deadzone: smooth (the hard plant has none)");
  return m;
}

PlantState<double> parse_initial_state(const YNode& node) {
  SimulationProblem defaults;
  PlantState<double> x = defaults.x0;
  if (!block_present(node)) return x;
  check_block(node, "initial_state");
  const char* names[4] = {"theta_l", "omega_l", "theta_m", "omega_m"};
  for (int i = 0; i < 4; ++i) read_number(node, "initial_state", names[i], x[i]);
  return x;
}

Reference parse_reference(const YNode& node, const std::string& base_dir) {
  Reference r;
  if (!block_present(node)) return r;
  const std::string type =
      read_choice(node, "reference", "type", {"step", "square", "sine", "ramp", "pwl"}, "step");
  check_block(node, "reference", type);
  const std::string s = "reference";
  if (type == "step") {
    r.type = Reference::Type::step;
    read_number(node, s, "value", r.value);
    read_number(node, s, "initial", r.initial);
  } else if (type == "square") {
    r.type = Reference::Type::square;
    read_number(node, s, "amplitude", r.amplitude);
    read_number(node, s, "period", r.period);
  } else if (type == "sine") {
    r.type = Reference::Type::sine;
    read_number(node, s, "amplitude", r.amplitude);
    read_number(node, s, "frequency", r.frequency);
    read_number(node, s, "phase", r.phase);
  } else if (type == "ramp") {
    r.type = Reference::Type::ramp;
    read_number(node, s, "slope", r.slope);
  } else {
    r.type = Reference::Type::pwl;
    if (!node.has("file")) node.fail("missing required key 'file' (CSV with columns t, ref)");
    const std::string file = node.child("file").as_string();
    r.source = resolve_path(base_dir, file);
    CsvReadOptions opt;
    opt.required = {"t", "ref"};
    opt.min_rows = 2;
    opt.increasing = "t";
    CsvTable tab;
    try {
      tab = read_csv(r.source, opt);
    } catch (const InputError& e) {
      node.child("file").fail(std::string("piecewise-linear reference: ") + e.what());
    }
    r.pwl_t = tab.column("t");
    r.pwl_r = tab.column("ref");
  }
  if (type != "pwl") {
    read_number(node, s, "time", r.time);
    if (type != "step") read_number(node, s, "offset", r.offset);
  }
  r.validate(where_of(node));
  return r;
}

std::vector<std::complex<double>> parse_pole_list(const YNode& node) {
  if (!node.is_seq()) node.fail("expected a list of poles, e.g. [-3, -3, {re: -2, im: 1}]");
  // "re+imi" / "re-imi" (also with j): one complex pole.
  static const std::regex complex_re(
      R"(^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*([+-])\s*((?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*\*?\s*[ij]\s*$)");
  std::vector<std::complex<double>> poles;
  for (size_t i = 0; i < node.size(); ++i) {
    const YNode it = node.at(i);
    if (it.is_map()) {
      check_block(it, "controller.poles[]");
      const double re = require_number(it, "controller.poles[]", "re");
      const double im = require_number(it, "controller.poles[]", "im");
      poles.emplace_back(re, im);
      poles.emplace_back(re, -im);
      continue;
    }
    if (it.node.IsScalar()) {
      std::smatch m;
      const std::string text = it.node.Scalar();
      if (std::regex_match(text, m, complex_re)) {
        const double re = std::stod(m[1].str());
        const double im = std::stod(m[3].str()) * (m[2].str() == "-" ? -1.0 : 1.0);
        if (!std::isfinite(re) || !std::isfinite(im)) it.fail("pole is not finite: '" + text + "'");
        poles.emplace_back(re, im);
        continue;
      }
    }
    poles.emplace_back(it.as_double(), 0.0);
  }
  return poles;
}

ControllerSpec parse_controller(const YNode& node) {
  ControllerSpec c;
  if (!block_present(node)) return c;
  check_block(node, "controller");
  const std::string s = "controller";
  const std::string type =
      read_choice(node, s, "type", {"fl", "fl_printed", "pd", "pd_observer", "open_loop"}, "fl");
  if (type == "fl")
    c.type = ControllerType::fl;
  else if (type == "fl_printed")
    c.type = ControllerType::fl_printed;
  else if (type == "pd")
    c.type = ControllerType::pd;
  else if (type == "pd_observer")
    c.type = ControllerType::pd_observer;
  else
    c.type = ControllerType::open_loop;

  read_number(node, s, "rho", c.rho);
  // Gains from poles, from k, or from both when they agree (a design written by `gts tune`
  // lists both); k_g defaults to feedforward_gain(k) (unit DC gain) in every case.
  if (node.has("poles")) {
    const YNode pn = node.child("poles");
    c.poles = parse_pole_list(pn);
    c.gains = place_poles(c.poles, where_of(pn));
  }
  if (node.has("k")) {
    const YNode kn = node.child("k");
    const std::vector<double> k = kn.as_double_list();
    if (k.size() != 4)
      kn.fail("expected 4 gains [k1, k2, k3, k4], got " + std::to_string(k.size()));
    Eigen::Vector4d kv(k[0], k[1], k[2], k[3]);
    if (node.has("poles")) {
      for (int i = 0; i < 4; ++i)
        if (std::abs(kv[i] - c.gains.k[i]) > 1e-6 * std::max(1.0, std::abs(c.gains.k[i])))
          kn.fail("k" + std::to_string(i + 1) + " = " + num_text(kv[i]) +
                  " disagrees with the poles, which give " + num_text(c.gains.k[i]) +
                  " (give one of poles and k, or both consistent to 1e-6)");
    } else {
      c.gains.k = kv;
      c.poles = closed_loop_poles(kv);
      for (const auto& p : c.poles)
        if (!(p.real() < 0)) {
          std::ostringstream os;
          os << "A_c = A - b k' is not Hurwitz: eigenvalue " << p.real()
             << (p.imag() >= 0 ? "+" : "") << p.imag() << "i has real part >= 0";
          kn.fail(os.str());
        }
      try {
        c.gains.k_g = feedforward_gain(kv);
      } catch (const InputError& e) {
        kn.fail(e.what());
      }
    }
  }
  read_number(node, s, "k_g", c.gains.k_g);
  read_number(node, s, "kp", c.kp);
  read_number(node, s, "kd", c.kd);
  read_number(node, s, "ko", c.ko);
  read_number(node, s, "ks", c.ks);
  read_number(node, s, "torque_limit", c.torque_limit);
  read_number(node, s, "sample_time", c.sample_time);
  read_number(node, s, "iota_min", c.iota_min);
  return c;
}

bool parse_simulation(const YNode& node, SimulationProblem& pb) {
  if (!block_present(node)) return false;
  check_block(node, "simulation");
  const std::string s = "simulation";
  IntegratorOptions& o = pb.integrator;
  read_number(node, s, "t_final", pb.t_final);
  // auto: DOPRI5 switching to RODAS4 while stiff (sim/dopri5.hpp); dopri5: explicit only.
  const std::string method =
      read_choice(node, s, "method", {"auto", "dopri5", "rk4"}, integration_method_name(pb));
  pb.method = method == "rk4" ? IntegrationMethod::rk4 : IntegrationMethod::dopri5;
  if (method != "rk4") o.stiff_switching = method == "auto";
  read_number(node, s, "rtol", o.rtol);
  read_number(node, s, "atol", o.atol);
  read_number(node, s, "h_init", o.h_init);
  read_number(node, s, "h_min", o.h_min);
  read_number(node, s, "h_max", o.h_max);
  read_integer(node, s, "max_steps", o.max_steps);
  read_number(node, s, "output_dt", o.output_dt);
  read_number(node, s, "event_tol", o.event_tol);
  long probes = o.event_probes;
  read_integer(node, s, "event_probes", probes);
  if (probes > 1000)
    node.child("event_probes").fail("got " + std::to_string(probes) + ": must be <= 1000");
  o.event_probes = int(probes);
  read_number(node, s, "rk4_dt", pb.rk4_dt);
  // Cross-field rules.
  if (node.has("h_max") && o.h_min >= o.h_max)
    node.child("h_max").fail("h_max = " + num_text(o.h_max) +
                             " s must exceed h_min = " + num_text(o.h_min) + " s");
  if (node.has("h_init") && o.h_init > o.h_max)
    node.child("h_init").fail("h_init = " + num_text(o.h_init) + " s exceeds h_max");
  const double n_out = pb.t_final / o.output_dt;
  if (n_out > 5e7)
    node.fail("t_final/output_dt = " + num_text(n_out) +
              " output samples (more than 5e7): raise output_dt");
  if (pb.method == IntegrationMethod::rk4) {
    const double ratio = o.output_dt / pb.rk4_dt;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
      node.fail("method rk4: output_dt = " + num_text(o.output_dt) +
                " s must be a whole multiple of rk4_dt = " + num_text(pb.rk4_dt) + " s");
    if (pb.t_final / pb.rk4_dt > 1e10)
      node.fail("method rk4: t_final/rk4_dt above 1e10 steps: raise rk4_dt");
  }
  return node.has("output_dt");
}

MetricsOptions parse_metrics(const YNode& node) {
  MetricsOptions m;
  if (!block_present(node)) return m;
  check_block(node, "metrics");
  read_number(node, "metrics", "settling_band", m.settling_band);
  read_number(node, "metrics", "tail_fraction", m.tail_fraction);
  read_number(node, "metrics", "limit_cycle_tol", m.limit_cycle_tol);
  read_number(node, "metrics", "impact_speed_tol", m.impact_speed_tol);
  read_number(node, "metrics", "rest_tol", m.rest_tol);
  if (node.has("windows")) {
    const YNode w = node.child("windows");
    if (!w.is_seq()) w.fail("expected a list of windows [[t_a, t_b], ...]");
    for (size_t i = 0; i < w.size(); ++i) {
      const YNode wi = w.at(i);
      const std::vector<double> v = wi.is_seq() ? wi.as_double_list() : std::vector<double>{};
      if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !(v[0] >= 0) ||
          !(v[1] > v[0]))
        wi.fail("expected [t_a, t_b] with 0 <= t_a < t_b (seconds)");
      m.windows.push_back({v[0], v[1]});
    }
  }
  if (node.has("error_times")) {
    const YNode e = node.child("error_times");
    for (double t : e.as_double_list()) {
      if (!std::isfinite(t) || t < 0)
        e.fail("got " + num_text(t) + ": times must be finite and >= 0");
      m.error_times.push_back(t);
    }
  }
  return m;
}

SensorOptions parse_sensor(const YNode& node) {
  SensorOptions o;
  if (!block_present(node)) return o;
  check_block(node, "sensor");
  const std::string s = "sensor";
  read_number(node, s, "rate", o.rate);
  read_integer(node, s, "counts_motor", o.counts_motor);
  read_integer(node, s, "counts_load", o.counts_load);
  read_number(node, s, "noise_theta_m", o.noise_theta_m);
  read_number(node, s, "noise_theta_l", o.noise_theta_l);
  read_number(node, s, "noise_omega_m", o.noise_omega_m);
  read_number(node, s, "noise_omega_l", o.noise_omega_l);
  read_number(node, s, "noise_tau", o.noise_tau);
  read_number(node, s, "noise_tau_relative", o.noise_tau_relative);
  o.random_encoder_phase =
      read_choice(node, s, "encoder_phase", {"zero", "random"}, "zero") == "random";
  read_number(node, s, "jitter", o.jitter);
  if (node.has("jitter") && !(o.jitter >= 0.0 && o.jitter < 0.5))
    node.child("jitter").fail("got " + num_text(o.jitter) +
                              ": the intervals' relative std must be in [0, 0.5)");
  o.log_export = read_choice(node, s, "export", {"si", "drive"}, "si") == "drive" ? LogExport::drive
                                                                                  : LogExport::si;
  if (o.log_export == LogExport::drive && (o.counts_motor <= 0 || o.counts_load <= 0))
    node.child("export").fail(
        "drive writes the encoders in counts: give sensor.counts_motor and sensor.counts_load");
  long seed = long(o.seed);
  read_integer(node, s, "seed", seed);
  o.seed = std::uint64_t(seed);
  return o;
}

// ---- whole problems ---------------------------------------------------------------------

ProblemFile parse_problem(const YNode& root, const std::string& file_stem,
                          const std::string& base_dir) {
  if (!root.defined()) root.fail("empty problem file (need at least a plant: block)");
  if (!root.is_map()) root.fail("expected a mapping of top-level keys (plant:, controller:, ...)");
  check_block(root, "");
  ProblemFile pf;
  pf.base_dir = base_dir;
  pf.name = problem_name(root, file_stem);
  if (root.has("description")) pf.description = root.child("description").as_string();

  SimulationProblem& pb = pf.sim;
  pb.plant = parse_plant(root.child("plant"));
  // law_plant: the law's model of the plant; set only when given, so a problem without it
  // runs exactly as before (the law uses `plant`).
  if (block_present(root.child("law_plant")))
    pb.law_plant = parse_law_plant(root.child("law_plant"), pb.plant);
  pb.controller = parse_controller(root.child("controller"));
  pb.plant_model = parse_plant_model(root.child("plant_model"), pb.controller.rho);
  pb.x0 = parse_initial_state(root.child("initial_state"));
  pb.reference = parse_reference(root.child("reference"), base_dir);
  pf.output_dt_given = parse_simulation(root.child("simulation"), pb);
  pf.metrics = parse_metrics(root.child("metrics"));
  pf.has_sensor = block_present(root.child("sensor"));
  pf.sensor = parse_sensor(root.child("sensor"));

  // Cross-block rules.
  const YNode ctl = root.child("controller");
  if (pb.method == IntegrationMethod::rk4 && pb.controller.sample_time > 0) {
    const double ratio = pb.controller.sample_time / pb.rk4_dt;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
      ctl.child("sample_time")
          .fail("with simulation.method rk4, sample_time must be a whole multiple of rk4_dt = " +
                num_text(pb.rk4_dt) + " s");
  }
  if (pf.has_sensor) {
    const YNode sen = root.child("sensor");
    const double period = 1.0 / pf.sensor.rate;
    if (!pf.output_dt_given) {
      // A grid that divides the sensor period and is no coarser than the default 1 ms; with
      // jitter ten points per period (the samples fall between them: io/sensor.hpp).
      const double m = std::max(pf.sensor.jitter > 0 ? 10.0 : 1.0, std::ceil(period / 1e-3 - 1e-9));
      pb.integrator.output_dt = period / m;
    } else if (pf.sensor.jitter > 0 &&
               10.0 * pf.sensor.rate * pb.integrator.output_dt > 1.0 + 1e-9) {
      sen.child("jitter").fail(
          "jittered samples are interpolated in the trajectory: simulation.output_dt = " +
          num_text(pb.integrator.output_dt) + " s must be <= 0.1/sensor.rate = " +
          num_text(0.1 * period) + " s (or leave output_dt out)");
    } else if (pf.sensor.rate * pb.integrator.output_dt > 1.0 + 1e-9) {
      (sen.has("rate") ? sen.child("rate") : sen)
          .fail("sensor rate " + num_text(pf.sensor.rate) +
                " Hz is faster than the trajectory grid " + "(simulation.output_dt = " +
                num_text(pb.integrator.output_dt) + " s): lower the rate or output_dt");
    }
  }
  return pf;
}

YNode load_yaml_with_overrides(const std::string& text, const std::string& file,
                               const std::vector<std::string>& overrides) {
  YNode root = load_yaml_text(text, file);
  for (const auto& a : overrides) {
    apply_override(root.node, a);
    // Replace the overridden value by a copy without marks: its line is not in the file.
    std::vector<std::string> keys;
    std::stringstream ss(override_path(a));
    for (std::string k; std::getline(ss, k, '.');) keys.push_back(k);
    YAML::Node cur;
    cur.reset(root.node);
    for (size_t i = 0; i + 1 < keys.size(); ++i) {
      YAML::Node next = cur[keys[i]];
      cur.reset(next);
    }
    cur[keys.back()] = without_marks(cur[keys.back()]);
  }
  if (!overrides.empty()) check_yaml_tree(root);  // a --set value may hold a list as key
  return root;
}

ProblemFile load_problem_text(const std::string& text, const std::string& name,
                              const std::vector<std::string>& overrides,
                              const std::string& base_dir) {
  std::string stem = std::filesystem::path(name).stem().string();
  if (name.rfind("embedded:", 0) == 0) stem = name.substr(9);
  try {
    const YNode root = load_yaml_with_overrides(text, name, overrides);
    ProblemFile pf = parse_problem(root, stem, base_dir);
    pf.source = name;
    return pf;
  } catch (const InputError& e) {
    // Point at the --set option when the failing key came from one.
    std::string msg = e.what();
    for (const auto& a : overrides) {
      const std::string p = override_path(a);
      const bool hit = msg.find(": " + p + ":") != std::string::npos ||
                       msg.find(": " + p + ".") != std::string::npos ||
                       msg.find(": " + p + "[") != std::string::npos;
      if (hit) {
        msg += " [from --set " + a + "]";
        break;
      }
    }
    throw InputError(msg);
  }
}

ProblemFile load_problem(const std::string& path, const std::vector<std::string>& overrides) {
  if (path.rfind("embedded:", 0) == 0) {
    const std::string name = path.substr(9);
    return load_problem_text(embedded_problem(name), path, overrides, ".");
  }
  const std::string text = read_text_file(path, "problem file");
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  return load_problem_text(text, path, overrides, dir);
}

}  // namespace gts
