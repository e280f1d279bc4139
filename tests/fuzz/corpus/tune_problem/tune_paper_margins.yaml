# gts tune: tune_paper (the acceptance problem) with margins for a real axis: every mode at rest
# decays at least at 0.01 1/s, in the gap and against any contact from 1 % to 100 % of
# max(k_l, k_r), in tune_paper's first, narrower pole box. The price: 27.7x below the paper's
# worst-case steady-state error instead of tune_paper's 168x (results/tuning/README.md):
#   torque peak <= 0.15 N·m, settling time <= 4 s (band ±0.02 rad around r), and
#   rest_decay_rate >= 0.01 1/s: every rest point in the gap attracts (a design driving the
#     error to zero drives the motor's restoring stiffness in the gap to zero, then negative);
#   contact_decay_rate >= 0.01 1/s: no hunting. The loop linearised at every rest point stays
#     stable, every mode decaying at least at 0.01 1/s, when the gap is replaced by a contact
#     of any stiffness from 1 % to 100 % of max(k_l, k_r) (the describing function of the
#     deadzone). Designs unstable there hunt, a limit cycle through both flanks, from some
#     initial state, however well they came to rest from this one (analysis/contact_stability.hpp).
# Compare: the paper's design (poles -3 x4, rho = 20), baseline below.
name: tune_paper_margins
description: "tune_paper with margins: every mode at rest decays at >= 0.01 1/s, in the gap and against any contact of 1-100 % max k"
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
    - {type: complex, omega_n: [0.5, 10], zeta: [0.2, 3]}
    - {type: complex, omega_n: [0.5, 10], zeta: [0.2, 3]}
  log10_rho: [-1, 4]                       # 0.1 ≤ ϱ ≤ 10⁴
objective:
  steady_state_error_worst: 1.0
constraints:
  torque_peak: {max: 0.15}                 # N·m
  settling_time: {max: 4.0}                # s
  rest_decay_rate: {min: 0.01}             # 1/s
  contact_decay_rate: {min: 0.01}          # 1/s, contact stiffness in contact_stiffness
contact_stiffness: [0.01, 1.0]             # × max(k_l, k_r) (the default)
solver:
  name: nlopt
  seed: 1
  global_algorithm: GN_ISRES
  local_algorithm: LN_COBYLA
  global_max_evals: 3000
  local_max_evals: 3000
  local_starts: 4         # NLopt: COBYLA runs from the best distinct designs of the screening and ISRES
  xtol_rel: 1.0e-5
  ftol_rel: 1.0e-5
  screen_points: 1000     # Halton screening: starts of NLopt's local runs and of Ipopt
  # Ipopt (--solver ipopt): the first start is the best point of the global stage above
  # (ipopt_global), the others the best distinct designs of the screening; each start
  # runs Ipopt in a trust region (results/tuning/README.md, "NLopt and Ipopt")
  multistart: 1           # the hybrid start alone: starts 2-4 from the screening reach the same
                          # KKT point (results/tuning/README.md, "NLopt and Ipopt"); 4 takes 2.3× as long
  ipopt_global: true
  trust_radius: 0.05
  trust_inner_iter: 30
  max_iter: 600           # per start, over all its trust-region subproblems
  mu_init: 1.0e-6
  mu_strategy: monotone   # adaptive: see results/tuning (feasible but worse here, fails the smooth short tune)
  rk4_dt: 0.001
  sample_dt: 0.02
  band_margin: 0          # the designs of this box meet the adaptive settling check without it
pareto:             # levels between the payoff table's ends (torque_min/torque_max override them)
  levels: 15
baseline: {rho: 20, poles: [-3, -3, -3, -3]}
