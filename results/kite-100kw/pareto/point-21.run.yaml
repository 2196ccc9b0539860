input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 21
limit: 26
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12296
  approx: 12294
  exact: 2
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997500000086755
  primary.area: 2.3620479224629236e-05
  secondary.area: 2.8344575080885522e-05
  slack_ratio: 0.19278065298796326
