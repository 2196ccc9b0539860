input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
point: 7
limit: 23.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 283901
  approx: 283516
  exact: 385
  failed: 0
variables:
  cells: 25
  primary.length: 19.09599998146282
  primary.area: 2.1617460213121253e-05
  secondary.area: 2.5940952230700085e-05
  slack_ratio: 0.1055519880288214
