# gts tune: the paper's plant and scenario (Table I, x0 of Sec. IV, r = 2 rad, 10 s), tuned for
# the smallest worst-case steady-state error the actuator affords:
#   torque peak <= 0.15 N·m, settling time <= 4 s (band ±0.02 rad around r),
# and the two conditions without which the "steady-state error" of the hard plant is never
# reached (results/tuning/README.md), at their edge:
#   rest_decay_rate >= 0.005 1/s: every rest point in the gap attracts, with a time constant of
#     at most 200 s (a design driving the error to zero drives the motor's restoring stiffness
#     in the gap to zero, then negative: the error is proportional to this rate);
#   contact_decay_rate >= 1e-5 1/s: no hunting. The loop linearised at every rest point stays
#     (strictly) stable when the gap is replaced by a contact of any stiffness from 1 % to
#     100 % of max(k_l, k_r) (the describing function of the deadzone). Designs unstable there
#     hunt, a limit cycle through both flanks, from some initial state
#     (analysis/contact_stability.hpp).
# No margin beyond that: for a real axis take tune_paper_margins.yaml (every mode at rest
# decaying at >= 0.01 1/s: 27.7x below the paper instead of 168x).
# Compare: the paper's design (poles -3 x4, rho = 20), baseline below.
name: tune_paper_equilibrium
description: "paper plant and x0, r = 2, 10 s; min worst-case steady-state error s.t. torque <= 0.15 N·m, settling <= 4 s, at rest"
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
reference: {type: step, value: 2.0}
simulation: {t_final: 10, rtol: 1.0e-8, atol: 1.0e-10, output_dt: 0.001}
law: fl
settling_band: 0.02
tail_window: 3.0
design:
  poles:                                   # two pairs s² + 2ζω_n s + ω_n² (ζ ≥ 1: two real poles)
    - {type: complex, omega_n: [0.5, 20], zeta: [0.05, 10]}
    - {type: complex, omega_n: [0.5, 20], zeta: [0.05, 10]}
  log10_rho: [-1, 4]                       # 0.1 ≤ ϱ ≤ 10⁴
objective:
  steady_state_error_worst: 1.0
constraints:
  torque_peak: {max: 0.15}                 # N·m
  settling_time: {max: 4.0}                # s
  rest_decay_rate: {min: 0.005}            # 1/s
  contact_decay_rate: {min: 1.0e-5}        # 1/s (a 28 h time constant: no margin, but strictly stable)
contact_stiffness: [0.01, 1.0]             # × max(k_l, k_r) (the default)
solver:
  name: nlopt
  seed: 1
  # NLopt: Halton screening and ISRES, COBYLA from the two best distinct designs, then SLSQP
  # on the smooth program from the best (polish): at this optimum the rest, contact, torque
  # and settling rows are active together, a thin curved valley in which COBYLA stalls
  # (110x from four starts and 10 000 evaluations); exact derivatives follow it.
  global_algorithm: GN_ISRES
  local_algorithm: LN_COBYLA
  polish_algorithm: LD_SLSQP
  global_max_evals: 1500
  local_max_evals: 1000
  local_starts: 2
  xtol_rel: 1.0e-5
  ftol_rel: 1.0e-5
  screen_points: 500      # Halton screening: starts of NLopt's local runs and of Ipopt
  # Ipopt (--solver ipopt): multistart from the two best distinct designs of the screening
  # (ISRES's best leads Ipopt to another KKT point, 12.6x), each in a trust region
  # (results/tuning/README.md, "NLopt and Ipopt")
  multistart: 2
  ipopt_global: false
  trust_radius: 0.05
  trust_inner_iter: 30
  max_iter: 600           # per start, over all its trust-region subproblems
  mu_init: 1.0e-6
  mu_strategy: monotone   # adaptive: see results/tuning (feasible but worse here, fails the smooth short tune)
  rk4_dt: 0.001
  sample_dt: 0.02         # settling rows at band × (1 - band_margin), band_margin 0.001
pareto:             # levels between the payoff table's ends (torque_min/torque_max override them)
  levels: 15
baseline: {rho: 20, poles: [-3, -3, -3, -3]}
