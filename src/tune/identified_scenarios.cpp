#include "tune/identified_scenarios.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "model/errors.hpp"

namespace gts {

double chi2_95(int n) {
  static const double q[9] = {3.841459,  5.991465,  7.814728,  9.487729, 11.070498,
                              12.591587, 14.067140, 15.507313, 16.918978};
  if (n < 1 || n > 9) throw InputError("chi2_95: n = " + std::to_string(n) + " outside 1..9");
  return q[n - 1];
}

std::vector<PlantParams> identified_plants(const IdentifiedUncertainty& u, int count,
                                           unsigned long seed, const std::string& where) {
  const int n = int(u.names.size());
  if (n == 0) throw InputError(where + ": the identification has no free parameters");
  Eigen::MatrixXd cov(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      cov(i, j) = u.std[size_t(i)] * u.corr[size_t(i)][size_t(j)] * u.std[size_t(j)];
  const Eigen::LLT<Eigen::MatrixXd> llt(cov);
  if (llt.info() != Eigen::Success)
    throw InputError(where +
                     ": the covariance of the identified parameters is not positive definite");
  const Eigen::MatrixXd L = llt.matrixL();
  const double radius = std::sqrt(chi2_95(n));
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<PlantParams> out;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd z(n);
    for (int i = 0; i < n; ++i) z[i] = normal(gen);
    const Eigen::VectorXd d = L * (z / z.norm()) * radius;
    PlantParams p = u.plant;
    for (int i = 0; i < n; ++i) {
      const int idx = plant_param_index(u.names[size_t(i)]);
      if (idx < 0)
        throw InputError(where + ": unknown plant parameter '" + u.names[size_t(i)] + "'");
      plant_param(p, idx) += d[i];
    }
    validate(p, where + ": drawn plant " + std::to_string(k + 1));
    out.push_back(p);
  }
  return out;
}

}  // namespace gts
