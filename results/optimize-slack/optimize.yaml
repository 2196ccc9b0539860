name: optimize-slack
status: optimized
feasible: true
objective:
  name: energy_to_failure
  sense: maximize
  approx: 5371.5521981882075
  exact: 5371.552198188209
  gap: -3.3863385040908477e-16
recheck_tolerance: 0.01
recheck_passed: true
variables:
  slack_ratio: 0.1269150326649065
cells: 40
constraints:
  elongation_max:
    quantity: elongation_at_failure
    value: 2.9999999996974247
    approx_value: 2.9999999996974247
    limit: 3
    margin: 1.0085843271667727e-10
    active: true
    state: active
  strength_ratio_min:
    quantity: strength_ratio
    value: 2
    approx_value: 2
    limit: 1.1
    margin: 0.8181818181818181
    active: false
    state: inactive
  tailoring:
    quantity: tailoring_margin
    value: 0.05345751633245322
    approx_value: 0.05345751633245322
    limit: 0
    margin: 0.8424142537967035
    active: false
    state: inactive
design:
  energy_to_failure: 5371.552198188209
  critical_velocity: 32.77667523769978
  mass: 0
  length: 20.82
  elongation_at_failure: 2.9999999996974247
  first_break_force: 2000
  ultimate_force: 4000
start:
  variables:
    slack_ratio: 0.040000000000000036
  objective:
    name: energy_to_failure
    sense: maximize
    approx: 2230.7286214613055
    exact: 2230.7286214613064
    gap: -4.0771194354297393e-16
  feasible: true
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: cells fixed
  exact_polish: not needed
evaluations:
  total: 1524
  approx: 1522
  exact: 2
  failed: 0
run_time: 0.0032952390001810272
algorithm: GN_ISRES
local_algorithm: LN_COBYLA
max_evaluations: 3000
relative_tolerance: 1e-10
seed: 3
tool_version: 0.1.0
nlopt_version: 2.7.1
libyaml_version: 0.2.5
input: tests/data/good/optimize-slack.yaml
input_sha256: b39ea84f2b85c1f24f38d7323075266482fd065e6306a2023ba27b41c9d0f923
