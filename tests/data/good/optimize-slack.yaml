# A known optimum in closed form: only slack_ratio is free and the
# elongation at failure is limited.  The energy to failure grows with the
# slack, so the optimum puts the elongation at failure on its limit:
#   d3 = n lp s + T (n lp (1 + s) / EAs + (n + 1) lc / EAc) = elongation_max.
name: optimize-slack
system: {airborne_mass: 10, station_mass: .inf}
tether:
  cells: 40
  primary: {axial_rigidity: 1.0e5, breaking_load: 2000, length: 0.5}
  secondary: {axial_rigidity: 2.0e5, breaking_load: 4000, length: 0.52}
  connector: {axial_rigidity: 3.0e5, breaking_load: 6000, length: 0.02}
design:
  objective: energy_to_failure
  variables:
    slack_ratio: {min: 0.03, max: 0.5}
  constraints:
    elongation_max: 3.0
  optimizer: {max_evaluations: 3000, relative_tolerance: 1.0e-10, seed: 3}
job: optimize
