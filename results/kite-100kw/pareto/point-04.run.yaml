input_sha256: 59d395c6953842afc04835c00cfb33ca8656fe26c855e96e65306348802d2d47
point: 4
limit: 17.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 105783
  approx: 105399
  exact: 384
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 1.5464232514264955e-05
  secondary.area: 1.855707901712064e-05
  slack_ratio: 0.19345741627531637
