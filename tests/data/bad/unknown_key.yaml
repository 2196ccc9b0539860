name: bad
system: {airborne_mass: 60, station_mass: 100}
tether:
  cels: 10
