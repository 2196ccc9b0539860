input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
point: 5
limit: 18
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: XTOL_REACHED
  exact_polish: not needed
evaluations:
  total: 11697
  approx: 11694
  exact: 3
  failed: 0
variables:
  cells: 325
  primary.length: 1.3766154013894607
  primary.area: 1.594491685139133e-05
  secondary.area: 1.9133907755135974e-05
  slack_ratio: 0.18997341507341778
