# gts identify: the problem as run (after --set), from results/identification/stiff/problem_truth_start.yaml
name: identify_stiff_truth_start
plant: {J_m: 2.0e-4, J_l: 0.05, c_m: 0.01, c_l: 0.2, N0: 10, k_l: 300, k_r: 400, alpha_l: 0.005, alpha_r: 0.003}
identify:
  synthetic: {problem: ../../../problems/identify_stiff_gear_pd_sine.yaml}
  free:
    k_l: {initial: 300}
    k_r: {initial: 400}
    alpha_l: {initial: 0.005}
    alpha_r: {initial: 0.003}
