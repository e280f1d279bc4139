# The bad-input catalogue (tests/test_bad_input_catalogue.cpp runs every case through the
# binary): each case must exit with `exit` (2: bad input), name in its message every string of
# `names` (the file, and the key or the row and column), and write nothing.
# Keys: id, cmd (after `gts`; ` --out out` appended unless out: false), copy (name: repo
# file), files (name: text), edit (name: [[old, new], ...], first occurrence), log_edit
# ({file, row, column, value}: one cell of a clean 2 s log the test simulates), clean_log
# (name: the clean log), exit, names.
- id: simulate_plant_J_m_neg
  cmd: simulate p.yaml
  copy: &id001
    p.yaml: problems/paper_fl_step_rho20.yaml
  edit:
    p.yaml:
    - - 'J_m: 0.01'
      - 'J_m: -0.01'
  exit: 2
  names:
  - p.yaml
  - plant.J_m
- id: simulate_plant_J_m_zero
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'J_m: 0.01'
      - 'J_m: 0'
  exit: 2
  names:
  - p.yaml
  - plant.J_m
- id: simulate_plant_J_l_neg
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'J_l: 0.5'
      - 'J_l: -1'
  exit: 2
  names:
  - p.yaml
  - plant.J_l
- id: simulate_plant_c_m_neg
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'c_m: 0.1'
      - 'c_m: -0.1'
  exit: 2
  names:
  - p.yaml
  - plant.c_m
- id: simulate_plant_c_l_neg
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'c_l: 0.12'
      - 'c_l: -1'
  exit: 2
  names:
  - p.yaml
  - plant.c_l
- id: simulate_plant_N0_zero
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'N0: 5'
      - 'N0: 0'
  exit: 2
  names:
  - p.yaml
  - plant.N0
- id: simulate_plant_k_l_neg
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'k_l: 0.2'
      - 'k_l: -0.2'
  exit: 2
  names:
  - p.yaml
  - plant.k_l
- id: simulate_plant_k_r_zero
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'k_r: 0.3'
      - 'k_r: 0'
  exit: 2
  names:
  - p.yaml
  - plant.k_r
- id: simulate_plant_alpha_l_neg
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'alpha_l: 0.002'
      - 'alpha_l: -0.002'
  exit: 2
  names:
  - p.yaml
  - plant.alpha_l
- id: simulate_plant_alpha_r_neg
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'alpha_r: 0.001'
      - 'alpha_r: -1'
  exit: 2
  names:
  - p.yaml
  - plant.alpha_r
- id: simulate_plant_J_m_nan
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'J_m: 0.01'
      - 'J_m: .nan'
  exit: 2
  names:
  - p.yaml
  - plant.J_m
- id: simulate_plant_J_l_inf
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'J_l: 0.5'
      - 'J_l: .inf'
  exit: 2
  names:
  - p.yaml
  - plant.J_l
- id: simulate_plant_k_l_text
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'k_l: 0.2'
      - 'k_l: abc'
  exit: 2
  names:
  - p.yaml
  - plant.k_l
- id: simulate_plant_N0_list
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'N0: 5'
      - 'N0: [5]'
  exit: 2
  names:
  - p.yaml
  - plant.N0
- id: simulate_plant_alpha_r_overflow
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'alpha_r: 0.001'
      - 'alpha_r: 1e999'
  exit: 2
  names:
  - p.yaml
  - plant.alpha_r
- id: simulate_plant_missing_k_r
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - '  k_r: 0.3        # N·m/rad

        '
      - ''
  exit: 2
  names:
  - p.yaml
  - k_r
- id: simulate_plant_unknown_key
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - '  J_m: 0.01'
      - "  J_mm: 0.01\n  J_m: 0.01"
  exit: 2
  names:
  - p.yaml
  - J_mm
- id: simulate_unknown_top_key
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'reference:'
      - 'referense: {type: step, value: 2.0}

        reference:'
  exit: 2
  names:
  - p.yaml
  - referense
- id: simulate_controller_unknown_key
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - '  rho: 20'
      - "  rhoo: 20\n  rho: 20"
  exit: 2
  names:
  - p.yaml
  - rhoo
- id: simulate_controller_type
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'type: fl'
      - 'type: lqr'
  exit: 2
  names:
  - p.yaml
  - controller.type
  - lqr
- id: simulate_rho_negative
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'rho: 20'
      - 'rho: -20'
  exit: 2
  names:
  - p.yaml
  - controller.rho
- id: simulate_rho_zero
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'rho: 20'
      - 'rho: 0'
  exit: 2
  names:
  - p.yaml
  - controller.rho
- id: simulate_rho_text
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'rho: 20'
      - 'rho: twenty'
  exit: 2
  names:
  - p.yaml
  - controller.rho
- id: simulate_poles_three
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'poles: [-3, -3, -3, -3]'
      - 'poles: [-3, -3, -3]'
  exit: 2
  names:
  - p.yaml
  - controller.poles
- id: simulate_poles_unstable
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'poles: [-3, -3, -3, -3]'
      - 'poles: [3, -3, -3, -3]'
  exit: 2
  names:
  - p.yaml
  - controller.poles
- id: simulate_poles_scalar
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'poles: [-3, -3, -3, -3]'
      - 'poles: -3'
  exit: 2
  names:
  - p.yaml
  - controller.poles
- id: simulate_poles_nan
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'poles: [-3, -3, -3, -3]'
      - 'poles: [.nan, -3, -3, -3]'
  exit: 2
  names:
  - p.yaml
  - controller.poles
- id: simulate_poles_unpaired_complex
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'poles: [-3, -3, -3, -3]'
      - 'poles: ["-3+1i", -3, -3, -3]'
  exit: 2
  names:
  - p.yaml
  - controller.poles
- id: simulate_torque_limit_negative
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - '  rho: 20'
      - "  torque_limit: -1\n  rho: 20"
  exit: 2
  names:
  - p.yaml
  - controller.torque_limit
- id: simulate_sample_time_negative
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - '  rho: 20'
      - "  sample_time: -0.001\n  rho: 20"
  exit: 2
  names:
  - p.yaml
  - controller.sample_time
- id: simulate_t_final_negative
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 't_final: 10'
      - 't_final: -10'
  exit: 2
  names:
  - p.yaml
  - simulation.t_final
- id: simulate_t_final_zero
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 't_final: 10'
      - 't_final: 0'
  exit: 2
  names:
  - p.yaml
  - simulation.t_final
- id: simulate_output_dt_zero
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'output_dt: 0.001'
      - 'output_dt: 0'
  exit: 2
  names:
  - p.yaml
  - simulation.output_dt
- id: simulate_rtol_negative
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'rtol: 1.0e-8'
      - 'rtol: -1.0e-8'
  exit: 2
  names:
  - p.yaml
  - simulation.rtol
- id: simulate_method_unknown
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 't_final: 10'
      - 't_final: 10, method: euler'
  exit: 2
  names:
  - p.yaml
  - simulation.method
  - euler
- id: simulate_rk4_dt_zero
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 't_final: 10'
      - 't_final: 10, method: rk4, rk4_dt: 0'
  exit: 2
  names:
  - p.yaml
  - simulation.rk4_dt
- id: simulate_max_steps_zero
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 't_final: 10'
      - 't_final: 10, max_steps: 0'
  exit: 2
  names:
  - p.yaml
  - simulation.max_steps
- id: simulate_simulation_unknown_key
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 't_final: 10'
      - 't_final: 10, tfinal: 3'
  exit: 2
  names:
  - p.yaml
  - tfinal
- id: simulate_reference_type
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'type: step, value: 2.0'
      - 'type: sawtooth, value: 2.0'
  exit: 2
  names:
  - p.yaml
  - reference.type
  - sawtooth
- id: simulate_reference_value_nan
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'type: step, value: 2.0'
      - 'type: step, value: .nan'
  exit: 2
  names:
  - p.yaml
  - reference.value
- id: simulate_reference_unknown_key
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'type: step, value: 2.0'
      - 'type: step, value: 2.0, slope: 1'
  exit: 2
  names:
  - p.yaml
  - slope
- id: simulate_initial_state_unknown
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'omega_m: 1.0}'
      - 'omega_m: 1.0, theta: 3}'
  exit: 2
  names:
  - p.yaml
  - initial_state
  - theta
- id: simulate_initial_state_inf
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'theta_l: 2.0,'
      - 'theta_l: .inf,'
  exit: 2
  names:
  - p.yaml
  - initial_state.theta_l
- id: simulate_name_traversal
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'name: paper_fl_step_rho20'
      - 'name: ../../x'
  exit: 2
  names:
  - p.yaml
  - name
  - ../../x
- id: simulate_name_absolute
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'name: paper_fl_step_rho20'
      - 'name: /tmp/x'
  exit: 2
  names:
  - p.yaml
  - name
  - /tmp/x
- id: simulate_name_slash
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'name: paper_fl_step_rho20'
      - 'name: a/b'
  exit: 2
  names:
  - p.yaml
  - name
  - a/b
- id: simulate_nonscalar_key
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'plant:'
      - '? [a, b]

        : 1

        plant:'
  exit: 2
  names:
  - p.yaml
  - key
- id: simulate_nonscalar_key_nested
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - '  J_m: 0.01'
      - "  ? {x: 1}\n  : 2\n  J_m: 0.01"
  exit: 2
  names:
  - p.yaml
  - plant
  - key
- id: simulate_duplicate_key
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - '  J_l: 0.5'
      - "  J_l: 0.5\n  J_l: 0.6"
  exit: 2
  names:
  - p.yaml
  - J_l
- id: simulate_yaml_syntax
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'plant:'
      - 'plant: [

        '
  exit: 2
  names:
  - p.yaml
  - YAML
- id: simulate_tab_indent
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - '  J_m: 0.01'
      - "\tJ_m: 0.01"
  exit: 2
  names:
  - p.yaml
  - YAML
- id: simulate_metrics_unknown
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'simulation:'
      - 'metrics: {band: 1}

        simulation:'
  exit: 2
  names:
  - p.yaml
  - metrics
  - band
- id: simulate_metrics_window_reversed
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'simulation:'
      - 'metrics: {windows: [[5, 1]]}

        simulation:'
  exit: 2
  names:
  - p.yaml
  - metrics.windows
- id: simulate_sensor_unknown
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'simulation:'
      - 'sensor: {rate: 1000, bits: 3}

        simulation:'
  exit: 2
  names:
  - p.yaml
  - sensor
  - bits
- id: simulate_empty_file
  cmd: simulate p.yaml
  files:
    p.yaml: ''
  exit: 2
  names:
  - p.yaml
- id: simulate_top_level_list
  cmd: simulate p.yaml
  files:
    p.yaml: '- 1

      - 2

      '
  exit: 2
  names:
  - p.yaml
- id: simulate_top_level_scalar
  cmd: simulate p.yaml
  files:
    p.yaml: 'hello

      '
  exit: 2
  names:
  - p.yaml
- id: simulate_deep_nesting
  cmd: simulate p.yaml
  files:
    p.yaml: 'a: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]

      '
  exit: 2
  names:
  - p.yaml
  - nested
- id: simulate_binary_garbage
  cmd: simulate p.yaml
  files:
    p.yaml: "\x01\x02\x03: [}\n"
  exit: 2
  names:
  - p.yaml
- id: simulate_missing_file
  cmd: simulate nope.yaml
  exit: 2
  names:
  - nope.yaml
- id: simulate_folder_as_problem
  cmd: simulate sub
  files:
    sub/x: '1'
  exit: 2
  names:
  - sub
- id: simulate_embedded_unknown
  cmd: simulate embedded:no_such
  exit: 2
  names:
  - no_such
- id: simulate_set_no_equals
  cmd: simulate embedded:paper_fl_step_rho20 --set controller.rho
  exit: 2
  names:
  - --set
  - controller.rho
- id: simulate_set_unknown_key
  cmd: simulate embedded:paper_fl_step_rho20 --set controller.rhoo=2
  exit: 2
  names:
  - controller
  - rhoo
- id: simulate_set_bad_yaml
  cmd: simulate embedded:paper_fl_step_rho20 --set "controller.poles=[-3,"
  exit: 2
  names:
  - --set
  - controller.poles
- id: simulate_set_nonscalar_key
  cmd: 'simulate embedded:paper_fl_step_rho20 --set "plant={? [a]: 1}"'
  exit: 2
  names:
  - plant
- id: simulate_out_is_file
  cmd: simulate embedded:paper_fl_step_rho20 --out f.txt
  files:
    f.txt: x
  out: false
  exit: 2
  names:
  - --out
  - f.txt
- id: simulate_out_under_file
  cmd: simulate embedded:paper_fl_step_rho20 --out f.txt/o
  files:
    f.txt: x
  out: false
  exit: 2
  names:
  - --out
  - f.txt
- id: simulate_log_missing_folder
  cmd: simulate embedded:paper_fl_step_rho20 --log nodir/log.csv
  exit: 2
  names:
  - --log
  - nodir
- id: simulate_log_is_folder
  cmd: simulate embedded:paper_fl_step_rho20 --log sub
  files:
    sub/x: '1'
  exit: 2
  names:
  - --log
  - sub
- id: simulate_unknown_option
  cmd: simulate embedded:paper_fl_step_rho20 --frobnicate
  exit: 2
  names:
  - frobnicate
- id: simulate_reference_csv_missing
  cmd: simulate p.yaml
  copy: *id001
  edit:
    p.yaml:
    - - 'type: step, value: 2.0'
      - 'type: pwl, file: r.csv'
  exit: 2
  names:
  - p.yaml
  - r.csv
- id: tune_unknown_top
  cmd: tune t.yaml
  copy: &id002
    t.yaml: problems/tune_paper.yaml
  edit:
    t.yaml:
    - - 'law: fl'
      - 'law: fl

        laww: fl'
  exit: 2
  names:
  - t.yaml
  - laww
- id: tune_law_unknown
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'law: fl'
      - 'law: lqr'
  exit: 2
  names:
  - t.yaml
  - law
  - lqr
- id: tune_settling_band_negative
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'settling_band: 0.02'
      - 'settling_band: -0.02'
  exit: 2
  names:
  - t.yaml
  - settling_band
- id: tune_window_reversed
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'window: [4, 100]'
      - 'window: [100, 4]'
  exit: 2
  names:
  - t.yaml
  - window
- id: tune_window_beyond_horizon
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'window: [4, 100]'
      - 'window: [4, 1000]'
  exit: 2
  names:
  - t.yaml
  - window
- id: tune_error_time_negative
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'error_time: 10'
      - 'error_time: -1'
  exit: 2
  names:
  - t.yaml
  - error_time
- id: tune_plant_negative
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'J_l: 0.5'
      - 'J_l: -0.5'
  exit: 2
  names:
  - t.yaml
  - plant.J_l
- id: tune_name_traversal
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'name: tune_paper'
      - 'name: ../../x'
  exit: 2
  names:
  - t.yaml
  - name
  - ../../x
- id: tune_name_absolute
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'name: tune_paper'
      - 'name: /tmp/evil'
  exit: 2
  names:
  - t.yaml
  - name
  - /tmp/evil
- id: tune_nonscalar_key
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'law: fl'
      - '? [a, b]

        : 1

        law: fl'
  exit: 2
  names:
  - t.yaml
  - key
- id: tune_initial_states_generator
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - '{generate: gap_edges}'
      - '{generate: corners}'
  exit: 2
  names:
  - t.yaml
  - initial_states
  - corners
- id: tune_initial_states_unknown_key
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - '{name: move,'
      - '{name: move, speed: 3,'
  exit: 2
  names:
  - t.yaml
  - initial_states
  - speed
- id: tune_initial_states_duplicate_name
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - '{name: move,'
      - '{name: paper,'
  exit: 2
  names:
  - t.yaml
  - initial_states
  - paper
- id: tune_perturb_of_unknown
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 'of: paper,'
      - 'of: nobody,'
  exit: 2
  names:
  - t.yaml
  - nobody
- id: tune_simulation_t_final_zero
  cmd: tune t.yaml
  copy: *id002
  edit:
    t.yaml:
    - - 't_final: 100'
      - 't_final: 0'
  exit: 2
  names:
  - t.yaml
  - simulation.t_final
- id: tune_missing_file
  cmd: tune nope.yaml
  exit: 2
  names:
  - nope.yaml
- id: tune_empty_file
  cmd: tune t.yaml
  files:
    t.yaml: ''
  exit: 2
  names:
  - t.yaml
- id: tune_no_objective
  cmd: tune t.yaml
  files:
    t.yaml: 'plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002,
      alpha_r: 0.001}

      '
  exit: 2
  names:
  - t.yaml
  - design
- id: tune_solver_unknown
  cmd: tune --solver cplex
  exit: 2
  names:
  - --solver
  - cplex
- id: tune_set_unknown
  cmd: tune --set solver.seeed=3
  exit: 2
  names:
  - solver
  - seeed
- id: tune_set_objective_unknown
  cmd: 'tune --set "objective={speed: 1}"'
  exit: 2
  names:
  - objective
  - speed
- id: tune_set_constraint_unknown
  cmd: 'tune --set "constraints={speed: {max: 1}}"'
  exit: 2
  names:
  - constraints
  - speed
- id: tune_set_constraint_bad_bound
  cmd: 'tune --set "constraints={torque_peak: {maxx: 1}}"'
  exit: 2
  names:
  - constraints.torque_peak
  - maxx
- id: tune_set_design_box
  cmd: 'tune --set "design.rho={min: 10, max: 1}"'
  exit: 2
  names:
  - design.rho
- id: tune_set_solver_algorithm
  cmd: tune --set solver.global_algorithm=GN_NOPE
  exit: 2
  names:
  - solver.global_algorithm
  - GN_NOPE
- id: tune_set_pareto_levels
  cmd: tune --pareto --set pareto.levels=0
  exit: 2
  names:
  - pareto.levels
- id: tune_plant_missing
  cmd: tune --plant nope.yaml
  exit: 2
  names:
  - --plant
  - nope.yaml
- id: tune_plant_no_block
  cmd: tune --plant p.yaml
  files:
    p.yaml: 'x: 1

      '
  exit: 2
  names:
  - p.yaml
- id: tune_plant_negative_file
  cmd: tune --plant p.yaml
  files:
    p.yaml: 'plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: -0.2, k_r: 0.3, alpha_l: 0.002,
      alpha_r: 0.001}

      '
  exit: 2
  names:
  - p.yaml
  - k_l
- id: tune_out_is_file
  cmd: tune --out f.txt
  files:
    f.txt: x
  out: false
  exit: 2
  names:
  - --out
  - f.txt
- id: tune_ipopt_impacts
  cmd: 'tune embedded:tune_paper_equilibrium --solver ipopt --set "constraints.impacts={max: 3}"'
  exit: 2
  names:
  - impacts
- id: identify_log_theta_l_1e308
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: &id003
    plant.yaml: problems/paper_fl_step_rho20.yaml
  log_edit:
    file: b.csv
    row: 301
    column: theta_l
    value: 1e308
  exit: 2
  names:
  - b.csv
  - row 301
  - theta_l
- id: identify_log_theta_m_1e100
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: theta_m
    value: 1e100
  exit: 2
  names:
  - b.csv
  - row 301
  - theta_m
- id: identify_log_theta_m_1e20
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: theta_m
    value: 1e20
  exit: 2
  names:
  - b.csv
  - row 301
  - theta_m
- id: identify_log_tau_1e200
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: tau
    value: 1e200
  exit: 2
  names:
  - b.csv
  - row 301
  - tau
- id: identify_log_tau_1e8
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: tau
    value: 1e8
  exit: 2
  names:
  - b.csv
  - row 301
  - tau
- id: identify_log_theta_l_spike
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 700
    column: theta_l
    value: '500'
  exit: 2
  names:
  - b.csv
  - row 700
  - theta_l
  - speed
- id: identify_log_theta_m_spike
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 10
    column: theta_m
    value: '-300'
  exit: 2
  names:
  - b.csv
  - row 10
  - theta_m
  - speed
- id: identify_log_omega_m_1e6
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: omega_m
    value: 1e6
  exit: 2
  names:
  - b.csv
  - row 301
  - omega_m
- id: identify_log_nan
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: theta_l
    value: nan
  exit: 2
  names:
  - b.csv
  - row 301
  - theta_l
- id: identify_log_inf
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: tau
    value: inf
  exit: 2
  names:
  - b.csv
  - row 301
  - tau
- id: identify_log_minus_inf
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 5
    column: theta_m
    value: -inf
  exit: 2
  names:
  - b.csv
  - row 5
  - theta_m
- id: identify_log_text
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: tau
    value: abc
  exit: 2
  names:
  - b.csv
  - row 301
  - tau
- id: identify_log_empty_cell
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: tau
    value: ''
  exit: 2
  names:
  - b.csv
  - row 301
  - tau
- id: identify_log_hex
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: tau
    value: 0x1p3x
  exit: 2
  names:
  - b.csv
  - row 301
  - tau
- id: identify_log_time_repeat
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 301
    column: t
    value: '0.299'
  exit: 2
  names:
  - b.csv
  - row 301
  - t
  - increasing
- id: identify_log_time_backwards
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 1000
    column: t
    value: '0.5'
  exit: 2
  names:
  - b.csv
  - row 1000
  - t
  - increasing
- id: identify_log_time_huge
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  log_edit:
    file: b.csv
    row: 2001
    column: t
    value: 1e12
  exit: 2
  names:
  - b.csv
  - row 2001
  - t
- id: identify_csv_missing_tau
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,theta_m,theta_l

      0,0,0

      0.001,0,0

      '
  exit: 2
  names:
  - b.csv
  - tau
- id: identify_csv_missing_theta_l
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,tau,theta_m

      0,0,0

      0.001,0,0

      '
  exit: 2
  names:
  - b.csv
  - theta_l
- id: identify_csv_empty
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: ''
  exit: 2
  names:
  - b.csv
  - empty
- id: identify_csv_header_only
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,tau,theta_m,theta_l

      '
  exit: 2
  names:
  - b.csv
  - rows
- id: identify_csv_one_row
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,tau,theta_m,theta_l

      0,0,0,0

      '
  exit: 2
  names:
  - b.csv
  - samples
- id: identify_csv_short_row
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,tau,theta_m,theta_l

      0,0,0,0

      0.001,0,0

      '
  exit: 2
  names:
  - b.csv
  - row 2
  - cells
- id: identify_csv_long_row
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,tau,theta_m,theta_l

      0,0,0,0

      0.001,0,0,0,9

      '
  exit: 2
  names:
  - b.csv
  - row 2
  - cells
- id: identify_csv_duplicate_column
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,tau,theta_m,theta_l,tau

      0,0,0,0,0

      0.001,0,0,0,0

      '
  exit: 2
  names:
  - b.csv
  - tau
  - twice
- id: identify_csv_unnamed_column
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,,theta_m,theta_l

      0,0,0,0

      0.001,0,0,0

      '
  exit: 2
  names:
  - b.csv
  - column 2
- id: identify_csv_quoted_missing_theta_l
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: '"t","tau","theta_m"

      0,0,0

      0.001,0,0

      '
  exit: 2
  names:
  - b.csv
  - theta_l
- id: identify_csv_pandas_index_nan
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: ',t,tau,theta_m,theta_l

      0,0,0,0,0

      1,0.001,nan,0,0

      '
  exit: 2
  names:
  - b.csv
  - row 2
  - tau
- id: identify_csv_units_not_si
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: '# units: s,N*m,deg,rad

      t,tau,theta_m,theta_l

      0,0,0,0

      0.001,0,0,0

      '
  exit: 2
  names:
  - b.csv
  - theta_m
  - deg
- id: identify_csv_comments_only
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: '# nothing

      # here

      '
  exit: 2
  names:
  - b.csv
  - empty
- id: identify_csv_semicolons
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't;tau;theta_m;theta_l

      0;0;0;0

      0.001;0;0;0

      '
  exit: 2
  names:
  - b.csv
  - tau
- id: identify_csv_nan_text
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,tau,theta_m,theta_l

      0,0,0,0

      0.001,NaN,0,0

      '
  exit: 2
  names:
  - b.csv
  - row 2
  - tau
- id: identify_csv_constant_time
  cmd: identify --log b.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    b.csv: 't,tau,theta_m,theta_l

      0,0,0,0

      0,0,0,0

      '
  exit: 2
  names:
  - b.csv
  - row 2
  - t
- id: identify_log_missing
  cmd: identify --log nope.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  exit: 2
  names:
  - nope.csv
- id: identify_log_is_folder
  cmd: identify --log sub --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r
  copy: *id003
  files:
    sub/x: '1'
  exit: 2
  names:
  - sub
- id: identify_free_unknown
  cmd: identify --log log.csv --plant plant.yaml --free k_l,stiffness
  copy: *id003
  clean_log: log.csv
  exit: 2
  names:
  - --free
  - stiffness
- id: identify_free_duplicate
  cmd: identify --log log.csv --plant plant.yaml --free k_l,k_l
  copy: *id003
  clean_log: log.csv
  exit: 2
  names:
  - --free
  - k_l
  - twice
- id: identify_free_empty
  cmd: identify --log log.csv --plant plant.yaml --free ,
  copy: *id003
  clean_log: log.csv
  exit: 2
  names:
  - --free
- id: identify_no_plant
  cmd: identify --log log.csv --free k_l
  clean_log: log.csv
  exit: 2
  names:
  - --plant
- id: identify_no_free
  cmd: identify --log log.csv --plant plant.yaml
  copy: *id003
  clean_log: log.csv
  exit: 2
  names:
  - --free
- id: identify_plant_missing
  cmd: identify --log log.csv --plant nope.yaml --free k_l
  clean_log: log.csv
  exit: 2
  names:
  - nope.yaml
- id: identify_plant_negative
  cmd: identify --log log.csv --plant p.yaml --free k_l
  clean_log: log.csv
  files:
    p.yaml: 'plant: {J_m: -0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002,
      alpha_r: 0.001}

      '
  exit: 2
  names:
  - p.yaml
  - J_m
- id: identify_plant_nonscalar_key
  cmd: identify --log log.csv --plant p.yaml --free k_l
  clean_log: log.csv
  files:
    p.yaml: '? [a, b]

      : 1

      '
  exit: 2
  names:
  - p.yaml
  - key
- id: identify_set_unknown
  cmd: identify --log log.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r --set identify.max_iter=3
  copy: *id003
  clean_log: log.csv
  exit: 2
  names:
  - identify
  - max_iter
- id: identify_set_negative_iterations
  cmd: identify --log log.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r --set identify.max_iterations=-3
  copy: *id003
  clean_log: log.csv
  exit: 2
  names:
  - identify.max_iterations
- id: identify_both_forms
  cmd: identify i.yaml --log log.csv
  clean_log: log.csv
  files:
    i.yaml: 'x: 1

      '
  exit: 2
  names:
  - either
- id: identify_problem_unknown_top
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'identify:'
      - 'idnetify: 1

        identify:'
  exit: 2
  names:
  - i.yaml
  - idnetify
- id: identify_problem_unknown_key
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - '  free:'
      - "  frees: [k_l]\n  free:"
  exit: 2
  names:
  - i.yaml
  - frees
- id: identify_problem_free_unknown
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'free: [k_l, k_r]'
      - 'free: [k_l, stiffness]'
  exit: 2
  names:
  - i.yaml
  - stiffness
- id: identify_problem_free_bounds_reversed
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'free: [k_l, k_r]'
      - 'free: {k_l: {lower: 1, upper: 0.5}}'
  exit: 2
  names:
  - i.yaml
  - identify.free.k_l
- id: identify_problem_free_initial_nan
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'free: [k_l, k_r]'
      - 'free: {k_l: {initial: .nan}}'
  exit: 2
  names:
  - i.yaml
  - identify.free.k_l.initial
- id: identify_problem_log_missing
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'logs: [log.csv]'
      - 'logs: [nope.csv]'
  exit: 2
  names:
  - i.yaml
  - identify.logs[0]
  - nope.csv
- id: identify_problem_name_traversal
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'name: fit'
      - 'name: ../../evil'
  exit: 2
  names:
  - i.yaml
  - name
  - ../../evil
- id: identify_problem_name_absolute
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'name: fit'
      - 'name: /tmp/evil'
  exit: 2
  names:
  - i.yaml
  - name
  - /tmp/evil
- id: identify_problem_nonscalar_key
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'identify:'
      - '? [a, b]

        : 1

        identify:'
  exit: 2
  names:
  - i.yaml
  - key
- id: identify_problem_nonscalar_free_key
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'free: [k_l, k_r]'
      - 'free: {? [k_l]: {}}'
  exit: 2
  names:
  - i.yaml
  - free
  - key
- id: identify_problem_model_unknown
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - '  free:'
      - "  model: exact\n  free:"
  exit: 2
  names:
  - i.yaml
  - identify.model
  - exact
- id: identify_problem_input_hold_unknown
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - '  free:'
      - "  input_hold: spline\n  free:"
  exit: 2
  names:
  - i.yaml
  - identify.input_hold
  - spline
- id: identify_problem_plant_missing_param
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - 'alpha_r: 0.001}'
      - 'alpha_x: 0.001}'
  exit: 2
  names:
  - i.yaml
  - alpha_x
- id: identify_problem_synthetic_and_logs
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n"
  clean_log: log.csv
  edit:
    i.yaml:
    - - '  logs: [log.csv]'
      - "  logs: [log.csv]\n  synthetic: {problem: embedded:paper_pd_step}"
  exit: 2
  names:
  - i.yaml
  - synthetic
- id: verify_pd_controller
  cmd: verify v.yaml
  copy: &id004
    v.yaml: problems/paper_fl_step_rho20.yaml
  edit:
    v.yaml:
    - - 'type: fl'
      - "type: pd\n  kp: 1\n  kd: 1"
  exit: 2
  names:
  - v.yaml
  - controller.type
- id: verify_rho_negative
  cmd: verify v.yaml
  copy: *id004
  edit:
    v.yaml:
    - - 'rho: 20'
      - 'rho: -1'
  exit: 2
  names:
  - v.yaml
  - controller.rho
- id: verify_plant_negative
  cmd: verify v.yaml
  copy: *id004
  edit:
    v.yaml:
    - - 'k_l: 0.2'
      - 'k_l: -0.2'
  exit: 2
  names:
  - v.yaml
  - plant.k_l
- id: verify_unknown_key
  cmd: verify v.yaml
  copy: *id004
  edit:
    v.yaml:
    - - '  rho: 20'
      - "  rhoo: 20\n  rho: 20"
  exit: 2
  names:
  - v.yaml
  - rhoo
- id: verify_nonscalar_key
  cmd: verify v.yaml
  copy: *id004
  edit:
    v.yaml:
    - - 'plant:'
      - '? [a, b]

        : 1

        plant:'
  exit: 2
  names:
  - v.yaml
  - key
- id: verify_poles_unstable
  cmd: verify v.yaml
  copy: *id004
  edit:
    v.yaml:
    - - 'poles: [-3, -3, -3, -3]'
      - 'poles: [1, -3, -3, -3]'
  exit: 2
  names:
  - v.yaml
  - controller.poles
- id: verify_name_traversal
  cmd: verify v.yaml
  copy: *id004
  edit:
    v.yaml:
    - - 'name: paper_fl_step_rho20'
      - 'name: ../x'
  exit: 2
  names:
  - v.yaml
  - name
- id: verify_missing_file
  cmd: verify nope.yaml
  exit: 2
  names:
  - nope.yaml
- id: verify_design_missing
  cmd: verify --design nope.yaml
  exit: 2
  names:
  - nope.yaml
- id: verify_design_not_fl
  cmd: verify --design d.yaml
  files:
    d.yaml: 'controller: {type: pd, kp: 1, kd: 1}

      '
  exit: 2
  names:
  - d.yaml
  - controller.type
- id: verify_design_garbage
  cmd: verify --design d.yaml
  files:
    d.yaml: 'controller: [

      '
  exit: 2
  names:
  - d.yaml
- id: verify_scenarios_negative
  cmd: verify --scenarios -1
  exit: 2
  names:
  - --scenarios
- id: verify_workers_zero
  cmd: verify --workers 0
  exit: 2
  names:
  - --workers
- id: tune_workers_zero
  cmd: tune --workers 0
  exit: 2
  names:
  - --workers
- id: identify_workers_too_many
  cmd: identify --workers 2000
  exit: 2
  names:
  - --workers
  - '2000'
- id: verify_out_is_file
  cmd: verify --out f.txt
  files:
    f.txt: x
  out: false
  exit: 2
  names:
  - --out
  - f.txt
- id: verify_set_unknown
  cmd: verify --set controller.rhoo=1
  exit: 2
  names:
  - rhoo
- id: reproduce_out_is_file
  cmd: reproduce --out f.txt
  files:
    f.txt: x
  out: false
  exit: 2
  names:
  - --out
  - f.txt
- id: no_subcommand_typo
  cmd: simulat p.yaml
  out: false
  exit: 2
  names:
  - simulat
- id: identify_column_unit_unknown
  cmd: identify --log b.csv --plant plant.yaml --free k_l --column theta_m=theta_m,unit=furlongs
  copy:
    plant.yaml: problems/paper_fl_step_rho20.yaml
  log_edit:
    file: b.csv
    row: 1
    column: tau
    value: '0.1'
  exit: 2
  names:
  - identify.columns.theta_m.unit
  - furlongs
- id: identify_column_missing_in_csv
  cmd: identify --log b.csv --plant plant.yaml --free k_l --column theta_m=pos,unit=counts,counts_per_rev=65536
  copy:
    plant.yaml: problems/paper_fl_step_rho20.yaml
  log_edit:
    file: b.csv
    row: 1
    column: tau
    value: '0.1'
  exit: 2
  names:
  - b.csv
  - '''pos'''
  - identify.columns.theta_m.column
- id: identify_column_scale_K_t_neither_given_nor_free
  cmd: identify --log b.csv --plant plant.yaml --free k_l --column tau=tau,unit=A,scale=K_t
  copy:
    plant.yaml: problems/paper_fl_step_rho20.yaml
  log_edit:
    file: b.csv
    row: 1
    column: tau
    value: '0.1'
  exit: 2
  names:
  - identify.columns.tau.scale
  - K_t
- id: identify_bootstrap_samples_one
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n  covariance: bootstrap\n\
      \  bootstrap: {samples: 1}\n"
  clean_log: log.csv
  exit: 2
  names:
  - i.yaml
  - identify.bootstrap.samples
  - '1'
- id: identify_covariance_unknown
  cmd: identify i.yaml
  files:
    i.yaml: "name: fit\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l:\
      \ 0.002, alpha_r: 0.001}\nidentify:\n  logs: [log.csv]\n  free: [k_l, k_r]\n  covariance: jackknife\n"
  clean_log: log.csv
  exit: 2
  names:
  - i.yaml
  - identify.covariance
  - jackknife
  - bootstrap
