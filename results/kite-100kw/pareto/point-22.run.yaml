input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 22
limit: 27.25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 85191
  approx: 84808
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.4820387351026474e-05
  secondary.area: 2.978446479286589e-05
  slack_ratio: 0.19268109083895008
