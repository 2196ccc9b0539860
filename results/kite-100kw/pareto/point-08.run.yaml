input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 8
limit: 23.75
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 287559
  approx: 287174
  exact: 385
  failed: 0
variables:
  cells: 33
  primary.length: 14.442424242113749
  primary.area: 2.191110715761401e-05
  secondary.area: 2.6293328588461986e-05
  slack_ratio: 0.10100549477457586
