#include "model/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "model/errors.hpp"

namespace gts {

namespace {
std::atomic<int> g_default_workers{0};  // 0: not set, hardware_threads()
thread_local bool t_in_region = false;

// Marks the current thread as inside a parallel region for its lifetime.
class RegionScope {
 public:
  RegionScope() : was_(t_in_region) { t_in_region = true; }
  ~RegionScope() { t_in_region = was_; }
  RegionScope(const RegionScope&) = delete;
  RegionScope& operator=(const RegionScope&) = delete;

 private:
  bool was_;
};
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
    return pool;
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

}  // namespace

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& f, int workers) {
  if (n == 0) return;
  const int w = workers > 0 ? workers : default_workers();
  const std::size_t threads = std::min<std::size_t>(std::size_t(w), n);
  if (threads <= 1 || t_in_region) {
    // On this thread alone: a parallel_for inside f may still use the cores (one start's
    // scenarios), unless this thread is a worker of an outer one.
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> failed_at{n};  // lowest index that threw so far
  std::mutex mu;
  std::exception_ptr error;
  std::size_t error_index = n;
  auto work = [&]() {
    RegionScope scope;
    for (std::size_t i = next++; i < n && i < failed_at.load(); i = next++) {
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
          failed_at.store(i);
        }
      }
    }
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
  if (error) std::rethrow_exception(error);
}

}  // namespace gts
