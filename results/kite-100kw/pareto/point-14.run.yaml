input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 14
limit: 25.25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 91939
  approx: 91556
  exact: 383
  failed: 0
variables:
  cells: 54
  primary.length: 8.787037037037035
  primary.area: 2.2440660609069524e-05
  secondary.area: 2.6928792730883297e-05
  slack_ratio: 0.1783676342626629
