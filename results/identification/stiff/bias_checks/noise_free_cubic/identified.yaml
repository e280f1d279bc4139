# gts identify: stiff_noise_free_cubic — status not_converged
# continuation in rho stopped after 8 stages with smooth-vs-hard mismatch 1592.1 standard errors (tolerance 10)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 300.0020068 ± 0.000235191  [300.002, 300.002]
#   k_r = 400.005055 ± 0.000334102  [400.004, 400.006]
#   alpha_l = 0.005000012002 ± 2.11963e-09  [0.00500001, 0.00500002]
#   alpha_r = 0.00300001267 ± 1.84369e-09  [0.00300001, 0.00300002]
name: stiff_noise_free_cubic_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.0020068
  k_r: 400.005055
  alpha_l: 0.005000012002
  alpha_r: 0.00300001267
