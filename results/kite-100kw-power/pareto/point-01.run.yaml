input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
point: 1
limit: 0.215
status: infeasible
exact_polished: true
stop_reason:
  global: MAXEVAL_REACHED
  local: XTOL_REACHED
  integer: whole counts profiled
  exact_polish: FTOL_REACHED
evaluations:
  total: 323997
  approx: 323546
  exact: 451
  failed: 0
variables:
  cells: 24
  primary.length: 19.810771467825045
  primary.area: 2.1539609710520904e-05
  secondary.area: 2.5737599689567245e-05
  slack_ratio: 0.17025893817587726
