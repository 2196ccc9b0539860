input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 9
limit: 24
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 271000
  approx: 270615
  exact: 385
  failed: 0
variables:
  cells: 34
  primary.length: 14.01470588235294
  primary.area: 2.194610493814287e-05
  secondary.area: 2.6335325925759794e-05
  slack_ratio: 0.11848024083308002
