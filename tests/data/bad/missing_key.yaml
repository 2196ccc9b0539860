name: bad
system:
  station_mass: 100
tether: {}
