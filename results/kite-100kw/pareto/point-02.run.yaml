input_sha256: 59d395c6953842afc04835c00cfb33ca8656fe26c855e96e65306348802d2d47
point: 2
limit: 16.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 89992
  approx: 89609
  exact: 383
  failed: 0
variables:
  cells: 108
  primary.length: 4.34351851527441
  primary.area: 1.4999999989110272e-05
  secondary.area: 1.7999999999571693e-05
  slack_ratio: 0.12568712294855686
