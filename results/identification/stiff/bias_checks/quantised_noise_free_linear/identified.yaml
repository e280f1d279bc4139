# gts identify: stiff_quantised_noise_free_linear — status not_converged
# continuation in rho stopped after 8 stages with smooth-vs-hard mismatch 12.1875 standard errors (tolerance 10)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 299.419253 ± 0.0599587  [299.302, 299.537]
#   k_r = 398.5015366 ± 0.451844  [397.616, 399.387]
#   alpha_l = 0.004990557463 ± 1.2647e-06  [0.00498808, 0.00499304]
#   alpha_r = 0.002998786941 ± 3.66151e-06  [0.00299161, 0.00300596]
name: stiff_quantised_noise_free_linear_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 299.419253
  k_r: 398.5015366
  alpha_l: 0.004990557463
  alpha_r: 0.002998786941
