input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 6
limit: 18.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 10440
  approx: 10437
  exact: 3
  failed: 0
variables:
  cells: 399
  primary.length: 1.1027568922305766
  primary.area: 1.642337762173249e-05
  secondary.area: 1.9708109218975984e-05
  slack_ratio: 0.19333123354417917
