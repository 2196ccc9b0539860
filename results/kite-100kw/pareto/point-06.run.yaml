input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 6
limit: 23.25
status: optimized
exact_polished: false
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: not needed
evaluations:
  total: 272743
  approx: 272358
  exact: 385
  failed: 0
variables:
  cells: 31
  primary.length: 15.380645161290323
  primary.area: 2.184213602304078e-05
  secondary.area: 2.6210563227648942e-05
  slack_ratio: 0.06582491043770987
