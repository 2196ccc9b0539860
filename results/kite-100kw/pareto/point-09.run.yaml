input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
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
