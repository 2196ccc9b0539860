input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 23
limit: 27
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 11964
  approx: 11961
  exact: 3
  failed: 0
variables:
  cells: 399
  primary.length: 1.1027568935700518
  primary.area: 2.4574586417608604e-05
  secondary.area: 2.949427419011865e-05
  slack_ratio: 0.1926564095304758
