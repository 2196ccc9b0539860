input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 1
limit: 16
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12985
  approx: 12982
  exact: 3
  failed: 0
variables:
  cells: 63
  primary.length: 7.517460317460317
  primary.area: 1.5000000000000002e-05
  secondary.area: 1.800000001025547e-05
  slack_ratio: 0.06539226824211872
