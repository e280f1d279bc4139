#include "cli/interrupt.hpp"

#include <signal.h>
#include <time.h>

#include "model/process_map.hpp"

namespace gts::cli {

namespace {

std::atomic<bool> g_interrupt{false};
std::atomic<long long> g_first_ns{0};  // when the first signal came (CLOCK_MONOTONIC)
static_assert(std::atomic<long long>::is_always_lock_free, "used in a signal handler");
struct sigaction g_prev_int, g_prev_term;

// A repeat this soon after the first signal is the same request delivered twice: timeout(1)
// signals its child and then the child's process group, and init systems do the like.
constexpr long long kRepeatWindowNs = 500'000'000;

extern "C" void on_interrupt(int sig) {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
  const long long now = ts.tv_sec * 1'000'000'000LL + ts.tv_nsec;
  if (!g_interrupt.exchange(true)) {
    g_first_ns.store(now);
    signal_process_tasks(sig);  // the Ipopt starts in processes of their own stop too
    return;
  }
  if (now - g_first_ns.load() < kRepeatWindowNs) return;
  // A second request: terminate as the signal's default action would.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  raise(sig);
}

}  // namespace

InterruptScope::InterruptScope() {
  g_interrupt.store(false);
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, &g_prev_int);
  sigaction(SIGTERM, &sa, &g_prev_term);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_prev_int, nullptr);
  sigaction(SIGTERM, &g_prev_term, nullptr);
}

const std::atomic<bool>* InterruptScope::flag() { return &g_interrupt; }
bool InterruptScope::raised() { return g_interrupt.load(); }

}  // namespace gts::cli
