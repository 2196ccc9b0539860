input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 19
limit: 26.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 90348
  approx: 89965
  exact: 383
  failed: 0
variables:
  cells: 165
  primary.length: 2.8084848484848477
  primary.area: 2.3725330950634547e-05
  secondary.area: 2.8470397140761375e-05
  slack_ratio: 0.18274490380962935
