input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
point: 11
limit: 24.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 776856
  approx: 775316
  exact: 1540
  failed: 0
variables:
  cells: 30
  primary.length: 15.896666666666663
  primary.area: 2.179411395325397e-05
  secondary.area: 2.615293674312484e-05
  slack_ratio: 0.17268270611590508
