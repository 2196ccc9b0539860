input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 2
limit: 16.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 13981
  approx: 13978
  exact: 3
  failed: 0
variables:
  cells: 170
  primary.length: 2.7230090099697843
  primary.area: 1.5000042732186207e-05
  secondary.area: 1.8000555366288494e-05
  slack_ratio: 0.1253979462942202
