input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
point: 3
limit: 0.219
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 213332
  approx: 212947
  exact: 385
  failed: 0
variables:
  cells: 24
  primary.length: 19.89583333333333
  primary.area: 2.2047952765369666e-05
  secondary.area: 2.6457543318443598e-05
  slack_ratio: 0.027272727303248596
