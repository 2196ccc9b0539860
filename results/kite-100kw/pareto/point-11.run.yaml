input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 11
limit: 21
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12822
  approx: 12820
  exact: 2
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 1.8822026527958507e-05
  secondary.area: 2.2586432450572707e-05
  slack_ratio: 0.19317879401739
