input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 18
limit: 26.25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 89918
  approx: 89535
  exact: 383
  failed: 0
variables:
  cells: 130
  primary.length: 3.591538461538461
  primary.area: 2.3445209276996177e-05
  secondary.area: 2.8134251132395422e-05
  slack_ratio: 0.18134502764718327
