input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 5
limit: 18
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 106345
  approx: 105958
  exact: 387
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 1.5943860858276055e-05
  secondary.area: 1.9132633018799067e-05
  slack_ratio: 0.19341761923358905
