#include "identify/bootstrap.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <random>

#include "model/parallel.hpp"

namespace gts {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// N(0, 1) and U[0, 1) from std::mt19937_64 (Box–Muller on 53-bit uniforms; the standard
// distributions are implementation-defined).
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return double(rng_() >> 11) * 0x1.0p-53; }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (double(rng_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

double quantise(double y, double q, double phase) {
  return q > 0 ? q * std::nearbyint((y + phase) / q) - phase : y;
}

// Linear interpolation between order statistics at probability p (sorted v).
double quantile(const std::vector<double>& v, double p) {
  const double x = p * double(v.size() - 1);
  const size_t i = size_t(std::floor(x));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - double(i)) * (v[i + 1] - v[i]);
}

}  // namespace

double encoder_quantum(const std::vector<double>& y) {
  std::vector<double> d;
  for (size_t k = 0; k + 1 < y.size(); ++k) {
    const double a = std::abs(y[k + 1] - y[k]);
    if (a > 1e-12 * (1.0 + std::abs(y[k]))) d.push_back(a);
  }
  if (d.size() < 10) return 0.0;
  const double q0 = *std::min_element(d.begin(), d.end());
  double sum_d = 0, sum_n = 0;
  size_t on_grid = 0;
  for (double a : d) {
    const double n = std::nearbyint(a / q0);
    if (std::abs(a / q0 - n) >= 0.01) continue;
    ++on_grid;
    sum_d += a;
    sum_n += n;
  }
  return double(on_grid) >= 0.95 * double(d.size()) ? sum_d / sum_n : 0.0;
}

BootstrapResult linearised_bootstrap(MultipleShooting& ms, const Eigen::MatrixXd& Jp,
                                     const Eigen::MatrixXd& Sinv, const std::vector<int>& keep,
                                     const std::vector<BootstrapLogNoise>& noise, int samples,
                                     std::uint64_t seed, int workers) {
  const int P = ms.num_free();
  const int nseg = ms.num_segments();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BootstrapResult out;
  out.samples = samples;
  out.covariance = Eigen::MatrixXd::Constant(P, P, nan);
  out.lower_offset = out.upper_offset = Eigen::VectorXd::Constant(P, nan);
  SegmentContext ctx = ms.context();
  ctx.loss = LossType::none;
  const double* theta = ms.theta().data();
  const double delta = assemble_params<double>(ctx, theta).delta;

  // Per segment: its first row, its log's noise, the model's outputs and residuals at the
  // estimate under the logged torque.
  std::vector<long> row0(static_cast<size_t>(nseg));
  std::vector<int> which(static_cast<size_t>(nseg), -1);
  std::vector<std::vector<double>> out0(static_cast<size_t>(nseg)), res0(static_cast<size_t>(nseg));
  long m = 0;
  for (int s = 0; s < nseg; ++s) {
    const SegmentSpec& sp = ms.segments()[s];
    row0[s] = m;
    m += sp.num_residuals();
    for (size_t i = 0; i < noise.size(); ++i)
      if (noise[i].log == sp.log) which[s] = int(i);
    assert(which[s] >= 0);
    res0[s].resize(size_t(sp.num_residuals()));
    out0[s].resize(4 * size_t(sp.count));
    segment_residuals<double>(ctx, sp, ms.state(s), sp.has_next ? ms.state(s + 1) : nullptr, theta,
                              res0[s].data(), false, out0[s].data());
  }
  assert(m == Jp.rows());
  // Δθ = −S⁻¹ J̃ᵀ r = −Gᵀ r with G = J̃ S⁻¹ on the identifiable parameters.
  Eigen::MatrixXd Sk = Eigen::MatrixXd::Zero(P, P);
  for (int a : keep)
    for (int b : keep) Sk(a, b) = Sinv(a, b);
  const Eigen::MatrixXd G = Jp * Sk;

  std::vector<Eigen::VectorXd> dtheta(size_t(std::max(0, samples)));
  std::vector<char> ok(dtheta.size(), 0);
  parallel_for(
      dtheta.size(),
      [&](size_t b) {
        Draws g(splitmix64(splitmix64(seed) ^ std::uint64_t(b + 1)));
        std::vector<ExperimentLog> pert(noise.size());
        std::vector<double> ph_m(noise.size()), ph_l(noise.size());
        for (size_t i = 0; i < noise.size(); ++i) {
          pert[i] = *noise[i].log;
          for (double& u : pert[i].tau) u -= std::sqrt(noise[i].torque.variance(u)) * g.normal();
          ph_m[i] = g.uniform() * noise[i].quantum_theta_m;
          ph_l[i] = g.uniform() * noise[i].quantum_theta_l;
        }
        Eigen::VectorXd r(m);
        std::vector<double> res, o;
        for (int s = 0; s < nseg; ++s) {
          SegmentSpec sp = ms.segments()[s];
          const BootstrapLogNoise& nz = noise[size_t(which[s])];
          sp.log = &pert[size_t(which[s])];
          res.resize(size_t(sp.num_residuals()));
          o.resize(4 * size_t(sp.count));
          if (!segment_residuals<double>(ctx, sp, ms.state(s),
                                         sp.has_next ? ms.state(s + 1) : nullptr, theta, res.data(),
                                         false, o.data()))
            return;
          const std::vector<double>& o0 = out0[s];
          long row = row0[s];
          for (int j = 0; j < sp.count; ++j) {
            const size_t q = 4 * size_t(j);
            if (sp.w_theta_m > 0) {
              const double y = quantise(o[q + 2] + nz.dither_theta_m * g.normal(),
                                        nz.quantum_theta_m, ph_m[size_t(which[s])]);
              r[row++] = sp.w_theta_m * (o0[q + 2] - y);
            }
            if (sp.w_theta_l > 0) {
              const double y = quantise(o[q] + delta + nz.dither_theta_l * g.normal(),
                                        nz.quantum_theta_l, ph_l[size_t(which[s])]);
              r[row++] = sp.w_theta_l * (o0[q] + delta - y);
            }
            if (sp.w_omega_m > 0)
              r[row++] = sp.w_omega_m * (o0[q + 3] - (o[q + 3] + nz.noise_omega_m * g.normal()));
            if (sp.w_omega_l > 0)
              r[row++] = sp.w_omega_l * (o0[q + 1] - (o[q + 1] + nz.noise_omega_l * g.normal()));
          }
          // Continuity: W(x_next − x_end(u)) − W(x_next − x_end(u − n)) = W(x_end(u − n) −
          // x_end(u)).
          if (sp.has_next)
            for (int a = 0; a < 4; ++a, ++row)
              r[row] = res0[s][size_t(row - row0[s])] - res[size_t(row - row0[s])];
        }
        dtheta[b] = -(G.transpose() * r);
        ok[b] = dtheta[b].allFinite();
      },
      workers);

  std::vector<Eigen::VectorXd> good;
  for (size_t b = 0; b < dtheta.size(); ++b)
    if (ok[b]) good.push_back(dtheta[b]);
  out.failures = samples - int(good.size());
  if (good.size() < 2) return out;
  const double n = double(good.size());
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(P);
  for (const auto& d : good) mean += d;
  mean /= n;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(P, P);
  for (const auto& d : good) C += (d - mean) * (d - mean).transpose();
  C /= (n - 1.0);
  for (int a : keep) {
    for (int b : keep) out.covariance(a, b) = C(a, b);
    std::vector<double> v;
    for (const auto& d : good) v.push_back(d[a]);
    std::sort(v.begin(), v.end());
    out.lower_offset[a] = -quantile(v, 0.975);
    out.upper_offset[a] = -quantile(v, 0.025);
  }
  return out;
}

}  // namespace gts
