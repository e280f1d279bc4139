// ClosedLoop's fast right-hand side (sim/closed_loop.hpp, rhs_fl_hard) and integrate_closed_loop
// (sim/integrate_closed_loop.hpp): taken exactly for the FL law on the hard deadzone with the
// live law and a step reference, and bit for bit the numbers of the generic rhs(): on random
// states in every mode, and for whole runs (events, a law/plant mismatch, a torque limit, the
// stiff switching of a long run, a singular law).
#include <catch2/catch.hpp>
#include <cstring>
#include <random>
#include <vector>

#include "model/errors.hpp"
#include "sim/closed_loop.hpp"
#include "sim/dopri5.hpp"
#include "sim/integrate_closed_loop.hpp"
#include "support/paper_cases.hpp"

using namespace gts;
using gts::test::generic_plant;
using gts::test::paper_problem;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

ClosedLoop loop_of(const SimulationProblem& pb, const PlantParams& law) {
  return ClosedLoop(pb.plant, pb.plant_model, pb.controller, pb.reference, law);
}

// Every sample and step of a run, and its statistics.
struct Trace {
  std::vector<double> t, v;
  void sample(double tt, const ClosedLoop::State& x, int mode) {
    t.push_back(tt);
    for (int i = 0; i < 6; ++i) v.push_back(x[i]);
    v.push_back(mode);
  }
  void step(double tt, const ClosedLoop::State& x, int) {
    t.push_back(tt);
    for (int i = 0; i < 6; ++i) v.push_back(x[i]);
  }
  void event(double tt, const ClosedLoop::State&, int i, int, int) {
    t.push_back(tt);
    v.push_back(i);
  }
};

Status check_same_runs(const SimulationProblem& pb, const PlantParams& law) {
  ClosedLoop generic = loop_of(pb, law), fast = loop_of(pb, law);
  REQUIRE(fast.fl_hard_live());
  Trace a, b;
  const IntegratorStats sa =
      integrate_dopri5(generic, 0.0, initial_loop_state(pb), pb.t_final, pb.integrator, a);
  const IntegratorStats sb =
      integrate_closed_loop(fast, 0.0, initial_loop_state(pb), pb.t_final, pb.integrator, b);
  CHECK(sa.status == sb.status);
  CHECK(sa.steps_accepted == sb.steps_accepted);
  CHECK(sa.steps_rejected == sb.steps_rejected);
  CHECK(sa.rhs_evals == sb.rhs_evals);
  CHECK(sa.events == sb.events);
  CHECK(sa.steps_stiff == sb.steps_stiff);
  CHECK(sa.switches == sb.switches);
  CHECK(same_bits(sa.t_end, sb.t_end));
  REQUIRE(a.t.size() == b.t.size());
  REQUIRE(a.v.size() == b.v.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.t.size(); ++i) differ += !same_bits(a.t[i], b.t[i]);
  for (size_t i = 0; i < a.v.size(); ++i) differ += !same_bits(a.v[i], b.v[i]);
  CHECK(differ == 0);
  CHECK(same_bits(generic.last_torque(), fast.last_torque()));
  return sb.status;
}

}  // namespace

TEST_CASE("ClosedLoop fast path: taken for the FL law on the hard deadzone only", "[sim][fast]") {
  const SimulationProblem fl = paper_problem(ControllerType::fl, 20.0, 10.0);
  CHECK(loop_of(fl, fl.plant).fl_hard_live());
  auto off = [&](auto&& change) {
    SimulationProblem pb = fl;
    change(pb);
    return !loop_of(pb, pb.plant).fl_hard_live();
  };
  CHECK(off([](SimulationProblem& pb) { pb.controller.type = ControllerType::fl_printed; }));
  CHECK(off([](SimulationProblem& pb) { pb.controller.type = ControllerType::pd; }));
  CHECK(off([](SimulationProblem& pb) { pb.controller.type = ControllerType::pd_observer; }));
  CHECK(off([](SimulationProblem& pb) { pb.plant_model.kind = DeadzoneKind::smooth; }));
  CHECK(off([](SimulationProblem& pb) { pb.controller.sample_time = 1e-3; }));
  CHECK(off([](SimulationProblem& pb) { pb.plant.T_cm = 1e-3; }));
  CHECK(off([](SimulationProblem& pb) { pb.plant.T_cl = 1e-3; }));
  CHECK(off([](SimulationProblem& pb) { pb.reference.type = Reference::Type::ramp; }));
}

TEST_CASE("ClosedLoop fast path: rhs_fl_hard gives rhs()'s numbers bit for bit", "[sim][fast]") {
  // The generic plant (no special values), a law on other parameters (model mismatch), a
  // torque limit that binds, ϱ from soft to stiff; states around the gap in all three modes,
  // times before, at and after the step and the segment's end.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  size_t compared = 0, singular = 0;
  for (double rho : {2.0, 20.0, 400.0, 1e5}) {
    for (double limit : {std::numeric_limits<double>::infinity(), 0.05}) {
      SimulationProblem pb = paper_problem(ControllerType::fl, rho, 10.0);
      pb.plant = generic_plant();
      pb.controller.torque_limit = limit;
      pb.reference.initial = 0.3;
      pb.reference.time = 1.0;
      PlantParams law = pb.plant;
      law.J_l *= 1.07;
      law.k_r *= 0.93;
      law.alpha_l *= 1.2;
      ClosedLoop generic = loop_of(pb, law), fast = loop_of(pb, law);
      REQUIRE(fast.fl_hard_live());
      for (int k = 0; k < 2000; ++k) {
        ClosedLoop::State x;
        x << uni(rng), 0.5 * uni(rng), 0.0, 2.0 * uni(rng), 0.0, 0.0;
        // θ within ±3 gap widths of the gap
        x[2] = pb.plant.N0 * x[0] + 0.01 * uni(rng);
        const double t = k % 4 == 0 ? 1.0 : k % 4 == 1 ? 0.5 : 2.0 + uni(rng);
        for (int mode : {-1, 0, 1}) {
          ClosedLoop::State da, db;
          generic.clear_failure();
          fast.clear_failure();
          generic.rhs(t, x, mode, da);
          fast.rhs_fl_hard(t, x, mode, db);
          CHECK(generic.failure() == fast.failure());
          singular += generic.failure() != Status::ok;
          for (int i = 0; i < 6; ++i) {
            if (!same_bits(da[i], db[i])) {
              INFO("rho " << rho << " limit " << limit << " t " << t << " mode " << mode << " i "
                          << i << ": " << da[i] << " vs " << db[i]);
              CHECK(same_bits(da[i], db[i]));
            }
          }
          CHECK(same_bits(generic.last_torque(), fast.last_torque()));
          ++compared;
        }
      }
    }
  }
  CHECK(compared == 4 * 2 * 2000 * 3);
  CHECK(singular > 0);  // ϱ = 1e5 puts states in the gap where ι is below iota_min
}

TEST_CASE("integrate_closed_loop: the fast path's runs equal the generic ones bit for bit",
          "[sim][fast]") {
  SECTION("the paper step, 10 s, events in both directions") {
    const SimulationProblem pb = paper_problem(ControllerType::fl, 20.0, 10.0);
    check_same_runs(pb, pb.plant);
  }
  SECTION("a mismatched law and a binding torque limit, a late step") {
    SimulationProblem pb = paper_problem(ControllerType::fl, 5.0, 8.0);
    pb.controller.torque_limit = 0.1;
    pb.reference.initial = 1.0;
    pb.reference.time = 2.5;
    PlantParams law = pb.plant;
    law.J_l *= 1.1;
    law.alpha_r *= 0.8;
    check_same_runs(pb, law);
  }
  SECTION("a 300 s run at rest: the stiff switching (RODAS4) on the fast right-hand side") {
    SimulationProblem pb = paper_problem(ControllerType::fl, 20.0, 300.0);
    pb.integrator.output_dt = 1.0;
    pb.integrator.stiff_switching = true;
    CHECK(check_same_runs(pb, pb.plant) == Status::ok);
  }
  SECTION("a singular law (ϱ too large for the gap): the same failure at the same time") {
    SimulationProblem pb = paper_problem(ControllerType::fl, 1e5, 10.0);
    CHECK(check_same_runs(pb, pb.plant) == Status::controller_singular);
  }
}
