input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
point: 9
limit: 24
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 272038
  approx: 271653
  exact: 385
  failed: 0
variables:
  cells: 27
  primary.length: 17.674074074074074
  primary.area: 2.169009087372953e-05
  secondary.area: 2.6028109048477268e-05
  slack_ratio: 0.14059366657817365
