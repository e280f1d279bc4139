#include "model/parallel.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "model/errors.hpp"
#include "model/process_map.hpp"

namespace gts {

namespace {
std::atomic<int> g_default_workers{0};  // 0: not set, hardware_threads()

// One loop's indices [0, n), handed out in increasing order to whichever threads work on it;
// the exception of the lowest index that threw is kept, and indices above it may be skipped.
class IndexLoop {
 public:
  IndexLoop(std::size_t n, const std::function<void(std::size_t)>& f)
      : n_(n), f_(f), failed_at_(n), error_index_(n) {}
  // Takes indices until none is left (any number of threads at once).
  void work() {
    for (std::size_t i = next_++; i < n_ && i < failed_at_.load(); i = next_++) {
      try {
        f_(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu_);
        if (i < error_index_) {
          error_index_ = i;
          error_ = std::current_exception();
          failed_at_.store(i);
        }
      }
    }
  }
  bool has_work() const { return next_.load() < std::min(n_, failed_at_.load()); }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }
  int helpers = 0;  // threads other than the owner inside work() (guarded by the Region's mutex)

 private:
  const std::size_t n_;
  const std::function<void(std::size_t)>& f_;
  std::atomic<std::size_t> next_{0};
  std::atomic<std::size_t> failed_at_;  // lowest index that threw so far
  std::mutex mu_;
  std::exception_ptr error_;
  std::size_t error_index_;
};

// A parallel_for running on several threads. A thread that runs out of the region's indices
// stays on as a helper until every thread has: it takes indices of the inner loops (parallel_for
// calls inside the tasks still running) so that one long last task — a multistart's slowest
// start — does not leave a core idle while its own loops (the 2n gradient runs of a
// finite-difference Hessian) could use it. Each index writes only its own slot (the callers'
// contract), so where an index runs does not change the result.
struct Region {
  std::mutex mu;
  std::condition_variable cv;
  std::size_t working = 0;       // threads still taking the region's own indices
  std::vector<IndexLoop*> open;  // inner loops that accept helpers
};

thread_local bool t_in_region = false;
thread_local Region* t_region = nullptr;  // the region whose task this thread runs
thread_local bool t_in_inner = false;     // running an inner loop's task: deeper loops serial

// Marks the current thread as working in `region` (null: an inner loop's task) for its
// lifetime.
class RegionScope {
 public:
  explicit RegionScope(Region* region)
      : was_in_(t_in_region), was_region_(t_region), was_inner_(t_in_inner) {
    t_in_region = true;
    if (region) {
      t_region = region;
      t_in_inner = false;
    } else {
      t_in_inner = true;
    }
  }
  ~RegionScope() {
    t_in_region = was_in_;
    t_region = was_region_;
    t_in_inner = was_inner_;
  }
  RegionScope(const RegionScope&) = delete;
  RegionScope& operator=(const RegionScope&) = delete;

 private:
  bool was_in_;
  Region* was_region_;
  bool was_inner_;
};

// After its last index of the region: helps the open inner loops until no thread of the region
// has a task left (then no inner loop can open any more).
void help_until_done(Region& r) {
  std::unique_lock<std::mutex> lock(r.mu);
  if (--r.working == 0) {
    r.cv.notify_all();
    return;
  }
  while (true) {
    IndexLoop* loop = nullptr;
    r.cv.wait(lock, [&] {
      for (IndexLoop* l : r.open)
        if (l->has_work()) {
          loop = l;
          return true;
        }
      return r.working == 0;
    });
    if (!loop) return;
    ++loop->helpers;
    lock.unlock();
    {
      RegionScope inner(nullptr);
      loop->work();
    }
    lock.lock();
    if (--loop->helpers == 0) r.cv.notify_all();
  }
}

// A parallel_for inside a task of `r`: open to the region's idle threads, run by the calling
// thread too, closed once its indices are handed out and its helpers have left.
void run_helped(Region& r, std::size_t n, const std::function<void(std::size_t)>& f) {
  IndexLoop loop(n, f);
  {
    std::lock_guard<std::mutex> lock(r.mu);
    r.open.push_back(&loop);
  }
  r.cv.notify_all();
  {
    RegionScope inner(nullptr);
    loop.work();
  }
  {
    std::unique_lock<std::mutex> lock(r.mu);
    r.open.erase(std::find(r.open.begin(), r.open.end(), &loop));
    r.cv.wait(lock, [&] { return loop.helpers == 0; });
  }
  loop.rethrow();
}
}  // namespace

int hardware_threads() { return std::max(1, int(std::thread::hardware_concurrency())); }

int default_workers() {
  const int n = g_default_workers.load();
  return n > 0 ? n : hardware_threads();
}

void set_default_workers(int n) {
  if (n < 1 || n > 1024)
    throw InputError("workers = " + std::to_string(n) + ": must be in [1, 1024]");
  g_default_workers.store(n);
}

bool in_parallel_region() { return t_in_region; }

namespace {

// The process's worker threads, started on first use and kept (issue 15: starting threads per
// call cost a tune evaluation of 8 starts 10 % of its speed-up). One parallel_for uses them at
// a time; a second one running concurrently (another thread of the caller's, e.g. Python's)
// starts threads of its own, as before. Workers sleep on a condition variable between jobs.
class WorkerPool {
 public:
  static WorkerPool& instance() {
    static WorkerPool pool;
    static const pid_t owner = getpid();
    if (getpid() == owner) return pool;
    // A child of process_map (model/process_map.hpp): the copy above holds thread objects of
    // the parent's threads, which do not exist here, so the child starts a pool of its own
    // (never destroyed: the children end with _exit).
    static WorkerPool* own = new WorkerPool;
    return *own;
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }
  // Runs `work` on the calling thread and on `extra` workers; returns once every worker that
  // joined has left it. False (nothing run) when the pool is busy or cannot grow.
  bool run(std::size_t extra, const std::function<void()>& work) {
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy.owns_lock()) return false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      try {
        while (threads_.size() < extra) threads_.emplace_back([this] { loop(); });
      } catch (...) {
        if (threads_.size() < extra) return false;
      }
      job_ = &work;
      seats_ = extra;
      ++generation_;
    }
    wake_.notify_all();
    work();
    std::unique_lock<std::mutex> lock(mu_);
    seats_ = 0;  // a worker not yet awake no longer joins: the work is done
    done_.wait(lock, [this] { return running_ == 0; });
    job_ = nullptr;
    return true;
  }

 private:
  WorkerPool() = default;
  void loop() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mu_);
    while (true) {
      wake_.wait(lock, [&] { return stop_ || (generation_ != seen && seats_ > 0); });
      if (stop_) return;
      seen = generation_;
      --seats_;
      ++running_;
      const std::function<void()>* job = job_;
      lock.unlock();
      (*job)();
      lock.lock();
      if (--running_ == 0) done_.notify_all();
    }
  }
  std::mutex busy_;  // held by the parallel_for using the pool
  std::mutex mu_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  const std::function<void()>* job_ = nullptr;
  std::uint64_t generation_ = 0;
  std::size_t seats_ = 0, running_ = 0;
  bool stop_ = false;
};

// Cores claimed from the process_map whose tasks this thread runs, given back at the end.
class ClaimedCores {
 public:
  explicit ClaimedCores(int wanted) : n_(claim_idle_process_cores(wanted)) {}
  ~ClaimedCores() { release_idle_process_cores(n_); }
  ClaimedCores(const ClaimedCores&) = delete;
  ClaimedCores& operator=(const ClaimedCores&) = delete;
  int count() const { return n_; }

 private:
  int n_;
};

}  // namespace

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& f, int workers) {
  if (n == 0) return;
  const int w = workers > 0 ? workers : default_workers();
  std::size_t threads = std::min<std::size_t>(std::size_t(w), n);
  if (threads > 1 && t_in_region && t_region && !t_in_inner) {
    // Inside a task of a region on several threads: its idle threads may help.
    run_helped(*t_region, n, f);
    return;
  }
  // In a task of process_map (model/process_map.hpp) this process has one core of the map's,
  // and those of the map's processes that have run out of tasks, if any are left unclaimed.
  std::optional<ClaimedCores> claimed;
  if (threads > 1 && !t_in_region && in_process_map_tasks()) {
    claimed.emplace(int(threads) - 1);
    threads = 1 + std::size_t(claimed->count());
  }
  if (threads <= 1 || t_in_region) {
    // On this thread alone: a parallel_for inside f may still use the cores (one start's
    // scenarios), unless this thread is a worker of an outer one.
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  IndexLoop loop(n, f);
  Region region;
  auto work = [&]() {
    RegionScope scope(&region);
    {
      std::lock_guard<std::mutex> lock(region.mu);
      ++region.working;
    }
    loop.work();
    help_until_done(region);
  };
  const std::function<void()> job = work;
  if (!WorkerPool::instance().run(threads - 1, job)) {
    // The pool is in use by a concurrent parallel_for: threads of this call's own.
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    try {
      for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    } catch (...) {
      // No more threads to be had: the ones started and this one do the work.
    }
    work();
    for (auto& t : pool) t.join();
  }
  loop.rethrow();
}

}  // namespace gts
