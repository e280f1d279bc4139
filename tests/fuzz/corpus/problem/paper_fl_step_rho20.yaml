# Figs 2-4: derived FL law (17),(21), rho = 20, step r = 2
name: paper_fl_step_rho20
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
reference: {type: step, value: 2.0}   # r = 2 rad; note y(0) = r
controller:
  type: fl
  rho: 20          # soft degree of (3) used in the law
  poles: [-3, -3, -3, -3]   # k = [81, 108, 54, 12]
simulation: {t_final: 10, rtol: 1.0e-8, atol: 1.0e-10, output_dt: 0.001}
