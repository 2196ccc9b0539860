input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 17
limit: 26
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 88286
  approx: 87903
  exact: 383
  failed: 0
variables:
  cells: 103
  primary.length: 4.559223300970874
  primary.area: 2.3180075660088304e-05
  secondary.area: 2.7816090777243967e-05
  slack_ratio: 0.18027777249583132
