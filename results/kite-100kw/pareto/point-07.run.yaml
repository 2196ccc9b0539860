input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
point: 7
limit: 23.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 1150163
  approx: 1148623
  exact: 1540
  failed: 0
variables:
  cells: 26
  primary.length: 18.357692307692307
  primary.area: 2.1630609474500593e-05
  secondary.area: 2.595673136755669e-05
  slack_ratio: 0.10449680098284539
