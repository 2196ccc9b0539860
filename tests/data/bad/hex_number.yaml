name: bad
system:
  airborne_mass: 0x10
  station_mass: 100
tether: {}
