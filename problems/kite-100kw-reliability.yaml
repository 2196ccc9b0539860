# A 100 kW-class pumping kite (ground-generation AWES), designed for
# reliability: the same kite, station and UHMWPE as problems/kite-100kw.yaml,
# whose deterministic optimum assumes every primary breaks at exactly its
# nominal load.  Under the scatter of braided sub-ropes (Weibull modulus 20)
# that optimum's weakest primary breaks below the 45 kN the working load
# needs with probability 0.999.  This job asks instead for the tether whose
# 5 % quantile of the energy to failure is largest, with the probability
# that any primary breaks below 1.5 x 30 kN at most 1e-4.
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
name: kite-100kw-reliability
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
tether:
  cells: 100
  primary:   {material: uhmwpe, area: 1.5e-5, length: 4.9}
  secondary: {material: uhmwpe, area: 2.0e-5, length: 5.3}
  connector: {material: uhmwpe, area: 3.5e-5, length: 0.1}

# The job: the largest 5 % quantile of the energy to failure (the energy
# 95 % of real tethers absorb) of a 480-520 m tether that carries the 30 kN
# traction with a safety factor of 1.5 at a probability of 1e-4 that its
# weakest primary breaks below that, stretches at most 100 m and keeps its
# secondaries 1.2 x as strong as their primaries.  Two limits of the
# deterministic job cannot be kept: at modulus 20 a first-break probability
# of 1e-4 needs primaries of about twice the 45 kN (so the ultimate force
# passes 90 kN: here at most 120 kN), and the lightest such tether weighs
# 26.2 kg against 20 (tether optimize with mass_max 20 says so): here at
# most 30 kg.
design:
  objective: energy_quantile
  variables:
    cells:          {min: 5, max: 400}
    primary.length: {min: 1.0, max: 100}
    primary.area:   {min: 5.0e-6, max: 4.0e-5}
    secondary.area: {min: 5.0e-6, max: 6.0e-5}
    slack_ratio:    {min: 0.01, max: 0.3}
  constraints:
    mass_max: 30
    length_min: 480
    length_max: 520
    elongation_max: 100
    working_load: 30000
    safety_factor: 1.5
    first_break_probability_max: 1.0e-4
    strength_ratio_min: 1.2
    peak_force_max: 120000
  optimizer:
    algorithm: GN_ISRES
    local_algorithm: LN_COBYLA
    max_evaluations: 20000
    relative_tolerance: 1.0e-6
    seed: 1
    recheck_tolerance: 0.01
# The strength scatter of the sub-ropes, as in kite-100kw.yaml: the search
# sees 200 common realisations per design, the polish 10000, the re-check
# the 10000 of seed 7.
reliability:
  weibull_modulus: 20
  samples: 10000
  seed: 7
  quantile: 0.05
job: optimize
