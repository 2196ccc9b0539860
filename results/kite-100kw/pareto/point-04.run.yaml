input_sha256: 53b3ca1507f981867fcdb323593175d906b46f5c0e4be3f16f59ec5e48779071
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
