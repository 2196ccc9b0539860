input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 11
limit: 24.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 222811
  approx: 222426
  exact: 385
  failed: 0
variables:
  cells: 41
  primary.length: 11.604878048780488
  primary.area: 2.212887226677841e-05
  secondary.area: 2.655464671895823e-05
  slack_ratio: 0.14385673310662841
