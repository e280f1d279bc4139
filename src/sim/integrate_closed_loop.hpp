#pragma once
// integrate_dopri5 on a ClosedLoop, through its fast right-hand side where it has one
// (ClosedLoop::fl_hard_live: FL law, hard deadzone, live law, step reference), else through
// rhs(). The two give the same numbers bit for bit; the fast one is the paper step's kernel at
// 1.06–1.11× the hand-written floor instead of 1.5× (benches/README.md, session 14).
#include "sim/closed_loop.hpp"
#include "sim/dopri5.hpp"

namespace gts {

template <class Obs>
IntegratorStats integrate_closed_loop(ClosedLoop& loop, double t0, const ClosedLoop::State& x0,
                                      double t_final, const IntegratorOptions& o, Obs& obs) {
  if (loop.fl_hard_live()) {
    ClosedLoopFlHard fast(loop);
    return integrate_dopri5(fast, t0, x0, t_final, o, obs);
  }
  return integrate_dopri5(loop, t0, x0, t_final, o, obs);
}

}  // namespace gts
