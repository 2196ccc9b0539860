input_sha256: 5aa5c948f109de08dfabff8ee818b2576b99455aec754557451e139d803e69dd
point: 12
limit: 24.75
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 205645
  approx: 205260
  exact: 385
  failed: 0
variables:
  cells: 35
  primary.length: 13.61142857142857
  primary.area: 2.1971074340390953e-05
  secondary.area: 2.6365289201749583e-05
  slack_ratio: 0.17763507323488478
