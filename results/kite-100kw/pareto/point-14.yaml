# point 14 of the mass sweep of problems/kite-100kw.yaml: mass <= 25.25 (status optimized)
# input sha256 df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
name: kite-100kw
description: 100 kW-class pumping kite on a 500 m tailored UHMWPE tether
materials:
  uhmwpe:
    modulus: 110000000000
    strength: 3000000000
    density: 975
    retardation_time: 1e-06
    retardation_time_band: [1e-06, 1.2e-05]
system:
  airborne_mass: 60
  airborne_name: kite
  station_mass: 20000
  airborne_force: 30000
  station_force: 0
  snap_velocity: 25
  station_velocity: 0
  kite:
    area: 50
    lift_coefficient: 1
    drag_coefficient: 0.2
load_cases:
- {name: snap-25, snap_velocity: 25, initial_state: slack}
- {name: gust, snap_velocity: 15, airborne_force: 40000, initial_state: tensioned}
- {name: winch-brake, snap_velocity: 8, initial_state: tensioned}
tether:
  cells: 54
  primary:
    material: uhmwpe
    area: 2.2440660609069524e-05
    length: 8.787037037037035
  secondary:
    material: uhmwpe
    area: 2.6928792730883297e-05
    length: 10.354360045511731
  connector:
    material: uhmwpe
    area: 3.5e-05
    length: 0.1
design:
  objective: energy_to_failure
  truth_model: lumped
  variables:
    cells:
      min: 20
      max: 400
    primary.length:
      min: 1
      max: 20
    primary.area:
      min: 5e-06
      max: 4e-05
    secondary.area:
      min: 5e-06
      max: 6e-05
    slack_ratio:
      min: 0.01
      max: 0.3
  constraints:
    mass_max: 25.25
    length_min: 480
    length_max: 520
    elongation_max: 100
    working_load: 30000
    safety_factor: 1.5
    strength_ratio_min: 1.2
    peak_force_max: 90000
    first_break_probability_max: 0.01
    arrest_all_load_cases: true
  optimizer:
    algorithm: GN_ISRES
    local_algorithm: LN_COBYLA
    max_evaluations: 20000
    relative_tolerance: 1e-06
    seed: 1
    recheck_tolerance: 0.01
    feasibility_tolerance: 1e-09
reliability:
  weibull_modulus: 20
  samples: 10000
  seed: 7
  quantile: 0.05
