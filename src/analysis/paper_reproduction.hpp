#pragma once
// `gts reproduce` computed: the paper's cases (problems/paper_*.yaml) simulated on the true,
// non-smooth plant, Fig. 1's deadzone curves, the ϱ sweep of (23), the observer-gain sweep of
// (26), and a verdict per statement of the paper (Figs 1–9), each with its evidence. Nothing
// here writes a file: report/reproduce_report.hpp formats this into results/paper/.
#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/metrics.hpp"
#include "model/plant.hpp"
#include "sim/simulate.hpp"

namespace gts {

// One of the paper's cases, as loaded from its problem file.
struct PaperCase {
  std::string name;  // e.g. "paper_fl_step_rho20"
  SimulationProblem sim;
  MetricsOptions metrics;
};

struct PaperRun {
  PaperCase problem;
  SimulationResult res;
  Metrics m;
};

// A statement of the paper and whether it holds in the runs.
struct PaperClaim {
  std::string figure, statement, verdict, evidence;
};

// Fig. 1: Dead (2) and T_s (3) for several soft degrees on θ ∈ [−3, 3] (6001 points).
struct DeadzoneCurves {
  PlantParams plant;  // k_l = 1, k_r = 2, α_l = 0.5, α_r = 1.5
  std::vector<double> rhos;
  std::vector<double> theta, dead;
  std::vector<std::vector<double>> smooth;  // T_s per ϱ
  std::vector<double> eta_sup;              // sup |Dead − T_s| per ϱ
};

// (23): the paper step under FL at soft degree rho.
struct RhoSweepRow {
  double rho = 0.0;
  double gap_stiffness = 0.0;  // k_r (α_l + α_r)
  Metrics m;
  double t_end = 0.0;  // where the run stopped
};

// (26): the square wave under PD + observer with compensation gain ks.
struct ObserverSweepRow {
  double ks = 0.0;
  Metrics m;
  double overshoot = 0.0;  // worst overshoot as a fraction of the jump
};

struct PaperReproduction {
  std::map<std::string, PaperRun> runs;  // by case name
  DeadzoneCurves fig1;
  std::vector<PaperClaim> claims;  // Figs 1–9 in order
  std::vector<RhoSweepRow> rho_sweep;
  std::vector<ObserverSweepRow> observer_sweep;
  bool all_ok = true;        // every case's metrics status ok
  bool interrupted = false;  // stopped by the interrupt flag: incomplete, not to be written
  const PaperRun& run(const std::string& name) const;  // InputError when missing
};

// Runs the cases, then the claims and sweeps; `progress` (may be empty) gets one line per
// simulation. The cases' integrator interrupt flags and `interrupt` stop it between parts.
PaperReproduction reproduce_paper(std::vector<PaperCase> cases, const std::atomic<bool>* interrupt,
                                  const std::function<void(const std::string&)>& progress);

// Numbers as the reproduction prints them: `prec` significant digits (%g), "–" when not finite.
std::string paper_number(double v, int prec = 3);
std::string paper_number(const std::optional<double>& v, int prec = 3);

}  // namespace gts
