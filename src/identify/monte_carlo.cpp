#include "identify/monte_carlo.hpp"

#include <algorithm>
#include <mutex>

#include "model/parallel.hpp"

namespace gts {

std::vector<MonteCarloRun> identify_monte_carlo(
    int seeds, const std::function<ExperimentLog(int)>& log_of_seed, const IdentifyOptions& opt,
    const std::function<void(const MonteCarloRun&)>& on_seed) {
  const auto raised = [&] { return opt.interrupt && opt.interrupt->load(); };
  // The seeds on the cores (model/parallel.hpp), each fit into its own slot; a seed not
  // started before the interrupt stays empty.
  const size_t n = size_t(std::max(0, seeds));
  std::vector<MonteCarloRun> slots(n);
  std::vector<char> ran(n, 0);
  std::mutex mu;
  IdentifyOptions o = opt;  // its progress lines from the seeds' threads, one at a time
  if (o.progress)
    o.progress = [&mu, inner = opt.progress](const std::string& line) {
      std::lock_guard<std::mutex> lock(mu);
      inner(line);
    };
  parallel_for(n, [&](size_t i) {
    if (raised()) return;
    MonteCarloRun& run = slots[i];
    run.seed = (unsigned long)(i + 1);
    run.result = identify({log_of_seed(int(i + 1))}, o);
    ran[i] = 1;
    if (on_seed) {
      std::lock_guard<std::mutex> lock(mu);
      on_seed(run);
    }
  });
  // In seed order, up to the first seed that did not run or was cut short (as a serial loop
  // stops there).
  std::vector<MonteCarloRun> runs;
  for (size_t i = 0; i < n; ++i) {
    if (!ran[i] || slots[i].result.status == Status::interrupted) break;
    runs.push_back(std::move(slots[i]));
  }
  return runs;
}

}  // namespace gts
