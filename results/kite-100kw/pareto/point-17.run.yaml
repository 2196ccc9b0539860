input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 17
limit: 24
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: ROUNDOFF_LIMITED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12114
  approx: 12112
  exact: 2
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997500000000537
  primary.area: 2.1700871764359037e-05
  secondary.area: 2.6041046117233686e-05
  slack_ratio: 0.19293993212986293
