input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 15
limit: 25.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 90394
  approx: 90011
  exact: 383
  failed: 0
variables:
  cells: 67
  primary.length: 7.062686567164177
  primary.area: 2.2681264362530715e-05
  secondary.area: 2.7217517234512186e-05
  slack_ratio: 0.17887132753202567
