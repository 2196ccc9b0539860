name: bad
system:
  airborne_mass: [60, 61]
  station_mass: 100
tether: {}
