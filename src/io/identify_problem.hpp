#pragma once
// Problem files of `gts identify` (YAML): the known plant, the logs, the free parameters
// and the options of identify/identify_options.hpp. Parsing is strict (unknown keys, wrong
// types, non-finite numbers → InputError naming file:line: key.path). Only headers of the
// identify layer are used here, so the io library does not link against it.
//
//   name: identify_paper_pd_sine        # optional; default: the file stem
//   description: ...                    # optional
//   plant: {J_m: ..., ..., alpha_r: ...}  # all nine (values of the fixed parameters and
//                                       # fallback guesses of the free ones)
//   identify:
//     logs: [train.csv]                 # relative to the problem file's folder; or
//     synthetic:                        # logs simulated from a gts simulate problem file
//       problem: embedded:identify_paper_pd_sine   # its plant is the truth, its sensor: the logger
//       validate: [reference.frequency=0.4, sensor.seed=1001]  # --set overrides of a held-out log
//       monte_carlo: 30                 # refit over sensor seeds 1..N (spread vs std errors)
//       monte_carlo_first_seed: 1       # ... or first .. first + N - 1
//     validate: [heldout.csv]           # optional held-out logs (fit % only)
//     columns:                          # optional: the CSV's own names and units
//       t: {column: time_ms, unit: ms}  # or scale: 0.001
//       theta_m: {column: pos, unit: counts, counts_per_rev: 131072}
//       tau: iq_Nm                      # a bare name: that column, SI
//     sensors: motor_only               # optional: no load encoder (default both)
//     free:                             # a list of names, or a mapping name → settings
//       k_l: {initial: 0.4, lower: 0.01, upper: 10}   # initial: number | auto | plant
//       alpha_r: {}
//     ...                               # further keys: identify_keys_help()
#include <optional>
#include <string>
#include <vector>

#include "identify/identify_options.hpp"
#include "io/log_columns.hpp"
#include "io/yaml_util.hpp"

namespace gts {

// Logs simulated from a `gts simulate` problem through its sensor model (io/sensor.hpp).
struct SyntheticExperiment {
  std::string problem;                    // path (resolved) or embedded:NAME
  bool has_validate = false;              // also a held-out log
  std::vector<std::string> validate_set;  // its --set overrides (may be empty)
  int monte_carlo = 0;                    // sensor seeds refitted (0: none) ...
  long monte_carlo_first_seed = 1;        // ... first .. first + N - 1 (a large study split
                                          // into gts batch jobs)
};

struct IdentifyProblem {
  std::string name;
  std::string description;
  std::string source;    // path of the problem file ("" for the shorthand)
  std::string base_dir;  // folder of relative log names
  IdentifyOptions options;
  std::vector<std::string> logs;  // resolved paths (empty when synthetic)
  std::optional<SyntheticExperiment> synthetic;
  std::vector<std::string> validate;  // resolved paths
  // Speed columns fitted besides the encoders (use_speeds: true → both, omega_m or
  // omega_l → that one, false → none); a log without a requested column is an InputError.
  bool use_omega_m = false, use_omega_l = false;
  // identify.columns (the CSV's names, units and scales of the log columns) and
  // identify.sensors: motor_only (no load encoder): how every log is read.
  LogReadOptions columns;
};

// `root` is the whole document (after --set overrides).
IdentifyProblem parse_identify_problem(const YNode& root, const std::string& file_stem,
                                       const std::string& base_dir);
IdentifyProblem load_identify_problem(const std::string& path,
                                      const std::vector<std::string>& overrides = {});

// Parses "k_l,k_r,alpha_l" (the --free option) into plant parameter names; throws
// InputError naming an unknown name and listing the nine.
std::vector<std::string> parse_free_list(const std::string& csv);

// The `identify:` keys, their defaults, units and meaning (for --help).
std::string identify_keys_help();

}  // namespace gts
