input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
point: 2
limit: 0.217
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 356932
  approx: 356547
  exact: 385
  failed: 0
variables:
  cells: 24
  primary.length: 19.89583333333339
  primary.area: 2.1565896359592888e-05
  secondary.area: 2.5879075634231856e-05
  slack_ratio: 0.027272786610108277
