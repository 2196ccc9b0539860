# Every key the loader accepts, each with a value other than its default
# (test_keys.c: each is written back by the optimum writer and documented).
name: every-key
description: every key of a problem file
materials:
  uhmwpe:
    modulus: 1.1e11
    strength: 3.0e9
    density: 975
    retardation_time: 2.0e-6
    retardation_time_band: [1.0e-6, 1.2e-5]
    dynamic_modulus: 1.33e11
system:
  airborne_mass: 60
  airborne_name: drone
  station_mass: 20000
  airborne_force: 300
  station_force: 100
  snap_velocity: 20
  station_velocity: 0.5
  force_rise_time: 0.01
  kite: {area: 50, lift_coefficient: 1.0, drag_coefficient: 0.2, tether_drag_coefficient: 1.1}
tether:
  cells: 20
  packing_factor: 0.7
  primary: {material: uhmwpe, area: 1.5e-5, length: 4.9}
  secondary: {material: uhmwpe, area: 2.0e-5, length: 5.3}
  connector:
    axial_rigidity: 3.85e6
    breaking_load: 1.05e5
    linear_density: 0.034
    retardation_time: 3.0e-6
    dynamic_axial_rigidity: 4.5e6
    length: 0.1
  scatter: {weibull_modulus: 12, seed: 7}
load_cases:
  - {name: gust, snap_velocity: 15, airborne_force: 400, station_force: 50, initial_state: tensioned,
     max_broken_primaries: 3}
lumped: {segments_per_element: 2, damping_ratio: 0.02, tolerance: 1.0e-5, initial_velocity: rest}
design:
  objective: mass
  truth_model: lumped
  variables:
    primary.area: {min: 1.0e-5, max: 3.0e-5, start: 1.5e-5}
  constraints:
    mass_max: 50
    length_min: 90
    length_max: 200
    elongation_max: 30
    elongation_max_ratio: 0.3
    working_load: 10000
    safety_factor: 1.5
    strength_ratio_min: 1.2
    peak_force_max: 2.0e6
    energy_min: 1.0e4
    critical_velocity_min: 5
    first_break_probability_max: 0.01
    arrest_probability_min: 0.9
    energy_quantile_min: 1.0e3
    critical_velocity_quantile_min: 4
    power_loss_max: 0.5
    diameter_max: 0.02
    arrest_all_load_cases: true
  optimizer:
    algorithm: GN_ORIG_DIRECT
    local_algorithm: none
    max_evaluations: 500
    relative_tolerance: 1.0e-5
    seed: 3
    recheck_tolerance: 0.02
    feasibility_tolerance: 1.0e-8
pareto: {minimize: mass, maximize: energy_to_failure, points: 3, range: [1, 2]}
reliability:
  weibull_modulus: {primary: 10, secondary: 12, connector: 14}
  reference_length: 2
  samples: 100
  seed: 5
  quantile: 0.1
  model: lumped
job: optimize
