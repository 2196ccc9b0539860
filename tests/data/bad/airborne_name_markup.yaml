name: bad
materials:
  uhmwpe: {modulus: 1.1e11, strength: 3.0e9, density: 975}
system: {airborne_mass: 60, airborne_name: "<b>kite</b>", station_mass: 100}
tether:
  cells: 10
  primary: {material: uhmwpe, area: 4.0e-6, length: 4.9}
  secondary: {material: uhmwpe, area: 6.0e-6, length: 5.3}
