input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
point: 5
limit: 0.223
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 231316
  approx: 230931
  exact: 385
  failed: 0
variables:
  cells: 24
  primary.length: 19.895833333333336
  primary.area: 2.3033782497620066e-05
  secondary.area: 2.7640538997144446e-05
  slack_ratio: 0.027272727304176146
