input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 10
limit: 20.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 84248
  approx: 83865
  exact: 383
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 1.8342285322684077e-05
  secondary.area: 2.2010742387218036e-05
  slack_ratio: 0.19321861030409895
