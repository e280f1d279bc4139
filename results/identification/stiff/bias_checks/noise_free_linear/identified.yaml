# gts identify: stiff_noise_free_linear — status not_converged
# continuation in rho stopped after 8 stages with smooth-vs-hard mismatch 298.601 standard errors (tolerance 10)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 300.0017968 ± 0.00339027  [299.995, 300.008]
#   k_r = 400.0026039 ± 0.00258753  [399.998, 400.008]
#   alpha_l = 0.004999886552 ± 1.39539e-07  [0.00499961, 0.00500016]
#   alpha_r = 0.003000032045 ± 1.75082e-08  [0.003, 0.00300007]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.008 ± 1.307e-07 rad, 95 % interval [0.008, 0.008] excludes 0
name: stiff_noise_free_linear_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.0017968
  k_r: 400.0026039
  alpha_l: 0.004999886552
  alpha_r: 0.003000032045
