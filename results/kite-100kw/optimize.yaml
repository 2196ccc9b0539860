name: kite-100kw
status: optimized
feasible: true
objective:
  name: energy_to_failure
  sense: maximize
  approx: 4997142.83749711
  exact: 4997142.837497108
  gap: 3.7274202675461046e-16
recheck_tolerance: 0.01
recheck_passed: true
variables:
  cells: 400
  primary.length: 1.0997500000032427
  primary.area: 1.7862562711598264e-05
  secondary.area: 2.1435075257067675e-05
  slack_ratio: 0.19325841515534878
cells: 400
constraints:
  mass_max:
    quantity: mass
    value: 19.99999999499626
    approx_value: 19.99999999499626
    limit: 20
    margin: 2.501870932647421e-10
    active: true
    state: active
  length_min:
    quantity: length
    value: 480.0000000012971
    approx_value: 480.0000000012971
    limit: 480
    margin: 2.702282841937631e-12
    active: true
    state: active
  length_max:
    quantity: length
    value: 480.0000000012971
    approx_value: 480.0000000012971
    limit: 520
    margin: 0.07692307692058253
    active: false
    state: inactive
  elongation_max:
    quantity: elongation_at_failure
    value: 99.99999997524586
    approx_value: 99.99999997524586
    limit: 100
    margin: 2.4754143179706034e-10
    active: true
    state: active
  working_load:
    quantity: first_break_force
    value: 53587.68813479479
    approx_value: 53587.68813479479
    limit: 45000
    margin: 0.19083751410655103
    active: false
    state: inactive
  strength_ratio_min:
    quantity: strength_ratio
    value: 1.200000000176333
    approx_value: 1.200000000176333
    limit: 1.2
    margin: 1.4694423455807737e-10
    active: true
    state: active
  peak_force_max:
    quantity: ultimate_force
    value: 64305.225771203026
    approx_value: 64305.225771203026
    limit: 90000
    margin: 0.2854974914310775
    active: false
    state: inactive
  tailoring:
    quantity: tailoring_margin
    value: 0.18254276024945104
    approx_value: 0.18254276024945104
    limit: 0
    margin: 0.8588794829758755
    active: false
    state: inactive
design:
  energy_to_failure: 4997142.837497108
  critical_velocity: 258.9809688472767
  mass: 19.99999999499626
  length: 480.0000000012971
  elongation_at_failure: 99.99999997524586
  first_break_force: 53587.68813479479
  ultimate_force: 64305.225771203026
  conventional_energy: 839160.8389508919
  energy_gain: 5.954928549507233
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
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 13365
  approx: 13363
  exact: 2
  failed: 0
run_time: 0.07189838200065424
evaluations_per_second:
  approx: 5823754.129803303
  exact: 252684.7912427433
algorithm: GN_ISRES
local_algorithm: LN_COBYLA
max_evaluations: 20000
relative_tolerance: 1e-06
seed: 1
tool_version: 0.1.0
nlopt_version: 2.7.1
libyaml_version: 0.2.5
input: problems/kite-100kw.yaml
input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
