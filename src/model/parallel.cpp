#include "model/parallel.hpp"

#include <algorithm>
#include <atomic>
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
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  try {
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  } catch (...) {
    // No more threads to be had: the ones started and this one do the work.
  }
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gts
