name: bad
system: {airborne_mass: 60, station_mass: 100}
tether:
  cells: 10
  primary: {axial_rigidity: 1.0e6, breaking_load: 1.0e4, length: 4.9}
  secondary: {axial_rigidity: 1.0e6, breaking_load: 1.2e4, length: 5.3}
design:
  objective: energy_to_failure
  variables:
    cells: {min: 1, max: 50}
pareto: {minimize: mass, maximize: energy_to_failure, points: 5, range: 3}
