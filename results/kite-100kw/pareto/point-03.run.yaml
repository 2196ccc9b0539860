input_sha256: 59d395c6953842afc04835c00cfb33ca8656fe26c855e96e65306348802d2d47
point: 3
limit: 17
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 83674
  approx: 83290
  exact: 384
  failed: 0
variables:
  cells: 326
  primary.length: 1.3720858895705523
  primary.area: 1.5000069586290698e-05
  secondary.area: 1.80000835035502e-05
  slack_ratio: 0.19008145900733883
