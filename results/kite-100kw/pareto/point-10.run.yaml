input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 10
limit: 24.25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 266552
  approx: 266167
  exact: 385
  failed: 0
variables:
  cells: 36
  primary.length: 13.230555567681272
  primary.area: 2.198544265553477e-05
  secondary.area: 2.6382531186451798e-05
  slack_ratio: 0.1356540653302037
