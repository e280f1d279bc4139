#pragma once
// The three kinds of failure (DESIGN.md): bad user input is an InputError (CLI exit 2);
// broken invariants are asserts; algorithm outcomes are Status values in summaries.
#include <stdexcept>
#include <string>

namespace gts {

// Bad user input: the message names the file, key or row, and the value.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// Outcome of an algorithm run (simulation, tuning, identification).
enum class Status {
  ok,
  step_size_underflow,  // adaptive step fell below h_min
  max_steps_exceeded,   // step budget used up before t_final
  non_finite_state,     // NaN/inf appeared in the state
  controller_singular,  // FL law: iota so small that tau is not representable
  not_converged,
  infeasible,
  not_identifiable,
  interrupted,
  diverged,  // the state left the physical range (|theta| > 1e9 rad, |omega| > 1e5 rad/s)
  failed,    // the algorithm could not proceed (e.g. a fit's cost turned non-finite)
};

const char* to_string(Status s);

}  // namespace gts
