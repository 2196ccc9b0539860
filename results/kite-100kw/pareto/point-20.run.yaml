input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 20
limit: 26.75
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 88879
  approx: 88496
  exact: 383
  failed: 0
variables:
  cells: 213
  primary.length: 2.153051643192488
  primary.area: 2.4030079216748916e-05
  secondary.area: 2.8836095059889227e-05
  slack_ratio: 0.18469652467955955
