name: bad
system:
  airborne_mass: 1e999
  station_mass: 100
tether: {}
