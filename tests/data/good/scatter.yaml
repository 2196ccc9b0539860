name: good-scatter
materials:
  glass: {modulus: 7.2e10, strength: 2.0e9, density: 2540}
system: {airborne_mass: 12, station_mass: 500, snap_velocity: 20}
tether:
  cells: 40
  primary: {material: glass, area: 1.0e-6, length: 1.0}
  secondary: {material: glass, area: 1.3e-6, length: 1.2}
  connector: {axial_rigidity: 2.0e5, breaking_load: 5000, length: 0}
  scatter: {weibull_modulus: 8.5, seed: 7}
