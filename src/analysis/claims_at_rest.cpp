// Claim 8.6 of `gts verify`: the steady state (23) presumes that the loop comes to rest. On the
// hard plant it need not: a rest point in the gap can repel the motor (rest_decay_rate < 0,
// analysis/rest_analysis.hpp), and a loop whose rest points all attract can still hunt, a
// limit cycle through both flanks (contact_decay_rate < 0, analysis/contact_stability.hpp).
// The row gives both closed-form rates for the design and long runs from several initial
// states (analysis/hunting_check.hpp) as the evidence.
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/claims.hpp"
#include "analysis/hunting_check.hpp"
#include "analysis/rest_stability.hpp"

namespace gts {

void claims_at_rest(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                    std::vector<DataTable>& tables) {
  const VerifyInputs& in = ctx.in;
  SimulationProblem pb;
  pb.plant = in.plant;
  pb.controller = in.design;
  pb.reference.type = Reference::Type::step;
  pb.reference.value = in.reference.type == Reference::Type::step ? in.reference.value : 2.0;
  pb.x0 = in.x0;
  pb.integrator.max_steps = 5'000'000;
  const std::optional<RestStability> rs = rest_stability(pb);
  const HuntingCheck hc = hunting_check(pb, hunting_starts(pb, in.hunting_random_states));

  DataTable t{"hunting_runs",
              {"theta_l0", "omega_l0", "theta_m0", "omega_m0", "tail_load_motion", "final_error",
               "limit_cycle", "at_rest"},
              {}};
  double worst_motion = 0.0;
  for (const HuntingRun& r : hc.runs) {
    t.rows.push_back({r.start.x0[0], r.start.x0[1], r.start.x0[2], r.start.x0[3], r.tail_motion,
                      r.final_error, r.limit_cycle ? 1.0 : 0.0, r.at_rest ? 1.0 : 0.0});
    worst_motion = std::max(worst_motion, r.tail_motion);
  }
  tables.push_back(t);

  // The slowest contact mode against the contact stiffness, 1e-5 … 1 × max k (61 points,
  // log-spaced): where the loop is closest to hunting, below the analysed range too.
  std::vector<double> fractions;
  for (int i = 0; i <= 60; ++i) fractions.push_back(std::pow(10.0, -5.0 + 5.0 * i / 60.0));
  const std::vector<double> profile = contact_rate_profile(pb, fractions);
  DataTable tp{
      "contact_rate_vs_stiffness", {"stiffness_fraction", "stiffness", "slowest_decay_rate"}, {}};
  const double kmax = std::max(pb.plant.k_l, pb.plant.k_r);
  const double lo = rs ? rs->contact_lo : 0.01;
  double below = std::numeric_limits<double>::infinity(), below_at = 0.0;
  for (size_t i = 0; i < profile.size(); ++i) {
    tp.rows.push_back({fractions[i], fractions[i] * kmax, profile[i]});
    if (fractions[i] < lo * (1.0 - 1e-12) && profile[i] < below)
      below = profile[i], below_at = fractions[i];
  }
  if (!profile.empty()) tables.push_back(tp);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double rest = rs ? rs->rest_decay_rate : nan;
  const double contact = rs ? rs->contact_decay_rate : nan;
  const bool singular = rs && rs->singular;
  const bool predicted = !singular && rest > 0.0 && contact > 0.0;
  const int moving = hc.not_at_rest(), cycles = hc.limit_cycles(), n = int(hc.runs.size());
  std::string first_moving;
  for (const HuntingRun& r : hc.runs)
    if (!r.at_rest) {
      first_moving = "\"" + r.start.label + "\"" +
                     (r.limit_cycle ? " (a limit cycle)" : " (still moving, no limit cycle)");
      break;
    }

  ClaimRow r;
  r.id = "8.6";
  r.claim =
      "(23) presumes that the loop comes to rest: for this design every rest point of the "
      "gap attracts and the loop does not hunt";
  r.paper = "y → y_ss (the linearised loop (20) is exponentially stable)";
  std::string rates = "the law is singular at rest in the gap";
  if (rs && !singular)
    rates = "rest_decay_rate " + fmt(rest, 4) + " 1/s, contact_decay_rate " + fmt(contact, 4) +
            " 1/s (contact stiffness " + fmt(rs->contact_lo, 2) + "…" + fmt(rs->contact_hi, 2) +
            " × max k); below that range the slowest contact mode decays at ≥ " + fmt(below, 3) +
            " 1/s (least at " + fmt(below_at, 2) + " × max k" +
            (below < 0 ? ": unstable there, contact_rate_vs_stiffness.csv)" : ")");
  r.toolkit = rates + "; " + std::to_string(moving) + " of " + std::to_string(n) + " runs of " +
              fmt(hc.options.t_final) + " s not at rest, " + std::to_string(cycles) +
              " in a limit cycle (largest load motion over the last " + fmt(hc.options.tail) +
              " s: " + fmt(worst_motion, 3) + " rad)";
  if (singular || moving > 0)
    r.verdict = "fails";
  else if (predicted)
    r.verdict = "holds";
  else
    r.verdict =
        "holds only in these runs: a negative decay rate means it can hunt from other states";
  r.evidence = moving > 0
                   ? "not at rest from " + first_moving + " (hunting_runs.csv)"
                   : "starts: x0, rest at 0, r − 0.1, r + 0.1 moving back, r − 0.01, the gear "
                     "past each flank, " +
                         std::to_string(in.hunting_random_states) +
                         " seeded random states (hunting_runs.csv); at rest: load motion ≤ " +
                         fmt(hc.options.tol, 2) + " rad over the tail and no limit cycle";
  r.numbers = {{"rest_decay_rate", rest},
               {"contact_decay_rate", contact},
               {"runs", double(n)},
               {"runs_not_at_rest", double(moving)},
               {"runs_limit_cycle", double(cycles)},
               {"worst_tail_motion", worst_motion},
               {"contact_rate_min_below_range", below},
               {"contact_rate_min_below_range_at", below_at}};
  rows.push_back(r);
}

}  // namespace gts
