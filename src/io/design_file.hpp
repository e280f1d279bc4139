#pragma once
// design.yaml: one controller design (written by `gts tune`, read by `gts verify --design`),
// and the writer of complete `gts simulate` problems (simulation_problem_yaml).
//
//   name: …            optional, text
//   description: …     optional, text
//   plant: {…}         optional, the nine plant parameters (as in problems/*.yaml)
//   controller: {…}    required, as in problems/*.yaml: type (fl), rho, poles or k [, k_g]
//   initial_state: {…} optional, replaces the problem's x0
//   reference: {…}     optional, replaces the problem's reference
//   simulation: {…}    optional, as in problems/*.yaml; t_final replaces the problem's horizon
//   metrics: {…}       optional, as in problems/*.yaml (checked, not used by gts verify)
//   tune: {…}          optional, free-form record of the tuning run (not read)
// Other keys are rejected (InputError naming the file, line and key).
#include <optional>
#include <string>
#include <vector>

#include "io/problem.hpp"

namespace gts {

struct DesignFile {
  std::string name;
  std::string source;
  std::optional<PlantParams> plant;
  ControllerSpec controller;
  std::optional<PlantState<double>> x0;
  std::optional<Reference> reference;
  std::optional<double> t_final;  // simulation.t_final                               [s]
};

DesignFile load_design(const std::string& path);
DesignFile parse_design_text(const std::string& text, const std::string& source,
                             const std::string& base_dir = ".");

// ---- writing ----------------------------------------------------------------------------
// The nine plant parameters as YAML lines "<indent>J_m: 0.01", shortest round-trip numbers.
std::string plant_yaml(const PlantParams& p, const std::string& indent);

// A complete `gts simulate` problem that reads back (load_problem) to exactly `pb` and
// `metrics`: every number in shortest round-trip form; plant, law_plant (when set),
// plant_model, initial_state, reference, the controller with its exact gains k, k_g (the
// poles as a comment), simulation and metrics options. `comments` become leading '#'
// lines. Used for the per-scenario recheck files of `gts tune` (scenarios/<name>.yaml).
// A pwl reference is written as its file name (pb.reference.source).
std::string simulation_problem_yaml(const SimulationProblem& pb, const MetricsOptions& metrics,
                                    const std::string& name, const std::string& description,
                                    const std::vector<std::string>& comments = {});

}  // namespace gts
