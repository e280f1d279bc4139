// The one table of problem-file keys: the parser's allowed keys and range rules, and the
// `--help` text, are all generated from it.
#include <algorithm>
#include <sstream>

#include "io/problem.hpp"

namespace gts {

namespace {
using T = KeyType;
using R = KeyRule;
}  // namespace

const std::vector<KeyDoc>& problem_keys() {
  static const std::vector<KeyDoc> keys = {
      // top level
      {"name", T::string, "file stem", "", R::any, "",
       "problem name; [A-Za-z0-9_.-] only (results/simulation/<name>)"},
      {"description", T::string, "\"\"", "", R::any, "", "free text, copied into reports"},
      {"plant", T::mapping, "required", "", R::any, "",
       "plant parameters, Table I (all nine required)"},
      {"law_plant", T::mapping, "plant", "", R::any, "",
       "plant parameters the control law uses (its model of the plant; model mismatch when they "
       "differ): the nine keys of plant, each optional, defaulting to plant's value, same rules; "
       "the simulated plant stays `plant`"},
      {"plant_model", T::mapping, "hard", "", R::any, "",
       "which transmission torque the simulated plant uses"},
      {"initial_state", T::mapping, "paper", "", R::any, "",
       "x(0) = [theta_l, omega_l, theta_m, omega_m]"},
      {"reference", T::mapping, "step 2", "", R::any, "", "reference signal r(t)"},
      {"controller", T::mapping, "fl", "", R::any, "", "control law"},
      {"simulation", T::mapping, "", "", R::any, "", "horizon and integrator options"},
      {"metrics", T::mapping, "", "", R::any, "", "options of the metrics in metrics.json"},
      {"sensor", T::mapping, "", "", R::any, "", "sensor model of `gts simulate --log`"},
      // plant (1)-(2)
      {"plant.J_m", T::number, "required", "kg·m²", R::positive, "",
       "motor-side moment of inertia"},
      {"plant.J_l", T::number, "required", "kg·m²", R::positive, "", "load-side moment of inertia"},
      {"plant.c_m", T::number, "required", "N·m·s/rad", R::nonnegative, "",
       "motor-side viscous friction"},
      {"plant.c_l", T::number, "required", "N·m·s/rad", R::nonnegative, "",
       "load-side viscous friction"},
      {"plant.N0", T::number, "required", "-", R::positive, "", "reduction ratio"},
      {"plant.k_l", T::number, "required", "N·m/rad", R::positive, "",
       "left-flank rigidity (theta <= -alpha_l)"},
      {"plant.k_r", T::number, "required", "N·m/rad", R::positive, "",
       "right-flank rigidity (theta >= alpha_r)"},
      {"plant.alpha_l", T::number, "required", "rad", R::nonnegative, "",
       "left break point of the deadzone (2)"},
      {"plant.alpha_r", T::number, "required", "rad", R::nonnegative, "",
       "right break point of the deadzone (2)"},
      // plant extension (issue 16; model/plant_params.hpp), optional
      {"plant.T_cm", T::number, "0", "N·m", R::nonnegative, "",
       "motor-side Coulomb friction, T_cm tanh(omega_m/coulomb_speed)"},
      {"plant.T_cl", T::number, "0", "N·m", R::nonnegative, "",
       "load-side Coulomb friction, T_cl tanh(omega_l/coulomb_speed)"},
      {"plant.coulomb_speed", T::number, "0.01", "rad/s", R::positive, "",
       "regularisation speed omega_c of the Coulomb friction"},
      {"plant.delta", T::number, "0", "rad", R::any, "",
       "load-encoder offset: the logged load angle is theta_l + delta"},
      {"plant.K_t", T::number, "1", "N·m/unit", R::positive, "",
       "torque per unit of the logged torque column u (tau = K_t u + tau_bias)"},
      {"plant.tau_bias", T::number, "0", "N·m", R::any, "",
       "torque bias of the logged torque column (tau = K_t u + tau_bias)"},
      // plant model
      {"plant_model.deadzone", T::choice, "hard", "", R::any, "",
       "hard: Dead (2), the true plant | smooth: T_s (3)"},
      {"plant_model.rho", T::number, "controller.rho", "1/(N·m)", R::positive, "",
       "soft degree of T_s when deadzone = smooth"},
      // initial state
      {"initial_state.theta_l", T::number, "2", "rad", R::any, "",
       "load angle theta_l(0) (paper, Sec. IV)"},
      {"initial_state.omega_l", T::number, "0.5", "rad/s", R::any, "", "load speed omega_l(0)"},
      {"initial_state.theta_m", T::number, "10", "rad", R::any, "", "motor angle theta_m(0)"},
      {"initial_state.omega_m", T::number, "1", "rad/s", R::any, "", "motor speed omega_m(0)"},
      // reference
      {"reference.type", T::choice, "step", "", R::any, "", "step | square | sine | ramp | pwl"},
      {"reference.value", T::number, "2", "rad", R::any, "step", "level from `time` on"},
      {"reference.initial", T::number, "0", "rad", R::any, "step", "level before `time`"},
      {"reference.time", T::number, "0", "s", R::nonnegative, "step square sine ramp",
       "start time (step time; square starts high here)"},
      {"reference.amplitude", T::number, "2", "rad", R::any, "square sine",
       "r = offset ± amplitude (square), offset + amplitude·sin (sine)"},
      {"reference.offset", T::number, "0", "rad", R::any, "square sine ramp",
       "offset of the signal"},
      {"reference.period", T::number, "10", "s", R::positive, "square",
       "period of the square wave"},
      {"reference.frequency", T::number, "0.1", "Hz", R::nonnegative, "sine",
       "frequency of the sine"},
      {"reference.phase", T::number, "0", "rad", R::any, "sine", "phase of the sine at `time`"},
      {"reference.slope", T::number, "0.1", "rad/s", R::any, "ramp",
       "r = offset + slope·max(0, t - time)"},
      {"reference.file", T::string, "required", "", R::any, "pwl",
       "CSV with columns t, ref (path relative to the problem file)"},
      // controller
      {"controller.type", T::choice, "fl", "", R::any, "",
       "fl (law derived from (14)-(16)) | fl_printed (17 as printed) | pd (25) | pd_observer (26) "
       "| open_loop (tau = 0)"},
      {"controller.rho", T::number, "20", "1/(N·m)", R::positive, "",
       "soft degree of T_s (3) used by the FL law"},
      {"controller.poles", T::pole_list, "[-3,-3,-3,-3]", "1/s", R::any, "",
       "4 closed-loop poles of (21): number = real pole, {re, im} = pair re ± im·i, \"re+imi\" = "
       "one complex pole"},
      {"controller.poles[].re", T::number, "required", "1/s", R::any, "",
       "real part of a conjugate pair"},
      {"controller.poles[].im", T::number, "required", "1/s", R::positive, "",
       "imaginary part of a conjugate pair (> 0)"},
      {"controller.k", T::number_list, "from poles", "-", R::any, "",
       "[k1, k2, k3, k4] of u = -k'z + k_g r (21), instead of poles (or with them, agreeing to "
       "1e-6); A_c must be Hurwitz"},
      {"controller.k_g", T::number, "unit DC gain", "-", R::any, "",
       "feedforward gain of (21); default -1/(c'A_c^-1 b) = k1"},
      {"controller.kp", T::number, "0.5", "N·m/rad", R::nonnegative, "",
       "PD proportional gain (25)"},
      {"controller.kd", T::number, "0.05", "N·m·s/rad", R::nonnegative, "",
       "PD derivative gain (25), on the measurement"},
      {"controller.ko", T::number, "1", "N·m/rad", R::positive, "", "load observer gain (26)"},
      {"controller.ks", T::number, "0.6", "-", R::unit_closed, "",
       "partial compensation of the observed load torque (26)"},
      {"controller.torque_limit", T::number, "none", "N·m", R::positive, "",
       "saturation |tau| <= torque_limit"},
      {"controller.sample_time", T::number, "0", "s", R::nonnegative, "",
       "> 0: controller sampled with zero-order hold"},
      {"controller.iota_min", T::number, "1e-12", "-", R::positive, "",
       "FL law singular when iota < iota_min·min(k_l, k_r)"},
      // simulation
      {"simulation.t_final", T::number, "10", "s", R::positive, "", "horizon"},
      {"simulation.method", T::choice, "auto", "", R::any, "",
       "auto (DOPRI5, RODAS4 while stiff, e.g. at rest; events at the break points) | dopri5 "
       "(explicit only) | rk4 (fixed step rk4_dt)"},
      {"simulation.rtol", T::number, "1e-08", "-", R::positive, "", "relative tolerance (dopri5)"},
      {"simulation.atol", T::number, "1e-10", "state units", R::positive, "",
       "absolute tolerance (dopri5)"},
      {"simulation.h_init", T::number, "0", "s", R::nonnegative, "", "first step (0: automatic)"},
      {"simulation.h_min", T::number, "1e-14", "s", R::positive, "",
       "step-size underflow threshold"},
      {"simulation.h_max", T::number, "none", "s", R::positive, "", "largest step"},
      {"simulation.max_steps", T::integer, "5000000", "-", R::positive, "",
       "budget of attempted steps"},
      {"simulation.output_dt", T::number, "0.001", "s", R::positive, "",
       "trajectory sampling interval (sensor: divides 1/sensor.rate)"},
      {"simulation.event_tol", T::number, "1e-13", "s", R::positive, "",
       "width to which contact events are located"},
      {"simulation.event_probes", T::integer, "4", "-", R::nonnegative, "",
       "dense-output probes per step for double crossings"},
      {"simulation.rk4_dt", T::number, "0.0001", "s", R::positive, "",
       "step of method rk4 (output_dt, sample_time: multiples)"},
      // metrics
      {"metrics.settling_band", T::number, "0.02", "rad", R::positive, "",
       "absolute band around r(t_final) for settling time"},
      {"metrics.tail_fraction", T::number, "0.3", "-", R::fraction, "",
       "tail of the horizon searched for a limit cycle"},
      {"metrics.limit_cycle_tol", T::number, "1e-06", "rad", R::positive, "",
       "smallest amplitude of y counted as a limit cycle"},
      {"metrics.impact_speed_tol", T::number, "1e-08", "rad/s", R::positive, "",
       "smallest relative speed into a flank counted as a gear impact"},
      {"metrics.windows", T::number_list, "none", "s", R::any, "",
       "windows [[t_a, t_b], ...] of window_error = max |r - y| over [t_a, t_b], exact on the "
       "integrator's dense output (constant r only)"},
      {"metrics.error_times", T::number_list, "none", "s", R::any, "",
       "times t of error_at = |r - y(t)|, e.g. [10, 100, 1000] (constant r only)"},
      {"metrics.rest_tol", T::number, "1e-06", "rad", R::positive, "",
       "band of time_to_rest = last time |y - y(t_final)| > rest_tol"},
      // sensor (--log)
      {"sensor.rate", T::number, "1000", "Hz", R::positive, "",
       "sample rate of the log (<= 1/simulation.output_dt)"},
      {"sensor.counts_motor", T::integer, "0", "-", R::nonnegative, "",
       "motor encoder counts per revolution (0: no quantisation)"},
      {"sensor.counts_load", T::integer, "0", "-", R::nonnegative, "",
       "load encoder counts per revolution (0: no quantisation)"},
      {"sensor.noise_theta_m", T::number, "0", "rad", R::nonnegative, "",
       "std of Gaussian noise on theta_m (added before quantisation)"},
      {"sensor.noise_theta_l", T::number, "0", "rad", R::nonnegative, "",
       "std of Gaussian noise on theta_l (added before quantisation)"},
      {"sensor.noise_omega_m", T::number, "0", "rad/s", R::nonnegative, "",
       "std of Gaussian noise on omega_m"},
      {"sensor.noise_omega_l", T::number, "0", "rad/s", R::nonnegative, "",
       "std of Gaussian noise on omega_l"},
      {"sensor.noise_tau", T::number, "0", "N·m", R::nonnegative, "",
       "std of additive Gaussian noise on tau"},
      {"sensor.noise_tau_relative", T::number, "0", "-", R::nonnegative, "",
       "std of relative Gaussian noise on tau (tau·(1 + n))"},
      {"sensor.encoder_phase", T::choice, "zero", "", R::any, "",
       "zero: each encoder's count grid contains angle 0 | random: shifted by a uniform fraction "
       "of a count drawn from the seed (the quantisation error then differs between seeds of one "
       "trajectory)"},
      {"sensor.jitter", T::number, "0", "-", R::nonnegative, "",
       "relative std of the sample intervals, dt = (1 + jitter·n)/rate (seeded; values "
       "interpolated at the jittered times; needs simulation.output_dt <= 0.1/rate)"},
      {"sensor.export", T::choice, "si", "", R::any, "",
       "si: t,tau,theta_m,theta_l,omega_m,omega_l in SI | drive: time_ms [ms], iq_A [A], "
       "motor_counts, load_counts [counts], motor_rpm, load_rpm [rpm], with the identify.columns "
       "mapping in the metadata (needs counts_motor, counts_load)"},
      {"sensor.seed", T::integer, "1", "-", R::nonnegative, "",
       "seed of std::mt19937_64 (same seed → same log)"},
  };
  return keys;
}

const KeyDoc* find_key(const std::string& path) {
  for (const auto& k : problem_keys())
    if (path == k.path) return &k;
  return nullptr;
}

std::vector<std::string> keys_under(const std::string& section, const std::string& variant) {
  std::vector<std::string> out;
  const std::string prefix = section.empty() ? "" : section + ".";
  for (const auto& k : problem_keys()) {
    const std::string p = k.path;
    if (p.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = p.substr(prefix.size());
    if (rest.empty() || rest.find('.') != std::string::npos || rest.find('[') != std::string::npos)
      continue;
    if (!variant.empty() && *k.only) {
      std::istringstream is(k.only);
      bool match = false;
      for (std::string v; is >> v;) match = match || v == variant;
      if (!match) continue;
    }
    out.push_back(rest);
  }
  return out;
}

namespace {

const char* type_name(KeyType t) {
  switch (t) {
    case KeyType::number:
      return "number";
    case KeyType::integer:
      return "integer";
    case KeyType::string:
      return "string";
    case KeyType::choice:
      return "choice";
    case KeyType::number_list:
      return "list";
    case KeyType::pole_list:
      return "poles";
    case KeyType::mapping:
      return "block";
  }
  return "?";
}

const char* rule_text(KeyRule r) {
  switch (r) {
    case KeyRule::any:
      return "";
    case KeyRule::positive:
      return "> 0";
    case KeyRule::nonnegative:
      return ">= 0";
    case KeyRule::fraction:
      return "(0, 1]";
    case KeyRule::unit_closed:
      return "[0, 1]";
  }
  return "";
}

// Display width of UTF-8 text (counts code points, not bytes).
size_t display_width(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

std::string pad(const std::string& s, size_t w) {
  const size_t d = display_width(s);
  return d >= w ? s + " " : s + std::string(w - d, ' ');
}

std::vector<std::string> wrap(const std::string& text, size_t width) {
  std::vector<std::string> lines;
  std::istringstream is(text);
  std::string line;
  for (std::string word; is >> word;) {
    if (!line.empty() && display_width(line) + 1 + display_width(word) > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  if (lines.empty()) lines.emplace_back();
  return lines;
}

}  // namespace

std::string problem_keys_help(int width) {
  std::ostringstream os;
  os << "Problem-file keys (YAML, SI units). Unknown keys, wrong types, non-finite or\n"
        "out-of-range values are errors (exit 2, nothing written). A key set to ~ takes its\n"
        "default. --set key.path=value changes a key before the checks (the value is YAML:\n"
        "--set controller.poles=[-2,-2,-3,-3]; --set controller.poles=~ removes a key).\n";
  const size_t indent = 24;
  const size_t wm = width > int(indent) + 30 ? size_t(width) - indent : 50;
  std::string section = "\x01";
  for (const auto& k : problem_keys()) {
    const std::string p = k.path;
    const size_t dot = p.find('.');
    const std::string sec = dot == std::string::npos ? "" : p.substr(0, dot);
    if (sec != section) {
      section = sec;
      os << "\n" << (sec.empty() ? std::string("top-level keys:") : sec + ":") << "\n";
    }
    std::string spec = type_name(k.type);
    if (*rule_text(k.rule)) spec += std::string(" ") + rule_text(k.rule);
    if (*k.unit && std::string(k.unit) != "-") spec += std::string(" [") + k.unit + "]";
    if (*k.def)
      spec += std::string(", ") +
              (std::string(k.def) == "required" ? "required" : "default " + std::string(k.def));
    std::string text =
        spec + " — " + (*k.only ? "(" + std::string(k.only) + ") " : std::string()) + k.meaning;
    const auto lines = wrap(text, wm);
    const std::string key = sec.empty() ? p : p.substr(dot + 1);
    os << "  " << pad(key, indent - 2) << lines[0] << "\n";
    for (size_t i = 1; i < lines.size(); ++i) os << std::string(indent, ' ') << lines[i] << "\n";
  }
  return os.str();
}

}  // namespace gts
