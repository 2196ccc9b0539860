# A 100 kW-class pumping kite (ground-generation AWES).
#
# Where the numbers come from (public descriptions of 100 kW-class soft-kite
# systems, rounded): a leading-edge-inflatable kite of about 40-60 m^2 with
# its kite control unit weighs about 60 kg and pulls about 30 kN in the
# reel-out phase; the tether is UHMWPE (Dyneema SK75/SK78-class fibre:
# modulus about 110 GPa, strength about 3.0 GPa as a braided rope, density
# 975 kg/m^3), several hundred metres long.  The ground station (drum,
# generator, foundation) is taken as 20 t.
#
# The tailored design: 100 cells of 4.9 m primaries (1.5e-5 m^2, breaking at
# 45 kN = 1.5 x the 30 kN traction) with 5.3 m secondaries (2.0e-5 m^2, 60 kN)
# and 0.1 m bonded connectors of both together: about 500 m in all.
name: kite-100kw
description: 100 kW-class pumping kite on a 500 m tailored UHMWPE tether
materials:
  uhmwpe: {modulus: 1.1e11, strength: 3.0e9, density: 975}
system:
  airborne_mass: 60          # kite + control unit [kg]
  station_mass: 20000        # ground station [kg]
  airborne_force: 30000      # aerodynamic traction [N]
  station_force: 0           # winch brake [N]
  snap_velocity: 25          # relative velocity when the tether snaps taut [m/s]
  station_velocity: 0
tether:
  cells: 100
  primary:   {material: uhmwpe, area: 1.5e-5, length: 4.9}
  secondary: {material: uhmwpe, area: 2.0e-5, length: 5.3}
  connector: {material: uhmwpe, area: 3.5e-5, length: 0.1}
