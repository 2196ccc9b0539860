input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 16
limit: 23.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 85043
  approx: 84660
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.1221017092302365e-05
  secondary.area: 2.5465220510929253e-05
  slack_ratio: 0.1929797479961766
