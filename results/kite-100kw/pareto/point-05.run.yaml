input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 5
limit: 23
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 265028
  approx: 264643
  exact: 385
  failed: 0
variables:
  cells: 24
  primary.length: 19.895833345443453
  primary.area: 2.1544213856265737e-05
  secondary.area: 2.5853056614274417e-05
  slack_ratio: 0.07047862355412476
