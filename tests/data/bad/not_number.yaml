name: bad
system:
  airborne_mass: sixty
  station_mass: 100
tether: {}
