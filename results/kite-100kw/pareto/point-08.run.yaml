input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 8
limit: 19.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 13417
  approx: 13414
  exact: 3
  failed: 0
variables:
  cells: 327
  primary.length: 1.3675840978593272
  primary.area: 1.7362552868455838e-05
  secondary.area: 2.0835063448976626e-05
  slack_ratio: 0.18996912365849025
