#pragma once
// Reference signals r(t): step, square wave, sine, ramp, piecewise-linear (from CSV).
#include <limits>
#include <string>
#include <vector>

namespace gts {

struct Reference {
  enum class Type { step, square, sine, ramp, pwl };
  Type type = Type::step;
  // step: r = initial for t < time, value after.
  double value = 2.0;    // step level                               [rad]
  double initial = 0.0;  // step level before `time`                 [rad]
  double time = 0.0;     // step time (0: r = value from the start)  [s]
  // square: r = offset ± amplitude, starting high at `time`, period `period`.
  // sine:   r = offset + amplitude sin(2π frequency (t - time) + phase).
  // ramp:   r = offset + slope·max(0, t - time).
  double amplitude = 2.0;  // [rad]
  double period = 10.0;    // [s]
  double frequency = 0.1;  // [Hz]
  double phase = 0.0;      // [rad]
  double offset = 0.0;     // [rad]
  double slope = 0.1;      // [rad/s]
  // pwl: breakpoints (t_i, r_i), t strictly increasing; held constant outside.
  std::vector<double> pwl_t, pwl_r;
  std::string source;  // file the pwl came from (for messages)

  // The step inline (the closed loop's right-hand side asks at every stage), the rest in
  // reference.cpp.
  double operator()(double t) const {
    return type == Type::step ? (t < time ? initial : value) : evaluate(t);
  }
  // Left limit r(t⁻): differs from r(t) only at a jump (step, square-wave edges).
  double left_limit(double t) const {
    return type == Type::step ? (t <= time ? initial : value) : evaluate_left_limit(t);
  }
  // First time > t at which r or its derivative jumps (integrators stop there), or +inf.
  double next_breakpoint(double t) const;
  // True when r is constant for all t ≥ t0 (step metrics are defined then).
  bool constant_after(double t0) const;
  double evaluate(double t) const;             // r(t), any type
  double evaluate_left_limit(double t) const;  // r(t⁻), any type
  // Throws InputError naming `where` for non-finite or non-physical settings.
  void validate(const std::string& where) const;
};

const char* to_string(Reference::Type t);

}  // namespace gts
