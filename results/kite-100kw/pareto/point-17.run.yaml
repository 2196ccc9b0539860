input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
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
