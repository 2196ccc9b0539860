input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 16
limit: 23.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12604
  approx: 12601
  exact: 3
  failed: 0
variables:
  cells: 71
  primary.length: 6.659154929577465
  primary.area: 2.0889531150933907e-05
  secondary.area: 2.5067437381166884e-05
  slack_ratio: 0.17905248734845083
