input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 15
limit: 23
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12098
  approx: 12095
  exact: 3
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.0741181293515092e-05
  secondary.area: 2.488941755222609e-05
  slack_ratio: 0.19301956229474274
