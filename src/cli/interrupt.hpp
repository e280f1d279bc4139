#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a long command: the first one sets a flag that the
// computation polls (tune's solvers, identify's Levenberg–Marquardt iterations, the
// integrators, verify's and reproduce's runs), so the command stops within about a second,
// writes what is done with status `interrupted` and exits 3. A second signal more than half
// a second after the first terminates the process as usual; one sooner is the same request
// delivered twice (timeout(1) signals the child and then its process group) and is ignored.
#include <atomic>

namespace gts::cli {

class InterruptScope {
 public:
  InterruptScope();   // installs the handlers and clears the flag
  ~InterruptScope();  // restores the previous handlers
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  static const std::atomic<bool>* flag();
  static bool raised();
};

}  // namespace gts::cli
