input_sha256: 53b3ca1507f981867fcdb323593175d906b46f5c0e4be3f16f59ec5e48779071
point: 25
limit: 28
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 84378
  approx: 83995
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.4999999999999998e-05
  secondary.area: 3e-05
  slack_ratio: 0.19266618750327638
