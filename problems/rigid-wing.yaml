# A rigid-wing crosswind AWES (fly-gen or ground-gen) of the 600 kW class.
#
# Where the numbers come from (public descriptions of rigid-wing systems of
# this size, rounded): an aircraft of about 1.7 t flying crosswind on a
# tether of about 430 m whose axial rigidity is of order 18 MN, with tether
# loads of order 200 kN.  The ground station is a fixed anchor.
#
# The tailored design is given directly by rigidity and load (a conductive
# tether's core is not one material): 50 cells of 8.4 m primaries (EA 18 MN,
# breaking at 300 kN = 1.5 x the 200 kN working load, 0.45 kg/m), 8.9 m
# secondaries (EA 22 MN, 400 kN, 0.55 kg/m) and 0.2 m connectors (EA 40 MN,
# 700 kN, 1.2 kg/m): 430.2 m in all, overall EA = K0 L = 18.2 MN.
name: rigid-wing
description: 1.7 t rigid-wing aircraft on a 430 m tailored tether, fixed anchor
system:
  airborne_mass: 1700        # aircraft [kg]
  airborne_name: aircraft
  station_mass: .inf         # fixed anchor
  airborne_force: 200000     # crosswind traction [N]
  station_force: 0
  snap_velocity: 20          # [m/s]
tether:
  cells: 50
  primary:   {axial_rigidity: 1.8e7, breaking_load: 3.0e5, linear_density: 0.45, length: 8.4}
  secondary: {axial_rigidity: 2.2e7, breaking_load: 4.0e5, linear_density: 0.55, length: 8.9}
  connector: {axial_rigidity: 4.0e7, breaking_load: 7.0e5, linear_density: 1.2, length: 0.2}
