input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 20
limit: 25.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 11929
  approx: 11926
  exact: 3
  failed: 0
variables:
  cells: 400
  primary.length: 1.099750004984101
  primary.area: 2.314054884083975e-05
  secondary.area: 2.776865884577024e-05
  slack_ratio: 0.19282045382143478
