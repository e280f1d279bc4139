#pragma once
// design.yaml: one controller design (written by `gts tune`, read by `gts verify --design`).
//
//   name: …            optional, text
//   description: …     optional, text
//   plant: {…}         optional, the nine plant parameters (as in problems/*.yaml)
//   controller: {…}    required, as in problems/*.yaml: type (fl), rho, poles or k [, k_g]
//   initial_state: {…} optional, replaces the problem's x0
//   reference: {…}     optional, replaces the problem's reference
//   tune: {…}          optional, free-form record of the tuning run (not read)
// Other keys are rejected (InputError naming the file, line and key).
#include <optional>
#include <string>

#include "io/problem.hpp"

namespace gts {

struct DesignFile {
  std::string name;
  std::string source;
  std::optional<PlantParams> plant;
  ControllerSpec controller;
  std::optional<PlantState<double>> x0;
  std::optional<Reference> reference;
};

DesignFile load_design(const std::string& path);
DesignFile parse_design_text(const std::string& text, const std::string& source,
                             const std::string& base_dir = ".");

}  // namespace gts
