# optimum of problems/kite-100kw-reliability.yaml by tether 0.1.0 (status optimized, seed 1)
# input sha256 d99c8d901020bc277daa7f7363ee0b3302e828df41cb4398d0d22939d391e7bd
name: kite-100kw-reliability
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
tether:
  cells: 7
  primary:
    material: uhmwpe
    area: 2.550838328849374e-05
    length: 68.45714285714286
  secondary:
    material: uhmwpe
    area: 3.407122753932665e-05
    length: 77.64244342871957
  connector:
    material: uhmwpe
    area: 3.5e-05
    length: 0.1
design:
  objective: energy_quantile
  variables:
    cells:
      min: 5
      max: 400
    primary.length:
      min: 1
      max: 100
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
    mass_max: 30
    length_min: 480
    length_max: 520
    elongation_max: 100
    working_load: 30000
    safety_factor: 1.5
    strength_ratio_min: 1.2
    peak_force_max: 120000
    first_break_probability_max: 0.0001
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
