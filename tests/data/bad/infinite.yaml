name: bad
system:
  airborne_mass: .inf
  station_mass: 100
tether: {}
