input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
point: 10
limit: 24.25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 792425
  approx: 791270
  exact: 1155
  failed: 0
variables:
  cells: 29
  primary.length: 16.448275862068968
  primary.area: 2.175493166917626e-05
  secondary.area: 2.610591800301149e-05
  slack_ratio: 0.15556442623480446
