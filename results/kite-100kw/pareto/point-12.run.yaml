input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 12
limit: 21.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12426
  approx: 12423
  exact: 3
  failed: 0
variables:
  cells: 143
  primary.length: 3.255944920692683
  primary.area: 1.9136117311100983e-05
  secondary.area: 2.2963362529524114e-05
  slack_ratio: 0.18198704412655442
