#pragma once
// parallel_for: the one way gts uses more than one core (issue 15, goal 6). It lives in
// model/, the lowest layer, because every layer that parallelises (analysis: verify's
// scenarios and claims; tune: the scenarios of a design, the multistarts, the Pareto sweeps;
// identify: the Monte Carlo seeds) links model/, and the utility needs nothing but the
// standard library (std::thread; no TBB: a loop over independent slots with a fixed-order
// reduction after it is all gts needs, and nesting is handled below).
//
// Determinism is the caller's contract, and the reason results are bit-identical whatever
// the thread count: task i writes only its own slot i, shares no RNG and no "best so far",
// and whatever combines the slots runs after parallel_for returns, in index order.
//
// Nesting: a parallel_for called from inside a task of another one runs on the calling thread,
// joined only by threads of the outer one that have run out of its tasks (so a tune's
// multistarts on two threads evaluate each design's scenarios on the start's own thread while
// both starts run, nothing oversubscribes the cores, and the slowest start's finite-difference
// Hessian gets the core the finished starts left). One level deep: a parallel_for inside such
// an inner task is serial.
//
// In a task of process_map (model/process_map.hpp, the tune's Ipopt multistarts in processes of
// their own) a parallel_for runs on this process's thread and on the cores of the map's
// processes that have run out of tasks, if it can claim any, with a pool of this process's own.
#include <cstddef>
#include <functional>

namespace gts {

// std::thread::hardware_concurrency(), at least 1.
int hardware_threads();

// The process-wide worker count used when parallel_for is given none (0): initially
// hardware_threads(); gts tune/identify/verify set it from --workers. Throws InputError
// unless 1 ≤ n ≤ 1024.
int default_workers();
void set_default_workers(int n);

// True on a thread running a task of parallel_for (its inner parallel_for is not spread over idle
// cores of its own; see "Nesting").
bool in_parallel_region();

// Runs f(i) for every i in [0, n), each exactly once, on up to `workers` threads (0: the
// default above; the calling thread is one of them), handing out indices in increasing
// order. Serial when workers or n is 1 (a serial one leaves the cores to the parallel_for
// calls inside its tasks); inside another parallel_for see "Nesting" above. When tasks throw,
// the exception of the lowest index is rethrown after every started task has finished
// (indices above a failed one may be skipped), as a serial loop would throw it.
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& f, int workers = 0);

}  // namespace gts
