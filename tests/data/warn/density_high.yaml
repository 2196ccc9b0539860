# a density above 10000 kg/m^3
name: warn-density-high
materials:
  fibre: {modulus: 1.1e11, strength: 3.0e9, density: 97500}
system: {airborne_mass: 60, station_mass: 20000, airborne_force: 30000, snap_velocity: 25}
tether:
  cells: 10
  primary: {material: fibre, area: 1.5e-5, length: 4.9}
  secondary: {material: fibre, area: 2.0e-5, length: 5.3}
