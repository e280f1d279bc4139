#include "identify/identify.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "identify/bootstrap.hpp"
#include "identify/equation_error.hpp"
#include "identify/hold_choice.hpp"
#include "identify/multiple_shooting.hpp"
#include "identify/sampling.hpp"
#include "identify/signal_estimates.hpp"
#include "identify/uncertainty.hpp"
#include "model/errors.hpp"
#include "model/parallel.hpp"

namespace gts {

const char* to_string(LossType t) {
  switch (t) {
    case LossType::none:
      return "none";
    case LossType::huber:
      return "huber";
    case LossType::cauchy:
      return "cauchy";
  }
  return "none";
}

const char* to_string(IdentifyModel m) {
  return m == IdentifyModel::hard_events ? "hard_events" : "smooth";
}

double fit_percent(const std::vector<double>& y, const std::vector<double>& yhat) {
  double mean = 0;
  for (double v : y) mean += v;
  mean /= double(std::max<size_t>(1, y.size()));
  double num = 0, den = 0;
  for (size_t i = 0; i < y.size(); ++i) {
    num += (y[i] - yhat[i]) * (y[i] - yhat[i]);
    den += (y[i] - mean) * (y[i] - mean);
  }
  return den > 0 ? 100.0 * (1.0 - std::sqrt(num / den)) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<PlantState<double>> simulate_log(const PlantParams& p, const ExperimentLog& log,
                                             const PlantState<double>& x0, InputHold hold,
                                             int n_sub, const PlantModel& model, bool events) {
  std::vector<PlantState<double>> out(log.size());
  PlantState<double> x = x0;
  Contact mode = contact_of(x[2] - p.N0 * x[0], p.alpha_l, p.alpha_r);
  for (size_t k = 0; k < log.size(); ++k) {
    out[k] = x;
    if (k + 1 >= log.size()) break;
    if (events)
      advance_interval_events(x, mode, p, torque_piece(log.t, log.tau, k, hold),
                              log.t[k + 1] - log.t[k], n_sub);
    else
      advance_interval(x, p, model, torque_piece(log.t, log.tau, k, hold), log.t[k + 1] - log.t[k],
                       n_sub);
  }
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

// Model states → the log's coordinates: the load encoder reads θ_l + δ (plant.delta).
std::vector<PlantState<double>> to_log_coordinates(std::vector<PlantState<double>> x,
                                                   const PlantParams& p) {
  for (auto& v : x) v[0] += p.delta;
  return x;
}

// fit % of the free run f.simulated on θ_l, θ_m and θ = θ_m − N0 θ_l.
// Motor only: θ_m alone (θ_l and θ are not measured: NaN).
void set_fit_percent(LogFit& f, const ExperimentLog& log, double N0) {
  f.sampling = sampling_stats(log.t);
  f.motor_only = log.motor_only();
  if (log.motor_only()) {
    std::vector<double> ym, hm;
    for (size_t k = 0; k < log.size(); ++k) {
      ym.push_back(log.theta_m[k]);
      hm.push_back(f.simulated[k][2]);
    }
    f.fit_theta_m = fit_percent(ym, hm);
    f.fit_theta_l = f.fit_theta = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  std::vector<double> yl, ym, yt, hl, hm, ht;
  for (size_t k = 0; k < log.size(); ++k) {
    yl.push_back(log.theta_l[k]);
    ym.push_back(log.theta_m[k]);
    yt.push_back(log.theta_m[k] - N0 * log.theta_l[k]);
    hl.push_back(f.simulated[k][0]);
    hm.push_back(f.simulated[k][2]);
    ht.push_back(f.simulated[k][2] - N0 * f.simulated[k][0]);
  }
  f.fit_theta_l = fit_percent(yl, hl);
  f.fit_theta_m = fit_percent(ym, hm);
  f.fit_theta = fit_percent(yt, ht);
}

// Per-log settings of the fit.
struct LogSetup {
  int S = 0;      // samples per segment
  int n_sub = 1;  // RK4 sub-steps per interval
  int first_seg = 0, num_seg = 0;
  double h_mean = 0, h_max = 0;
  double sig_m = 0, sig_l = 0, sig_wm = 0, sig_wl = 0;
  double sig_m_data = 0;  // the motor encoder's noise from the data alone (before reweighting)
  TorqueNoise tn;         // logged-torque noise model
  double sig_tau = 0;     // its RMS over the log [N·m]
};

void check_options(const IdentifyOptions& o) {
  validate(o.plant, "identify: plant");
  if (o.free.empty()) throw InputError("identify: no free parameter (free: is empty)");
  std::set<int> seen;
  for (const auto& f : o.free) {
    if (f.index < 0 || f.index >= kNumAllPlantParams)
      throw InputError("identify: free parameter index " + std::to_string(f.index) +
                       " is not one of the plant parameters");
    if (f.index == kCoulombSpeed)
      throw InputError(
          "identify: free.coulomb_speed: the Coulomb regularisation speed is a modelling choice "
          "(model/plant.hpp), not a parameter to fit; free T_cm, T_cl instead");
    const std::string& n = plant_param_names()[f.index];
    if (!seen.insert(f.index).second) throw InputError("identify: free." + n + " given twice");
    if (f.initial && !std::isfinite(*f.initial))
      throw InputError("identify: free." + n + ".initial is not finite");
    if (std::isfinite(f.lower) && std::isfinite(f.upper) && !(f.lower < f.upper)) {
      std::ostringstream os;
      os << "identify: free." << n << ": lower bound " << f.lower << " is not below upper bound "
         << f.upper;
      throw InputError(os.str());
    }
  }
  auto positive = [](double v, const char* key) {
    if (!(v > 0) || !std::isfinite(v)) {
      std::ostringstream os;
      os << "identify: " << key << " = " << v << " must be a positive number";
      throw InputError(os.str());
    }
  };
  positive(o.rho_factor, "rho_factor");
  if (!(o.rho_factor > 1)) throw InputError("identify: rho_factor must be > 1");
  positive(o.mismatch_tol, "mismatch_tol");
  positive(o.loss_scale, "loss_scale");
  positive(double(o.max_iterations), "max_iterations");
  positive(double(o.max_rho_stages), "max_rho_stages");
  positive(double(o.threads), "threads");
  if (o.bootstrap.samples < 10)
    throw InputError("identify: bootstrap.samples = " + std::to_string(o.bootstrap.samples) +
                     " must be ≥ 10 (its 2.5 % and 97.5 % quantiles; 200 is the default)");
  if (o.substeps < 0) throw InputError("identify: substeps must be ≥ 0 (0 = automatic)");
  if (o.segment_time < 0 || !std::isfinite(o.segment_time))
    throw InputError("identify: segment_time must be ≥ 0 s (0 = automatic)");
  if (o.rho_initial < 0 || !std::isfinite(o.rho_initial))
    throw InputError("identify: rho_initial must be ≥ 0 (0 = automatic)");
}

// Van Loan: covariance of the state error at the end of a segment of length L caused by
// white torque noise of intensity q [N²·m²·s] entering ω̇_m through 1/J_m, for the plant
// linearised with transmission stiffness kappa.
Eigen::Matrix4d torque_noise_covariance(const PlantParams& p, double kappa, double q, double L) {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 1) = 1.0;
  A(1, 0) = -p.N0 * p.N0 * kappa / p.J_l;
  A(1, 1) = -p.c_l / p.J_l;
  A(1, 2) = p.N0 * kappa / p.J_l;
  A(2, 3) = 1.0;
  A(3, 0) = p.N0 * kappa / p.J_m;
  A(3, 2) = -kappa / p.J_m;
  A(3, 3) = -p.c_m / p.J_m;
  Eigen::Vector4d B(0, 0, 0, 1.0 / p.J_m);
  Eigen::Matrix<double, 8, 8> M = Eigen::Matrix<double, 8, 8>::Zero();
  M.topLeftCorner<4, 4>() = -A * L;
  M.topRightCorner<4, 4>() = B * q * B.transpose() * L;
  M.bottomRightCorner<4, 4>() = A.transpose() * L;
  const Eigen::Matrix<double, 8, 8> E = M.exp();
  Eigen::Matrix4d Q = E.bottomRightCorner<4, 4>().transpose() * E.topRightCorner<4, 4>();
  return 0.5 * (Q + Q.transpose());
}

// The longest log interval a segment integrates over (its last one reaches the next
// segment's first sample).
double segment_h_max(const SegmentSpec& sp) {
  const ExperimentLog& log = *sp.log;
  const int last = std::min<int>(sp.first + sp.count, int(log.size()) - 1);
  double h = 0;
  for (int k = sp.first; k < last; ++k) h = std::max(h, log.t[k + 1] - log.t[k]);
  return h;
}

// Motor only: the largest ratio of the θ_m residual RMS to the data's encoder noise that
// is still a fit of the data (a good fit: ≈ 1; quantisation and torque noise: < 2).
constexpr double kMotorOnlyResidualRatio = 10.0;

class Fit {
 public:
  // `warm`: the free parameters start from a converged fit of the same logs (input_hold
  // auto's second fit); with model hard_events the continuation in ϱ is then skipped.
  Fit(const std::vector<ExperimentLog>& logs, const IdentifyOptions& o, bool warm = false)
      : logs_(logs), o_(o), warm_(warm) {}

  IdentifyResult run(const std::vector<ExperimentLog>& validation);

 private:
  void start_values(IdentifyResult& r);
  void setup_logs();
  std::vector<SegmentSpec> make_segments();
  void initial_states();
  void update_weights();  // measurement weights from setups, continuity weights from Q
  // One Levenberg–Marquardt solve. `loose`: a stage before the final one (tolerance below).
  ceres::Solver::Summary solve(int stage, bool states_only = false, bool events = false,
                               bool loose = false);
  bool hard_events() const { return o_.model == IdentifyModel::hard_events; }
  // Whether final_stage() solves again after the continuation (then the continuation's
  // stages may stop loosely: the final solve, at the user's tolerance, sets the digits).
  bool final_stage_solves() const {
    return hard_events() || o_.reweight || o_.loss != LossType::none;
  }
  // Summary of a finished stage (smooth: with its smooth-vs-hard mismatch).
  RhoStage stage_summary(const ceres::Solver::Summary& s, bool hard) {
    RhoStage rs;
    rs.rho = rho_;
    rs.hard_events = hard;
    rs.iterations = int(s.iterations.size()) - 1;
    rs.cost = s.final_cost;
    rs.termination = s.message;
    rs.mismatch = hard ? 0.0 : mismatch();
    return rs;
  }
  double mismatch();
  double weighted_rms(const SegmentContext& c, bool robust);
  void reweight();
  PlantParams current_plant() const;
  void segment_outputs(const SegmentContext& c, int s, std::vector<double>& res,
                       std::vector<double>& out);
  LogFit log_fit(int li);
  LogFit validation_fit(const ExperimentLog& log);
  // After a solve: the reason to stop early, when the user interrupted or the cost is no
  // longer finite at the current estimates (Ceres then reports cost −1 and stops; nothing
  // after it, least of all the covariance, can be computed). `what` names the stage.
  std::optional<std::pair<Status, std::string>> stop_reason(const std::string& what);
  // The result of a fit stopped early: the estimates reached, no standard errors; the log
  // fits only when the model still evaluates (interrupted).
  void finish_stopped(IdentifyResult& r, Status st, const std::string& msg);

  // The steps of run(), in order. Those returning bool return true when the fit stopped
  // early (r is then final: finish_stopped).
  void prepare(const std::vector<ExperimentLog>& validation, IdentifyResult& r);
  double initial_rho() const;
  bool stopped(IdentifyResult& r, const std::string& what);
  bool continuation(IdentifyResult& r, ceres::Solver::Summary& last, bool& converged);
  bool final_stage(IdentifyResult& r, ceres::Solver::Summary& last);
  void hard_model_check(IdentifyResult& r);
  bool uncertainty(IdentifyResult& r, UncertaintyResult& u);
  BootstrapResult bootstrap(IdentifyResult& r, const UncertaintyResult& u);
  void final_status(IdentifyResult& r, const UncertaintyResult& u,
                    const ceres::Solver::Summary& last, bool converged) const;

  const std::vector<ExperimentLog>& logs_;
  const IdentifyOptions& o_;
  std::vector<int> free_idx_;  // plant index of each free parameter
  std::vector<std::string> free_names_;
  std::vector<double> theta0_, lower_, upper_;
  std::vector<LogSetup> setup_;
  std::unique_ptr<MultipleShooting> ms_;
  double rho_ = 0;
  bool settled_ = false;  // the hard_events final stage stopped by the settle rule
  bool warm_ = false;     // see the constructor
  Clock::time_point t0_;  // start of run()
};

PlantParams Fit::current_plant() const {
  PlantParams p = o_.plant;
  const auto& th = ms_ ? ms_->theta() : theta0_;
  for (size_t i = 0; i < free_idx_.size(); ++i) plant_param(p, free_idx_[i]) = th[i];
  return p;
}

void Fit::start_values(IdentifyResult& r) {
  std::array<bool, kNumAllPlantParams> need{};
  bool any = false;
  for (const auto& f : o_.free)
    if (!f.initial) need[f.index] = any = true;
  EquationErrorFit ee;
  const bool motor_only = std::any_of(logs_.begin(), logs_.end(),
                                      [](const ExperimentLog& l) { return l.motor_only(); });
  if (any && motor_only) {
    // The summed equation needs the load's motion: no equation-error start without θ_l.
    r.equation_error_note =
        "no equation-error start: a log has the motor encoder only (identify.sensors: "
        "motor_only); free parameters without initial: start from the plant: block";
  } else if (any) {
    ee = equation_error_fit(logs_, o_.plant, need);
    r.equation_error_note = ee.note;
  }
  for (const auto& f : o_.free) {
    free_idx_.push_back(f.index);
    free_names_.push_back(plant_param_names()[f.index]);
    ParameterEstimate e;
    e.name = free_names_.back();
    double v;
    if (f.initial) {
      v = *f.initial;
      e.initial_source = "given";
    } else if (ee.estimated[f.index]) {
      v = plant_param(ee.plant, f.index);
      e.initial_source = "equation_error";
    } else {
      v = plant_param(o_.plant, f.index);
      e.initial_source = "plant";
    }
    double lo = f.lower, hi = f.upper;
    if (!std::isfinite(lo))
      lo = plant_param_must_be_positive(f.index) ? 1e-6 * std::abs(v)
           : plant_param_is_signed(f.index)      ? -HUGE_VAL
                                                 : 0.0;
    if (!std::isfinite(hi)) {
      // A positive parameter 1000× its nominal value (the plant: block) is a fit running away:
      // an outlier in a log drives the stiffnesses up, and the RK4 sub-steps with them (hours
      // instead of seconds). Not 1000× the start: an equation-error start is corrupted by the
      // same outlier. The estimate then ends on this bound, which the report flags.
      const double nominal = std::abs(plant_param(o_.plant, f.index));
      hi = plant_param_must_be_positive(f.index) && nominal > 0
               ? 1e3 * std::max(nominal, std::abs(lo))
               : HUGE_VAL;
      // A break point beyond every measured θ would switch its flank off: bound α_r by the
      // largest measured θ = θ_m − N0 θ_l and α_l by the largest −θ (when positive).
      if (f.index == kAlphaL || f.index == kAlphaR) {
        double m = 0;
        for (const auto& l : logs_)
          for (size_t k = 0; k < l.size() && !l.motor_only(); ++k) {
            const double th = l.theta_m[k] - o_.plant.N0 * (l.theta_l[k] - o_.plant.delta);
            m = std::max(m, f.index == kAlphaR ? th : -th);
          }
        if (m > 0) hi = m;
      }
    }
    if (plant_param_must_be_positive(f.index) && !(v > 0))
      throw InputError("identify: free." + e.name + ": initial guess must be > 0");
    v = std::clamp(v, lo, hi);
    e.initial = v;
    e.lower = lo;
    e.upper = hi;
    theta0_.push_back(v);
    lower_.push_back(lo);
    upper_.push_back(std::isfinite(hi) ? hi : HUGE_VAL);
    r.estimates.push_back(e);
  }
}

void Fit::setup_logs() {
  const PlantParams p0 = current_plant();
  // Stiffest plant the fit may reach: twice the larger initial rigidity.
  const double k_hi = 2.0 * std::max(p0.k_l, p0.k_r);
  const double w_max = std::sqrt(k_hi * (1.0 / p0.J_m + p0.N0 * p0.N0 / p0.J_l));
  setup_.clear();
  for (const auto& log : logs_) {
    LogSetup s;
    const size_t n = log.size();
    s.h_mean = (log.t.back() - log.t.front()) / double(n - 1);
    for (size_t k = 1; k < n; ++k) s.h_max = std::max(s.h_max, log.t[k] - log.t[k - 1]);
    s.n_sub = o_.substeps > 0 ? o_.substeps : rk4_substeps_for(p0, k_hi, s.h_max);
    const double range_m = 1e-9 * (1.0 + std::abs(log.theta_m.front()));
    s.sig_m = o_.noise_theta_m > 0 ? o_.noise_theta_m
                                   : std::max(difference_noise_std(log.theta_m), range_m);
    s.sig_m_data = std::max(difference_noise_std(log.theta_m), range_m);
    // Motor only: σ_l only scales the continuity floor (no θ_l residuals): the motor
    // encoder's noise seen through the gear.
    s.sig_l = o_.noise_theta_l > 0 ? o_.noise_theta_l
              : log.motor_only()   ? s.sig_m / p0.N0
                                   : std::max(difference_noise_std(log.theta_l), range_m);
    if (log.has_omega_m())
      s.sig_wm = o_.noise_omega_m > 0 ? o_.noise_omega_m
                                      : std::max(difference_noise_std(log.omega_m), 1e-9);
    if (log.has_omega_l())
      s.sig_wl = o_.noise_omega_l > 0 ? o_.noise_omega_l
                                      : std::max(difference_noise_std(log.omega_l), 1e-9);
    if (o_.torque_noise >= 0 && o_.torque_noise_relative >= 0)
      s.tn = TorqueNoise{o_.torque_noise, o_.torque_noise_relative};
    else
      s.tn = torque_noise_model(log.tau);
    double v = 0;
    for (double tau : log.tau) v += s.tn.variance(tau);
    s.sig_tau = std::sqrt(v / double(n));
    // Segment length (IdentifyOptions::segment_time): the accumulated torque-noise error in
    // θ_m over L, σ_τ √h L^{3/2} / (J_m √3), equal to the encoder noise; at most one
    // period of the fastest mode (a factor-2 error in stiffness cannot wrap the phase).
    double L = 2.0 * M_PI / w_max;
    if (s.sig_tau > 0)
      L = std::min(L,
                   std::pow(s.sig_m * p0.J_m * std::sqrt(3.0) / (s.sig_tau * std::sqrt(s.h_mean)),
                            2.0 / 3.0));
    if (o_.segment_time > 0) L = o_.segment_time;
    s.S = std::clamp(int(std::lround(L / s.h_mean)), 4, 400);
    s.S = std::min<int>(s.S, int(n) - 1);
    // Speeds (use_speeds): their noise from third differences can be far below the model's
    // own speed error inside a segment, the logged torque's noise integrated (exact speeds:
    // ~1e-9 rad/s), and such weights let the speeds outweigh the encoders until the noise is
    // re-estimated from the residuals (which only happens near the hard model): from
    // factor-2 guesses the fit then ended not_identifiable. Floor: the RMS over a segment of
    // that error, √(Q(L)/2) from the covariance of the continuity weights (stiffer flank).
    if (s.sig_tau > 0 && (log.has_omega_m() || log.has_omega_l())) {
      const Eigen::Matrix4d Q = torque_noise_covariance(
          p0, std::max(p0.k_l, p0.k_r), s.sig_tau * s.sig_tau * s.h_mean, double(s.S) * s.h_mean);
      if (log.has_omega_m() && !(o_.noise_omega_m > 0))
        s.sig_wm = std::max(s.sig_wm, std::sqrt(0.5 * Q(3, 3)));
      if (log.has_omega_l() && !(o_.noise_omega_l > 0))
        s.sig_wl = std::max(s.sig_wl, std::sqrt(0.5 * Q(1, 1)));
    }
    setup_.push_back(s);
  }
}

std::vector<SegmentSpec> Fit::make_segments() {
  std::vector<SegmentSpec> segs;
  for (size_t li = 0; li < logs_.size(); ++li) {
    LogSetup& s = setup_[li];
    const int n = int(logs_[li].size());
    s.first_seg = int(segs.size());
    int first = 0;
    while (first < n) {
      int count = s.S;
      if (n - (first + count) < s.S / 2) count = n - first;  // merge a short tail
      SegmentSpec sp;
      sp.log = &logs_[li];
      sp.first = first;
      sp.count = count;
      sp.has_next = first + count < n;
      sp.n_sub = s.n_sub;
      if (o_.substeps <= 0) {  // from the segment's own longest interval (irregular logs)
        const PlantParams p0 = current_plant();
        sp.n_sub = rk4_substeps_for(p0, 2.0 * std::max(p0.k_l, p0.k_r), segment_h_max(sp));
      }
      segs.push_back(sp);
      first += count;
    }
    s.num_seg = int(segs.size()) - s.first_seg;
  }
  return segs;
}

void Fit::initial_states() {
  const double delta = current_plant().delta;  // model θ_l = logged θ_l − δ
  for (size_t li = 0; li < logs_.size(); ++li) {
    const ExperimentLog& log = logs_[li];
    std::vector<double> wm, wl;
    local_derivatives(log.t, log.theta_m, 5, &wm, nullptr);
    // Motor only: the load starts where the gear is centred, θ = 0 (θ_l = θ_m/N0).
    const double N0 = current_plant().N0;
    if (!log.motor_only()) local_derivatives(log.t, log.theta_l, 5, &wl, nullptr);
    for (int s = setup_[li].first_seg; s < setup_[li].first_seg + setup_[li].num_seg; ++s) {
      const int k = ms_->segments()[s].first;
      double* x = ms_->state(s);
      x[0] = log.motor_only() ? log.theta_m[k] / N0 : log.theta_l[k] - delta;
      x[1] = log.has_omega_l() ? log.omega_l[k] : log.motor_only() ? wm[k] / N0 : wl[k];
      x[2] = log.theta_m[k];
      x[3] = log.has_omega_m() ? log.omega_m[k] : wm[k];
    }
  }
}

void Fit::update_weights() {
  const PlantParams p = current_plant();
  for (size_t li = 0; li < logs_.size(); ++li) {
    const LogSetup& st = setup_[li];
    for (int s = st.first_seg; s < st.first_seg + st.num_seg; ++s) {
      SegmentSpec& sp = ms_->segments()[s];
      sp.w_theta_m = 1.0 / st.sig_m;
      sp.w_theta_l = sp.log->motor_only() ? 0.0 : 1.0 / st.sig_l;
      sp.w_omega_m = st.sig_wm > 0 ? 1.0 / st.sig_wm : 0.0;
      sp.w_omega_l = st.sig_wl > 0 ? 1.0 / st.sig_wl : 0.0;
      if (!sp.has_next) continue;
      const ExperimentLog& log = *sp.log;
      const double L = log.t[sp.first + sp.count] - log.t[sp.first];
      const double* x = ms_->state(s);
      const double kappa = iota(x[2] - p.N0 * x[0], p, rho_);
      Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
      double var = 0;  // mean torque-noise variance over the segment
      for (int j = 0; j < sp.count; ++j) var += st.tn.variance(log.tau[sp.first + j]);
      var /= double(sp.count);
      if (var > 0) Q = torque_noise_covariance(p, kappa, var * st.h_mean, L);
      // Floor: continuity to 1 % of the encoder noise (nearly hard without torque noise).
      const double f = 0.01;
      Q(0, 0) += std::pow(f * st.sig_l, 2);
      Q(1, 1) += std::pow(f * st.sig_l / L, 2);
      Q(2, 2) += std::pow(f * st.sig_m, 2);
      Q(3, 3) += std::pow(f * st.sig_m / L, 2);
      Eigen::LLT<Eigen::Matrix4d> llt(Q);
      sp.W = llt.matrixL().solve(Eigen::Matrix4d::Identity());
    }
  }
}

class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(const IdentifyOptions& o, int stage, double rho)
      : o_(o), stage_(stage), rho_(rho) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (o_.progress) {
      std::ostringstream os;
      os.precision(6);
      os << "identify: stage " << stage_ << " rho " << rho_ << " iter " << s.iteration << " cost "
         << s.cost << " |step| " << s.step_norm << " |grad| " << s.gradient_max_norm
         << (s.step_is_successful ? "" : " (rejected)");
      o_.progress(os.str());
    }
    // Ctrl-C: stop at this iterate (kept: TERMINATE_SUCCESSFULLY leaves the parameter blocks
    // at the current estimates); Fit::stop_reason then reports status interrupted.
    if (o_.interrupt && o_.interrupt->load()) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const IdentifyOptions& o_;
  int stage_;
  double rho_;
};

// The settle rule of IdentifyOptions::settle_tolerance: stops Levenberg–Marquardt once no
// free parameter moved by more than tol·|value| over the last `window` successful
// iterations (needs Solver::Options::update_state_every_iteration).
class SettleCallback : public ceres::IterationCallback {
 public:
  SettleCallback(const std::vector<double>& theta, double tol, int window)
      : theta_(theta), tol_(tol), window_(window) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (!s.step_is_successful && s.iteration > 0) return ceres::SOLVER_CONTINUE;
    history_.push_back(theta_);
    if (int(history_.size()) <= window_) return ceres::SOLVER_CONTINUE;
    history_.pop_front();
    const std::vector<double>& old = history_.front();
    for (size_t i = 0; i < theta_.size(); ++i)
      if (std::abs(theta_[i] - old[i]) > tol_ * std::abs(theta_[i])) return ceres::SOLVER_CONTINUE;
    settled = true;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }
  bool settled = false;

 private:
  const std::vector<double>& theta_;
  double tol_;
  int window_;
  std::deque<std::vector<double>> history_;
};

// Relative cost decrease at which the states-only start stops: it needs a trajectory near the
// data, not its last digits (the stages after it move the states again with the parameters).
// The continuation's stages before a final solve stop at solver.stage_function_tolerance.
// Their tails were a third of the stiff gear's iterations (issue 15, goal 4).
constexpr double kStatesOnlyTolerance = 1e-4;

ceres::Solver::Summary Fit::solve(int stage, bool states_only, bool events, bool loose) {
  // Sub-steps for the current estimates (the stiffness may have grown since the start).
  if (o_.substeps <= 0) {
    const PlantParams p = current_plant();
    // Per segment, from its own longest interval: a gap in an irregular log makes only its
    // segment's sub-steps finer (n_sub of the log: the largest, for the free run).
    for (size_t li = 0; li < logs_.size(); ++li) {
      LogSetup& st = setup_[li];
      for (int s = st.first_seg; s < st.first_seg + st.num_seg; ++s) {
        SegmentSpec& sp = ms_->segments()[s];
        const int n = std::max(
            sp.n_sub, rk4_substeps_for(p, 1.5 * std::max(p.k_l, p.k_r), segment_h_max(sp)));
        sp.n_sub = n;
        st.n_sub = std::max(st.n_sub, n);
      }
    }
  }
  update_weights();
  ms_->context().model = PlantModel{DeadzoneKind::smooth, rho_};
  ms_->context().events = events;
  ms_->build();
  if (states_only) ms_->problem().SetParameterBlockConstant(ms_->theta().data());
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = o_.max_iterations;
  so.function_tolerance = o_.function_tolerance;
  if (states_only) so.function_tolerance = std::max(so.function_tolerance, kStatesOnlyTolerance);
  if (loose) so.function_tolerance = std::max(so.function_tolerance, o_.stage_function_tolerance);
  so.parameter_tolerance = o_.parameter_tolerance;
  so.gradient_tolerance = 1e-14;
  so.num_threads = o_.threads;
  so.minimizer_progress_to_stdout = false;
  so.logging_type = ceres::SILENT;
  ProgressCallback cb(o_, stage, rho_);
  so.callbacks.push_back(&cb);
  SettleCallback settle(ms_->theta(), o_.settle_tolerance, o_.settle_window);
  if (events && !states_only && o_.settle_tolerance > 0) {
    so.update_state_every_iteration = true;
    so.callbacks.push_back(&settle);
  }
  ceres::Solver::Summary sum = ms_->solve(so);
  if (settle.settled) settled_ = true;
  return sum;
}

void Fit::segment_outputs(const SegmentContext& c, int s, std::vector<double>& res,
                          std::vector<double>& out) {
  const SegmentSpec& sp = ms_->segments()[s];
  res.resize(sp.num_residuals());
  out.resize(4 * size_t(sp.count));
  segment_residuals<double>(c, sp, ms_->state(s), sp.has_next ? ms_->state(s + 1) : nullptr,
                            ms_->theta().data(), res.data(), true, out.data());
}

// Norm of the difference between the smooth-model and hard-model residual vectors at the
// current estimates, in units of the residual std σ̂: a model discrepancy d moves the
// linearised estimate by (JᵀJ)⁻¹Jᵀd, i.e. by at most ‖d‖/σ̂ standard errors in any
// parameter. (An RMS would divide this by √m and hide a bias of many standard errors.)
double Fit::mismatch() {
  SegmentContext hard = ms_->context();
  hard.model = PlantModel{DeadzoneKind::hard, 0.0};
  hard.events = hard_events();
  SegmentContext smooth = ms_->context();
  smooth.events = false;
  std::vector<double> r1, r2, o1, o2;
  double sum = 0, ssr = 0;
  long m = 0;
  for (int s = 0; s < ms_->num_segments(); ++s) {
    const SegmentSpec& sp = ms_->segments()[s];
    r1.resize(sp.num_residuals());
    r2.resize(sp.num_residuals());
    const double* xn = sp.has_next ? ms_->state(s + 1) : nullptr;
    segment_residuals<double>(smooth, sp, ms_->state(s), xn, ms_->theta().data(), r1.data(), false);
    segment_residuals<double>(hard, sp, ms_->state(s), xn, ms_->theta().data(), r2.data(), false);
    for (size_t i = 0; i < r1.size(); ++i) {
      sum += (r1[i] - r2[i]) * (r1[i] - r2[i]);
      ssr += r1[i] * r1[i];
    }
    m += long(r1.size());
  }
  const double sigma2 = ssr / double(std::max<long>(1, m - ms_->num_parameters()));
  return std::sqrt(sum / std::max(sigma2, 1e-300));
}

double Fit::weighted_rms(const SegmentContext& c, bool robust) {
  std::vector<double> res;
  double sum = 0;
  long n = 0;
  for (int s = 0; s < ms_->num_segments(); ++s) {
    const SegmentSpec& sp = ms_->segments()[s];
    res.resize(sp.num_residuals());
    segment_residuals<double>(c, sp, ms_->state(s), sp.has_next ? ms_->state(s + 1) : nullptr,
                              ms_->theta().data(), res.data(), robust);
    for (double v : res) sum += v * v;
    n += long(res.size());
  }
  return std::sqrt(sum / double(std::max<long>(1, n)));
}

// Re-estimates each log's encoder noise from its measurement residuals,
// σ² = SSR/(n (1 − p/m)) (the fit's degrees of freedom shared evenly), or 1.4826·MAD
// with a robust loss.
void Fit::reweight() {
  long m = 0;
  for (const auto& sp : ms_->segments()) m += sp.num_residuals();
  const double dof = std::max(0.05, 1.0 - double(ms_->num_parameters()) / double(m));
  std::vector<double> res, out;
  const double delta = current_plant().delta;
  for (size_t li = 0; li < logs_.size(); ++li) {
    LogSetup& st = setup_[li];
    const ExperimentLog& log = logs_[li];
    std::vector<double> em, el, ewm, ewl;
    for (int s = st.first_seg; s < st.first_seg + st.num_seg; ++s) {
      const SegmentSpec& sp = ms_->segments()[s];
      segment_outputs(ms_->context(), s, res, out);
      for (int j = 0; j < sp.count; ++j) {
        const int k = sp.first + j;
        em.push_back(out[4 * j + 2] - log.theta_m[k]);
        if (!log.motor_only()) el.push_back(out[4 * j + 0] + delta - log.theta_l[k]);
        if (log.has_omega_m()) ewm.push_back(out[4 * j + 3] - log.omega_m[k]);
        if (log.has_omega_l()) ewl.push_back(out[4 * j + 1] - log.omega_l[k]);
      }
    }
    auto scale = [&](std::vector<double>& e) {
      if (e.empty()) return 0.0;
      if (o_.loss != LossType::none) {
        for (double& v : e) v = std::abs(v);
        std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
        return 1.4826 * e[e.size() / 2] / std::sqrt(dof);
      }
      double s2 = 0;
      for (double v : e) s2 += v * v;
      return std::sqrt(s2 / (double(e.size()) * dof));
    };
    if (!(o_.noise_theta_m > 0)) st.sig_m = std::max(scale(em), 1e-12);
    if (!(o_.noise_theta_l > 0) && !el.empty()) st.sig_l = std::max(scale(el), 1e-12);
    if (log.has_omega_m() && !(o_.noise_omega_m > 0)) st.sig_wm = std::max(scale(ewm), 1e-12);
    if (log.has_omega_l() && !(o_.noise_omega_l > 0)) st.sig_wl = std::max(scale(ewl), 1e-12);
  }
}

LogFit Fit::log_fit(int li) {
  const ExperimentLog& log = logs_[li];
  const LogSetup& st = setup_[li];
  LogFit f;
  f.name = log.name;
  f.noise_theta_m = st.sig_m;
  f.noise_theta_l = st.sig_l;
  f.noise_omega_m = st.sig_wm;
  f.noise_omega_l = st.sig_wl;
  f.torque_noise = st.tn.abs;
  f.torque_noise_relative = st.tn.rel;
  f.samples_per_segment = st.S;
  f.segments = st.num_seg;
  f.substeps = st.n_sub;
  const double* x0 = ms_->state(st.first_seg);
  f.x0 << x0[0], x0[1], x0[2], x0[3];
  const PlantParams p = current_plant();
  const PlantModel hard{DeadzoneKind::hard, 0.0};
  f.simulated =
      to_log_coordinates(simulate_log(p, log, f.x0, o_.hold, st.n_sub, hard, hard_events()), p);
  SegmentContext hc = ms_->context();
  hc.model = hard;
  hc.events = hard_events();
  std::vector<double> res, out;
  double sm = 0, sl = 0;
  for (int s = st.first_seg; s < st.first_seg + st.num_seg; ++s) {
    const SegmentSpec& sp = ms_->segments()[s];
    segment_outputs(hc, s, res, out);
    for (int j = 0; j < sp.count; ++j) {
      PlantState<double> x;
      x << out[4 * j] + p.delta, out[4 * j + 1], out[4 * j + 2], out[4 * j + 3];
      f.segment_prediction.push_back(x);
      const int k = sp.first + j;
      sm += std::pow(x[2] - log.theta_m[k], 2);
      if (!log.motor_only()) sl += std::pow(x[0] - log.theta_l[k], 2);
    }
  }
  f.rms_theta_m = std::sqrt(sm / double(log.size()));
  f.rms_theta_l = log.motor_only() ? std::numeric_limits<double>::quiet_NaN()
                                   : std::sqrt(sl / double(log.size()));
  set_fit_percent(f, log, p.N0);
  return f;
}

// Residuals of one segment as a function of its initial state only (all parameters fixed).
struct InitialStateCost {
  const SegmentContext* c;
  SegmentSpec s;
  template <class T>
  bool operator()(const T* x, T* r) const {
    const T none[1] = {T(0.0)};
    return segment_residuals(*c, s, x, static_cast<const T*>(nullptr), none, r);
  }
};

// A held-out log: its initial state is fitted on its first samples (parameters fixed at the
// estimates, final smooth model), then the hard model runs free through the whole log.
LogFit Fit::validation_fit(const ExperimentLog& log) {
  LogFit f;
  f.name = log.name;
  f.held_out = true;
  const PlantParams p = current_plant();
  const double k_hi = std::max(p.k_l, p.k_r);
  double h_max = 0;
  for (size_t k = 1; k < log.size(); ++k) h_max = std::max(h_max, log.t[k] - log.t[k - 1]);
  const int n_sub = o_.substeps > 0 ? o_.substeps : rk4_substeps_for(p, 2.0 * k_hi, h_max);
  f.substeps = n_sub;
  f.noise_theta_m = std::max(difference_noise_std(log.theta_m), 1e-12);
  f.noise_theta_l = log.motor_only() ? f.noise_theta_m / p.N0
                                     : std::max(difference_noise_std(log.theta_l), 1e-12);
  SegmentContext c;
  c.fixed = p;
  c.slot.fill(-1);
  c.model = ms_->context().model;
  c.events = ms_->context().events;
  c.hold = o_.hold;
  SegmentSpec sp;
  sp.log = &log;
  sp.first = 0;
  sp.count = int(std::min<size_t>(log.size(), std::max(setup_[0].S, 50)));
  sp.n_sub = n_sub;
  sp.w_theta_m = 1.0 / f.noise_theta_m;
  sp.w_theta_l = log.motor_only() ? 0.0 : 1.0 / f.noise_theta_l;
  std::vector<double> wm, wl;
  local_derivatives(log.t, log.theta_m, 5, &wm, nullptr);
  if (log.motor_only()) {
    wl = wm;
    for (double& v : wl) v /= p.N0;
  } else {
    local_derivatives(log.t, log.theta_l, 5, &wl, nullptr);
  }
  double x0[4] = {log.motor_only() ? log.theta_m[0] / p.N0 : log.theta_l[0] - p.delta, wl[0],
                  log.theta_m[0], wm[0]};
  ceres::Problem pb;
  pb.AddResidualBlock(new ceres::AutoDiffCostFunction<InitialStateCost, ceres::DYNAMIC, 4>(
                          new InitialStateCost{&c, sp}, sp.num_residuals()),
                      nullptr, x0);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.logging_type = ceres::SILENT;
  so.max_num_iterations = 50;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &pb, &sum);
  f.x0 << x0[0], x0[1], x0[2], x0[3];
  f.simulated = to_log_coordinates(simulate_log(p, log, f.x0, o_.hold, n_sub,
                                                PlantModel{DeadzoneKind::hard, 0.0}, hard_events()),
                                   p);
  set_fit_percent(f, log, p.N0);
  return f;
}

std::optional<std::pair<Status, std::string>> Fit::stop_reason(const std::string& what) {
  if (o_.interrupt && o_.interrupt->load())
    return std::make_pair(
        Status::interrupted,
        "interrupted in " + what + "; the estimates reached so far are kept (no standard errors)");
  double cost = 0;
  if (ms_->evaluate(&cost, nullptr, nullptr)) return std::nullopt;
  std::ostringstream os;
  os.precision(6);
  os << what << ": the fit's cost is not finite at the estimates";
  for (size_t i = 0; i < free_names_.size(); ++i)
    os << (i ? ", " : " (") << free_names_[i] << " " << ms_->theta()[i];
  os << "): the model's response overflows on these logs; check them for outliers, and the "
        "initial values";
  return std::make_pair(Status::failed, os.str());
}

void Fit::finish_stopped(IdentifyResult& r, Status st, const std::string& msg) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int P = int(free_idx_.size());
  r.status = st;
  r.message = msg;
  r.plant = current_plant();
  r.sigma2 = nan;
  r.covariance = r.covariance_model = r.covariance_robust = r.correlation =
      Eigen::MatrixXd::Constant(P, P, nan);
  r.covariance_method = "none";
  for (int i = 0; i < P; ++i) {
    ParameterEstimate& e = r.estimates[i];
    e.value = ms_->theta()[i];
    e.std = e.std_model = e.std_robust = e.std_bootstrap = e.ci_low = e.ci_high = nan;
  }
  if (st == Status::interrupted)
    for (size_t li = 0; li < logs_.size(); ++li) r.fits.push_back(log_fit(int(li)));
}

// Checks, start values, log setups and the multiple-shooting problem with its initial
// segment states.
void Fit::prepare(const std::vector<ExperimentLog>& validation, IdentifyResult& r) {
  check_options(o_);
  if (logs_.empty()) throw InputError("identify: no log given");
  for (const auto& l : logs_) validate_log(l);
  for (const auto& l : validation) validate_log(l);
  start_values(r);
  setup_logs();

  SegmentContext ctx;
  ctx.fixed = o_.plant;
  ctx.slot.fill(-1);
  for (size_t i = 0; i < free_idx_.size(); ++i) ctx.slot[free_idx_[i]] = int(i);
  ctx.hold = o_.hold;
  // The robust loss is switched on only once the model is close to the hard one: from
  // guesses off by a factor of 2 most residuals start far out, and a loss that discounts
  // them would discount the data.
  ctx.loss = LossType::none;
  ctx.loss_scale = o_.loss_scale;
  ms_ = std::make_unique<MultipleShooting>(ctx, make_segments(), theta0_);
  ms_->set_bounds(lower_, upper_);
  initial_states();
}

// ϱ_0: the smooth corner no wider than the gap, 1/(ϱ k) ≤ α_l + α_r, and the largest
// softening error (8), ≈ ln 2/ϱ, at most a tenth of the RMS logged torque.
double Fit::initial_rho() const {
  if (o_.rho_initial > 0) return o_.rho_initial;
  const PlantParams p0 = current_plant();
  const double gap = std::max(p0.alpha_l + p0.alpha_r, 1e-9);
  double tau_rms = 0;
  long n_tau = 0;
  for (const auto& l : logs_)
    for (double v : l.tau) tau_rms += v * v, ++n_tau;
  tau_rms = std::sqrt(tau_rms / double(std::max<long>(1, n_tau)));
  return std::max(1.0 / (std::max(p0.k_l, p0.k_r) * gap), 10.0 * std::log(2.0) / tau_rms);
}

// After a solve: stop (true) when interrupted or when the cost turned non-finite.
bool Fit::stopped(IdentifyResult& r, const std::string& what) {
  const auto why = stop_reason(what);
  if (why) {
    finish_stopped(r, why->first, why->second);
    r.wall_time = std::chrono::duration<double>(Clock::now() - t0_).count();
  }
  return bool(why);
}

// The segment states alone, then the continuation in ϱ: each stage fits at ϱ and multiplies
// it by rho_factor until the smooth-vs-hard mismatch is below tolerance (`converged`).
bool Fit::continuation(IdentifyResult& r, ceres::Solver::Summary& last, bool& converged) {
  // The segment states first, the parameters held at their initial guesses: the states then
  // start from a trajectory that fits the data, not from finite differences.
  last = solve(0, true);
  r.iterations += std::max(0, int(last.iterations.size()) - 1);
  if (stopped(r, "the initial fit of the segment states")) return true;
  // From a converged fit's estimates the continuation has nothing left to do for the hard
  // model: its job, estimates near the hard model's optimum, is where the fit starts.
  if (warm_ && hard_events()) {
    converged = true;
    return false;
  }
  for (int stage = 0; stage < o_.max_rho_stages; ++stage) {
    last = solve(stage, false, false, final_stage_solves());
    if (stopped(r, "stage " + std::to_string(stage) + " (rho " + std::to_string(rho_) + ")"))
      return true;
    RhoStage rs = stage_summary(last, false);
    r.iterations += std::max(0, rs.iterations);
    // Re-estimate the encoder noise only once the smooth model is close to the hard one:
    // residuals of a too-soft model would inflate it.
    if (rs.mismatch < 10.0) {
      if (o_.reweight) reweight();
      ms_->context().loss = o_.loss;
    }
    r.stages.push_back(rs);
    if (o_.progress) {
      std::ostringstream os;
      os << "identify: stage " << stage << " done: rho " << rho_ << ", " << rs.iterations
         << " iterations, cost " << rs.cost << ", smooth-vs-hard mismatch " << rs.mismatch
         << " std errors";
      o_.progress(os.str());
    }
    // hard_events: the final solve fits the hard model itself, so the continuation only has
    // to bring the estimates close (events_switch) — the high-ϱ stages, where every impact
    // is a kink inside a sub-step and Levenberg–Marquardt creeps, are skipped.
    if (rs.mismatch <
        (hard_events() ? std::max(o_.mismatch_tol, o_.events_switch) : o_.mismatch_tol)) {
      converged = true;
      break;
    }
    rho_ *= o_.rho_factor;
  }
  return false;
}

// Final solve with the re-estimated weights (and the robust loss): on the hard model (2) with
// event-located RK4 (hard_events), else at the last soft degree.
bool Fit::final_stage(IdentifyResult& r, ceres::Solver::Summary& last) {
  ms_->context().loss = o_.loss;
  if (hard_events()) {
    if (o_.reweight) reweight();
    last = solve(int(r.stages.size()), false, true);
    if (stopped(r, "the hard-model stage")) return true;
    const RhoStage rs = stage_summary(last, true);
    r.iterations += std::max(0, rs.iterations);
    r.stages.push_back(rs);
    if (o_.progress) {
      std::ostringstream os;
      os << "identify: hard-model stage (event-located RK4) done: " << rs.iterations
         << " iterations, cost " << rs.cost;
      o_.progress(os.str());
    }
  } else if (o_.reweight || o_.loss != LossType::none) {
    last = solve(int(r.stages.size()));
    if (stopped(r, "the final stage")) return true;
    const RhoStage rs = stage_summary(last, false);
    r.iterations += std::max(0, rs.iterations);
    r.stages.push_back(rs);
  }
  return false;
}

// The residual RMS of the final model against the hard deadzone (2) with plain RK4.
void Fit::hard_model_check(IdentifyResult& r) {
  SegmentContext hard = ms_->context();
  hard.model = PlantModel{DeadzoneKind::hard, 0.0};
  hard.events = false;
  r.rms_smooth = weighted_rms(ms_->context(), true);
  r.rms_hard = weighted_rms(hard, true);
}

// Covariance, correlation and the estimates with their standard errors; true when the
// covariance could not be evaluated (status failed).
bool Fit::uncertainty(IdentifyResult& r, UncertaintyResult& u) {
  r.plant = current_plant();
  UncertaintyOptions uo;
  uo.rcond = o_.identifiability_rcond;
  uo.max_relative_std = o_.max_relative_std;
  uo.cluster_segments = o_.cluster_segments;
  uo.threads = o_.threads;
  // Signed parameters may be 0: their scale is physical. δ: the gap as a load angle,
  // (α_l + α_r)/N0 (δ moves the gap's edges by N0·δ); tau_bias: the RMS applied torque.
  double tau_rms = 0;
  long n_tau = 0;
  for (const auto& l : logs_)
    for (double v : l.tau) tau_rms += v * v, ++n_tau;
  tau_rms = r.plant.K_t * std::sqrt(tau_rms / double(std::max<long>(1, n_tau)));
  // T_cm, T_cl may be 0 (no Coulomb friction: the compare_coulomb fit of a log without it):
  // a friction torque's scale is the RMS applied torque, as tau_bias's.
  // α_l, α_r may be 0 (a rigid drive: issue 16's "no backlash detected"): their scale is the
  // resolution of θ = θ_m − N0 θ_l in the data, √(σ_m² + N0² σ_l²) (the finest log's), so
  // an α at 0 whose std is below max_relative_std of it is an estimate, not a lost direction.
  double theta_resolution = std::numeric_limits<double>::infinity();
  for (const auto& st : setup_)
    theta_resolution = std::min(theta_resolution, std::hypot(st.sig_m, r.plant.N0 * st.sig_l));
  if (!std::isfinite(theta_resolution)) theta_resolution = 0.0;
  for (int i : free_idx_)
    uo.scale_floor.push_back(i == kDelta     ? (r.plant.alpha_l + r.plant.alpha_r) / r.plant.N0
                             : i == kTauBias ? tau_rms
                             : (i == kAlphaL || i == kAlphaR) ? theta_resolution
                             : (i == kTcm || i == kTcl)       ? tau_rms
                                                              : 0.0);
  u = parameter_uncertainty(*ms_, free_names_, uo);
  if (!u.evaluated) {
    finish_stopped(r, Status::failed, "covariance: " + u.note);
    r.wall_time = std::chrono::duration<double>(Clock::now() - t0_).count();
    return true;
  }
  r.sigma2 = u.sigma2;
  r.num_residuals = u.m;
  r.num_parameters = u.p;
  r.covariance_model = u.covariance_model;
  r.covariance_robust = u.covariance_robust;
  r.clusters = u.clusters;
  // robust and max need the sandwich (enough clusters); else the model covariance (which the
  // bootstrap replaces below).
  const bool robust =
      (o_.covariance == CovarianceKind::robust || o_.covariance == CovarianceKind::max) &&
      u.robust_available;
  r.covariance_method = robust ? to_string(o_.covariance) : "model";
  r.covariance = robust ? u.covariance_robust : u.covariance_model;
  BootstrapResult boot;
  const bool use_boot = o_.covariance == CovarianceKind::bootstrap;
  if (use_boot) {
    boot = bootstrap(r, u);
    r.covariance_method = "bootstrap";
    r.covariance = boot.covariance;
  } else if (robust &&
             o_.covariance == CovarianceKind::max) {  // D R_robust D (uncertainty_kind.hpp)
    const Eigen::VectorXd sr = u.covariance_robust.diagonal().cwiseSqrt();
    const Eigen::VectorXd d = sr.cwiseMax(u.covariance_model.diagonal().cwiseSqrt());
    const Eigen::VectorXd f = d.cwiseQuotient(sr);
    r.covariance = f.asDiagonal() * u.covariance_robust * f.asDiagonal();
  }
  r.covariance_crosscheck = u.crosscheck;
  r.identifiability_note = u.note;
  // Motor only: the load angle's offset is unmeasured, so one gap edge is measured only
  // relative to the other (fixed) one, weakly, and its std is too small: the paper's 20 s
  // log, k_l, k_r, alpha_r free, 8 sensor seeds: alpha_r's spread 22 % against a mean std
  // of 12 %, 6 of 8 intervals covering (k_l, k_r: spread/std 1.5 and 0.9, 0.05 %).
  const bool motor_only = std::any_of(logs_.begin(), logs_.end(),
                                      [](const ExperimentLog& l) { return l.motor_only(); });
  const bool al = std::count(free_idx_.begin(), free_idx_.end(), int(kAlphaL)) > 0;
  const bool ar = std::count(free_idx_.begin(), free_idx_.end(), int(kAlphaR)) > 0;
  if (motor_only && al != ar)
    r.identifiability_note +=
        std::string(r.identifiability_note.empty() ? "" : "; ") +
        "motor encoder only: " + (al ? "alpha_l" : "alpha_r") +
        " is measured relative to the fixed " + (al ? "alpha_r" : "alpha_l") +
        " (the load angle's offset is not measured), weakly, and its std is too small (about 2x "
        "in a Monte Carlo study): treat it as indicative, or log the load encoder";
  const int P = int(free_idx_.size());
  r.correlation = Eigen::MatrixXd::Constant(P, P, std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < P; ++i)
    for (int j = 0; j < P; ++j)
      r.correlation(i, j) = r.covariance(i, j) / std::sqrt(r.covariance(i, i) * r.covariance(j, j));
  for (int i = 0; i < P; ++i) {
    ParameterEstimate& e = r.estimates[i];
    e.value = ms_->theta()[i];
    const bool bad = std::find(u.not_identifiable.begin(), u.not_identifiable.end(), i) !=
                     u.not_identifiable.end();
    e.identifiable = !bad;
    e.std = std::sqrt(r.covariance(i, i));
    e.std_model = std::sqrt(u.covariance_model(i, i));
    e.std_robust = std::sqrt(u.covariance_robust(i, i));
    e.std_bootstrap = use_boot ? e.std : std::numeric_limits<double>::quiet_NaN();
    e.ci_low = e.value - 1.96 * e.std;
    e.ci_high = e.value + 1.96 * e.std;
    if (use_boot) {
      e.ci_basic_low = e.value + boot.lower_offset[i];
      e.ci_basic_high = e.value + boot.upper_offset[i];
    }
    const double tol = 1e-9 * std::max(1.0, std::abs(e.value));
    e.at_bound = std::abs(e.value - e.lower) <= tol ||
                 (std::isfinite(e.upper) && std::abs(e.value - e.upper) <= tol);
    if (bad) r.not_identifiable.push_back(e.name);
  }
  return false;
}

// covariance: bootstrap (bootstrap.hpp) at the estimate: each log's encoder counts (given,
// or from its data), the dither left of the fit's encoder noise beside the quantisation,
// σ_d² = max(0, σ² − q²/12), the speeds' and the torque's noise as the fit weighted them.
BootstrapResult Fit::bootstrap(IdentifyResult& r, const UncertaintyResult& u) {
  std::vector<BootstrapLogNoise> noise;
  for (size_t li = 0; li < logs_.size(); ++li) {
    const LogSetup& st = setup_[li];
    const ExperimentLog& log = logs_[li];
    BootstrapLogNoise n;
    n.log = &log;
    n.quantum_theta_m = o_.bootstrap.quantum_theta_m >= 0 ? o_.bootstrap.quantum_theta_m
                                                          : encoder_quantum(log.theta_m);
    n.quantum_theta_l = log.motor_only()                    ? 0.0
                        : o_.bootstrap.quantum_theta_l >= 0 ? o_.bootstrap.quantum_theta_l
                                                            : encoder_quantum(log.theta_l);
    n.dither_theta_m =
        std::sqrt(std::max(0.0, st.sig_m * st.sig_m - n.quantum_theta_m * n.quantum_theta_m / 12));
    n.dither_theta_l =
        std::sqrt(std::max(0.0, st.sig_l * st.sig_l - n.quantum_theta_l * n.quantum_theta_l / 12));
    n.noise_omega_m = st.sig_wm;
    n.noise_omega_l = st.sig_wl;
    n.torque = st.tn;
    noise.push_back(n);
    r.bootstrap_quantum_theta_m.push_back(n.quantum_theta_m);
    r.bootstrap_quantum_theta_l.push_back(n.quantum_theta_l);
    r.bootstrap_dither_theta_m.push_back(n.dither_theta_m);
    r.bootstrap_dither_theta_l.push_back(n.dither_theta_l);
  }
  const Clock::time_point t0 = Clock::now();
  BootstrapResult b = linearised_bootstrap(*ms_, u.projected_jacobian, u.information_inverse,
                                           u.keep, noise, o_.bootstrap.samples, o_.bootstrap.seed);
  r.bootstrap_samples = b.samples;
  r.bootstrap_failures = b.failures;
  r.bootstrap_seed = (unsigned long)o_.bootstrap.seed;
  r.bootstrap_wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
  return b;
}

// The status and its message, in order of precedence: not identifiable, continuation not
// converged, Ceres' failure or iteration cap in the final stage, the hard-model check, ok.
void Fit::final_status(IdentifyResult& r, const UncertaintyResult& u,
                       const ceres::Solver::Summary& last, bool converged) const {
  std::ostringstream msg;
  // Motor only: no θ_l shows a fit that missed the load's motion, and reweighting takes any
  // residual for encoder noise. A motor residual far above the encoder's noise in the data
  // (third differences) is a fit that did not reach the data (a local minimum from the
  // initial guesses): none of its values is an estimate.
  std::string inadequate;
  for (size_t li = 0; li < logs_.size() && li < r.fits.size(); ++li) {
    if (!logs_[li].motor_only()) continue;
    const double ratio = r.fits[li].rms_theta_m / setup_[li].sig_m_data;
    if (ratio > kMotorOnlyResidualRatio) {
      std::ostringstream os;
      os.precision(3);
      os << "motor-only fit did not reach the data: " << logs_[li].name
         << ": the theta_m residual RMS " << r.fits[li].rms_theta_m << " rad is " << ratio
         << "x the encoder noise of the data (" << setup_[li].sig_m_data << " rad, limit "
         << kMotorOnlyResidualRatio
         << "x): a local minimum from the initial guesses, or a model the log does not follow; "
            "no value is an estimate (give better initial values, or log the load encoder)";
      inadequate = os.str();
      break;
    }
  }
  if (!inadequate.empty()) {
    r.status = Status::not_converged;
    msg << inadequate;
    if (!u.identifiable) {
      msg << "; not identifiable either:";
      for (const auto& n : r.not_identifiable) msg << " " << n;
    }
  } else if (!u.identifiable) {
    r.status = Status::not_identifiable;
    msg << "not identifiable from these logs:";
    for (const auto& n : r.not_identifiable) msg << " " << n;
    msg << " (" << u.note << ")";
  } else if (!converged) {
    r.status = Status::not_converged;
    // The mismatch of the last continuation stage (with hard_events, r.stages ends with the
    // hard-model stage, whose mismatch is 0 by construction).
    const RhoStage& smooth_last = r.stages[r.stages.size() - (hard_events() ? 2 : 1)];
    msg << "continuation in rho stopped after " << o_.max_rho_stages
        << " stages with smooth-vs-hard mismatch " << smooth_last.mismatch
        << " standard errors (tolerance "
        << (hard_events() ? std::max(o_.mismatch_tol, o_.events_switch) : o_.mismatch_tol) << ")";
  } else if (last.termination_type == ceres::FAILURE ||
             last.termination_type == ceres::USER_FAILURE) {
    r.status = Status::not_converged;
    msg << "Ceres failed: " << last.message;
  } else if (last.termination_type == ceres::NO_CONVERGENCE) {
    r.status = Status::not_converged;
    msg << "Levenberg–Marquardt stopped in the final stage after " << o_.max_iterations
        << " iterations without meeting its tolerances (" << last.message << ")";
  } else if (r.rms_hard > 1.1 * r.rms_smooth) {
    r.status = Status::not_converged;
    msg << "hard-model check failed: residual RMS " << r.rms_hard << " with the hard deadzone vs "
        << r.rms_smooth << " with the smooth one";
  } else {
    msg << "ok: " << r.stages.size() << " stages, " << r.iterations << " iterations";
    if (settled_)
      msg << " (final stage stopped by the settle rule: no free parameter moved more than "
          << o_.settle_tolerance << " relative over " << o_.settle_window << " iterations)";
  }
  // The bootstrap's left-out samples (a model that turned non-finite): said, never silent.
  if (r.bootstrap_failures > 0)
    msg << "; bootstrap: " << r.bootstrap_failures << " of " << r.bootstrap_samples
        << " samples failed (non-finite model) and are left out"
        << (r.bootstrap_samples - r.bootstrap_failures < 2 ? ": no standard errors" : "");
  r.message = msg.str();
}

IdentifyResult Fit::run(const std::vector<ExperimentLog>& validation) {
  t0_ = Clock::now();
  IdentifyResult r;
  prepare(validation, r);
  rho_ = initial_rho();
  ceres::Solver::Summary last;
  bool converged = false;
  if (continuation(r, last, converged)) return r;
  if (final_stage(r, last)) return r;
  hard_model_check(r);
  UncertaintyResult u;
  if (uncertainty(r, u)) return r;
  for (size_t li = 0; li < logs_.size(); ++li) r.fits.push_back(log_fit(int(li)));
  for (const auto& v : validation) r.fits.push_back(validation_fit(v));
  final_status(r, u, last, converged);
  r.wall_time = std::chrono::duration<double>(Clock::now() - t0_).count();
  return r;
}

}  // namespace

namespace {

IdentifyResult run_fit(const std::vector<ExperimentLog>& logs, const IdentifyOptions& options,
                       const std::vector<ExperimentLog>& validation, bool warm = false) {
  Fit fit(logs, options, warm);
  IdentifyResult r = fit.run(validation);
  r.motor_only =
      std::any_of(logs.begin(), logs.end(), [](const ExperimentLog& l) { return l.motor_only(); });
  r.hold_choice.chosen = options.hold;
  // A hold chosen by the user: the steps test still runs (it is cheap) and a held-looking
  // torque under linear or cubic interpolation gets a note (input_hold: auto decides it).
  if (options.hold != InputHold::zoh) {
    r.hold_choice.repeated_fraction = repeated_torque_fraction(logs);
    if (r.hold_choice.repeated_fraction >= kHeldRepeatedFraction) {
      std::ostringstream note;
      note << "the logged torque looks held (" << 100.0 * r.hold_choice.repeated_fraction
           << " % of consecutive samples equal) but input_hold is " << to_string(options.hold)
           << ": consider input_hold: zoh (or auto)";
      r.hold_choice.note = note.str();
    }
  }
  return r;
}

// −2 ln L of the fitted logs' measurement residuals (hold_choice.hpp); NaN when the fit
// produced no log fits (stopped early).
double hold_score(const IdentifyResult& r) {
  double s = 0;
  int n_logs = 0;
  for (const auto& f : r.fits) {
    if (f.held_out) continue;
    ++n_logs;
    const double n = double(f.simulated.size());
    s += n * std::log(f.rms_theta_m * f.rms_theta_m);
    if (!f.motor_only) s += n * std::log(f.rms_theta_l * f.rms_theta_l);
  }
  return n_logs > 0 ? s : std::numeric_limits<double>::quiet_NaN();
}

// input_hold: auto (hold_choice.hpp).
IdentifyResult identify_auto_hold(const std::vector<ExperimentLog>& logs,
                                  const IdentifyOptions& options,
                                  const std::vector<ExperimentLog>& validation) {
  for (const auto& l : logs) validate_log(l);
  HoldChoice hc;
  hc.automatic = true;
  hc.repeated_fraction = repeated_torque_fraction(logs);
  IdentifyOptions o = options;
  o.hold_auto = false;
  std::ostringstream note;
  note.precision(4);
  if (hc.repeated_fraction >= kHeldRepeatedFraction) {
    o.hold = InputHold::zoh;
    IdentifyResult r = run_fit(logs, o, validation);
    hc.chosen = InputHold::zoh;
    hc.method = "steps";
    note << "zoh: " << 100.0 * hc.repeated_fraction
         << " % of consecutive torque samples are equal (a held command logged faster than "
            "it changes; threshold "
         << 100.0 * kHeldRepeatedFraction << " %)";
    hc.note = note.str();
    r.hold_choice = hc;
    return r;
  }
  if (o.progress) o.progress("identify: input_hold auto: fit with linear ...");
  o.hold = InputHold::linear;
  IdentifyResult rl = run_fit(logs, o, validation);
  if (rl.status == Status::interrupted) {
    hc.method = "fit_comparison";
    hc.note = "interrupted in the linear fit: the zoh fit was not run (linear kept)";
    rl.hold_choice = hc;
    return rl;
  }
  if (o.progress) o.progress("identify: input_hold auto: fit with zoh ...");
  o.hold = InputHold::zoh;
  // The two holds differ by half a sample of input delay, so their optima are close: the zoh
  // fit starts from the linear one's estimates at its last soft degree (a converged fit's),
  // which skips the continuation from the guesses (all of it under hard_events: Fit's `warm`).
  const bool warm = rl.status == Status::ok && !rl.stages.empty();
  if (warm) {
    for (auto& f : o.free) f.initial = plant_param(rl.plant, f.index);
    o.rho_initial = rl.stages.back().rho;
  }
  IdentifyResult rz = run_fit(logs, o, validation, warm);
  hc.method = "fit_comparison";
  hc.score_linear = hold_score(rl);
  hc.score_zoh = hold_score(rz);
  hc.delta = hc.score_linear - hc.score_zoh;
  // The larger score loses; a NaN one (a fit stopped early) loses to a finite one.
  const bool zoh = std::isfinite(hc.score_zoh) && !(hc.score_linear <= hc.score_zoh);
  IdentifyResult& win = zoh ? rz : rl;
  const IdentifyResult& lose = zoh ? rl : rz;
  hc.chosen = zoh ? InputHold::zoh : InputHold::linear;
  for (const auto& e : lose.estimates) {
    hc.alternative_names.push_back(e.name);
    hc.alternative_values.push_back(e.value);
  }
  note << (zoh ? "zoh" : "linear") << ": -2 ln L of the residuals " << hc.score_linear
       << " (linear) vs " << hc.score_zoh << " (zoh), delta " << hc.delta << " (> 0 favours zoh); "
       << 100.0 * hc.repeated_fraction << " % of consecutive torque samples equal";
  if (std::abs(hc.delta) < kWeakHoldEvidence)
    note << "; weak evidence (|delta| < " << kWeakHoldEvidence
         << "): the two holds fit these logs about equally well";
  hc.note = note.str();
  win.hold_choice = hc;
  win.wall_time += lose.wall_time;
  return std::move(win);
}

}  // namespace

namespace {

IdentifyResult identify_one_model(const std::vector<ExperimentLog>& logs,
                                  const IdentifyOptions& options,
                                  const std::vector<ExperimentLog>& validation) {
  if (options.hold_auto) return identify_auto_hold(logs, options, validation);
  return run_fit(logs, options, validation);
}

// compare_coulomb (model_choice.hpp): the fit with the Coulomb frictions free, then without
// them (fixed at 0); the chosen one is returned with the comparison.
IdentifyResult identify_compare_coulomb(const std::vector<ExperimentLog>& logs,
                                        const IdentifyOptions& options,
                                        const std::vector<ExperimentLog>& validation) {
  IdentifyOptions without = options;
  without.free.clear();
  for (const auto& f : options.free)
    if (f.index != kTcm && f.index != kTcl) without.free.push_back(f);
  if (without.free.size() == options.free.size())
    throw InputError(
        "identify.compare_coulomb: T_cm or T_cl must be free (the model without "
        "Coulomb friction fixes them at 0)");
  if (without.free.empty())
    throw InputError(
        "identify.compare_coulomb: the model without Coulomb friction would have no "
        "free parameter");
  without.plant.T_cm = 0.0;
  without.plant.T_cl = 0.0;
  // The two models' fits are independent: side by side (parallel_for, bit-identical to one
  // thread; serial under --workers 1 or inside a Monte Carlo's seeds), each with its own hold
  // under input_hold: auto.
  if (options.progress)
    options.progress("identify: compare_coulomb: fits with and without Coulomb friction ...");
  const auto t0 = Clock::now();
  IdentifyResult fits[2];
  parallel_for(2, [&](size_t i) {
    fits[i] = identify_one_model(logs, i == 0 ? options : without, validation);
  });
  IdentifyResult& with = fits[0];
  IdentifyResult& no = fits[1];
  if (with.status == Status::interrupted) return std::move(with);
  CoulombComparison c = choose_coulomb(with, no);
  IdentifyResult& win = c.chosen == "coulomb" ? with : no;
  win.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();  // both fits
  win.coulomb_comparison = std::move(c);
  return std::move(win);
}

}  // namespace

IdentifyResult identify(const std::vector<ExperimentLog>& logs, const IdentifyOptions& options,
                        const std::vector<ExperimentLog>& validation) {
  IdentifyResult r = options.compare_coulomb ? identify_compare_coulomb(logs, options, validation)
                                             : identify_one_model(logs, options, validation);
  r.backlash = detect_backlash(r);
  return r;
}

}  // namespace gts
