# Every element given by material + area, with connectors.
name: good-material
description: "all three element kinds from materials"
materials:
  uhmwpe: {modulus: 1.1e11, strength: 3.0e9, density: 975}
  aramid:
    modulus: 7.0e10
    strength: 2.385e9
    density: 1440
system:
  airborne_mass: 60.5
  station_mass: 20000
  airborne_force: 1200
  station_force: 300
  snap_velocity: 12.5
  station_velocity: 0.25
tether:
  cells: 12
  primary:   {material: uhmwpe, area: 4.0e-6, length: 4.9}
  secondary: {material: aramid, area: 6.0e-6, length: 5.3}
  connector: {material: uhmwpe, area: 1.0e-5, length: 0.1}
