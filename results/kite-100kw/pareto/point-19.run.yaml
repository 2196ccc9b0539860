input_sha256: 5aa5c948f109de08dfabff8ee818b2576b99455aec754557451e139d803e69dd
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
