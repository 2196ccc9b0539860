input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 9
limit: 20
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 13365
  approx: 13363
  exact: 2
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997500000032427
  primary.area: 1.7862562711598264e-05
  secondary.area: 2.1435075257067675e-05
  slack_ratio: 0.19325841515534878
