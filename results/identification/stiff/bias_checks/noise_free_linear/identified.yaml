# gts identify: stiff_noise_free_linear — status not_converged
# continuation in rho stopped after 8 stages with smooth-vs-hard mismatch 298.596 standard errors (tolerance 10)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 300.0017966 ± 0.00339035  [299.995, 300.008]
#   k_r = 400.0026044 ± 0.00258745  [399.998, 400.008]
#   alpha_l = 0.004999886551 ± 1.39539e-07  [0.00499961, 0.00500016]
#   alpha_r = 0.003000032045 ± 1.75074e-08  [0.003, 0.00300007]
name: stiff_noise_free_linear_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.0017966
  k_r: 400.0026044
  alpha_l: 0.004999886551
  alpha_r: 0.003000032045
