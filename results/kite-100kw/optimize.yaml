name: kite-100kw
status: optimized
feasible: true
objective:
  name: energy_to_failure
  sense: maximize
  approx: 4997142.842556966
  exact: 4997142.842556965
  gap: 1.8637101318859528e-16
recheck_tolerance: 0.01
recheck_passed: true
variables:
  cells: 400
  primary.length: 1.0997499999974099
  primary.area: 1.78625627206652e-05
  secondary.area: 2.14350752610498e-05
  slack_ratio: 0.19325841526421172
cells: 400
constraints:
  mass_max:
    quantity: mass
    value: 20.00000000182513
    approx_value: 20.00000000182513
    limit: 20
    margin: -9.125633582129922e-11
    active: true
    state: active
  length_min:
    quantity: length
    value: 479.999999998964
    approx_value: 479.999999998964
    limit: 480
    margin: -2.158384582173767e-12
    active: true
    state: active
  length_max:
    quantity: length
    value: 479.999999998964
    approx_value: 479.999999998964
    limit: 520
    margin: 0.07692307692506928
    active: false
    state: inactive
  elongation_max:
    quantity: elongation_at_failure
    value: 100.00000002403839
    approx_value: 100.00000002403839
    limit: 100
    margin: -2.403839349796044e-10
    active: true
    state: active
  working_load:
    quantity: first_break_force
    value: 53587.6881619956
    approx_value: 53587.6881619956
    limit: 45000
    margin: 0.1908375147110133
    active: false
    state: inactive
  strength_ratio_min:
    quantity: strength_ratio
    value: 1.1999999997901512
    approx_value: 1.1999999997901512
    limit: 1.2
    margin: -1.7487400416626997e-10
    active: true
    state: active
  peak_force_max:
    quantity: ultimate_force
    value: 64305.2257831494
    approx_value: 64305.2257831494
    limit: 90000
    margin: 0.28549749129834
    active: false
    state: inactive
  tailoring:
    quantity: tailoring_margin
    value: 0.18254276036820505
    approx_value: 0.18254276036820505
    limit: 0
    margin: 0.8588794830553692
    active: false
    state: inactive
design:
  energy_to_failure: 4997142.842556965
  critical_velocity: 258.98096907967863
  mass: 20.00000000182513
  length: 479.999999998964
  elongation_at_failure: 100.00000002403839
  first_break_force: 53587.6881619956
  ultimate_force: 64305.2257831494
  conventional_energy: 839160.839237418
  energy_gain: 5.954928553503624
  first_break_probability: 0.9991817320470334
lumped_recheck:
  settings:
    segments_per_element: auto
    damping_ratio: 0
    tolerance: 0.0001
    initial_velocity: linear
  critical_velocity: 0
  first_break_velocity: 0
  segments_per_element: 1
  critical_velocity_all_cases: 0
  critical_velocity_relative_tolerance: 0.001
  exact_critical_velocity: 258.98096907967863
  difference: -1
  truth_model: exact
start:
  variables:
    cells: 100
    primary.length: 4.9
    primary.area: 1.5e-05
    secondary.area: 2e-05
    slack_ratio: 0.08163265306122436
  objective:
    name: energy_to_failure
    sense: maximize
    approx: 2155617.2184585584
    exact: 2155617.21845856
    gap: -6.480667578458915e-16
  feasible: true
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 105696
  approx: 105313
  exact: 383
  failed: 0
profile:
  counts: 381
  counts_in_bounds: 381
  method: every count
  sweeps: 4
  evaluations: 95577
algorithm: GN_ISRES
local_algorithm: LN_COBYLA
max_evaluations: 20000
relative_tolerance: 1e-06
seed: 1
feasibility_tolerance: 1e-09
tool_version: 0.1.0
nlopt_version: 2.7.1
libyaml_version: 0.2.5
input: problems/kite-100kw.yaml
input_sha256: 0e943d9451a267573213de0d458effe3479bf227ca34fddd3c5b4e8c3ee3c2ca
