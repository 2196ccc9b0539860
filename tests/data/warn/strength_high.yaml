# a strength above 10 GPa
name: warn-strength-high
materials:
  fibre: {modulus: 5.0e11, strength: 2.0e10, density: 975}
system: {airborne_mass: 60, station_mass: 20000, airborne_force: 30000, snap_velocity: 25}
tether:
  cells: 10
  primary: {material: fibre, area: 1.5e-5, length: 4.9}
  secondary: {material: fibre, area: 2.0e-5, length: 5.3}
