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
  total: 1090510
  approx: 1088970
  exact: 1540
  failed: 0
variables:
  cells: 25
  primary.length: 19.09599998101034
  primary.area: 2.1603379006817283e-05
  secondary.area: 2.592405478254069e-05
  slack_ratio: 0.08609765881620876
