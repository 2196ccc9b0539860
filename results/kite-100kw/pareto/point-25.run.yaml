input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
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
  total: 112424
  approx: 112040
  exact: 384
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.5000000000002668e-05
  secondary.area: 3e-05
  slack_ratio: 0.19266618749405248
