input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
point: 9
limit: 0.23099999999999998
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 144557
  approx: 144172
  exact: 385
  failed: 0
variables:
  cells: 316
  primary.length: 1.4186708860759492
  primary.area: 2.4508692452482218e-05
  secondary.area: 2.941043093880037e-05
  slack_ratio: 0.027272727412989972
