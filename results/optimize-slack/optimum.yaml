# optimum of tests/data/good/optimize-slack.yaml by tether 0.1.0 (status optimized, seed 3)
# input sha256 b39ea84f2b85c1f24f38d7323075266482fd065e6306a2023ba27b41c9d0f923
name: optimize-slack
system:
  airborne_mass: 10
  station_mass: .inf
  airborne_force: 0
  station_force: 0
  station_velocity: 0
tether:
  cells: 40
  primary:
    axial_rigidity: 100000
    breaking_load: 2000
    linear_density: 0
    length: 0.5
  secondary:
    axial_rigidity: 200000
    breaking_load: 4000
    linear_density: 0
    length: 0.5634575163324532
  connector:
    axial_rigidity: 300000
    breaking_load: 6000
    linear_density: 0
    length: 0.02
design:
  objective: energy_to_failure
  variables:
    slack_ratio:
      min: 0.03
      max: 0.5
  constraints:
    elongation_max: 3
    strength_ratio_min: 1.1
  optimizer:
    algorithm: GN_ISRES
    local_algorithm: LN_COBYLA
    max_evaluations: 3000
    relative_tolerance: 1e-10
    seed: 3
    recheck_tolerance: 0.01
