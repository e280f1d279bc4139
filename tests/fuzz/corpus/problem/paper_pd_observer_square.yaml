# Fig 9: PD + Brandenburg load observer (26), ko = 1, ks = 0.6, square wave
name: paper_pd_observer_square
plant:            # Table I of the paper (SI units)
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
reference:        # the paper gives no period or amplitude: our choice, see README
  type: square
  amplitude: 2.0  # rad: r switches between +2 and -2
  offset: 0.0
  period: 20.0    # s (starts high, first edge at 10 s)
controller: {type: pd_observer, kp: 0.5, kd: 0.05, ko: 1.0, ks: 0.6}
simulation: {t_final: 40, rtol: 1.0e-8, atol: 1.0e-10, output_dt: 0.001}
