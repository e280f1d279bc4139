#pragma once
// Problem files (YAML) → SimulationProblem, MetricsOptions and sensor options.
//
// Parsing is strict: unknown or duplicate keys, wrong types, non-finite numbers and
// non-physical values are InputErrors naming "file:line: key.path: value and rule"
// (CLI exit 2). Every key the parser accepts is a row of one table, problem_keys(): the
// parser's allowed-key lists, its range checks and `gts simulate --help` all come from it.
//
// Top level: name, description, plant, law_plant, plant_model, initial_state, reference,
// controller, simulation, metrics, sensor. The blocks have their own parse_* functions so
// other commands (tune, identify, verify) can read the same blocks in their own files.
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/metrics.hpp"
#include "io/yaml_util.hpp"
#include "sim/simulate.hpp"

namespace gts {

// ---- the key table ---------------------------------------------------------------------
enum class KeyType { number, integer, string, choice, number_list, pole_list, mapping };
enum class KeyRule {
  any,          // finite
  positive,     // > 0
  nonnegative,  // ≥ 0
  fraction,     // in (0, 1]
  unit_closed,  // in [0, 1]
};

struct KeyDoc {
  const char* path;  // "controller.rho"; "controller.poles[].re" for items of a list
  KeyType type;
  const char* def;   // default as text ("required" when there is none)
  const char* unit;  // SI unit, "-" when dimensionless, "" for non-numbers
  KeyRule rule;
  const char* only;     // reference keys: the reference types they belong to ("" = all)
  const char* meaning;  // one line
};

const std::vector<KeyDoc>& problem_keys();
// The row of `path` (e.g. "plant.J_m"); nullptr when the table has none.
const KeyDoc* find_key(const std::string& path);
// Names of the keys directly under `section` ("" = top level), optionally restricted to
// those that apply to a reference type (`variant`, see KeyDoc::only).
std::vector<std::string> keys_under(const std::string& section, const std::string& variant = "");
// The table as text for --help (generated, so it cannot drift from the parser).
std::string problem_keys_help(int width = 100);

// ---- options that are not part of SimulationProblem ----------------------------------------
// Column layout of the written log (io/sensor.hpp): si — the DESIGN.md log (t, tau, theta_m,
// theta_l, omega_m, omega_l in SI); drive — a drive-style export (time in ms, the torque
// column as a current in A, encoders as integer counts, speeds in rpm) whose metadata gives the
// identify.columns mapping that reads it back.
enum class LogExport { si, drive };

// Sensor model of `gts simulate --log` (see io/sensor.hpp).
struct SensorOptions {
  double rate = 1000.0;             // sample rate                                [Hz]
  long counts_motor = 0;            // motor encoder counts per revolution (0: exact) [-]
  long counts_load = 0;             // load encoder counts per revolution (0: exact)  [-]
  double noise_theta_m = 0.0;       // std of additive noise on θ_m               [rad]
  double noise_theta_l = 0.0;       // std of additive noise on θ_l               [rad]
  double noise_omega_m = 0.0;       // std of additive noise on ω_m               [rad/s]
  double noise_omega_l = 0.0;       // std of additive noise on ω_l               [rad/s]
  double noise_tau = 0.0;           // std of additive noise on τ                 [N·m]
  double noise_tau_relative = 0.0;  // std of multiplicative noise on τ           [-]
  std::uint64_t seed = 1;           // std::mt19937_64 seed (same seed → same log)
  // Position of each encoder's count grid relative to the angle's origin: false → the grid
  // contains 0; true → shifted by a uniform fraction of one count drawn from the seed (a real
  // encoder's zero is not aligned with the start position to a fraction of a count).
  bool random_encoder_phase = false;
  // Relative std of the sample intervals: dt_k = (1/rate)·(1 + jitter·n_k), n_k ~ N(0, 1) from
  // its own generator (the other channels' noise is unchanged), floored at 0.1/rate. 0: the
  // regular grid t_k = k/rate. Needs simulation.output_dt <= 0.1/rate (values interpolated).
  double jitter = 0.0;  // [-]
  LogExport log_export = LogExport::si;
};

// A parsed problem file.
struct ProblemFile {
  std::string name;  // `name:` or the file stem; safe as a folder name
  std::string description;
  std::string source;    // path, or "embedded:NAME"
  std::string base_dir;  // folder against which relative file names resolve
  SimulationProblem sim;
  MetricsOptions metrics;
  SensorOptions sensor;
  bool has_sensor = false;       // a `sensor:` block was given
  bool output_dt_given = false;  // simulation.output_dt was given explicitly
};

// ---- reusable block parsers (node = the block itself, e.g. root.child("plant")) ----------
// All nine parameters required; each checked against its rule, then gts::validate.
PlantParams parse_plant(const YNode& node);
// law_plant: the plant parameters the control law uses (SimulationProblem::law_plant).
// The nine keys of plant:, each optional and defaulting to `plant`'s value, checked by the
// same rules, then gts::validate.
PlantParams parse_law_plant(const YNode& node, const PlantParams& plant);
// {deadzone: hard|smooth, rho}; rho defaults to `default_rho` (the controller's ϱ).
PlantModel parse_plant_model(const YNode& node, double default_rho);
// {theta_l, omega_l, theta_m, omega_m}; absent keys keep the paper's x0 = (2, 0.5, 10, 1).
PlantState<double> parse_initial_state(const YNode& node);
// type step|square|sine|ramp|pwl; pwl reads `file` (CSV with columns t, ref) relative to
// `base_dir`. Keys of other types are rejected.
Reference parse_reference(const YNode& node, const std::string& base_dir);
// type fl|fl_printed|pd|pd_observer|open_loop; gains from `poles` (a number is a real
// pole, {re, im} the conjugate pair re ± im·i, a string "-2+1.5i" one complex pole) or from
// `k: [k1, k2, k3, k4]` with optional `k_g` (default feedforward_gain(k)).
ControllerSpec parse_controller(const YNode& node);
// Fills pb.t_final, pb.integrator, pb.method, pb.rk4_dt. Returns whether output_dt was given.
bool parse_simulation(const YNode& node, SimulationProblem& pb);
MetricsOptions parse_metrics(const YNode& node);
SensorOptions parse_sensor(const YNode& node);
// Poles of a `poles:` list (expanded: a {re, im} pair counts as two).
std::vector<std::complex<double>> parse_pole_list(const YNode& node);

// ---- whole problems ---------------------------------------------------------------------
// `path` may be "embedded:NAME" (problems/NAME.yaml compiled in). `overrides` are
// "key.path=value" strings (--set), applied to the YAML tree before the strict parse, so a
// mistyped key is an unknown-key error. Throws InputError; returns a validated problem.
// Relative file names in the problem (reference.file) resolve against the problem file's
// folder, or the current folder for embedded problems and for load_problem_text's default.
ProblemFile load_problem(const std::string& path, const std::vector<std::string>& overrides = {});
ProblemFile load_problem_text(const std::string& text, const std::string& name,
                              const std::vector<std::string>& overrides = {},
                              const std::string& base_dir = ".");
// Parses an already loaded (and overridden) tree. `file_stem` is the default name.
ProblemFile parse_problem(const YNode& root, const std::string& file_stem,
                          const std::string& base_dir);

// Loads YAML text or a file, then applies the --set overrides (marks of overridden values
// are cleared so messages do not point at a wrong line). For commands with their own
// top-level keys that still want --set semantics.
YNode load_yaml_with_overrides(const std::string& text, const std::string& file,
                               const std::vector<std::string>& overrides);

}  // namespace gts
