input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 16
limit: 25.75
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 89844
  approx: 89461
  exact: 383
  failed: 0
variables:
  cells: 83
  primary.length: 5.681927710843374
  primary.area: 2.292710979485238e-05
  secondary.area: 2.7512531752156786e-05
  slack_ratio: 0.17949422756088726
