# a strength 10 x too small: the fibre breaks at 0.27 % strain
name: warn-strain-low
materials:
  fibre: {modulus: 1.1e11, strength: 3.0e8, density: 975}
system: {airborne_mass: 60, station_mass: 20000, airborne_force: 3000, snap_velocity: 25}
tether:
  cells: 10
  primary: {material: fibre, area: 1.5e-5, length: 4.9}
  secondary: {material: fibre, area: 2.0e-5, length: 5.3}
