input_sha256: 53b3ca1507f981867fcdb323593175d906b46f5c0e4be3f16f59ec5e48779071
point: 5
limit: 18
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 106345
  approx: 105958
  exact: 387
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 1.5943860858276055e-05
  secondary.area: 1.9132633018799067e-05
  slack_ratio: 0.19341761923358905
