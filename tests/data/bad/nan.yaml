name: bad
system:
  airborne_mass: 60
  station_mass: .nan
tether: {}
