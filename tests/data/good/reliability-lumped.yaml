# A 1-cell glass tether whose lumped critical velocity costs milliseconds:
# the lumped Monte Carlo's command-line tests (cli_reliability_lumped.sh,
# cli_mpi.sh).  Its system's snap (1.88 m/s) lies at its nominal lumped
# critical velocity (1.885 m/s), so that strength scatter arrests about
# half of the realisations; "slow" and "gust" arrest nearly all, "fast"
# none.
name: reliability-lumped
materials:
  glass: {modulus: 7.2e10, strength: 1.44e9, density: 2000, retardation_time: 1.0e-6}
system: {airborne_mass: 10.5791, station_mass: 500, airborne_force: 100, station_force: 0,
         snap_velocity: 1.88}
load_cases:
  - {name: snap, snap_velocity: 1.88}
  - {name: slow, snap_velocity: 1.0}
  - {name: gust, snap_velocity: 1.3, airborne_force: 300, initial_state: tensioned}
  - {name: fast, snap_velocity: 2.2}
tether:
  cells: 1
  primary:   {material: glass, area: 1.3888888888888889e-6, length: 0.5}
  secondary: {material: glass, area: 1.5e-6, length: 0.525}
  connector: {material: glass, area: 4.1666666666666667e-6, length: 0.02}
lumped: {segments_per_element: 1}
reliability: {weibull_modulus: 20, samples: 200, seed: 7}
