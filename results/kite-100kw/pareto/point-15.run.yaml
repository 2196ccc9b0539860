input_sha256: 53b3ca1507f981867fcdb323593175d906b46f5c0e4be3f16f59ec5e48779071
point: 15
limit: 23
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 108825
  approx: 108442
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.07411812938643e-05
  secondary.area: 2.4889417552084914e-05
  slack_ratio: 0.19301956229365005
