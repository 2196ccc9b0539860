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
  total: 265855
  approx: 265470
  exact: 385
  failed: 0
variables:
  cells: 28
  primary.length: 17.039285701419832
  primary.area: 2.1724255640180148e-05
  secondary.area: 2.6069106748651057e-05
  slack_ratio: 0.15823682456873847
