name: kite-100kw-reliability
status: optimized
feasible: true
objective:
  name: energy_quantile
  sense: maximize
  approx: 2963140.4305619956
  exact: 2999503.5111696906
  gap: -0.012123033186087134
recheck_tolerance: 0.01
recheck_passed: true
variables:
  cells: 7
  primary.length: 68.45714285714286
  primary.area: 2.550838328849374e-05
  secondary.area: 3.407122753932665e-05
  slack_ratio: 0.13417592654640434
cells: 7
constraints:
  mass_max:
    quantity: mass
    value: 29.999999999999847
    approx_value: 29.999999999999847
    limit: 30
    margin: 5.10702591327572e-15
    active: true
    state: active
  length_min:
    quantity: length
    value: 480
    approx_value: 480
    limit: 480
    margin: -0
    active: true
    state: active
  length_max:
    quantity: length
    value: 480
    approx_value: 480
    limit: 520
    margin: 0.07692307692307687
    active: false
    state: inactive
  elongation_max:
    quantity: elongation_at_failure
    value: 79.14099149875216
    approx_value: 79.14099149875216
    limit: 100
    margin: 0.20859008501247844
    active: false
    state: inactive
  working_load:
    quantity: first_break_force
    value: 76525.14986548123
    approx_value: 76525.14986548123
    limit: 45000
    margin: 0.7005588858995828
    active: false
    state: inactive
  strength_ratio_min:
    quantity: strength_ratio
    value: 1.335687454355267
    approx_value: 1.335687454355267
    limit: 1.2
    margin: 0.1130728786293893
    active: false
    state: inactive
  peak_force_max:
    quantity: ultimate_force
    value: 102213.68261797994
    approx_value: 102213.68261797994
    limit: 120000
    margin: 0.14821931151683387
    active: false
    state: inactive
  first_break_probability_max:
    quantity: first_break_probability
    value: 9.999999999999994e-05
    approx_value: 9.999999999999994e-05
    limit: 0.0001
    margin: 6.661338147750941e-16
    active: true
    state: active
  tailoring:
    quantity: tailoring_margin
    value: 7.3182875845637305
    approx_value: 7.3182875845637305
    limit: 0
    margin: 0.7967390417276456
    active: false
    state: inactive
design:
  energy_to_failure: 3824006.3263713564
  critical_velocity: 220.69953937332275
  mass: 29.999999999999847
  length: 480
  elongation_at_failure: 79.14099149875216
  first_break_force: 76525.14986548123
  ultimate_force: 102213.68261797994
  conventional_energy: 1258741.2587412524
  energy_gain: 3.0379605815061486
  diameter: 0.010124836773186279
  first_break_probability: 9.999999999999994e-05
  energy_quantile: 2999503.5111696906
  critical_velocity_quantile: 181.47890110933764
  arrest_probability: 0.9997
lumped_recheck:
  settings:
    segments_per_element: auto
    damping_ratio: 0
    tolerance: 0.0001
    initial_velocity: linear
  critical_velocity: 44.86352576762579
  first_break_velocity: 44.86352576762579
  segments_per_element: 2
  critical_velocity_relative_tolerance: 0.001
  exact_critical_velocity: 220.69953937332275
  difference: -0.7967212532703242
  truth_model: exact
start:
  variables:
    cells: 100
    primary.length: 4.9
    primary.area: 1.5e-05
    secondary.area: 2e-05
    slack_ratio: 0.08163265306122436
  objective:
    name: energy_quantile
    sense: maximize
    approx: 802104.3040309056
    exact: 802104.3040309056
    gap: 0
  feasible: false
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 18868
  approx: 18840
  exact: 28
  failed: 0
profile:
  counts: 22
  counts_in_bounds: 396
  method: grid and bisection
  sweeps: 3
  evaluations: 8257
reliability_recheck:
  search_samples: 200
  polish_samples: 10000
  search_seed: 11400714819323198482
  samples: 10000
  seed: 7
  quantile: 0.05
  completed: true
  objective:
    name: energy_quantile
    search: 2963140.4305619956
    search_low: 2837833.445570664
    search_high: 3016484.682797966
    recheck: 2999503.5111696906
    recheck_low: 2923387.447410447
    recheck_high: 3036569.533239285
    agree: true
  constraints: {}
  polish_rounds: 0
  passed: true
  untailored_probability: 0
algorithm: GN_ISRES
local_algorithm: LN_COBYLA
max_evaluations: 20000
relative_tolerance: 1e-06
seed: 1
feasibility_tolerance: 1e-09
tool_version: 0.1.0
nlopt_version: 2.7.1
libyaml_version: 0.2.5
input: problems/kite-100kw-reliability.yaml
input_sha256: d99c8d901020bc277daa7f7363ee0b3302e828df41cb4398d0d22939d391e7bd
