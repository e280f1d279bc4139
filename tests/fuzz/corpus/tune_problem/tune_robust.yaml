# gts tune, robust: one design for the paper's plant under backlash wear and stiffness spread.
# The law keeps the NOMINAL plant as its model (the controller does not know the wear); each
# scenario is a true plant and an initial state, and every metric is taken in its worst case
# over them: break points α_l, α_r scaled 0.5 (new gears) to 2 (worn), rigidities k_l, k_r
# ±20 %, and a second initial state (a 0.2 rad step from rest in contact).
# Spec as tune_paper_margins (torque, settling, rest and contact decay >= 0.01 1/s, its pole
# box), worst case over the scenarios.
name: tune_robust
description: "tune_paper_margins worst-case over wear (alpha x0.5..x2), rigidity (+-20 %) and two initial states"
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
  contact_decay_rate: {min: 0.01}          # 1/s: no hunting (tune_paper_margins.yaml)
scenarios:
  - {name: nominal}
  - {name: worn_alpha_x2, plant_scale: {alpha_l: 2.0, alpha_r: 2.0}}
  - {name: new_alpha_x0.5, plant_scale: {alpha_l: 0.5, alpha_r: 0.5}}
  - {name: stiff_k_x1.2, plant_scale: {k_l: 1.2, k_r: 1.2}}
  - {name: soft_k_x0.8, plant_scale: {k_l: 0.8, k_r: 0.8}}
  - {name: worn_soft, plant_scale: {alpha_l: 2.0, alpha_r: 2.0, k_l: 0.8, k_r: 0.8}}
  - {name: step_from_rest, initial_state: {theta_l: 1.8, omega_l: 0.0, theta_m: 9.0, omega_m: 0.0}}
solver:
  name: nlopt
  seed: 1
  global_algorithm: GN_ISRES
  local_algorithm: LN_COBYLA
  global_max_evals: 3000
  local_max_evals: 3000
  xtol_rel: 1.0e-5
  ftol_rel: 1.0e-5
  # Ipopt (--solver ipopt)
  multistart: 4
  max_iter: 150
  rk4_dt: 0.001
  sample_dt: 0.02
pareto:
  levels: 15
  torque_min: 0.05
  torque_max: 0.5
baseline: {rho: 20, poles: [-3, -3, -3, -3]}
