# gts identify: bootstrap_stiff — status ok
# ok: 4 stages, 133 iterations (final stage stopped by the settle rule: no free parameter moved more than 1e-06 relative over 10 iterations)
# free parameters (value ± std, 95 % interval, bootstrap covariance):
#   k_l = 300.132244 ± 0.170185  [299.799, 300.466]
#   k_r = 400.1991039 ± 0.193455  [399.82, 400.578]
#   alpha_l = 0.005002776423 ± 2.83061e-06  [0.00499723, 0.00500832]
#   alpha_r = 0.002998427215 ± 2.83055e-06  [0.00299288, 0.00300398]
name: bootstrap_stiff_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.132244
  k_r: 400.1991039
  alpha_l: 0.005002776423
  alpha_r: 0.002998427215
