input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 23
limit: 27.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 84827
  approx: 84444
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.5000000010262517e-05
  secondary.area: 3e-05
  slack_ratio: 0.19266618748487874
