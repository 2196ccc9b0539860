input_sha256: 59d395c6953842afc04835c00cfb33ca8656fe26c855e96e65306348802d2d47
point: 22
limit: 26.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 85719
  approx: 85336
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997500000000002
  primary.area: 2.4100428317798512e-05
  secondary.area: 2.8920513966486264e-05
  slack_ratio: 0.19274082930998607
