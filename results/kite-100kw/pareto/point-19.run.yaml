input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 19
limit: 25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12686
  approx: 12683
  exact: 3
  failed: 0
variables:
  cells: 317
  primary.length: 1.4138801261829654
  primary.area: 2.254836681240049e-05
  secondary.area: 2.705816737200965e-05
  slack_ratio: 0.18918589360542065
