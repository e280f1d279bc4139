# gts tune: the paper's plant (Table I) and step r = 2 rad, tuned for the accuracy an engineer
# sees: the worst-case error max |r - y(t)| over t in [4 s, 100 s] (after the settling limit,
# up to the horizon), from a set of starts — the paper's x0, a real move 0.5 rad below the
# reference, the load at rest on each edge of the gap, and the paper's x0 moved by ±0.5 rad
# and ±0.5 rad/s. The window is exact on the integrator's dense output.
#   spec from the paper's x0: torque peak <= 0.15 N·m, settling time <= 4 s (band ±0.02 rad);
#   from every other start: a torque peak at most 10 % above the paper design's own peak from
#   that start (a larger move needs more torque), and never less than the 0.15 N·m of the spec
#   (from rest on a gap edge the paper's design needs 2e-4 N·m: 1.1x that is no actuator limit);
#   and, as in tune_paper_equilibrium.yaml, every rest point attracts and the loop at rest
#   does not hunt (rest_decay_rate, contact_decay_rate; results/tuning/README.md).
# The equilibrium-set error (steady_state_error_worst) stays a reported metric; as the
# objective it is tune_paper_equilibrium.yaml (168x below the paper there, but minutes to
# get there). Compare: the paper's design (poles -3 x4, rho = 20), baseline below.
name: tune_paper
description: "paper plant, r = 2; min worst-case |r - y| over [4, 100] s from 8 starts s.t. torque and settling from x0, torque <= 1.1x the paper's from the others, at rest"
plant:            # Table I (SI units): the law's model and the simulated plant
  J_m: 0.01       # kg·m²
  J_l: 0.5        # kg·m²
  c_m: 0.1        # N·m·s/rad
  c_l: 0.12       # N·m·s/rad
  N0: 5           # -
  k_l: 0.2        # N·m/rad
  k_r: 0.3        # N·m/rad
  alpha_l: 0.002  # rad
  alpha_r: 0.001  # rad
initial_state: {theta_l: 2.0, omega_l: 0.5, theta_m: 10.0, omega_m: 1.0}   # Sec. IV
initial_states:
  - {name: paper, theta_l: 2.0, omega_l: 0.5, theta_m: 10.0, omega_m: 1.0}  # Sec. IV
  - {name: move, theta_l: 1.5, omega_l: -0.3, theta_m: 7.5, omega_m: -1.0}  # 0.5 rad below r
  - {generate: gap_edges}                                  # gap_left, gap_right: at rest at r
  - {generate: perturb, of: paper, position: 0.5, velocity: 0.5}  # paper_pos_plus/minus, paper_vel_plus/minus
reference: {type: step, value: 2.0}
simulation: {t_final: 100, rtol: 1.0e-8, atol: 1.0e-10, output_dt: 0.001, max_steps: 5000}
                                           # (the paper's design takes ~500 steps per start;
                                           # designs 10x stiffer fail as max_steps_exceeded)
law: fl
settling_band: 0.02
window: [4, 100]                           # s: window_error = max |r - y| over it
error_time: 10                             # s: error_at (reported)
design:
  poles:                                   # two pairs s² + 2ζω_n s + ω_n² (ζ ≥ 1: two real poles)
    - {type: complex, omega_n: [0.5, 20], zeta: [0.05, 10]}
    - {type: complex, omega_n: [0.5, 20], zeta: [0.05, 10]}
  log10_rho: [-1, 4]                       # 0.1 ≤ ϱ ≤ 10⁴
  initial: [3, 1, 3, 1, 1.30103]           # the paper's design (poles -3 x4, ϱ = 20): a local start
objective:
  window_error: 1.0
constraints:
  torque_peak:
    - {max: 0.15, starts: [paper]}         # N·m
    - {vs_baseline: 1.1, at_least: 0.15, starts: [move, gap_left, gap_right, paper_pos_plus, paper_pos_minus, paper_vel_plus, paper_vel_minus]}
  settling_time: {max: 4.0, starts: [paper]}   # s
  rest_decay_rate: {min: 0.005}            # 1/s
  contact_decay_rate: {min: 1.0e-5}        # 1/s
contact_stiffness: [0.01, 1.0]             # × max(k_l, k_r) (the default)
solver:
  name: nlopt        # the window and per-start limits are not in Ipopt's smooth program
  seed: 1
  # Halton screening and ISRES over the wide box, then COBYLA from the best distinct designs
  # (derivative-free on the exact adaptive simulation of every start).
  global_algorithm: GN_ISRES
  local_algorithm: LN_COBYLA
  polish_algorithm: none
  global_max_evals: 600
  local_max_evals: 1200
  local_starts: 2
  xtol_rel: 1.0e-5
  ftol_rel: 1.0e-6
  screen_points: 300
  eval_output_dt: 0.5     # s: evaluations need no 1 ms grid (window, settling exact)
pareto:
  levels: 15
baseline: {rho: 20, poles: [-3, -3, -3, -3]}
