input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 19
limit: 25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 85618
  approx: 85235
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.266063774647101e-05
  secondary.area: 2.7192765276502284e-05
  slack_ratio: 0.19286029569041294
