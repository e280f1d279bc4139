#pragma once
// Tuning problem files (problems/tune_*.yaml) → TuneProblem. Read only by `gts tune`;
// the blocks shared with simulation problems (plant, initial_state, reference, simulation)
// go through the parsers of io/problem.hpp, the tuning blocks are checked as strictly
// (unknown keys, wrong types, bad ranges: InputError naming file:line: key path and value).
//
// Top level: name, description, plant (nominal plant: the law's model), initial_state
// (default x0 of the scenarios), reference (step at t = 0 only), simulation (t_final and the
// DOPRI5 options of every evaluation), law (fl | fl_printed), settling_band, tail_window,
// design, objective, constraints, scenarios, solver, pareto, baseline.
// tune_problem_keys_help() lists every key with its default, unit and meaning.
#include <string>
#include <vector>

#include "io/yaml_util.hpp"
#include "tune/tune_problem.hpp"

namespace gts {

struct TuneProblemFile {
  TuneProblem problem;
  std::string source;  // path or "embedded:NAME"
};

// `path` may be "embedded:NAME". `overrides` are --set key.path=value strings (value "~"
// removes a key, e.g. --set constraints.contact_decay_rate=~).
TuneProblemFile load_tune_problem(const std::string& path,
                                  const std::vector<std::string>& overrides = {});
TuneProblemFile load_tune_problem_text(const std::string& text, const std::string& name,
                                       const std::vector<std::string>& overrides = {});
TuneProblem parse_tune_problem(const YNode& root, const std::string& file_stem);

// The `plant:` block of a YAML file (gts identify's identified.yaml, or any problem file) as
// the override "plant={J_m: ..., ...}" (doubles written to round-trip): `gts tune --plant`.
// Throws InputError naming the file when it has no valid plant block.
std::string plant_override_from_file(const std::string& path);

// Every key of a tuning problem file, for `gts tune --help`.
std::string tune_problem_keys_help();

}  // namespace gts
