#include "cli/interrupt.hpp"

#include <signal.h>

namespace gts::cli {

namespace {

std::atomic<bool> g_interrupt{false};
struct sigaction g_prev_int, g_prev_term;

extern "C" void on_interrupt(int) { g_interrupt.store(true); }

}  // namespace

InterruptScope::InterruptScope() {
  g_interrupt.store(false);
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // one-shot: the second signal gets the default action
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
