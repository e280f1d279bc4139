#include "identify/monte_carlo.hpp"

namespace gts {

std::vector<MonteCarloRun> identify_monte_carlo(
    int seeds, const std::function<ExperimentLog(int)>& log_of_seed, const IdentifyOptions& opt,
    const std::function<void(const MonteCarloRun&)>& on_seed) {
  std::vector<MonteCarloRun> runs;
  const auto raised = [&] { return opt.interrupt && opt.interrupt->load(); };
  for (int s = 1; s <= seeds && !raised(); ++s) {
    MonteCarloRun run;
    run.seed = (unsigned long)s;
    run.result = identify({log_of_seed(s)}, opt);
    if (on_seed) on_seed(run);
    if (run.result.status == Status::interrupted) break;  // a seed cut short is not kept
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace gts
