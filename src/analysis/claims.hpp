#pragma once
// The claim table of `gts verify`: one row per claim of the paper (or per check of the
// toolkit's corrected statements), with the paper's number, the toolkit's independently
// computed number, a verdict and the evidence; plus the data series behind the plots.
//
// Two kinds of rows:
//   - paper claims (must_hold = false): verdict "holds", "fails" or "holds only when …";
//     a failing paper claim is a finding, not an error;
//   - toolkit checks (must_hold = true): the corrected bounds and consistency checks; one
//     failing means a bug in the toolkit, and `gts verify` exits 3.
#include <string>
#include <utility>
#include <vector>

#include "analysis/verification_scenarios.hpp"
#include "sim/simulate.hpp"

namespace gts {

struct ClaimRow {
  std::string id;          // "1.4"
  std::string claim;       // what is claimed (paper) or checked (toolkit)
  std::string paper;       // the paper's number or statement
  std::string toolkit;     // the toolkit's number
  std::string verdict;     // "holds" | "fails" | "holds only when …"
  std::string evidence;    // counterexample θ, time, parameter set, scenario id …
  bool must_hold = false;  // a toolkit check (exit 3 when it fails)
  bool passed = true;      // for must_hold rows: the check passed
  std::vector<std::pair<std::string, double>> numbers;  // machine-readable values (SI)
};

// A data table behind a plot (columns of doubles; NaN = missing).
struct DataTable {
  std::string name;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

// What is verified: the problem's plant, design (controller type fl, ϱ, gains), initial
// state, reference and horizon; ϱ-sweeps use the plant and gains with ϱ over the grid.
struct VerifyInputs {
  PlantParams plant;
  ControllerSpec design;
  PlantState<double> x0{2.0, 0.5, 10.0, 1.0};
  Reference reference;
  double t_final = 10.0;          // horizon of the design simulations          [s]
  int n_rho_sweep = 41;           // ϱ grid of the sweeps, log-spaced 1 … 1e4    [-]
  double t_steady = 60.0;         // horizon of the steady-state simulations     [s]
  int hunting_random_states = 4;  // random starts of the hunting runs (claim 8.6) [-]
};

struct ClaimContext {
  const VerifyInputs& in;
  const ScenarioSetResult& scenarios;   // the generic scenario set (may be empty)
  const ScenarioSetResult& design_set;  // the design's own scenarios (first: x0, reference)
  std::vector<double> rho_grid;         // sweep grid (includes the design's ϱ)
};

// Claims 1-3: softening error (Theorems 1, 2, (4), (7), (8)), ι range, Theorem 3.
void claims_deadzone(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                     std::vector<DataTable>& tables);
// Claims 4-6: exactness of (15)+(17), σ of (18), Lemma 1.
void claims_linearisation(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                          std::vector<DataTable>& tables);
// Claim 7: L1 norms, (22) as printed and corrected, the scenario set.
void claims_theorem4(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                     std::vector<DataTable>& tables);
// Claim 8: (23) steady state against ϱ, its torque cost.
void claims_steady_state(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                         std::vector<DataTable>& tables);

// Claim 8.6: the design comes to rest (rest and contact decay rates, long runs).
void claims_at_rest(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                    std::vector<DataTable>& tables);

// Number formatting for the table: `sig` significant digits, SI, no trailing noise.
std::string fmt(double v, int sig = 4);

}  // namespace gts
