name: kite-100kw
status: optimized
feasible: true
objective:
  name: energy_to_failure
  sense: maximize
  approx: 5821610.746241443
  exact: 5821610.74624144
  gap: 4.799303570150722e-16
recheck_tolerance: 0.01
recheck_passed: true
variables:
  cells: 44
  primary.length: 10.806818181818183
  primary.area: 2.2207144726663003e-05
  secondary.area: 2.664857367196607e-05
  slack_ratio: 0.17777294653603826
cells: 44
constraints:
  mass_max:
    quantity: mass
    value: 25.00000000001137
    approx_value: 25.00000000001137
    limit: 25
    margin: -4.547473508864641e-13
    active: true
    state: active
  length_min:
    quantity: length
    value: 480.00000000000006
    approx_value: 480.00000000000006
    limit: 480
    margin: 2.220446049250313e-16
    active: true
    state: active
  length_max:
    quantity: length
    value: 480.00000000000006
    approx_value: 480.00000000000006
    limit: 520
    margin: 0.07692307692307676
    active: false
    state: inactive
  elongation_max:
    quantity: elongation_at_failure
    value: 99.89805283963935
    approx_value: 99.89805283963935
    limit: 100
    margin: 0.0010194716036064921
    active: false
    state: inactive
  working_load:
    quantity: first_break_force
    value: 66621.43417998901
    approx_value: 66621.43417998901
    limit: 45000
    margin: 0.48047631511086686
    active: false
    state: inactive
  strength_ratio_min:
    quantity: strength_ratio
    value: 1.19999999999867
    approx_value: 1.19999999999867
    limit: 1.2
    margin: -1.1083356454832938e-12
    active: true
    state: active
  peak_force_max:
    quantity: ultimate_force
    value: 79945.7210158982
    approx_value: 79945.7210158982
    limit: 90000
    margin: 0.11171421093446443
    active: false
    state: inactive
  first_break_probability_max:
    quantity: first_break_probability
    value: 0.009999999999943002
    approx_value: 0.009999999999943002
    limit: 0.01
    margin: 5.699773986139335e-12
    active: true
    state: active
  arrest_all_load_cases:
    quantity: load_case_margin
    value: 1.1102322396883912
    approx_value: 1.4441074325502115
    limit: 1
    margin: 0.11023223968839124
    active: false
    state: inactive
  tailoring:
    quantity: tailoring_margin
    value: 1.6264285059023722
    approx_value: 1.6264285059023722
    limit: 0
    margin: 0.8465867389728421
    active: false
    state: inactive
design:
  energy_to_failure: 5821610.74624144
  critical_velocity: 307.7950613254964
  mass: 25.00000000001137
  length: 480.00000000000006
  elongation_at_failure: 99.89805283963935
  first_break_force: 66621.43417998901
  ultimate_force: 79945.7210158982
  conventional_energy: 1048951.048951526
  energy_gain: 5.549935578080983
  diameter: 0.009168470697699114
  power_loss: 0.21965399120775897
  first_break_probability: 0.009999999999943002
lumped_recheck:
  settings:
    segments_per_element: auto
    damping_ratio: 0
    tolerance: 0.0001
    initial_velocity: linear
  critical_velocity: 27.75580599220978
  first_break_velocity: 27.75580599220978
  segments_per_element: 1
  critical_velocity_all_cases: 27.75580599220978
  critical_velocity_relative_tolerance: 0.001
  exact_critical_velocity: 307.7950613254964
  difference: -0.9098237448233202
  truth_model: lumped
  critical_velocity_min: 0
  critical_velocity_min_met: true
truth_recheck:
  model: lumped
  method: the search on the massless models with the inertia rule (src/MODEL.md section 14), its optimum checked by the truth model in every case; back-off of the failing cases' corrections, then bisection between the last failing and the first passing corrections
  rounds_run: 1
  truth_evaluations: 3
  evaluations_all_rounds: 141570
  passed: true
  adopted_round: 1
  rounds:
  - {round: 1, kind: search, search_status: optimized, cells: 44, variables: {cells: 44, primary.length: 10.806818181818183, primary.area: 2.2207144726663003e-05, secondary.area: 2.664857367196607e-05, slack_ratio: 0.17777294653603826}, objective: 5821610.74624144, truth_answered: true, passed: true, cases: [{name: system, required: 0, correction: 1, overshoot: 2, fast: 36.102685813755286, fast_corrected: 36.102685813755286, truth: 27.75580599220978, met: true}, {name: snap-25, required: 25, correction: 1, overshoot: 2, fast: 36.102685813755286, fast_corrected: 36.102685813755286, truth: 27.75580599220978, met: true}, {name: gust, required: 15, correction: 1, overshoot: 2, fast: 45.35532977717937, fast_corrected: 45.35532977717937, truth: 43.27945389664326, met: true}, {name: winch-brake, required: 8, correction: 1, overshoot: 2, fast: 62.265521432040224, fast_corrected: 62.265521432040224, truth: 59.35081580494393, met: true}]}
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
  feasible: false
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 141570
  approx: 141186
  exact: 384
  failed: 0
profile:
  counts: 381
  counts_in_bounds: 381
  method: every count
  sweeps: 5
  evaluations: 131350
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
input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
