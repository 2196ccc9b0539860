name: bad
systems: {airborne_mass: 60, station_mass: 100}
