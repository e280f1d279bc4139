// The logged torque between samples (identify/input_interpolation.hpp): each hold reproduces
// exactly the polynomials of its order, on uneven sample times and at the log's ends, and the
// interpolation error on a sinusoid follows the closed forms (ωh)²/8 (linear) and
// (3/128)(ωh)⁴ (cubic, middle interval) quoted in the header.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "identify/input_interpolation.hpp"

using namespace gts;

namespace {

// Uneven times: t_i = 0.01 i + 0.003 sin(i).
std::vector<double> uneven_times(int n) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = 0.01 * i + 0.003 * std::sin(double(i));
  return t;
}

double cubic_poly(double t) { return 0.7 - 3.0 * t + 40.0 * t * t - 900.0 * t * t * t; }

}  // namespace

TEST_CASE("torque pieces reproduce the polynomials of their order", "[identify][interpolation]") {
  const std::vector<double> t = uneven_times(8);
  std::vector<double> cub(t.size()), lin(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    cub[i] = cubic_poly(t[i]);
    lin[i] = 0.4 - 12.0 * t[i];
  }
  for (size_t k = 0; k + 1 < t.size(); ++k) {  // includes both ends (stencil shifted inwards)
    const double h = t[k + 1] - t[k];
    for (double f : {0.0, 0.3, 0.5, 0.9, 1.0}) {
      const double s = f * h;
      CHECK(torque_piece(t, cub, k, InputHold::cubic).at(s) ==
            Approx(cubic_poly(t[k] + s)).epsilon(1e-11));
      CHECK(torque_piece(t, lin, k, InputHold::linear).at(s) ==
            Approx(0.4 - 12.0 * (t[k] + s)).epsilon(1e-12));
      CHECK(torque_piece(t, cub, k, InputHold::zoh).at(s) == cub[k]);
    }
  }
}

TEST_CASE("cubic pieces are continuous and fall back to linear on short logs",
          "[identify][interpolation]") {
  const std::vector<double> t = uneven_times(10);
  std::vector<double> y(t.size());
  for (size_t i = 0; i < t.size(); ++i) y[i] = std::cos(37.0 * t[i]) + 0.01 * double(i * i % 7);
  for (size_t k = 0; k + 1 < t.size(); ++k) {
    const TorquePiece p = torque_piece(t, y, k, InputHold::cubic);
    CHECK(p.at(0.0) == Approx(y[k]).margin(1e-12));  // interpolates the samples
    CHECK(p.at(t[k + 1] - t[k]) == Approx(y[k + 1]).margin(1e-12));
  }
  const std::vector<double> t3{0.0, 0.1, 0.3}, y3{1.0, 2.0, 0.0};
  const TorquePiece p = torque_piece(t3, y3, 1, InputHold::cubic);
  CHECK(p.at(0.1) == Approx(1.0));  // the chord of (0.1, 2) – (0.3, 0)
  CHECK(p.c[2] == 0.0);
}

TEST_CASE("interpolation error on a sinusoid follows the closed forms",
          "[identify][interpolation]") {
  // 270 Hz sampled at 2 kHz (the stiff gear's ringing): ωh = 0.848.
  const double w = 2 * M_PI * 270.0, h = 1.0 / 2000.0;
  std::vector<double> t(40), y(40);
  for (int i = 0; i < 40; ++i) {
    t[i] = h * i;
    y[i] = std::sin(w * t[i] + 0.3);
  }
  double e_lin = 0, e_cub = 0;
  for (size_t k = 1; k + 2 < t.size(); ++k)
    for (int j = 0; j <= 200; ++j) {
      const double s = h * j / 200.0, exact = std::sin(w * (t[k] + s) + 0.3);
      e_lin = std::max(e_lin, std::abs(torque_piece(t, y, k, InputHold::linear).at(s) - exact));
      e_cub = std::max(e_cub, std::abs(torque_piece(t, y, k, InputHold::cubic).at(s) - exact));
    }
  const double wh = w * h;
  // sup over the phase of the interpolation error: linear 1 − cos(ωh/2) (exact for a sine),
  // cubic within a few % of (3/128)(ωh)⁴ (the f'''' term; higher terms are O((ωh)⁶)).
  CHECK(e_lin == Approx(1.0 - std::cos(wh / 2)).epsilon(0.01));
  CHECK(e_lin == Approx(wh * wh / 8).epsilon(0.05));
  CHECK(e_cub == Approx(3.0 / 128.0 * std::pow(wh, 4)).epsilon(0.15));
  CHECK(e_cub < e_lin / 5);
}
