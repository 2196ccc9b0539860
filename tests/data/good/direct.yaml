# Elements given directly; fixed anchor; no connector; no snap velocity.
name: good_direct.v2
system:
  airborne_mass: 1700
  station_mass: .inf
tether:
  cells: 50
  primary: {axial_rigidity: 1.8e7, breaking_load: 3.0e5, linear_density: 0.45, length: 8.5}
  secondary: {axial_rigidity: 2.0e7, breaking_load: 3.8e5, length: 9.0}
