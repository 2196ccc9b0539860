input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 10
limit: 20.5
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: FTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 13257
  approx: 13255
  exact: 2
  failed: 0
variables:
  cells: 400
  primary.length: 1.09975
  primary.area: 1.834228532268258e-05
  secondary.area: 2.201074238721919e-05
  slack_ratio: 0.1932186103040857
