input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
point: 8
limit: 23.75
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 1151863
  approx: 1150322
  exact: 1541
  failed: 0
variables:
  cells: 26
  primary.length: 18.35769230769231
  primary.area: 2.165047587081037e-05
  secondary.area: 2.5980571044972266e-05
  slack_ratio: 0.12339602344276111
