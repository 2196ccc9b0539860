input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 4
limit: 17.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12748
  approx: 12745
  exact: 3
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997500000060179
  primary.area: 1.5464232514265318e-05
  secondary.area: 1.8557079017118388e-05
  slack_ratio: 0.19345740380980708
