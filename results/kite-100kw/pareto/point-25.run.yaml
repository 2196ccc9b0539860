input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 25
limit: 28
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 12985
  approx: 12982
  exact: 3
  failed: 0
variables:
  cells: 400
  primary.length: 1.0997501157588205
  primary.area: 2.4999996102648267e-05
  secondary.area: 2.999999993405217e-05
  slack_ratio: 0.19266615333814097
