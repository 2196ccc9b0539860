input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 7
limit: 23.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 278493
  approx: 278108
  exact: 385
  failed: 0
variables:
  cells: 32
  primary.length: 14.896875000000001
  primary.area: 2.187577724240345e-05
  secondary.area: 2.625093269088413e-05
  slack_ratio: 0.08351258925117282
