input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 14
limit: 22.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12281
  approx: 12278
  exact: 3
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997500001916851
  primary.area: 2.0261364308220945e-05
  secondary.area: 2.4313637354185114e-05
  slack_ratio: 0.1930593711110926
