input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 18
limit: 24.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 13201
  approx: 13198
  exact: 3
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 2.2180745311901677e-05
  secondary.area: 2.661689437468602e-05
  slack_ratio: 0.19290011469925142
