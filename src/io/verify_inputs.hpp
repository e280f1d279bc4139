#pragma once
// The inputs of `gts verify` from a problem file and an optional design file (a
// design.yaml of gts tune, or any problem whose controller block is the design): the
// design's plant, controller, initial state, reference and horizon override the problem's.
#include <string>
#include <vector>

#include "analysis/verification_run.hpp"

namespace gts {

struct LoadedVerifyInputs {
  VerifyInputs inputs;
  std::string problem_name, problem_source;
  std::string design_source;  // "" when the problem's controller is the design
};

// Throws InputError for bad files, and when the design is not the FL law of Theorem 4.
LoadedVerifyInputs load_verify_inputs(const std::string& problem,
                                      const std::vector<std::string>& sets,
                                      const std::string& design);

}  // namespace gts
