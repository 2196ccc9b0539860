input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
point: 6
limit: 0.22499999999999998
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 188334
  approx: 187949
  exact: 385
  failed: 0
variables:
  cells: 24
  primary.length: 19.895833333333332
  primary.area: 2.3537704744874747e-05
  secondary.area: 2.8245245693849697e-05
  slack_ratio: 0.02727274116152103
