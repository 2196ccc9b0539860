input_sha256: 59d395c6953842afc04835c00cfb33ca8656fe26c855e96e65306348802d2d47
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
