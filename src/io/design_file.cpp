#include "io/design_file.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/csv.hpp"
#include "io/files.hpp"
#include "model/errors.hpp"

namespace gts {

DesignFile parse_design_text(const std::string& text, const std::string& source,
                             const std::string& base_dir) {
  const YNode root = load_yaml_text(text, source);
  if (!root.is_map()) root.fail("a design file is a mapping with a controller: block");
  root.check_keys({"name", "description", "plant", "controller", "initial_state", "reference",
                   "simulation", "metrics", "tune"});
  DesignFile d;
  d.source = source;
  d.name = std::filesystem::path(source).stem().string();
  root.get("name", d.name);
  if (!root.has("controller")) root.fail("missing required block 'controller'");
  d.controller = parse_controller(root.child("controller"));
  if (root.has("plant")) d.plant = parse_plant(root.child("plant"));
  if (root.has("initial_state")) d.x0 = parse_initial_state(root.child("initial_state"));
  if (root.has("reference")) d.reference = parse_reference(root.child("reference"), base_dir);
  // gts tune's design.yaml is also a complete gts simulate problem: its simulation: and
  // metrics: blocks are checked by the same rules; t_final is the design's horizon.
  if (root.has("simulation")) {
    SimulationProblem pb;
    parse_simulation(root.child("simulation"), pb);
    if (root.child("simulation").has("t_final")) d.t_final = pb.t_final;
  }
  if (root.has("metrics")) parse_metrics(root.child("metrics"));
  if (root.has("tune") && !root.child("tune").is_map())
    root.child("tune").fail("expected a mapping (free-form record of the tuning run)");
  return d;
}

DesignFile load_design(const std::string& path) {
  const std::string text = read_text_file(path, "design file");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_design_text(text, path, dir.empty() ? "." : dir);
}

namespace {

std::string num(double v) { return format_shortest(v); }

// A YAML double-quoted string.
std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char ch : text) q += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  return q + "\"";
}

std::string reference_yaml(const Reference& r) {
  std::ostringstream os;
  os << "{type: " << to_string(r.type);
  switch (r.type) {
    case Reference::Type::step:
      os << ", value: " << num(r.value) << ", initial: " << num(r.initial);
      break;
    case Reference::Type::square:
      os << ", amplitude: " << num(r.amplitude) << ", period: " << num(r.period);
      break;
    case Reference::Type::sine:
      os << ", amplitude: " << num(r.amplitude) << ", frequency: " << num(r.frequency)
         << ", phase: " << num(r.phase);
      break;
    case Reference::Type::ramp:
      os << ", slope: " << num(r.slope);
      break;
    case Reference::Type::pwl:
      os << ", file: " << quoted(r.source) << "}";
      return os.str();
  }
  os << ", time: " << num(r.time);
  if (r.type != Reference::Type::step) os << ", offset: " << num(r.offset);
  os << "}";
  return os.str();
}

}  // namespace

std::string plant_yaml(const PlantParams& p, const std::string& indent) {
  std::ostringstream os;
  for (int i = 0; i < kNumAllPlantParams; ++i)
    if (plant_param_listed(p, i))
      os << indent << plant_param_names()[i] << ": " << num(plant_param(p, i)) << "\n";
  return os.str();
}

std::string simulation_problem_yaml(const SimulationProblem& pb, const MetricsOptions& metrics,
                                    const std::string& name, const std::string& description,
                                    const std::vector<std::string>& comments) {
  std::ostringstream os;
  for (const auto& c : comments) os << "# " << c << "\n";
  os << "name: " << name << "\n";
  os << "description: " << quoted(description) << "\n";
  os << "plant:       # the simulated (true) plant\n" << plant_yaml(pb.plant, "  ");
  if (pb.law_plant)
    os << "law_plant:   # the plant the control law is computed with\n"
       << plant_yaml(*pb.law_plant, "  ");
  os << "plant_model: {deadzone: "
     << (pb.plant_model.kind == DeadzoneKind::smooth ? "smooth, rho: " + num(pb.plant_model.rho)
                                                     : std::string("hard"))
     << "}\n";
  os << "initial_state: {theta_l: " << num(pb.x0[0]) << ", omega_l: " << num(pb.x0[1])
     << ", theta_m: " << num(pb.x0[2]) << ", omega_m: " << num(pb.x0[3]) << "}\n";
  os << "reference: " << reference_yaml(pb.reference) << "\n";
  const ControllerSpec& c = pb.controller;
  os << "controller:\n";
  os << "  type: " << to_string(c.type) << "\n";
  os << "  rho: " << num(c.rho) << "\n";
  os << "  # poles:";
  for (const auto& z : c.poles) {
    os << " " << num(z.real());
    if (z.imag() != 0.0) os << (z.imag() < 0 ? "" : "+") << num(z.imag()) << "i";
  }
  os << " (the gains below are the exact ones)\n";
  const Eigen::Vector4d& k = c.gains.k;
  os << "  k: [" << num(k[0]) << ", " << num(k[1]) << ", " << num(k[2]) << ", " << num(k[3])
     << "]\n";
  os << "  k_g: " << num(c.gains.k_g) << "\n";
  os << "  kp: " << num(c.kp) << "\n  kd: " << num(c.kd) << "\n  ko: " << num(c.ko)
     << "\n  ks: " << num(c.ks) << "\n";
  if (std::isfinite(c.torque_limit)) os << "  torque_limit: " << num(c.torque_limit) << "\n";
  os << "  sample_time: " << num(c.sample_time) << "\n";
  os << "  iota_min: " << num(c.iota_min) << "\n";
  const IntegratorOptions& o = pb.integrator;
  os << "simulation: {t_final: " << num(pb.t_final) << ", method: " << integration_method_name(pb)
     << ", rtol: " << num(o.rtol) << ", atol: " << num(o.atol) << ", h_init: " << num(o.h_init)
     << ", h_min: " << num(o.h_min);
  if (std::isfinite(o.h_max)) os << ", h_max: " << num(o.h_max);
  os << ", max_steps: " << o.max_steps << ", output_dt: " << num(o.output_dt)
     << ", event_tol: " << num(o.event_tol) << ", event_probes: " << o.event_probes
     << ", rk4_dt: " << num(pb.rk4_dt) << "}\n";
  os << "metrics: {settling_band: " << num(metrics.settling_band)
     << ", tail_fraction: " << num(metrics.tail_fraction)
     << ", limit_cycle_tol: " << num(metrics.limit_cycle_tol)
     << ", impact_speed_tol: " << num(metrics.impact_speed_tol)
     << ", rest_tol: " << num(metrics.rest_tol);
  if (!metrics.windows.empty()) {
    os << ", windows: [";
    for (size_t i = 0; i < metrics.windows.size(); ++i)
      os << (i ? ", " : "") << "[" << num(metrics.windows[i][0]) << ", "
         << num(metrics.windows[i][1]) << "]";
    os << "]";
  }
  if (!metrics.error_times.empty()) {
    os << ", error_times: [";
    for (size_t i = 0; i < metrics.error_times.size(); ++i)
      os << (i ? ", " : "") << num(metrics.error_times[i]);
    os << "]";
  }
  os << "}\n";
  return os.str();
}

}  // namespace gts
