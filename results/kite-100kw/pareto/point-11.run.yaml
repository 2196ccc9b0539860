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
  total: 193957
  approx: 193572
  exact: 385
  failed: 0
variables:
  cells: 29
  primary.length: 16.448275856404067
  primary.area: 2.176023289420886e-05
  secondary.area: 2.61122794641136e-05
  slack_ratio: 0.17566590534924487
