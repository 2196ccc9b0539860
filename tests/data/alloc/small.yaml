# A small problem for the allocation-failure sweeps (tests/cli_alloc_fail.sh):
# every section a review shows (load cases, a design with a reliability
# constraint, a Pareto sweep, strength scatter), each sized so that one run
# takes milliseconds: a sweep runs the command once per allocation.
name: alloc-small
description: glass-fibre tether of 30 cells on a 10 kg airborne mass
materials:
  glass: {modulus: 7.2e10, strength: 1.44e9, density: 2000}
system: {airborne_mass: 10, station_mass: 500, airborne_force: 600, snap_velocity: 6}
load_cases:
  - {name: snap, snap_velocity: 6}
  - {name: gust, snap_velocity: 3, airborne_force: 900, initial_state: tensioned}
tether:
  cells: 30
  primary: {material: glass, area: 1.4e-6, length: 0.5}
  secondary: {material: glass, area: 2.8e-6, length: 0.525}
  connector: {material: glass, area: 4.2e-6, length: 0.02}
design:
  objective: energy_to_failure
  variables:
    primary.area: {min: 0.5e-6, max: 2.5e-6}
    slack_ratio: {min: 0.03, max: 0.4}
  constraints:
    mass_max: 0.2
    working_load: 1000
    safety_factor: 1.5
    strength_ratio_min: 1.2
    arrest_probability_min: 0.5
  optimizer: {max_evaluations: 120, seed: 4}
pareto:
  minimize: mass
  maximize: energy_to_failure
  points: 3
  range: [0.1, 0.3]
reliability:
  weibull_modulus: 10
  samples: 16
  seed: 3
  quantile: 0.05
