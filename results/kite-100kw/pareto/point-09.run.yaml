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
  total: 813602
  approx: 812447
  exact: 1155
  failed: 0
variables:
  cells: 28
  primary.length: 17.039285714285715
  primary.area: 2.1722895619310028e-05
  secondary.area: 2.606747474317904e-05
  slack_ratio: 0.1377444350520707
