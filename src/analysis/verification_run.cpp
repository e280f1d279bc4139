#include "analysis/verification_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

#include "analysis/linear_response.hpp"
#include "analysis/theorem4_bounds.hpp"
#include "model/parallel.hpp"

namespace gts {

std::vector<VerificationScenario> design_scenarios(const VerifyInputs& in, int random_states,
                                                   std::uint64_t seed) {
  std::vector<VerificationScenario> out;
  std::mt19937_64 rng(seed);
  std::vector<std::pair<std::string, PlantState<double>>> x0s{{"problem", in.x0}};
  for (int k = 0; k < random_states; ++k)
    x0s.push_back({"random" + std::to_string(k), random_initial_state(rng, in.plant.N0)});
  std::vector<std::tuple<std::string, Reference, double>> refs;
  if (piecewise_constant(in.reference)) refs.push_back({"problem", in.reference, in.t_final});
  refs.push_back({"step", scenario_step_reference(), 15.0});
  refs.push_back({"square", scenario_square_reference(), 20.0});
  int id = 0;
  for (const auto& [xn, x0] : x0s)
    for (const auto& [rn, r, T] : refs) {
      VerificationScenario sc;
      sc.id = id++;
      sc.plant_name = "design";
      sc.plant = in.plant;
      sc.pole_set = "design";
      sc.poles = in.design.poles;
      sc.gains = in.design.gains;
      sc.rho = in.design.rho;
      sc.x0_name = xn;
      sc.x0 = x0;
      sc.reference_name = rn;
      sc.reference = r;
      sc.t_final = T;
      out.push_back(sc);
    }
  return out;
}

std::vector<VerificationScenario> scenario_subset(const std::vector<VerificationScenario>& all,
                                                  int n, std::uint64_t seed) {
  if (n <= 0 || size_t(n) >= all.size()) return all;
  std::vector<size_t> idx(all.size());
  std::iota(idx.begin(), idx.end(), size_t(0));
  std::mt19937_64 rng(seed);
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(size_t(n));
  std::sort(idx.begin(), idx.end());
  std::vector<VerificationScenario> out;
  for (size_t i : idx) out.push_back(all[i]);
  return out;
}

namespace {
// Runs one scenario set, logging progress at most every 2 s.
ScenarioSetResult run_set(const std::vector<VerificationScenario>& sc, const VerifyOptions& o,
                          const std::string& what) {
  auto last = std::chrono::steady_clock::now();
  const auto start = last;
  auto progress = [&](int done, int total) {
    if (!o.log) return;
    const auto now = std::chrono::steady_clock::now();
    if (done == total || std::chrono::duration<double>(now - last).count() > 2.0) {
      last = now;
      std::ostringstream os;
      os.precision(3);
      os << what << ": " << done << "/" << total << " scenarios ("
         << std::chrono::duration<double>(now - start).count() << " s)";
      o.log(os.str());
    }
  };
  return run_scenario_set(sc, o.sim, o.workers, progress);
}
}  // namespace

VerificationReport run_verification(const VerifyInputs& in, const VerifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  VerificationReport rep;
  auto log = [&](const std::string& s) {
    if (o.log) o.log(s);
  };
  // ϱ grid of the sweeps: log-spaced 1 … 1e4 plus the design's ϱ.
  std::vector<double> grid;
  for (int i = 0; i < in.n_rho_sweep; ++i)
    grid.push_back(std::pow(10.0, 4.0 * double(i) / double(std::max(1, in.n_rho_sweep - 1))));
  grid.push_back(in.design.rho);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end(),
                         [](double a, double b) { return std::abs(a - b) <= 1e-12 * b; }),
             grid.end());

  const double r_inf = reference_sup_norm(in.reference, in.t_final);
  rep.design_bound = evaluate_bound(in.plant, in.design, in.x0, r_inf);

  const auto all = default_scenario_set(o.set);
  const auto chosen = scenario_subset(all, o.max_scenarios, o.subset_seed);
  log("scenario set: " + std::to_string(chosen.size()) + " of " + std::to_string(all.size()) +
      " scenarios, " + std::to_string(o.workers > 0 ? o.workers : default_workers()) + " workers");
  auto interrupted = [&] { return o.interrupt && o.interrupt->load(); };
  rep.scenarios = run_set(chosen, o, "scenario set");
  if (interrupted()) {
    rep.interrupted = true;
    return rep;
  }
  if (rep.design_bound.applicable) {
    const auto ds = design_scenarios(in, o.design_random_states, o.set.seed + 17);
    log("design: " + std::to_string(ds.size()) + " scenarios");
    rep.design_set = run_set(ds, o, "design scenarios");
  }
  if (interrupted()) {
    rep.interrupted = true;
    return rep;
  }
  ClaimContext ctx{in, rep.scenarios, rep.design_set, grid};
  // The five groups of claims side by side (model/parallel.hpp), each into its own rows and
  // tables, appended in this order.
  using ClaimGroup = void (*)(const ClaimContext&, std::vector<ClaimRow>&, std::vector<DataTable>&);
  const std::vector<std::pair<const char*, ClaimGroup>> groups{
      {"claims 1-3: softening error, iota range, Theorem 3", claims_deadzone},
      {"claims 4-6: linearisation, sigma of (18), Lemma 1", claims_linearisation},
      {"claim 7: Theorem 4", claims_theorem4},
      {"claim 8: steady state against rho", claims_steady_state},
      {"claim 8.6: the design at rest, hunting runs", claims_at_rest}};
  std::string names;
  for (const auto& g : groups) names += std::string(names.empty() ? "" : "; ") + g.first;
  log(names);
  std::vector<std::vector<ClaimRow>> rows(groups.size());
  std::vector<std::vector<DataTable>> tables(groups.size());
  parallel_for(
      groups.size(), [&](size_t k) { groups[k].second(ctx, rows[k], tables[k]); }, o.workers);
  for (size_t k = 0; k < groups.size(); ++k) {
    rep.rows.insert(rep.rows.end(), rows[k].begin(), rows[k].end());
    rep.tables.insert(rep.tables.end(), tables[k].begin(), tables[k].end());
  }
  for (const auto& r : rep.rows)
    if (r.must_hold) {
      ++rep.must_hold;
      if (!r.passed) ++rep.must_hold_failed;
    }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace gts
