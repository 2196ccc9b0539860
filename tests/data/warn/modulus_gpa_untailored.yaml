# a modulus given in GPa: the primary stretches 1.5e8 m before it breaks, so the
# file is refused as not tailored; the warning that explains why comes first
name: warn-modulus-gpa-untailored
materials:
  uhmwpe: {modulus: 100, strength: 3.0e9, density: 975}
system: {airborne_mass: 60, station_mass: 20000, airborne_force: 30000, snap_velocity: 25}
tether:
  cells: 100
  primary:   {material: uhmwpe, area: 1.5e-5, length: 4.9}
  secondary: {material: uhmwpe, area: 2.0e-5, length: 5.3}
