# Three free variables, one of them the integer cell count, for a
# brute-force check; the objective is the critical velocity under a mass
# limit, with a steady traction.
name: optimize-grid3
materials:
  glass: {modulus: 7.2e10, strength: 1.44e9, density: 2000}
system: {airborne_mass: 10, station_mass: 500, airborne_force: 400}
tether:
  cells: 30
  primary: {material: glass, area: 1.4e-6, length: 0.5}
  secondary: {material: glass, area: 2.8e-6, length: 0.525}
  connector: {material: glass, area: 4.2e-6, length: 0.02}
design:
  objective: critical_velocity
  variables:
    cells: {min: 10, max: 60}
    secondary.area: {min: 1.5e-6, max: 5.0e-6}
    slack_ratio: {min: 0.03, max: 0.2}
  constraints:
    mass_max: 0.3
    length_max: 40
    strength_ratio_min: 1.2
  optimizer: {max_evaluations: 8000, seed: 5}
