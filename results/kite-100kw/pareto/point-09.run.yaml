input_sha256: 53b3ca1507f981867fcdb323593175d906b46f5c0e4be3f16f59ec5e48779071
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
