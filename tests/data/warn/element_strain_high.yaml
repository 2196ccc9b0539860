# an axial rigidity given in kN: the primary breaks at 2000 % strain
name: warn-element-strain-high
system: {airborne_mass: 10, station_mass: .inf, airborne_force: 1200}
tether:
  cells: 15
  primary: {axial_rigidity: 100, breaking_load: 2000, length: 0.5}
  secondary: {axial_rigidity: 2.0e5, breaking_load: 4000, length: 20.6}
