# gts identify: bootstrap_stiff — status ok
# ok: 4 stages, 96 iterations (final stage stopped by the settle rule: no free parameter moved more than 1e-06 relative over 10 iterations)
# free parameters (value ± std, 95 % interval, bootstrap covariance):
#   k_l = 300.1329343 ± 0.170446  [299.799, 300.467]
#   k_r = 400.199062 ± 0.193445  [399.82, 400.578]
#   alpha_l = 0.005002749518 ± 2.83236e-06  [0.0049972, 0.0050083]
#   alpha_r = 0.002998405293 ± 2.83141e-06  [0.00299286, 0.00300395]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.008001 ± 3.364e-06 rad, 95 % interval [0.007995, 0.008008] excludes 0
name: bootstrap_stiff_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.1329343
  k_r: 400.199062
  alpha_l: 0.005002749518
  alpha_r: 0.002998405293
