input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
point: 1
limit: 22
status: infeasible
exact_polished: true
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: XTOL_REACHED
evaluations:
  total: 189833
  approx: 189370
  exact: 463
  failed: 0
variables:
  cells: 24
  primary.length: 19.72857433150993
  primary.area: 2.1535162365255182e-05
  secondary.area: 2.562607869463217e-05
  slack_ratio: 0.02763058320959185
