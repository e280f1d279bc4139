#include "analysis/hunting_check.hpp"

#include <algorithm>
#include <random>

#include "analysis/metrics.hpp"
#include "model/parallel.hpp"

namespace gts {

int HuntingCheck::not_at_rest() const {
  return int(
      std::count_if(runs.begin(), runs.end(), [](const HuntingRun& r) { return !r.at_rest; }));
}

int HuntingCheck::limit_cycles() const {
  return int(
      std::count_if(runs.begin(), runs.end(), [](const HuntingRun& r) { return r.limit_cycle; }));
}

std::vector<HuntingStart> hunting_starts(const SimulationProblem& pb, int random,
                                         std::uint64_t seed) {
  const PlantParams& p = pb.plant;
  const double r = pb.reference.value, N0 = p.N0, g = p.alpha_l + p.alpha_r;
  auto at = [&](double y, double wl, double theta, double wm) {
    return PlantState<double>(y, wl, theta + N0 * y, wm);
  };
  std::vector<HuntingStart> s = {{"x0", pb.x0},
                                 {"rest at 0", PlantState<double>(0.0, 0.0, 0.0, 0.0)},
                                 {"r - 0.1 at rest", at(r - 0.1, 0.0, 0.0, 0.0)},
                                 {"r + 0.1 moving back", at(r + 0.1, -0.5, 0.0, -1.0)},
                                 {"r - 0.01 at rest", at(r - 0.01, 0.0, 0.0, 0.0)},
                                 {"r, past the right flank", at(r, 0.0, p.alpha_r + g, 0.0)},
                                 {"r, past the left flank", at(r, 0.0, -p.alpha_l - g, 0.0)}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < random; ++i) {
    const double y = r + 0.2 * U(rng), wl = 0.5 * U(rng);
    const double theta = 0.5 * (p.alpha_r - p.alpha_l) + (0.5 * g + g) * U(rng);
    const double wm = 2.0 * U(rng);
    s.push_back({"random " + std::to_string(i + 1), at(y, wl, theta, wm)});
  }
  return s;
}

HuntingCheck hunting_check(const SimulationProblem& pb, const std::vector<HuntingStart>& starts,
                           const HuntingCheckOptions& o) {
  HuntingCheck hc;
  hc.options = o;
  // The long runs on the cores (model/parallel.hpp), each into its own slot.
  hc.runs.resize(starts.size());
  parallel_for(starts.size(), [&](size_t k) {
    const HuntingStart& st = starts[k];
    SimulationProblem q = pb;
    q.x0 = st.x0;
    q.t_final = o.t_final;
    q.integrator.output_dt = o.output_dt;
    const SimulationResult res = simulate(q);
    HuntingRun run;
    run.start = st;
    run.status = res.stats.status;
    const Trajectory& tr = res.traj;
    if (run.status == Status::ok && !tr.t.empty()) {
      double lo = tr.x.back()[0], hi = lo;
      for (size_t i = 0; i < tr.t.size(); ++i)
        if (tr.t[i] >= o.t_final - o.tail) {
          lo = std::min(lo, tr.x[i][0]);
          hi = std::max(hi, tr.x[i][0]);
        }
      run.tail_motion = hi - lo;
      run.final_error = q.reference.value - tr.x.back()[0];
      run.limit_cycle = detect_limit_cycle(tr, q.plant.N0, o.tail / o.t_final, o.tol).detected;
    }
    run.at_rest = run.status == Status::ok && run.tail_motion <= o.tol && !run.limit_cycle;
    hc.runs[k] = run;
  });
  return hc;
}

}  // namespace gts
