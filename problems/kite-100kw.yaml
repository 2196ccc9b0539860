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
  uhmwpe:
    modulus: 1.1e11
    strength: 3.0e9
    density: 975
    # Material damping, read by the lumped model only (src/MODEL.md section
    # 13, "Material damping data"): Kelvin-Voigt tau = loss factor / omega at
    # omega = 1e4 rad/s (1.6 kHz, a cell transit of ~100 us).  Loss factor
    # 0.01-0.1 (damping ratio 0.005-0.05): the order of magnitude of issue
    # 24's figures, no measured tan delta of Dyneema at that rate found; the
    # default is the band's low end, the conservative side.  Static modulus:
    # DSM Dyneema fact sheet (SK75/SK78, 109-132 GPa); no dynamic_modulus
    # given (the springs take the static one).
    retardation_time: 1.0e-6
    retardation_time_band: [1.0e-6, 1.2e-5]
system:
  airborne_mass: 60          # kite + control unit [kg]
  airborne_name: kite
  station_mass: 20000        # ground station [kg]
  airborne_force: 30000      # aerodynamic traction [N]
  station_force: 0           # winch brake [N]
  snap_velocity: 25          # relative velocity when the tether snaps taut [m/s]
  station_velocity: 0
  # The kite's aerodynamics, for what the tether's drag costs in crosswind
  # flight (src/MODEL.md section 15): a 50 m^2 leading-edge-inflatable kite
  # in traction, C_L about 1.0 at a lift-to-drag ratio of about 5 (the
  # range measured on such kites in flight); the tether's cross-flow drag
  # coefficient is the default 1.2.
  kite: {area: 50, lift_coefficient: 1.0, drag_coefficient: 0.2}
# The scenarios a review asks about (src/MODEL.md section 12): the snap of
# a slack tether at 25 m/s (the system's own case); a gust that raises the
# traction to 40 kN while the tether is already loaded, with a 15 m/s
# relative velocity on top; and a winch brake under the normal 30 kN
# traction, a sudden 8 m/s of relative velocity.
load_cases:
  - {name: snap-25, snap_velocity: 25}
  - {name: gust, snap_velocity: 15, airborne_force: 40000, initial_state: tensioned}
  - {name: winch-brake, snap_velocity: 8, initial_state: tensioned}
tether:
  cells: 100
  primary:   {material: uhmwpe, area: 1.5e-5, length: 4.9}
  secondary: {material: uhmwpe, area: 2.0e-5, length: 5.3}
  connector: {material: uhmwpe, area: 3.5e-5, length: 0.1}

# The main job: the most energy-absorbing tether of at most 25 kg and
# 480-520 m that carries the 30 kN traction with a safety factor of 1.5,
# whose weakest primary breaks below that 45 kN with probability at most
# 0.01 under the reliability section's scatter, whose secondaries are at
# least 1.2 x as strong as their primaries, that stretches at most 100 m
# before it fails (the room the kite has to be arrested in), whose ultimate
# force stays below the 90 kN the kite and the station take, and that
# arrests every load case by the truth model: the lumped-mass tether with
# its inertia, at the low end of the damping band (src/MODEL.md sections 13
# and 14).  The massless optimum of the 20 kg version of this job fails
# the slack snap by the lumped model at any velocity (its first break
# cascades); surviving it costs the 5 kg more mass (README, "What surviving
# costs").
design:
  objective: energy_to_failure
  truth_model: lumped
  variables:
    cells:          {min: 20, max: 400}
    primary.length: {min: 1.0, max: 20}
    primary.area:   {min: 5.0e-6, max: 4.0e-5}
    secondary.area: {min: 5.0e-6, max: 6.0e-5}
    slack_ratio:    {min: 0.01, max: 0.3}
  constraints:
    mass_max: 25
    length_min: 480
    length_max: 520
    elongation_max: 100
    working_load: 30000
    safety_factor: 1.5
    strength_ratio_min: 1.2
    peak_force_max: 90000
    first_break_probability_max: 0.01
    arrest_all_load_cases: true
  optimizer:
    algorithm: GN_ISRES
    local_algorithm: LN_COBYLA
    max_evaluations: 20000
    relative_tolerance: 1.0e-6
    seed: 1
    recheck_tolerance: 0.01

# `tether pareto` on this file: what another kilogram of tether buys, from
# 22 to 28 kg (below 22.5 kg no tether meets the other limits: the
# first-break probability and the arrest of the slack snap need primaries
# of about 2.15e-5 m^2; above 27.4 kg the area bounds, not the mass, limit
# it), every point optimized as above with its mass limit swept.
pareto:
  minimize: mass
  maximize: energy_to_failure
  points: 25
  range: [22.0, 28.0]
# The strength scatter of the sub-ropes: braided fibre ropes show Weibull
# moduli of about 20-40 (glass fibres 5-15); 20, the low end, is what the
# review's reliability section and `tether reliability` use.
reliability:
  weibull_modulus: 20
  samples: 10000
  seed: 7
  quantile: 0.05
job: optimize
