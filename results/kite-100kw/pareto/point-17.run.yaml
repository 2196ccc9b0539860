input_sha256: 5aa5c948f109de08dfabff8ee818b2576b99455aec754557451e139d803e69dd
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
