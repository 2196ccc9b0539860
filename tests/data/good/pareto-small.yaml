# A small Pareto problem for the brute-force check: two free variables,
# the mass limit swept, the energy to failure maximized.
name: pareto-small
materials:
  glass: {modulus: 7.2e10, strength: 1.44e9, density: 2000}
system: {airborne_mass: 10, station_mass: 500}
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
    working_load: 1000
    safety_factor: 1.5
    strength_ratio_min: 1.2
  optimizer: {max_evaluations: 4000, seed: 4}
pareto:
  minimize: mass
  maximize: energy_to_failure
  points: 6
  range: [0.1, 0.3]
job: pareto
