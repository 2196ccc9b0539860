input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 4
limit: 22.75
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 246880
  approx: 246495
  exact: 385
  failed: 0
variables:
  cells: 24
  primary.length: 19.89583333333333
  primary.area: 2.154421384566416e-05
  secondary.area: 2.5853056614784094e-05
  slack_ratio: 0.04970797192998257
