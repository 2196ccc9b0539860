input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
point: 21
limit: 27
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 87266
  approx: 86883
  exact: 383
  failed: 0
variables:
  cells: 284
  primary.length: 1.5897887323943658
  primary.area: 2.437946212343371e-05
  secondary.area: 2.925535454812245e-05
  slack_ratio: 0.18765439387244676
