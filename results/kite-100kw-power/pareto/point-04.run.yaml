input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
point: 4
limit: 0.221
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 201573
  approx: 201188
  exact: 385
  failed: 0
variables:
  cells: 24
  primary.length: 19.895833333333332
  primary.area: 2.2537223471257488e-05
  secondary.area: 2.704466816550895e-05
  slack_ratio: 0.02727272982031928
