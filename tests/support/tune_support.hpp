#pragma once
// Shared set-up of the gts tune tests: the embedded tune_paper_margins problem (tune_paper
// with 0.01 1/s rest and contact margins, the narrower pole box), shortened so that a
// tune takes about a second — one repeated real pole (s + a)^4 and ϱ, one local run.
#include <string>
#include <vector>

#include "io/tune_problem_file.hpp"

namespace gts::test {

inline std::vector<std::string> short_paper_overrides() {
  return {"design.poles=[{type: real, multiplicity: 4, rate: [1, 5]}]", "design.log10_rho=[-1, 2]",
          "solver.global_max_evals=300", "solver.local_max_evals=600", "solver.multistart=1",
          "solver.screen_points=0", "solver.local_starts=1",
          // Ipopt: one plain solve per start (tune_paper.yaml's trust region and hybrid start
          // are for the full problem; test_tune_trust_region.cpp sets them itself)
          "solver.ipopt_global=false", "solver.trust_radius=0", "solver.mu_init=1e-4",
          "solver.max_iter=150"};
}

inline TuneProblem short_paper(std::vector<std::string> extra = {}) {
  std::vector<std::string> o = short_paper_overrides();
  o.insert(o.end(), extra.begin(), extra.end());
  return load_tune_problem("embedded:tune_paper_margins", o).problem;
}

}  // namespace gts::test
