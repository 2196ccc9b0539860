# a modulus entered in GPa
name: warn-modulus-low
materials:
  fibre: {modulus: 110, strength: 5, density: 975}
system: {airborne_mass: 60, station_mass: 20000, airborne_force: 30000, snap_velocity: 25}
tether:
  cells: 10
  primary: {material: fibre, area: 1.5e-5, length: 4.9}
  secondary: {material: fibre, area: 2.0e-5, length: 5.3}
