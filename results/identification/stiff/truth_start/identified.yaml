# gts identify: identify_stiff_truth_start — status ok
# ok: 5 stages, 293 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 299.9547448 ± 0.569678  [298.838, 301.071]
#   k_r = 400.7030637 ± 0.66523  [399.399, 402.007]
#   alpha_l = 0.00500378423 ± 1.99509e-06  [0.00499987, 0.00500769]
#   alpha_r = 0.002997758503 ± 2.03736e-06  [0.00299377, 0.00300175]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.008002 ± 2.781e-06 rad, 95 % interval [0.007996, 0.008007] excludes 0
name: identify_stiff_truth_start_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 299.9547448
  k_r: 400.7030637
  alpha_l: 0.00500378423
  alpha_r: 0.002997758503
