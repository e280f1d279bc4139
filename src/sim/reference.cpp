#include "sim/reference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace gts {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
}  // namespace

const char* to_string(Reference::Type t) {
  switch (t) {
    case Reference::Type::step:
      return "step";
    case Reference::Type::square:
      return "square";
    case Reference::Type::sine:
      return "sine";
    case Reference::Type::ramp:
      return "ramp";
    case Reference::Type::pwl:
      return "pwl";
  }
  return "?";
}

double Reference::evaluate(double t) const {
  switch (type) {
    case Type::step:
      return t < time ? initial : value;
    case Type::square: {
      if (t < time) return offset + amplitude;
      const double phase_in = std::fmod(t - time, period) / period;
      return offset + (phase_in < 0.5 ? amplitude : -amplitude);
    }
    case Type::sine:
      return offset + amplitude * std::sin(2 * kPi * frequency * (t - time) + phase);
    case Type::ramp:
      return offset + slope * std::max(0.0, t - time);
    case Type::pwl: {
      if (pwl_t.empty()) return 0.0;
      if (t <= pwl_t.front()) return pwl_r.front();
      if (t >= pwl_t.back()) return pwl_r.back();
      const auto it = std::upper_bound(pwl_t.begin(), pwl_t.end(), t);
      const size_t i = size_t(it - pwl_t.begin()) - 1;
      const double w = (t - pwl_t[i]) / (pwl_t[i + 1] - pwl_t[i]);
      return pwl_r[i] + w * (pwl_r[i + 1] - pwl_r[i]);
    }
  }
  return 0.0;
}

double Reference::evaluate_left_limit(double t) const {
  switch (type) {
    case Type::step:
      return t <= time ? initial : value;
    case Type::square: {
      if (t <= time) return offset + amplitude;
      // t in (time + n·P/2, time + (n+1)·P/2]: level n (even: high).
      const double n = std::ceil((t - time) / (0.5 * period)) - 1.0;
      return offset + (std::fmod(n, 2.0) == 0.0 ? amplitude : -amplitude);
    }
    default:
      return (*this)(t);
  }
}

double Reference::next_breakpoint(double t) const {
  switch (type) {
    case Type::step:
      return (t < time && time > 0) ? time : kInf;
    case Type::square: {
      if (t < time) return time;
      // The first edge time + n·half strictly after t. No fudge in the floor: a fudge
      // skipped an edge lying within 1e-12·half after t (e.g. after an event located just
      // before the edge). Both roundings of (t - time)/half are corrected instead.
      const double half = 0.5 * period;
      const double n = std::floor((t - time) / half) + 1.0;
      double tb = time + n * half;
      if (tb - half > t) tb -= half;  // quotient rounded up onto an integer
      if (tb <= t) tb += half;        // t on an edge, or quotient rounded down
      return tb;
    }
    case Type::sine:
      return kInf;
    case Type::ramp:
      return t < time ? time : kInf;
    case Type::pwl: {
      const auto it = std::upper_bound(pwl_t.begin(), pwl_t.end(), t);
      return it == pwl_t.end() ? kInf : *it;
    }
  }
  return kInf;
}

bool Reference::constant_after(double t0) const {
  switch (type) {
    case Type::step:
      return true;
    case Type::ramp:
      return slope == 0.0;
    case Type::pwl: {
      for (size_t i = 1; i < pwl_t.size(); ++i)
        if (pwl_t[i] > t0 && pwl_r[i] != pwl_r[i - 1]) return false;
      return true;
    }
    default:
      return amplitude == 0.0;
  }
}

void Reference::validate(const std::string& where) const {
  auto fail = [&](const std::string& key, double v, const char* rule) {
    std::ostringstream os;
    os.precision(17);
    os << where << "." << key << " = " << v << ": " << rule;
    throw InputError(os.str());
  };
  const std::pair<const char*, double> finite[] = {
      {"value", value},         {"initial", initial}, {"time", time},
      {"amplitude", amplitude}, {"period", period},   {"frequency", frequency},
      {"phase", phase},         {"offset", offset},   {"slope", slope}};
  for (const auto& [k, v] : finite)
    if (!std::isfinite(v)) fail(k, v, "must be finite");
  if (time < 0) fail("time", time, "must be ≥ 0 s");
  if (type == Type::square && period <= 0) fail("period", period, "must be > 0 s");
  if (type == Type::sine && frequency < 0) fail("frequency", frequency, "must be ≥ 0 Hz");
  if (type == Type::pwl) {
    if (pwl_t.size() < 2)
      throw InputError(where + ": piecewise-linear reference needs ≥ 2 rows" +
                       (source.empty() ? "" : " in " + source));
    for (size_t i = 0; i < pwl_t.size(); ++i) {
      if (!std::isfinite(pwl_t[i]) || !std::isfinite(pwl_r[i])) {
        std::ostringstream os;
        os << source << ": row " << i + 1 << ": non-finite value";
        throw InputError(os.str());
      }
      if (i > 0 && !(pwl_t[i] > pwl_t[i - 1])) {
        std::ostringstream os;
        os.precision(17);
        os << source << ": row " << i + 1 << ": t = " << pwl_t[i]
           << " is not greater than the previous t = " << pwl_t[i - 1];
        throw InputError(os.str());
      }
    }
  }
}

}  // namespace gts
