name: bad
system:
  airborne_mass: -2.385
  station_mass: 100
tether: {}
