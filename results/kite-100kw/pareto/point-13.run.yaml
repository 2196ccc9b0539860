input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 13
limit: 25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 141570
  approx: 141186
  exact: 384
  failed: 0
variables:
  cells: 44
  primary.length: 10.806818181818183
  primary.area: 2.2207144726663003e-05
  secondary.area: 2.664857367196607e-05
  slack_ratio: 0.17777294653603826
