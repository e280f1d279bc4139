#pragma once
// value_of(x): the plain double behind a scalar (double itself, or the .a of a dual
// number such as ceres::Jet), for decisions that must not carry derivatives.
namespace gts {
inline double value_of(double x) { return x; }
template <class T>
double value_of(const T& x) {
  return value_of(x.a);
}
}  // namespace gts
