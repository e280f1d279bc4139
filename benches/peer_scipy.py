#!/usr/bin/python3
"""SciPy peer of benches/bench_simulate.cpp: the same closed loop integrated by
scipy.integrate.solve_ivp(method='RK45') (the same Dormand–Prince 5(4) pair as gts'
DOPRI5), at the same tolerances.

Model (transcribed from src/model/deadzone.hpp, src/model/plant.hpp,
src/control/fl_law.hpp and src/control/closed_loop_rhs.hpp; scalar Python floats and
the math module, no numpy in the right-hand side):
  * plant: state equations (14) with the HARD deadzone (2), Table I parameters;
  * controller: the feedback-linearising law DERIVED from (14)-(16) (ControllerType::fl),
      tau = J_m/(N0 iota) [J_l u - N0 lambda thdot^2 + N0^2 iota z3 + c_l z4] + T_s + c_m w_m,
      u = -k.z + k_g r                                                      (21)
    with T_s (3), iota (16), lambda computed on the smooth model with rho = 20 and the
    overflow-free forms of deadzone.hpp:
      softplus(x)/rho = x/rho + log1p(exp(-x))/rho for x > 0, log1p(exp(x))/rho otherwise
                        (linear part x/rho supplied exactly),
      S(x) = 1/(1+e^-x) for x >= 0, e^x/(1+e^x) otherwise,
      S(x)(1-S(x)) = e^-|x| / (1+e^-|x|)^2;
    or the PD law (25) with the derivative on the measurement, tau = kp (r - th_l) - kd w_l;
  * the state has gts' six components [th_l, w_l, th_m, w_m, w_m_hat, T_hat]; the last two
    (Brandenburg observer, unused here) have zero derivative, exactly as in gts, so the RMS
    error norm over the state — the same in both codes — is taken over the same vector.
  * k and k_g are computed here from the poles (numpy.poly and -1/(c^T A_c^-1 b)),
    independently of gts' pole placement.

Integration (default, `mode_locked=True`): the same mode-locked scheme as gts. The piece
of (2) is frozen per solve_ivp call; terminal events at theta = alpha_r and
theta = -alpha_l (with the crossing direction the current piece implies) stop the call,
the piece is switched and solve_ivp restarts from the located event state. With
`mode_locked=False` the hard deadzone is evaluated directly and RK45 integrates across
the kinks (its step control copes by rejecting steps; accuracy is lower).

Run as a script: prints the final state as one JSON line.
"""
import argparse
import json
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp

# Table I of the paper (SI units), as in gts::PlantParams.
J_m, J_l, c_m, c_l, N0 = 0.01, 0.5, 0.1, 0.12, 5.0
k_l, k_r, alpha_l, alpha_r = 0.2, 0.3, 0.002, 0.001
RHO = 20.0                       # soft degree of (3) used in the law
POLES = [-3.0, -3.0, -3.0, -3.0]
KP, KD = 0.5, 0.05               # PD (25)
R_STEP = 2.0                     # step reference r = 2 rad from t = 0
X0 = [2.0, 0.5, 10.0, 1.0, 1.0, 0.0]   # paper x0; observer w_m_hat(0) = w_m(0), T_hat = 0
T_FINAL = 10.0
RTOL, ATOL = 1e-8, 1e-10         # same pair as bench_simulate.cpp
IOTA_MIN_REL = 1e-12             # gts ControllerSpec::iota_min

GAP, RIGHT, LEFT = 0, 1, -1


def gains_from_poles(poles):
    """k (u = -k.z + k_g r) and k_g = -1/(c^T A_c^-1 b) for the chain of integrators (18)."""
    coeffs = np.real(np.poly(poles))         # s^4 + a3 s^3 + ... + a0
    k = coeffs[::-1][:4].copy()              # [a0, a1, a2, a3]
    A = np.diag(np.ones(3), 1)
    b = np.array([0.0, 0.0, 0.0, 1.0])
    c = np.array([1.0, 0.0, 0.0, 0.0])
    Ac = A - np.outer(b, k)
    k_g = -1.0 / (c @ np.linalg.solve(Ac, b))
    return [float(v) for v in k], float(k_g)


K, K_G = gains_from_poles(POLES)
K1, K2, K3, K4 = K
KMIN = min(k_l, k_r)


def _softplus_over_rho(x, lin_over_rho, rho):
    # ln(1+e^x)/rho, branch form of deadzone.hpp: x/rho + ln(1+e^-x)/rho for x > 0
    if x > 0.0:
        return lin_over_rho + math.log1p(math.exp(-x)) / rho
    return math.log1p(math.exp(x)) / rho


def _logistic(x):
    if x >= 0.0:
        return 1.0 / (1.0 + math.exp(-x))
    e = math.exp(x)
    return e / (1.0 + e)


def _logistic_slope(x):
    e = math.exp(-abs(x))
    return e / ((1.0 + e) * (1.0 + e))


def dead_smooth(theta, rho=RHO):
    """T_s (3)."""
    dr = theta - alpha_r
    dl = -(theta + alpha_l)
    return (_softplus_over_rho(rho * k_r * dr, k_r * dr, rho)
            - _softplus_over_rho(rho * k_l * dl, k_l * dl, rho))


def iota(theta, rho=RHO):
    """dT_s/dtheta (16)."""
    a = rho * k_r * (theta - alpha_r)
    b = -rho * k_l * (theta + alpha_l)
    return k_r * _logistic(a) + k_l * _logistic(b)


def lam(theta, rho=RHO):
    """d iota / d theta."""
    a = rho * k_r * (theta - alpha_r)
    b = -rho * k_l * (theta + alpha_l)
    return rho * k_r * k_r * _logistic_slope(a) - rho * k_l * k_l * _logistic_slope(b)


def dead_hard(theta):
    """Dead (2)."""
    if theta >= alpha_r:
        return k_r * (theta - alpha_r)
    if theta <= -alpha_l:
        return k_l * (theta + alpha_l)
    return 0.0


def dead_piece(theta, mode):
    if mode == RIGHT:
        return k_r * (theta - alpha_r)
    if mode == LEFT:
        return k_l * (theta + alpha_l)
    return 0.0


class ControllerSingular(RuntimeError):
    pass


def fl_torque(x1, x2, x3, x4, r):
    """Derived FL law (src/control/fl_law.hpp, FlVariant::derived) with (21)."""
    theta = x3 - N0 * x1
    theta_dot = x4 - N0 * x2
    Ts = dead_smooth(theta)
    io = iota(theta)
    la = lam(theta)
    z3 = (N0 * Ts - c_l * x2) / J_l
    z4 = (N0 * io * theta_dot - c_l * z3) / J_l
    u = -(K1 * x1 + K2 * x2 + K3 * z3 + K4 * z4) + K_G * r
    if not io > IOTA_MIN_REL * KMIN:
        raise ControllerSingular("iota below iota_min")
    N0i = N0 * io
    bracket = J_l * u - N0 * la * theta_dot * theta_dot + N0 * N0i * z3 + c_l * z4
    return J_m / N0i * bracket + Ts + c_m * x4


def pd_torque(x1, x2, r):
    return KP * (r - x1) - KD * x2


def make_rhs(controller, mode):
    """Closed-loop RHS for solve_ivp; mode None means: hard deadzone evaluated directly."""
    fl = controller == "fl"

    def rhs(t, y):
        x1, x2, x3, x4, _, _ = y.tolist()
        tau = fl_torque(x1, x2, x3, x4, R_STEP) if fl else pd_torque(x1, x2, R_STEP)
        theta = x3 - N0 * x1
        D = dead_hard(theta) if mode is None else dead_piece(theta, mode)
        return [x2, (N0 * D - c_l * x2) / J_l, x4, (tau - D - c_m * x4) / J_m, 0.0, 0.0]

    return rhs


def _theta(y):
    return y[2] - N0 * y[0]


def _event(fn, direction):
    fn.terminal = True
    fn.direction = direction
    return fn


def _events_for(mode):
    """Surfaces watched in `mode` and the mode entered on crossing each."""
    if mode == GAP:
        return ([_event(lambda t, y: _theta(y) - alpha_r, 1.0),
                 _event(lambda t, y: _theta(y) + alpha_l, -1.0)], [RIGHT, LEFT])
    if mode == RIGHT:
        return [_event(lambda t, y: _theta(y) - alpha_r, -1.0)], [GAP]
    return [_event(lambda t, y: _theta(y) + alpha_l, 1.0)], [GAP]


def initial_mode(y):
    th = _theta(y)
    if th >= alpha_r:
        return RIGHT
    if th <= -alpha_l:
        return LEFT
    return GAP


def simulate(controller="fl", mode_locked=True, output_dt=None, rtol=RTOL, atol=ATOL,
             t_final=T_FINAL, method="RK45"):
    """Integrate the closed loop on [0, t_final]; returns (final state, info dict).

    method: solve_ivp's method, "RK45" (gts' DOPRI5 pair) or "LSODA" (ODEPACK's Adams/BDF
    with automatic stiffness switching, SciPy's fastest set-up for this loop: the long
    horizons at rest are stiff, benches/long_horizon.py). Both mode-locked alike.

    output_dt: None → solve_ivp's own step points only (its cheapest mode; it still
    stores every step); a number → also evaluate the dense output on that grid (t_eval),
    like gts' trajectory recording.
    """
    y = np.array(X0, dtype=float)
    t = 0.0
    grid = None
    if output_dt is not None:
        n = int(round(t_final / output_dt))
        grid = np.linspace(0.0, t_final, n + 1)
    nfev = nsteps = events = segments = 0
    n_out = 0
    if not mode_locked:
        sol = solve_ivp(make_rhs(controller, None), (0.0, t_final), y, method=method,
                        rtol=rtol, atol=atol, t_eval=grid)
        if sol.status != 0:
            raise RuntimeError(sol.message)
        return sol.y[:, -1].copy(), {"nfev": int(sol.nfev), "segments": 1, "events": 0,
                                     "steps": len(sol.t) - 1 if grid is None else None,
                                     "outputs": len(sol.t)}
    mode = initial_mode(y)
    while True:
        evs, next_modes = _events_for(mode)
        t_eval = None
        if grid is not None:
            t_eval = grid[grid >= t] if segments == 0 else grid[grid > t]
        sol = solve_ivp(make_rhs(controller, mode), (t, t_final), y, method=method,
                        rtol=rtol, atol=atol, events=evs, t_eval=t_eval)
        segments += 1
        nfev += int(sol.nfev)
        if grid is None:
            nsteps += len(sol.t) - 1
        n_out += len(sol.t)
        if sol.status == 1:  # a terminal event
            i = next(j for j, te in enumerate(sol.t_events) if len(te))
            t = float(sol.t_events[i][0])
            y = np.array(sol.y_events[i][0], dtype=float)
            mode = next_modes[i]
            events += 1
            if t >= t_final:
                break
            continue
        if sol.status != 0:
            raise RuntimeError(sol.message)
        y = sol.y[:, -1].copy()
        t = float(sol.t[-1])
        break
    return y, {"nfev": nfev, "segments": segments, "events": events,
               "steps": nsteps if grid is None else None, "outputs": n_out, "t_end": t}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", choices=["fl", "pd"], default="fl")
    ap.add_argument("--across-kinks", action="store_true",
                    help="integrate the hard deadzone directly (no events, no mode locking)")
    ap.add_argument("--output-dt", type=float, default=None)
    ap.add_argument("--rtol", type=float, default=RTOL)
    ap.add_argument("--atol", type=float, default=ATOL)
    a = ap.parse_args(argv)
    x, info = simulate(a.case, not a.across_kinks, a.output_dt, a.rtol, a.atol)
    print(json.dumps({"status": "ok", "case": a.case, "rtol": a.rtol, "atol": a.atol,
                      "mode_locked": not a.across_kinks, "x": [float(v) for v in x], **info}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
