input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
point: 6
limit: 23.25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 272519
  approx: 272134
  exact: 385
  failed: 0
variables:
  cells: 24
  primary.length: 19.895833333333336
  primary.area: 2.1576830098201336e-05
  secondary.area: 2.5892196117841678e-05
  slack_ratio: 0.08834001205820576
