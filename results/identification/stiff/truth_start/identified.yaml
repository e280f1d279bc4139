# gts identify: identify_stiff_truth_start — status not_converged
# Levenberg–Marquardt stopped in the final stage after 100 iterations without meeting its tolerances (Maximum number of iterations reached. Number of iterations: 100.)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 299.1931987 ± 0.553892  [298.108, 300.279]
#   k_r = 399.697245 ± 0.64128  [398.44, 400.954]
#   alpha_l = 0.005003466888 ± 1.98934e-06  [0.00499957, 0.00500737]
#   alpha_r = 0.002999006303 ± 2.23428e-06  [0.00299463, 0.00300339]
name: identify_stiff_truth_start_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 299.1931987
  k_r: 399.697245
  alpha_l: 0.005003466888
  alpha_r: 0.002999006303
