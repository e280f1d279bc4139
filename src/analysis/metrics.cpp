#include "analysis/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "analysis/finite_time_metrics.hpp"

namespace gts {

LimitCycle detect_limit_cycle(const Trajectory& tr, double N0, double tail_fraction, double tol) {
  LimitCycle lc;
  const size_t n = tr.t.size();
  if (n < 16) return lc;
  const double t_end = tr.t.back();
  const double t_start = t_end - tail_fraction * (t_end - tr.t.front());
  size_t i0 = 0;
  while (i0 < n && tr.t[i0] < t_start) ++i0;
  if (n - i0 < 16) return lc;
  double mean = 0;
  double ymin = INFINITY, ymax = -INFINITY, thmin = INFINITY, thmax = -INFINITY;
  for (size_t i = i0; i < n; ++i) {
    const double y = tr.x[i][0], th = tr.theta(i, N0);
    mean += y;
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
    thmin = std::min(thmin, th);
    thmax = std::max(thmax, th);
  }
  mean /= double(n - i0);
  lc.amplitude_y = 0.5 * (ymax - ymin);
  lc.amplitude_theta = 0.5 * (thmax - thmin);
  // Upward zero crossings of y - mean (linear interpolation).
  std::vector<double> up;
  for (size_t i = i0 + 1; i < n; ++i) {
    const double a = tr.x[i - 1][0] - mean, b = tr.x[i][0] - mean;
    if (a < 0 && b >= 0) up.push_back(tr.t[i - 1] + (tr.t[i] - tr.t[i - 1]) * (-a) / (b - a));
  }
  if (up.size() < 4 || lc.amplitude_y <= tol) return lc;
  std::vector<double> periods;
  for (size_t i = 1; i < up.size(); ++i) periods.push_back(up[i] - up[i - 1]);
  const double pm = std::accumulate(periods.begin(), periods.end(), 0.0) / double(periods.size());
  double var = 0;
  for (double p : periods) var += (p - pm) * (p - pm);
  const double rel_std = std::sqrt(var / double(periods.size())) / pm;
  // Amplitude of the first and of the last full cycle on the tail.
  auto cycle_amp = [&](double ta, double tb) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = i0; i < n; ++i)
      if (tr.t[i] >= ta && tr.t[i] <= tb) {
        lo = std::min(lo, tr.x[i][0]);
        hi = std::max(hi, tr.x[i][0]);
      }
    return 0.5 * (hi - lo);
  };
  const double a_first = cycle_amp(up[0], up[1]);
  const double a_last = cycle_amp(up[up.size() - 2], up.back());
  lc.cycles = int(periods.size());
  lc.period = pm;
  lc.detected = rel_std <= 0.2 && a_last >= 0.5 * a_first && a_last > tol;
  return lc;
}

Metrics compute_metrics(const SimulationProblem& pb, const SimulationResult& res,
                        const MetricsOptions& opt) {
  Metrics m;
  m.status = res.stats.status;
  m.message = res.stats.message;
  const Trajectory& tr = res.traj;
  const size_t n = tr.t.size();
  if (n == 0) return m;
  const double rf = tr.ref.back();
  const double y0 = tr.x.front()[0];
  m.final_error = rf - tr.x.back()[0];
  m.torque_peak = tr.torque_peak_all_steps;
  for (size_t i = 0; i < n; ++i) {
    m.torque_peak = std::max(m.torque_peak, std::abs(tr.tau[i]));
    m.peak_deviation = std::max(m.peak_deviation, std::abs(tr.x[i][0] - rf));
    if (i > 0) {
      // Interval [t_{i-1}, t_i]: r(t_{i-1}) as recorded (right-continuous) at its start and
      // r(t_i⁻) at its end, so a reference edge on the grid adds no O(Δr·dt) error.
      const double e0 = std::abs(tr.ref[i - 1] - tr.x[i - 1][0]);
      const double e1 = std::abs(pb.reference.left_limit(tr.t[i]) - tr.x[i][0]);
      m.iae += 0.5 * (e0 + e1) * (tr.t[i] - tr.t[i - 1]);
    }
  }
  const bool complete = res.stats.status == Status::ok;
  if (pb.reference.constant_after(0.0)) {
    const double delta = rf - y0;
    if (std::abs(delta) > opt.settling_band) {
      const double sgn = delta > 0 ? 1.0 : -1.0;
      double over = 0;
      for (size_t i = 0; i < n; ++i) over = std::max(over, sgn * (tr.x[i][0] - rf));
      m.overshoot = 100.0 * over / std::abs(delta);
      // Rise time 10 % → 90 % of Δ (first crossings, interpolated).
      auto crossing = [&](double frac) -> std::optional<double> {
        const double level = y0 + frac * delta;
        for (size_t i = 1; i < n; ++i) {
          const double a = sgn * (tr.x[i - 1][0] - level), b = sgn * (tr.x[i][0] - level);
          if (a < 0 && b >= 0) return tr.t[i - 1] + (tr.t[i] - tr.t[i - 1]) * (-a) / (b - a);
        }
        return std::nullopt;
      };
      const auto t10 = crossing(0.1), t90 = crossing(0.9);
      if (t10 && t90) m.rise_time = *t90 - *t10;
    }
    // Settling: the last time outside the band, exact on the per-step polynomials of y
    // (on the output grid, interpolated, where a run has none).
    const auto& segs = tr.y_segments;
    if (!segs.empty()) {
      const auto ts = last_time_outside(segs, rf, opt.settling_band);
      if (ts && (complete || *ts == 0.0)) m.settling_time = ts;
      const LoadRange all = load_range(segs, tr.t.front(), tr.t.back());
      m.peak_deviation =
          std::max(m.peak_deviation, std::max(std::abs(all.lo - rf), std::abs(all.hi - rf)));
      for (const auto& w : opt.windows)
        if (const auto e = window_error(segs, rf, w[0], std::min(w[1], tr.t.back()));
            e && w[0] <= tr.t.back())
          m.window_error.push_back({w[0], w[1], *e});
      for (double t : opt.error_times)
        if (t <= tr.t.back() + 1e-12)
          if (const auto y = load_at(segs, t)) m.error_at.push_back({t, std::abs(rf - *y)});
      if (complete) m.time_to_rest = last_time_outside(segs, tr.x.back()[0], opt.rest_tol);
    } else {
      long last_out = -1;
      for (size_t i = 0; i < n; ++i)
        if (std::abs(tr.x[i][0] - rf) > opt.settling_band) last_out = long(i);
      if (last_out < 0) {
        m.settling_time = 0.0;
      } else if (size_t(last_out) + 1 < n && complete) {
        const size_t i = size_t(last_out);
        const double a = std::abs(tr.x[i][0] - rf) - opt.settling_band;
        const double b = std::abs(tr.x[i + 1][0] - rf) - opt.settling_band;
        m.settling_time = tr.t[i] + (tr.t[i + 1] - tr.t[i]) * a / (a - b);
      }
    }
    // Equilibrium-set analysis (worst steady-state error over θ ∈ [-α_l, α_r]).
    const EquilibriumSet es = equilibrium_set(rf, pb.plant, law_params(pb), pb.controller);
    if (!es.singular) {
      m.steady_state_error_worst = es.worst;
      m.theta_worst = es.theta_worst;
    }
  }
  for (const auto& ev : tr.events) {
    if (ev.from != int(Contact::gap) || ev.to == int(Contact::gap)) continue;
    const double into_flank = ev.to == int(Contact::right) ? ev.theta_dot : -ev.theta_dot;
    if (into_flank > opt.impact_speed_tol) {
      ++m.contact_switches;
      m.impact_speed_max = std::max(m.impact_speed_max, std::abs(ev.theta_dot));
    }
  }
  if (complete)
    m.limit_cycle = detect_limit_cycle(tr, pb.plant.N0, opt.tail_fraction, opt.limit_cycle_tol);
  return m;
}

}  // namespace gts
