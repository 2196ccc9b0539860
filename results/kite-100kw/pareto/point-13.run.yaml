input_sha256: 59d395c6953842afc04835c00cfb33ca8656fe26c855e96e65306348802d2d47
point: 13
limit: 22
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 84788
  approx: 84405
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997499999999998
  primary.area: 1.9781566307335982e-05
  secondary.area: 2.3737879568691857e-05
  slack_ratio: 0.19309918619511246
