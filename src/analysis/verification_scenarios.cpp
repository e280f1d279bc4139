#include "analysis/verification_scenarios.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <random>

#include "analysis/linear_response.hpp"
#include "control/pole_placement.hpp"
#include "model/parallel.hpp"

namespace gts {

namespace {

using cd = std::complex<double>;

struct NamedPlant {
  const char* name;
  PlantParams p;
};

std::vector<NamedPlant> scenario_plants() {
  const PlantParams paper;  // Table I
  PlantParams equal = paper;
  equal.k_l = equal.k_r = 0.25;
  equal.alpha_l = equal.alpha_r = 0.0015;
  PlantParams wide = paper;
  wide.alpha_l = 0.02;
  wide.alpha_r = 0.01;
  PlantParams stiff = paper;
  stiff.k_l = 20.0;
  stiff.k_r = 30.0;
  return {{"paper", paper}, {"equal_k", equal}, {"wide_gap", wide}, {"stiff", stiff}};
}

struct NamedPoles {
  const char* name;
  std::vector<cd> poles;
};

std::vector<NamedPoles> scenario_pole_sets() {
  const double s = 3.0;  // Butterworth radius
  const double a1 = s * std::cos(M_PI / 8), b1 = s * std::sin(M_PI / 8);
  const double a2 = s * std::cos(3 * M_PI / 8), b2 = s * std::sin(3 * M_PI / 8);
  return {
      {"paper_-3x4", {-3.0, -3.0, -3.0, -3.0}},
      {"real_-1-2-3-4", {-1.0, -2.0, -3.0, -4.0}},
      {"complex_-2pm2i_-3pm1i", {cd(-2, 2), cd(-2, -2), cd(-3, 1), cd(-3, -1)}},
      {"lightly_damped_-0.5pm3i_-2x2", {cd(-0.5, 3), cd(-0.5, -3), -2.0, -2.0}},
      {"fast_-8x4", {-8.0, -8.0, -8.0, -8.0}},
      {"butterworth_r3", {cd(-a1, b1), cd(-a1, -b1), cd(-a2, b2), cd(-a2, -b2)}},
  };
}

}  // namespace

Reference scenario_step_reference() {
  Reference r;
  r.type = Reference::Type::step;
  r.value = 2.0;
  return r;
}

Reference scenario_square_reference() {
  Reference r;
  r.type = Reference::Type::square;
  r.amplitude = 1.0;
  r.offset = 0.0;
  r.period = 10.0;
  return r;
}

PlantState<double> random_initial_state(std::mt19937_64& rng, double N0) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * U(rng); };
  const double thl = uni(-1.0, 3.0), oml = uni(-1.0, 1.0);
  const double th = uni(-0.05, 0.05), thd = uni(-1.0, 1.0);
  return PlantState<double>(thl, oml, N0 * thl + th, N0 * oml + thd);
}

std::vector<VerificationScenario> default_scenario_set(const ScenarioSetOptions& o) {
  std::vector<VerificationScenario> out;
  std::mt19937_64 rng(o.seed);
  const auto plants = scenario_plants();
  const auto poles = scenario_pole_sets();
  std::vector<double> rhos;
  for (int i = 0; i < o.n_rho; ++i) {
    const double f = o.n_rho > 1 ? double(i) / double(o.n_rho - 1) : 0.0;
    rhos.push_back(o.rho_min * std::pow(o.rho_max / o.rho_min, f));
  }
  const Reference step = scenario_step_reference(), square = scenario_square_reference();
  int id = 0;
  for (const auto& pl : plants)
    for (const auto& ps : poles)
      for (double rho : rhos) {
        // Initial states: the paper's, then seeded random ones (θ_l, ω_l, θ, θ̇ uniform).
        std::vector<std::pair<std::string, PlantState<double>>> x0s;
        x0s.push_back({"paper", PlantState<double>(2.0, 0.5, 10.0, 1.0)});
        for (int k = 0; k < o.random_states; ++k)
          x0s.push_back({"random" + std::to_string(k), random_initial_state(rng, pl.p.N0)});
        for (const auto& [xname, x0] : x0s)
          for (int ref = 0; ref < 2; ++ref) {
            VerificationScenario sc;
            sc.id = id++;
            sc.plant_name = pl.name;
            sc.plant = pl.p;
            sc.pole_set = ps.name;
            sc.poles = ps.poles;
            sc.gains = place_poles(ps.poles);
            sc.rho = rho;
            sc.x0_name = xname;
            sc.x0 = x0;
            sc.reference_name = ref == 0 ? "step" : "square";
            sc.reference = ref == 0 ? step : square;
            sc.t_final = ref == 0 ? o.t_step : o.t_square;
            out.push_back(sc);
          }
      }
  return out;
}

ScenarioOutcome run_scenario(const VerificationScenario& sc, const Theorem4Bound& bound,
                             const ScenarioSimOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  ScenarioOutcome out;
  out.id = sc.id;
  out.applicable = bound.applicable;
  SimulationProblem pb;
  pb.plant = sc.plant;
  pb.plant_model = PlantModel{DeadzoneKind::hard, sc.rho};
  pb.controller.type = ControllerType::fl;
  pb.controller.rho = sc.rho;
  pb.controller.poles = sc.poles;
  pb.controller.gains = sc.gains;
  pb.reference = sc.reference;
  pb.x0 = sc.x0;
  pb.t_final = sc.t_final;
  pb.integrator.rtol = o.rtol;
  pb.integrator.atol = o.atol;
  pb.integrator.output_dt = o.output_dt;
  pb.integrator.max_steps = o.max_steps;
  pb.integrator.interrupt = o.interrupt;
  const SimulationResult res = simulate(pb);
  out.status = res.stats.status;
  out.message = res.stats.message;
  out.t_reached = res.stats.t_end;
  out.steps = res.stats.steps_accepted;
  const Trajectory& tr = res.traj;
  out.samples = long(tr.t.size());
  out.torque_peak = tr.torque_peak_all_steps;

  const std::vector<double> ylin =
      linear_response(pb.controller.gains.k, pb.controller.gains.k_g, bound.z0, sc.reference, tr.t);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    out.y_inf = std::max(out.y_inf, std::abs(tr.x[i][0]));
    out.y_lin_inf = std::max(out.y_lin_inf, std::abs(ylin[i]));
    out.deviation_inf = std::max(out.deviation_inf, std::abs(tr.x[i][0] - ylin[i]));
  }
  const SigmaAlongTrajectory sa = sigma_along_trajectory(pb, tr);
  out.sigma_measured_sup = sa.sup_abs;
  out.sigma_measured_norm_sup = sa.sup_norm;
  out.sigma_mismatch_derived = sa.mismatch_derived;
  out.sigma_mismatch_paper = sa.mismatch_paper;
  out.sigma_scale = sa.sigma_scale;
  out.zdot_scale = sa.zdot_scale;
  out.theta_min = sa.theta_min;
  out.theta_max = sa.theta_max;
  for (int i = 1; i < 4; ++i) out.bound_deviation_posterior += bound.l1_H[i] * sa.sup_abs[i];

  out.bound_deviation = bound.deviation_bound;
  out.bound_output = bound.output_bound;
  out.paper_22 = bound.paper_bound_22;
  out.paper_22_abs_sigma = bound.paper_bound_22_abs_sigma;
  out.ratio_deviation = bound.deviation_bound > 0 ? out.deviation_inf / bound.deviation_bound : 0;
  out.ratio_output = bound.output_bound > 0 ? out.y_inf / bound.output_bound : 0;
  auto exceeds = [&](double sim, double b) {
    return sim > b * (1.0 + o.violation_rel) + o.violation_abs;
  };
  if (bound.applicable && out.samples > 0) {
    out.violates_deviation = exceeds(out.deviation_inf, bound.deviation_bound);
    out.violates_output = exceeds(out.y_inf, bound.output_bound);
    out.violates_paper_22 = exceeds(out.y_inf, bound.paper_bound_22);
    out.violates_paper_22_abs = exceeds(out.y_inf, bound.paper_bound_22_abs_sigma);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return out;
}

ScenarioSetResult run_scenario_set(const std::vector<VerificationScenario>& scenarios,
                                   const ScenarioSimOptions& o, int workers,
                                   const std::function<void(int, int)>& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  ScenarioSetResult R;
  R.scenarios = scenarios;
  const size_t n = scenarios.size();
  R.bounds.resize(n);
  R.outcomes.resize(n);
  // Ingredients once per (plant, ϱ) and per pole set, each into its own slot; then each
  // scenario's bound and run into its own (model/parallel.hpp); progress one call at a time.
  std::map<std::pair<std::string, double>, SofteningIngredients> soft;
  std::map<std::string, ClosedLoopNorms> norms;
  std::vector<const VerificationScenario*> soft_of, norms_of;  // the first with each key
  for (const auto& sc : scenarios) {
    const auto key = std::make_pair(sc.plant_name, sc.rho);
    if (soft.emplace(key, SofteningIngredients{}).second) soft_of.push_back(&sc);
    if (norms.emplace(sc.pole_set, ClosedLoopNorms{}).second) norms_of.push_back(&sc);
  }
  parallel_for(
      soft_of.size() + norms_of.size(),
      [&](size_t j) {
        if (j < soft_of.size()) {
          const VerificationScenario& sc = *soft_of[j];
          soft.at({sc.plant_name, sc.rho}) = softening_ingredients(sc.plant, sc.rho);
        } else {
          const VerificationScenario& sc = *norms_of[j - soft_of.size()];
          norms.at(sc.pole_set) = closed_loop_norms(sc.gains.k);
        }
      },
      workers);
  std::atomic<int> done{0};
  std::mutex mu;
  parallel_for(
      n,
      [&](size_t i) {
        const auto& sc = scenarios[i];
        ControllerSpec spec;
        spec.type = ControllerType::fl;
        spec.rho = sc.rho;
        spec.poles = sc.poles;
        spec.gains = sc.gains;
        const double r_inf = reference_sup_norm(sc.reference, sc.t_final);
        R.bounds[i] = combine_bound(sc.plant, spec, soft.at({sc.plant_name, sc.rho}),
                                    norms.at(sc.pole_set), sc.x0, r_inf);
        if (o.interrupt && o.interrupt->load()) {
          R.outcomes[i].id = scenarios[i].id;
          R.outcomes[i].status = Status::interrupted;
          return;
        }
        R.outcomes[i] = run_scenario(scenarios[i], R.bounds[i], o);
        const int d = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(mu);
          progress(d, int(n));
        }
      },
      workers);
  R.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return R;
}

}  // namespace gts
