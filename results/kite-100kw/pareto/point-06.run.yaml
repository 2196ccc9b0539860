input_sha256: 53b3ca1507f981867fcdb323593175d906b46f5c0e4be3f16f59ec5e48779071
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
