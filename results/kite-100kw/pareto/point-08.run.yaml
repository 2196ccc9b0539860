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
  total: 287221
  approx: 286836
  exact: 385
  failed: 0
variables:
  cells: 26
  primary.length: 18.357692307692307
  primary.area: 2.1654240794857482e-05
  secondary.area: 2.5985088953828806e-05
  slack_ratio: 0.12305581583729398
