#pragma once
// value_of(x): the plain double behind a scalar (double itself, or the .a of a dual
// number such as ceres::Jet), for decisions that must not carry derivatives.
namespace gts {
inline double value_of(double x) { return x; }
template <class T>
double value_of(const T& x) {
  return value_of(x.a);
}

// is_exact_zero(x): x is 0 with all its derivatives (a double 0, a Jet 0 with zero dual part),
// so a term multiplied by x may be skipped without changing a value or a derivative.
inline bool is_exact_zero(double x) { return x == 0.0; }
template <class T>
bool is_exact_zero(const T& x) {
  if (!is_exact_zero(x.a)) return false;
  for (int i = 0; i < int(x.v.size()); ++i)
    if (!is_exact_zero(x.v[i])) return false;
  return true;
}
}  // namespace gts
