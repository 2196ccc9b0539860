input_sha256: 59d395c6953842afc04835c00cfb33ca8656fe26c855e96e65306348802d2d47
point: 6
limit: 18.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 105598
  approx: 105215
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997500000000924
  primary.area: 1.642350804029062e-05
  secondary.area: 1.970820964792058e-05
  slack_ratio: 0.19337782059610883
