# The bundled kite (kite-100kw.yaml) asked the other question: what a
# tailored tether that survives its own snap costs in power.  The same
# kite, system, load cases and constraints; the objective is the critical
# velocity of the system's snap by the truth model (the lumped-mass tether
# at the low end of the damping band), and the Pareto sweep trades it
# against the power loss: the fraction of the kite's zero-drag crosswind
# (Loyd) power the tether's drag takes (src/MODEL.md section 15).
name: kite-100kw-power
description: 100 kW-class pumping kite - the snap it survives against the power its tether's drag takes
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

# The main job: the tether of the kite's main job (mass, length, working
# load, strength ratio, first-break probability, elongation and ultimate
# force limits, every load case arrested by the truth model) whose drag
# takes at most 22 % of the kite's zero-drag power, with the highest
# critical velocity by the truth model.
design:
  objective: critical_velocity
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
    power_loss_max: 0.22
  optimizer:
    algorithm: GN_ISRES
    local_algorithm: LN_COBYLA
    max_evaluations: 20000
    relative_tolerance: 1.0e-6
    seed: 1
    recheck_tolerance: 0.01

# `tether pareto` on this file: the critical velocity by the truth model
# against the power loss, from 21.5 % to 23.5 % of the zero-drag power
# (below about 21.7 % no tether meets the working load, the strength ratio
# and the first-break probability in 480 m; above about 22.9 % the mass
# limit, not the power, limits it; the conventional tether at equal
# working load takes 13 %), every point optimized as above with its
# power-loss limit swept.  The file's job is the sweep: `tether run` writes
# the front, then reviews its best point within the design's own 22 %
# with the front beside it (results/kite-100kw-power/).
pareto:
  minimize: power_loss
  maximize: critical_velocity
  points: 11
  range: [0.215, 0.235]
# The strength scatter of the sub-ropes: braided fibre ropes show Weibull
# moduli of about 20-40 (glass fibres 5-15); 20, the low end, is what the
# review's reliability section and `tether reliability` use.
reliability:
  weibull_modulus: 20
  samples: 10000
  seed: 7
  quantile: 0.05
job: pareto
