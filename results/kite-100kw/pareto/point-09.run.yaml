input_sha256: 59d395c6953842afc04835c00cfb33ca8656fe26c855e96e65306348802d2d47
point: 9
limit: 20
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 105696
  approx: 105313
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997499999974099
  primary.area: 1.78625627206652e-05
  secondary.area: 2.14350752610498e-05
  slack_ratio: 0.19325841526421172
