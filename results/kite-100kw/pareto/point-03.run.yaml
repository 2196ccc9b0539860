input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 3
limit: 17
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 11940
  approx: 11937
  exact: 3
  failed: 0
variables:
  cells: 57
  primary.length: 8.319311777449975
  primary.area: 1.5052292496270983e-05
  secondary.area: 1.806301781680542e-05
  slack_ratio: 0.17856609308680696
