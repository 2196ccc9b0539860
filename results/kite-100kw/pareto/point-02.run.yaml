input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 2
limit: 22.25
status: infeasible
exact_polished: true
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: XTOL_REACHED
evaluations:
  total: 254583
  approx: 254124
  exact: 459
  failed: 0
variables:
  cells: 24
  primary.length: 19.8168531501502
  primary.area: 2.1539928172555834e-05
  secondary.area: 2.5745818042592397e-05
  slack_ratio: 0.027286690123842744
