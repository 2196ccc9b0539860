input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 7
limit: 19
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 10873
  approx: 10870
  exact: 3
  failed: 0
variables:
  cells: 400
  primary.length: 1.099750000000837
  primary.area: 1.690317407819739e-05
  secondary.area: 2.0283808893877602e-05
  slack_ratio: 0.19333802032792644
