#pragma once
// A tuning problem of `gts tune`: plant, scenarios, design variables, objective,
// constraints and solver options (read from problems/tune_*.yaml by io/tune_problem_file).
//
// Scenarios. The law (15)-(17),(21) is always computed with the nominal `plant` (the
// controller's model). Each scenario is a true plant (e.g. worn: α_l, α_r scaled, k_l, k_r
// off by ±20 %) and an initial state; every metric is taken in its worst case over the
// scenarios (robust tuning). Without a scenario list there is one: the nominal plant at x0.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "model/plant.hpp"
#include "sim/integrator_options.hpp"
#include "tune/design_space.hpp"

namespace gts {

// Metrics usable in objectives and constraints (all in SI units):
enum class TuneMetric {
  steady_state_error_worst,  // max |r - y*(θ)| over the equilibrium set θ ∈ [-α_l, α_r] [rad]
  final_error,               // |r - y(t_final)|                                         [rad]
  torque_peak,               // max |τ(t)|                                               [N·m]
  settling_time,             // last time |y - r| > band                                 [s]
  overshoot,                 // 100 max(0, sgn(Δ)(y - r))/|Δ|, Δ = r - y(0)               [%]
  iae,                       // ∫|r - y| dt                                              [rad·s]
  impacts,                   // gap → flank contact switches (gear impacts)              [-]
  rest_decay_rate,           // slowest decay rate of the motor at rest in the gap       [1/s]
  tail_motion,               // max √(Δy² + (Δθ/N0)²) from t_final over the tail window [rad]
  contact_decay_rate,        // slowest decay at rest against any contact stiffness       [1/s]
                             // N ∈ contact_stiffness (no hunting, analysis/contact_stability.hpp)
  // Finite-time accuracy, exact on the integrator's dense output (analysis/finite_time_metrics):
  window_error,        // max |r - y(t)| over the problem's window [t_a, t_b]          [rad]
  error_at,            // |r - y(error_time)|                                        [rad]
  time_to_rest,        // last time |y - y(t_final)| > rest_tol                       [s]
  rest_time_constant,  // 1/rest_decay_rate (inf when a rest point does not attract)  [s]
};
constexpr int kNumTuneMetrics = 14;
const char* to_string(TuneMetric m);
// The metric of a name, or nullopt.
std::optional<TuneMetric> tune_metric_from_string(const std::string& s);
// Upper limit is the natural sense for every metric but the decay rates (lower limits).
bool larger_is_better(TuneMetric m);

struct Scenario {
  std::string name;
  std::string start;  // name of its initial state (initial_states), or ""

  PlantParams plant;                           // the true plant of this scenario
  PlantState<double> x0{2.0, 0.5, 10.0, 1.0};  // [θ_l, ω_l, θ_m, ω_m]
};

struct ObjectiveTerm {
  TuneMetric metric = TuneMetric::steady_state_error_worst;
  double weight = 1.0;  // > 0, in 1/(unit of the metric)
};

struct Constraint {
  TuneMetric metric = TuneMetric::torque_peak;
  double limit = 0.0;  // in the metric's unit
  bool upper = true;   // true: metric ≤ limit; false: metric ≥ limit
  // Only the scenarios whose start (Scenario::start) is listed; empty: every scenario.
  std::vector<std::string> starts;
  // > 0: the limit of each scenario is vs_baseline × the baseline design's value there (e.g.
  // 1.1: at most 10 % above the paper design's torque peak from the same start), resolved by
  // resolve_baseline_limits (tune/evaluate.hpp) into scenario_limits.
  double vs_baseline = 0.0;
  double at_least = 0.0;  // with vs_baseline: no scenario's limit below this (a move of nothing
                          // from rest still gets the spec's own torque)
  std::vector<double> scenario_limits;  // per scenario (resolved vs_baseline), else empty
  bool applies_to(const Scenario& s) const;
  double limit_for(size_t scenario) const {
    return scenario < scenario_limits.size() ? scenario_limits[scenario] : limit;
  }
  // metric ≤ limit (upper) or ≥ limit on every scenario.
  static Constraint bound(TuneMetric m, double limit, bool upper) {
    Constraint c;
    c.metric = m;
    c.limit = limit;
    c.upper = upper;
    return c;
  }
};

enum class SolverKind { nlopt, ipopt };
const char* to_string(SolverKind s);

// The solver options, grouped by the stages of the pipeline screen → global → local → polish
// (tune/solver_pipeline.hpp). The YAML keys (solver.*, io/tune_problem_file.cpp) are flat; each
// field's comment names its key where the two differ.

// Screen: quasi-random points of the design box evaluated with the adaptive simulation; the
// best distinct ones start Ipopt (and, with local.starts > 1, NLopt's local runs).
struct ScreenOptions {
  long points = 0;  // solver.screen_points; 0: no screening
};

// Global: NLopt's global stage on the unit box (the NLopt pipeline's, and Ipopt's first start
// with ipopt.from_global).
struct GlobalStageOptions {
  std::string algorithm = "GN_ISRES";  // solver.global_algorithm: GN_ISRES, or GN_DIRECT_L /
                                       // GN_CRS2_LM in AUGLAG
  long max_evals = 1500;               // solver.global_max_evals; 0: no global stage
  long population = 0;  // solver.population: ISRES/CRS population (also set on a local
                        // algorithm run inside AUGLAG); 0: NLopt's default
};

// Local (NLopt): runs from the best point so far and (starts > 1) the next best distinct ones.
struct LocalStageOptions {
  // solver.local_algorithm: LN_COBYLA, or LN_BOBYQA in AUGLAG; or LD_SLSQP / LD_MMA / LD_CCSAQ
  // on the smooth program (tune/smooth_nlp.hpp, exact derivatives)
  std::string algorithm = "LN_COBYLA";
  long max_evals = 1500;   // solver.local_max_evals: budget of each start
  double xtol_rel = 1e-7;  // stopping tolerance on the unit-box variables
  double ftol_rel = 1e-9;  // stopping tolerance on the objective
  int starts = 1;          // solver.local_starts: local runs from the best distinct points
};

// Local (Ipopt): exact gradients by forward sensitivities (fixed-step RK4 on ceres::Jet),
// multistart.
struct IpoptOptions {
  int multistart = 4;                    // number of starting points (first: the box centre)
  int max_iter = 150;                    // Ipopt iterations per start
  double tol = 1e-7;                     // Ipopt tol
  std::string mu_strategy = "monotone";  // Ipopt's barrier update: monotone | adaptive
  double mu_init = 1e-4;                 // Ipopt's initial barrier parameter (ipopt_solver.cpp)
  // Ipopt's Hessian of the Lagrangian: exact_fd (central differences of the exact
  // forward-sensitivity gradient, tune/lagrangian_hessian.hpp) | limited_memory (L-BFGS).
  std::string hessian = "limited_memory";
  // solver.ipopt_global: Ipopt's first start is the best point of NLopt's global stage
  // (global.*, seed), i.e. the hybrid global + gradient-based local scheme.
  bool from_global = false;
};

// The trust region of the smooth-program runs (Ipopt's starts; NLopt's LD_* local stage and
// polish): each is a sequence of solves with the design boxed to ±radius (unit box) around the
// current point (tune/trust_region.hpp).
struct TrustRegionOptions {
  double radius = 0.0;  // solver.trust_radius; 0: off (one solve on the whole box)
  int inner_iter = 30;  // solver.trust_inner_iter: iterations per subproblem
};

// Polish (NLopt): after the local stage, a gradient-based run on the smooth program from the
// best feasible design.
struct PolishOptions {
  std::string algorithm = "none";  // solver.polish_algorithm: LD_SLSQP, LD_MMA, LD_CCSAQ; none
};

// The smooth program of the gradient-based runs (tune/smooth_nlp.hpp).
struct SmoothProgramOptions {
  double rk4_dt = 1e-3;     // RK4 step of the sensitivity simulation         [s]
  double sample_dt = 5e-3;  // spacing of the per-sample constraints           [s]
  // The settling rows bound |y(t_i) - r| by band × (1 - band_margin): the rows see the
  // samples, the adaptive check the continuous response, which between two samples can pass
  // a sampled peak by about |ÿ| sample_dt²/8.
  double band_margin = 1e-3;
};

struct SolverOptions {
  SolverKind solver = SolverKind::nlopt;  // solver.name
  unsigned long seed = 1;         // random seed (global stage, screening, multistart points)
  double feasibility_tol = 1e-3;  // a constraint counts as met within this fraction of its limit
  int theta_grid = 41;            // equilibrium grid points over each scenario's gap
  // Output grid of the solvers' DOPRI5 evaluations [s]; 0: none when no metric in use needs
  // one (iae, overshoot and tail_motion do; then simulation.output_dt). The window, settling,
  // error_at, time-to-rest and rest rows are exact on the dense output, the torque peak on
  // each step's dense output (tune/evaluate.hpp, EvaluationGrid).
  double eval_output_dt = 0.0;
  // Output on stdout: Ipopt's own (0: none, 5: per iteration) and, > 0, one line per
  // trust-region subproblem.
  int print_level = 0;
  ScreenOptions screen;
  GlobalStageOptions global;
  LocalStageOptions local;
  IpoptOptions ipopt;
  TrustRegionOptions trust;
  PolishOptions polish;
  SmoothProgramOptions smooth;
};

// ε-constraint sweep on the torque peak. The range of the limits comes from the payoff
// table (tune/tuner.hpp) unless torque_min / torque_max override its ends.
struct ParetoOptions {
  bool enabled = false;
  // The ε-constrained metric (an upper limit; its levels are the front's x axis): torque_peak,
  // or e.g. rest_time_constant (accuracy at rest against the time it takes to get there).
  TuneMetric metric = TuneMetric::torque_peak;
  int levels = 15;                   // number of torque-peak limits (≥ 2)
  std::optional<double> torque_min;  // smallest limit of `metric` (default: the front's left end)
  std::optional<double> torque_max;  // largest limit of `metric` (default: the front's right end)
  bool log_spacing = true;           // geometric spacing of the levels
  long local_max_evals = 600;        // local-stage budget of each warm-started level
};

struct TuneProblem {
  std::string name = "tune";
  std::string description;
  PlantParams plant;                // nominal plant: the law's model
  std::vector<Scenario> scenarios;  // true plants and initial states (≥ 1)
  double reference = 2.0;           // constant reference r (step at t = 0)   [rad]
  double t_final = 10.0;            // horizon                                [s]
  double settling_band = 0.02;      // |y - r| band of the settling time      [rad]
  double tail_window = 3.0;         // the tail [t_final - tail_window, t_final] of tail_motion [s]
  // Window [t_a, t_b] of window_error; unset: [settling-time limit (or 0), t_final].
  std::optional<std::array<double, 2>> window;
  std::optional<double> error_time;  // time of error_at; unset: t_final              [s]
  double rest_tol = 1e-6;            // band of time_to_rest                            [rad]
  // Contact stiffnesses N of contact_decay_rate, as fractions of each scenario plant's
  // max(k_l, k_r) (the describing function of the deadzone lies in [0, max k]).
  double contact_lo = 0.01, contact_hi = 1.0;
  IntegratorOptions integrator;             // adaptive simulation of every evaluation (DOPRI5)
  ControllerType law = ControllerType::fl;  // fl (derived) or fl_printed
  DesignSpace design;
  std::vector<ObjectiveTerm> objective;
  std::vector<Constraint> constraints;
  SolverOptions solver;
  ParetoOptions pareto;
  // The design compared against in reports and plots (default: the paper's, poles -3, ϱ = 20).
  double baseline_rho = 20.0;
  std::vector<std::complex<double>> baseline_poles{-3.0, -3.0, -3.0, -3.0};
  std::optional<std::vector<double>> initial_values;  // optional start (all variables)
};

// Throws InputError naming `where` when the problem is inconsistent (no scenario, no
// objective term, a metric the solver cannot use, non-positive limits, ...).
void validate(const TuneProblem& p, const std::string& where);

// The window of window_error: p.window, or [settling-time limit (0 without one), t_final].
std::array<double, 2> error_window(const TuneProblem& p);
// The metrics only the adaptive (NLopt) path evaluates: not in Ipopt's smooth program.
bool smooth_program_lacks(TuneMetric m);

}  // namespace gts
