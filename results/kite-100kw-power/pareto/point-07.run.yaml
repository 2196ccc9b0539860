input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
point: 7
limit: 0.22699999999999998
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 207969
  approx: 207584
  exact: 385
  failed: 0
variables:
  cells: 70
  primary.length: 6.755714287317739
  primary.area: 2.4049066017635175e-05
  secondary.area: 2.8858879201877914e-05
  slack_ratio: 0.02727272971119528
