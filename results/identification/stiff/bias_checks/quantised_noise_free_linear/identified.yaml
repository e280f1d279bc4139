# gts identify: stiff_quantised_noise_free_linear — status not_converged
# continuation in rho stopped after 8 stages with smooth-vs-hard mismatch 12.1604 standard errors (tolerance 10)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 299.4182605 ± 0.0607141  [299.299, 299.537]
#   k_r = 398.4990879 ± 0.451032  [397.615, 399.383]
#   alpha_l = 0.004990550078 ± 1.26629e-06  [0.00498807, 0.00499303]
#   alpha_r = 0.002998771749 ± 3.64422e-06  [0.00299163, 0.00300591]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.007989 ± 3.61e-06 rad, 95 % interval [0.007982, 0.007996] excludes 0
name: stiff_quantised_noise_free_linear_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 299.4182605
  k_r: 398.4990879
  alpha_l: 0.004990550078
  alpha_r: 0.002998771749
