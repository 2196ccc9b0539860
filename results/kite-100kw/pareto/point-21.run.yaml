input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 21
limit: 27
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 87266
  approx: 86883
  exact: 383
  failed: 0
variables:
  cells: 284
  primary.length: 1.5897887323943658
  primary.area: 2.437946212343371e-05
  secondary.area: 2.925535454812245e-05
  slack_ratio: 0.18765439387244676
