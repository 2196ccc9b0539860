# Where the approximate model is weak: a short chain with a large slack
# ratio (D / lp = 20 %) under a steady traction of 0.6 Pp.  Each break
# drops the force a long way (partly to slack), so a straight yield line
# spreads over the whole progressive failure work that the exact zig-zag
# concentrates near its peaks; with Feff > 0 the energy barrier then sits
# early in the exact response but not in the approximate one.  Kept as the
# input of results/compare/large-slack.{csv,md}.
name: large-slack
system: {airborne_mass: 10, station_mass: .inf, airborne_force: 1200}
tether:
  cells: 15
  primary: {axial_rigidity: 1.0e5, breaking_load: 2000, length: 0.5}
  secondary: {axial_rigidity: 2.0e5, breaking_load: 4000, length: 0.6}
  connector: {axial_rigidity: 3.0e5, breaking_load: 6000, length: 0.02}
