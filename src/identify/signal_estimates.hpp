#pragma once
// Simple estimates from raw log columns, used to start the fit: noise levels from high-order
// differences and derivatives from local polynomial regression (Savitzky–Golay style).
#include <vector>

namespace gts {

// Standard deviation of white noise on a smooth signal from its third differences
// d_k = y_{k+2} − 3y_{k+1} + 3y_k − y_{k−1} (var d = 20σ² for white noise, while a smooth
// signal contributes h³·y‴): σ = sqrt(trimmed mean of d²/20), the largest 2 % of |d|
// dropped (jumps of the signal, e.g. reference edges in a torque command).
double difference_noise_std(const std::vector<double>& y);

// Noise of a logged torque, additive and multiplicative: std at torque τ is
// sqrt(abs² + rel²·τ²) (the sensor model of `gts simulate --log`, io/sensor.hpp).
struct TorqueNoise {
  double abs = 0.0;  // [N·m]
  double rel = 0.0;  // [-]
  double variance(double tau) const { return abs * abs + rel * rel * tau * tau; }
};

// Both parts from the third differences d_k of the log (E d_k² = 20 abs² + rel² Σ c_j² τ_j²,
// c = (−1, 3, −3, 1), for a torque that is smooth at the sample rate): least squares of d_k²
// on (20, Σ c_j² τ_j²), the largest 2 % of d_k² dropped (torque jumps), non-negative parts.
TorqueNoise torque_noise_model(const std::vector<double>& tau);

// First and second derivatives at every sample by a least-squares quadratic over the
// window of samples k−w … k+w (shrunk at the ends), in the sample times t.
void local_derivatives(const std::vector<double>& t, const std::vector<double>& y, int w,
                       std::vector<double>* dy, std::vector<double>* d2y);

}  // namespace gts
