input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 12
limit: 24.75
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 205645
  approx: 205260
  exact: 385
  failed: 0
variables:
  cells: 35
  primary.length: 13.61142857142857
  primary.area: 2.1971074340390953e-05
  secondary.area: 2.6365289201749583e-05
  slack_ratio: 0.17763507323488478
