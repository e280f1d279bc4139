// The plant-model extension of issue 16 (model/plant_params.hpp): Coulomb friction
// T_c·tanh(ω/ω_c) in the one templated right-hand side (model/plant.hpp), the load-encoder
// offset δ (output equation) and the torque constant/bias of the logged torque (input equation,
// identify/open_loop.hpp), shared by simulate, the sensor of `gts simulate --log` and identify.
#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "identify/segment_cost.hpp"
#include "support/identify_cases.hpp"

using namespace gts;

namespace {

// (14) written out without the extension: what plant_rhs was before issue 16.
PlantState<double> rhs14(const PlantState<double>& x, double tau, double D, const PlantParams& p) {
  PlantState<double> dx;
  dx << x[1], (p.N0 * D - p.c_l * x[1]) / p.J_l, x[3], (tau - D - p.c_m * x[3]) / p.J_m;
  return dx;
}

// The paper's plant with the extension of the "realistic" logs (issue 16, item 5).
PlantParams realistic_plant() {
  PlantParams p;
  p.T_cm = 0.02;   // ≈ 7.5 % of the peak motor torque of paper_pd_sine(…, 0.5, 0.25)
  p.T_cl = 0.03;   // ≈ 7.5 % of the peak load-side torque N0·D
  p.delta = 0.05;  // load-encoder offset [rad]
  p.K_t = 0.98;    // true torque constant; the nominal guess 1 is 2 % off
  return p;
}

// Closed loop of `plant` sampled by `sensor` through the plant's output/input equations.
ExperimentLog realistic_log(const PlantParams& plant, const SensorOptions& s, double t_final) {
  SimulationProblem pb = test::paper_pd_sine(t_final);
  pb.plant = plant;
  pb.integrator.output_dt = 1.0 / s.rate;
  const SimulationResult res = simulate(pb);
  REQUIRE(res.stats.status == Status::ok);
  return experiment_from_sensor_log(sample_sensor(res.traj, s, plant), false);
}

}  // namespace

TEST_CASE("plant extension: defaults give exactly (14) and the old sensor log", "[plant_ext]") {
  const PlantParams p;  // T_cm = T_cl = 0, δ = 0, K_t = 1, bias = 0
  for (int k = 0; k < 50; ++k) {
    PlantState<double> x;
    x << 0.1 * std::sin(k), 0.7 * std::cos(3 * k), 0.4 * std::sin(2 * k), 2.0 * std::cos(k);
    const double tau = 0.3 * std::sin(5.0 * k), D = 0.01 * std::cos(7.0 * k);
    const PlantState<double> a = plant_rhs_given_torque(x, tau, D, p), b = rhs14(x, tau, D, p);
    for (int i = 0; i < 4; ++i) CHECK(a[i] == b[i]);  // bit-identical, not approximately
    CHECK(applied_torque(tau, p) == tau);
  }
  // The sensor with the plant's defaults writes what it wrote without a plant.
  SimulationProblem pb = test::paper_pd_sine(2.0);
  pb.integrator.output_dt = 1e-3;
  const SimulationResult res = simulate(pb);
  const SensorOptions s = test::acceptance_sensors(5);
  const SensorLog a = sample_sensor(res.traj, s), b = sample_sensor(res.traj, s, PlantParams{});
  CHECK(a.theta_l == b.theta_l);
  CHECK(a.tau == b.tau);
  // δ and K_t, bias act on the written columns only: θ_l + δ, (τ − bias)/K_t (noise-free).
  PlantParams q;
  q.delta = 0.05, q.K_t = 0.8, q.tau_bias = 0.01;
  const SensorLog c = sample_sensor(res.traj, test::clean_sensors(), q);
  const SensorLog d = sample_sensor(res.traj, test::clean_sensors());
  for (size_t k = 0; k < c.t.size(); k += 97) {
    CHECK(c.theta_l[k] == Approx(d.theta_l[k] + 0.05).margin(1e-15));
    CHECK(c.tau[k] == Approx((d.tau[k] - 0.01) / 0.8).margin(1e-15));
    CHECK(c.theta_m[k] == d.theta_m[k]);
  }
  // Listing: the nine always, the extension only when set.
  CHECK(plant_param_listed(p, kAlphaR));
  CHECK_FALSE(plant_param_listed(p, kTcm));
  CHECK(plant_param_listed(q, kDelta));
  CHECK_FALSE(plant_param_listed(q, kTcl));
}

TEST_CASE("plant extension: validate() rules of the new parameters", "[plant_ext]") {
  auto rejects = [](int i, double v) {
    PlantParams p;
    plant_param(p, i) = v;
    try {
      validate(p, "plant");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(plant_param_names()[i]) != std::string::npos);
      return true;
    }
    return false;
  };
  CHECK(rejects(kTcm, -1e-3));
  CHECK(rejects(kTcl, -1e-3));
  CHECK(rejects(kKt, 0.0));
  CHECK(rejects(kCoulombSpeed, 0.0));
  CHECK(rejects(kDelta, NAN));
  CHECK_FALSE(rejects(kDelta, -0.3));
  CHECK_FALSE(rejects(kTauBias, -0.02));
  CHECK_FALSE(rejects(kTcm, 0.0));
  CHECK(plant_param_index("T_cm") == kTcm);
  CHECK(plant_param_index("tau_bias") == kTauBias);
}

TEST_CASE("plant extension: Coulomb friction, closed forms of the free motor and load",
          "[plant_ext]") {
  // Break points far away: D = 0, motor and load decouple. Motor under constant τ reaches
  // ω* with τ = c_m ω* + T_cm tanh(ω*/ω_c); the load coasting from ω_0 > 0 follows the
  // hard-sign Coulomb law ω(t) = (ω_0 + T/c) e^{−ct/J} − T/c while ω ≫ ω_c.
  PlantParams p;
  p.alpha_l = p.alpha_r = 1e3;
  p.T_cm = 0.05, p.T_cl = 0.1;
  const double tau = 0.1;
  double lo = 0, hi = 10;  // bisection for ω*
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (p.c_m * m + p.T_cm * std::tanh(m / p.coulomb_speed) < tau ? lo : hi) = m;
  }
  const double w_star = 0.5 * (lo + hi);
  const double w0 = 1.0;
  PlantState<double> x;
  x << 0.0, w0, 0.0, 0.0;
  const PlantModel hard{DeadzoneKind::hard, 0.0};
  TorquePiece piece;
  piece.c[0] = tau;
  const double h = 1e-3;
  const int n_sub = rk4_substeps_for(p, 0.3, h);
  CHECK(n_sub >= 1);
  const double t1 = 2.0;  // the load stops at J/c ln(1 + c ω_0/T) ≈ 3.3 s
  for (int k = 0; k < int(t1 / h + 0.5); ++k) advance_interval(x, p, hard, piece, h, n_sub);
  const double a = p.c_l / p.J_l, b = p.T_cl / p.c_l;
  const double w_load = (w0 + b) * std::exp(-a * t1) - b;
  CHECK(x[1] == Approx(w_load).epsilon(1e-4));  // tanh(0.25/0.01) = 1 − 4e-22
  for (int k = 0; k < 8000; ++k) advance_interval(x, p, hard, piece, h, n_sub);  // 10 s in all
  CHECK(x[3] == Approx(w_star).epsilon(1e-9));
  CHECK(w_star == Approx((tau - p.T_cm) / p.c_m).epsilon(1e-9));  // tanh saturated
  CHECK(std::abs(x[1]) < 2e-3);  // stopped (creeps at ω_c atanh(...) only with a load torque)
}

TEST_CASE("plant extension: Jet derivatives of the new terms against finite differences",
          "[plant_ext]") {
  using J = ceres::Jet<double, 5>;  // d/d[T_cm, T_cl, ω_m, ω_l, K_t]
  PlantParams p;
  p.T_cm = 0.02, p.T_cl = 0.05, p.K_t = 0.97, p.tau_bias = 0.003;
  const double wm = 0.004, wl = -0.007;  // inside the tanh band: the stiff part
  const double u = 0.2, D = 0.01;
  auto f = [&](double Tcm, double Tcl, double w_m, double w_l, double Kt) {
    PlantParams q = p;
    q.T_cm = Tcm, q.T_cl = Tcl, q.K_t = Kt;
    PlantState<double> x;
    x << 0.0, w_l, 0.0, w_m;
    return plant_rhs_given_torque(x, applied_torque(u, q), D, q);
  };
  PlantParamsT<J> pj = p.cast<J>();
  pj.T_cm = J(p.T_cm, 0), pj.T_cl = J(p.T_cl, 1), pj.K_t = J(p.K_t, 4);
  PlantState<J> xj;
  xj << J(0.0), J(wl, 3), J(0.0), J(wm, 2);
  const PlantState<J> dj = plant_rhs_given_torque(xj, applied_torque(J(u), pj), J(D), pj);
  const double base[5] = {p.T_cm, p.T_cl, wm, wl, p.K_t};
  for (int v = 0; v < 5; ++v) {
    double hp[5], hm[5];
    const double e = 1e-7;
    for (int i = 0; i < 5; ++i) hp[i] = hm[i] = base[i];
    hp[v] += e, hm[v] -= e;
    const PlantState<double> a = f(hp[0], hp[1], hp[2], hp[3], hp[4]);
    const PlantState<double> b = f(hm[0], hm[1], hm[2], hm[3], hm[4]);
    for (int i : {1, 3}) {
      INFO("state " << i << " variable " << v);
      const double fd = (a[i] - b[i]) / (2 * e);
      CHECK(dj[i].v[v] == Approx(fd).epsilon(1e-6).margin(1e-7));
    }
  }
  // The output equation: d(residual θ_l)/dδ = w_l, through segment_residuals.
  const ExperimentLog log = realistic_log(realistic_plant(), test::clean_sensors(), 0.2);
  SegmentContext ctx;
  ctx.fixed = realistic_plant();
  ctx.slot.fill(-1);
  ctx.slot[kDelta] = 0, ctx.slot[kKt] = 1, ctx.slot[kTauBias] = 2;
  ctx.model = PlantModel{DeadzoneKind::smooth, 2e3};
  SegmentSpec s;
  s.log = &log;
  s.count = 30;
  s.w_theta_m = 1 / 1e-5, s.w_theta_l = 2 / 1e-5;
  using J3 = ceres::Jet<double, 3>;
  const J3 th[3] = {J3(0.04, 0), J3(1.01, 1), J3(0.002, 2)};
  J3 x0[4] = {J3(log.theta_l[0] - 0.05), J3(0.0), J3(log.theta_m[0]), J3(0.0)};
  std::vector<J3> r(size_t(s.num_residuals()));
  REQUIRE(segment_residuals(ctx, s, x0, static_cast<const J3*>(nullptr), th, r.data()));
  auto value = [&](double d, double kt, double bias) {
    const double t[3] = {d, kt, bias};
    double xd[4] = {log.theta_l[0] - 0.05, 0.0, log.theta_m[0], 0.0};
    std::vector<double> rd(r.size());
    segment_residuals(ctx, s, xd, static_cast<const double*>(nullptr), t, rd.data());
    return rd;
  };
  for (int v = 0; v < 3; ++v) {
    double tp[3] = {0.04, 1.01, 0.002}, tm[3] = {0.04, 1.01, 0.002};
    const double e = 1e-6;
    tp[v] += e, tm[v] -= e;
    const auto a = value(tp[0], tp[1], tp[2]), b = value(tm[0], tm[1], tm[2]);
    for (size_t i = 2; i < r.size(); i += 7) {
      INFO("residual " << i << " variable " << v);
      CHECK(r[i].v[v] == Approx((a[i] - b[i]) / (2 * e)).epsilon(1e-5).margin(1e-3));
    }
    if (v == 0) CHECK(r[1].v[0] == Approx(s.w_theta_l));  // θ_l residual of sample 0
  }
}

TEST_CASE("plant extension: the offset and the gap's centre are one direction", "[plant_ext]") {
  // θ_l → θ_l − ε, δ → δ + ε, α_r → α_r + N0 ε, α_l → α_l − N0 ε leaves θ_l + δ and D(θ) as
  // they were: from a log only δ − (α_r − α_l)/(2 N0) and α_l + α_r are identifiable, so a free
  // delta needs one break point (or the centre) fixed.
  const PlantParams truth = realistic_plant();
  const ExperimentLog log = realistic_log(truth, test::clean_sensors(), 2.0);
  SegmentContext ctx;
  ctx.fixed = truth;
  ctx.slot.fill(-1);
  ctx.slot[kDelta] = 0, ctx.slot[kAlphaL] = 1, ctx.slot[kAlphaR] = 2;
  ctx.model = PlantModel{DeadzoneKind::hard, 0.0};
  SegmentSpec s;
  s.log = &log;
  s.first = 300;
  s.count = 400;
  s.n_sub = 2;
  s.w_theta_m = s.w_theta_l = 1.0;
  auto residuals = [&](double eps) {
    const double th[3] = {truth.delta + eps, truth.alpha_l - truth.N0 * eps,
                          truth.alpha_r + truth.N0 * eps};
    double x0[4] = {log.theta_l[300] - truth.delta - eps, 0.0, log.theta_m[300], 0.0};
    std::vector<double> r(size_t(s.num_residuals()));
    REQUIRE(segment_residuals(ctx, s, x0, static_cast<const double*>(nullptr), th, r.data()));
    return r;
  };
  const std::vector<double> a = residuals(0.0), b = residuals(1e-4);
  double change = 0, size = 0;
  for (size_t i = 0; i < a.size(); ++i)
    change = std::max(change, std::abs(a[i] - b[i])), size = std::max(size, std::abs(a[i]));
  CHECK(size > 1e-3);     // the segment moves (residuals of the zero initial speeds)
  CHECK(change < 1e-12);  // but not along the direction
}

TEST_CASE("plant extension: identify a realistic log (friction, offset, K_t 2 % off)",
          "[plant_ext][identify]") {
  // Issue 16 acceptance on the model side: the paper's plant under PD through both flanks,
  // Coulomb friction 7.5 % of the peak torques, δ = 0.05 rad, K_t 2 % below its nominal
  // value, logged by the acceptance sensors (encoder counts, 1 % torque noise). Guesses: k
  // and α_l off by 2×, the frictions by 1.5× and 0.7×, δ = 0, K_t = 1 (nominal), bias 0.
  // α_r is fixed (the offset-centre direction of the test above).
  const PlantParams truth = realistic_plant();
  const ExperimentLog log = realistic_log(truth, test::acceptance_sensors(1), 20.0);
  const std::vector<std::string> names = {"k_l",  "k_r",   "alpha_l", "T_cm",
                                          "T_cl", "delta", "K_t",     "tau_bias"};
  IdentifyOptions o = test::free_options(truth, names, {2.0, 0.5, 0.5, 1.5, 0.7, 0, 0, 0});
  o.free[6].initial = 1.0;
  const IdentifyResult r = identify({log}, o);
  REQUIRE(r.status == Status::ok);
  REQUIRE(r.estimates.size() == names.size());
  for (const auto& e : r.estimates) {
    const double t = plant_param(truth, plant_param_index(e.name));
    INFO(e.name << " = " << e.value << " ± " << e.std << " (truth " << t << ")");
    CHECK(e.identifiable);
    CHECK(e.ci_low <= t);  // the truth inside the reported 95 % interval
    CHECK(t <= e.ci_high);
    if (e.name[0] == 'k') CHECK(std::abs(e.value - t) < 0.01 * t);
    if (e.name == "alpha_l") CHECK(std::abs(e.value - t) < 0.03 * t);
  }
  CHECK(r.fits[0].fit_theta > 99.0);
}

TEST_CASE("plant extension: identify with a known offset, K_t and bias equals the plain fit",
          "[plant_ext][identify]") {
  // The same closed loop logged twice with the same noise draws: once plainly (the defaults),
  // once through δ, K_t, tau_bias (θ_l + δ and u = (τ − bias)/K_t, load encoder unquantised so
  // the shift is exact). Identified with the extension known (fixed at its values), the
  // output and input equations undo it: the same estimates and standard errors.
  // Torque noise off: u·(1 + n) through K_t·u + bias would be τ(1 + n) − bias·n, another noise.
  SensorOptions s = test::acceptance_sensors(2);
  s.counts_load = 0;
  s.noise_tau_relative = 0.0;
  PlantParams shifted;
  shifted.delta = -0.3, shifted.K_t = 1.25, shifted.tau_bias = 0.01;
  SimulationProblem pb = test::paper_pd_sine(10.0);
  pb.integrator.output_dt = 1e-3;
  const SimulationResult res = simulate(pb);
  REQUIRE(res.stats.status == Status::ok);
  const ExperimentLog plain = experiment_from_sensor_log(sample_sensor(res.traj, s), false);
  const ExperimentLog moved =
      experiment_from_sensor_log(sample_sensor(res.traj, s, shifted), false);
  const std::vector<std::string> names = {"k_l", "k_r", "alpha_l", "alpha_r"};
  const std::vector<double> f = {2.0, 0.5, 0.5, 2.0};
  IdentifyOptions oa = test::free_options(PlantParams{}, names, f);
  IdentifyOptions ob = oa;
  ob.plant.delta = shifted.delta, ob.plant.K_t = shifted.K_t, ob.plant.tau_bias = shifted.tau_bias;
  oa.torque_noise = ob.torque_noise = 0.0;  // the logged torque is exact
  oa.torque_noise_relative = ob.torque_noise_relative = 0.0;
  const IdentifyResult a = identify({plain}, oa), b = identify({moved}, ob);
  REQUIRE(a.status == Status::ok);
  REQUIRE(b.status == Status::ok);
  for (size_t i = 0; i < names.size(); ++i) {
    INFO(names[i] << ": " << a.estimates[i].value << " vs " << b.estimates[i].value);
    CHECK(std::abs(a.estimates[i].value - b.estimates[i].value) < 1e-3 * a.estimates[i].std);
    CHECK(b.estimates[i].std == Approx(a.estimates[i].std).epsilon(1e-3));
  }
  CHECK(b.fits[0].fit_theta_l == Approx(a.fits[0].fit_theta_l).margin(1e-6));
}
