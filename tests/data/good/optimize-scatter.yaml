# Strength scatter defeats the approximate optimum: the search (nominal,
# identical cells) drives the primary's strength up to the nominal
# tailoring limit, where the strongest drawn primary would load its own
# secondary.  The exact re-check fails, those evaluations are counted as
# failed, and the exact polish brings the strength back.
name: optimize-scatter
system: {airborne_mass: 10, station_mass: .inf}
tether:
  cells: 40
  primary: {axial_rigidity: 1.0e5, breaking_load: 1500, length: 0.5}
  secondary: {axial_rigidity: 2.0e5, breaking_load: 6000, length: 0.512}
  connector: {axial_rigidity: 3.0e5, breaking_load: 9000, length: 0.02}
  scatter: {weibull_modulus: 4, seed: 9}
design:
  objective: energy_to_failure
  variables:
    primary.breaking_load: {min: 500, max: 3000}
  constraints:
    elongation_max: 10
  optimizer: {max_evaluations: 2000, seed: 2}
