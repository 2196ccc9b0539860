name: kite-100kw-power
status: complete
sweep:
  minimize: power_loss
  maximize: critical_velocity
  points: 11
  range: [0.215, 0.235]
  replaces: power_loss_max
finished: 11
exported: 7
front:
  1:
    point: 2
    sweep_limit: 0.217
    status: optimized
    power_loss: 0.21699999999594854
    critical_velocity: 25.784389832289545
    critical_velocity_approx: 30.78177332509982
    gap: 0.1938143010292258
    feasible: true
    energy_gain: 1.3655378215163634
    variables:
      cells: 24
      primary.length: 19.89583333333339
      primary.area: 2.1565896359592888e-05
      secondary.area: 2.5879075634231856e-05
      slack_ratio: 0.027272786610108277
    constraints:
      mass: 22.502503729244786
      length: 480.00000000000136
      elongation_at_failure: 26.451062724747857
      first_break_force: 64697.68907877866
      strength_ratio: 1.200000000126143
      ultimate_force: 77637.22690269556
      first_break_probability: 0.009801806929992711
      power_loss: 0.21699999999594854
      load_case_margin: 1.0313755932915818
      tailoring_margin: 1.180566644110037e-06
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 356932
      approx: 356547
      exact: 385
      failed: 0
  2:
    point: 3
    sweep_limit: 0.219
    status: optimized
    power_loss: 0.21899999999999997
    critical_velocity: 28.688993278366006
    critical_velocity_approx: 35.00787711725633
    gap: 0.22025463834087583
    marginal: 1452.301720096283
    feasible: true
    energy_gain: 1.365696629774334
    variables:
      cells: 24
      primary.length: 19.89583333333333
      primary.area: 2.2047952765369666e-05
      secondary.area: 2.6457543318443598e-05
      slack_ratio: 0.027272727303248596
    constraints:
      mass: 23.003588157565154
      length: 479.9999999999999
      elongation_at_failure: 26.452160518484327
      first_break_force: 66143.858296109
      strength_ratio: 1.2
      ultimate_force: 79372.62995533079
      first_break_probability: 0.006310362497910697
      power_loss: 0.21899999999999997
      load_case_margin: 1.1475597311346402
      tailoring_margin: 6.072480296381855e-10
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 213332
      approx: 212947
      exact: 385
      failed: 0
  3:
    point: 4
    sweep_limit: 0.221
    status: optimized
    power_loss: 0.22099999999999986
    critical_velocity: 31.503857357405764
    critical_velocity_approx: 38.81233230471351
    gap: 0.23198666958126338
    marginal: 1407.4320395199559
    feasible: true
    energy_gain: 1.3658548709321536
    variables:
      cells: 24
      primary.length: 19.895833333333332
      primary.area: 2.2537223471257488e-05
      secondary.area: 2.704466816550895e-05
      slack_ratio: 0.02727272982031928
    constraints:
      mass: 23.512172411477074
      length: 480
      elongation_at_failure: 26.453305502866783
      first_break_force: 67611.67041377246
      strength_ratio: 1.1999999999999986
      ultimate_force: 81134.00449652686
      first_break_probability: 0.00407285982466668
      power_loss: 0.22099999999999986
      load_case_margin: 1.2601542942962305
      tailoring_margin: 5.068646702355295e-08
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 201573
      approx: 201188
      exact: 385
      failed: 0
  4:
    point: 5
    sweep_limit: 0.223
    status: optimized
    power_loss: 0.2230000000000001
    critical_velocity: 34.18740130058637
    critical_velocity_approx: 42.308947800970905
    gap: 0.23755963283015705
    marginal: 1341.7719715901546
    feasible: true
    energy_gain: 1.3660105567866272
    variables:
      cells: 24
      primary.length: 19.895833333333336
      primary.area: 2.3033782497620066e-05
      secondary.area: 2.7640538997144446e-05
      slack_ratio: 0.027272727304176146
    constraints:
      mass: 24.02833262231622
      length: 480.00000000000006
      elongation_at_failure: 26.454465055975707
      first_break_force: 69101.3474928602
      strength_ratio: 1.2000000000000162
      ultimate_force: 82921.61699143334
      first_break_probability: 0.002635817741159156
      power_loss: 0.2230000000000001
      load_case_margin: 1.367496052023455
      tailoring_margin: 6.257007134635728e-10
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 231316
      approx: 230931
      exact: 385
      failed: 0
  5:
    point: 6
    sweep_limit: 0.22499999999999998
    status: optimized
    power_loss: 0.22499999999999976
    critical_velocity: 36.820789728582305
    critical_velocity_approx: 45.568555830534024
    gap: 0.23757681914033543
    marginal: 1316.694213998184
    feasible: true
    energy_gain: 1.3661644845777157
    variables:
      cells: 24
      primary.length: 19.895833333333332
      primary.area: 2.3537704744874747e-05
      secondary.area: 2.8245245693849697e-05
      slack_ratio: 0.02727274116152103
    constraints:
      mass: 24.5521469244019
      length: 480
      elongation_at_failure: 26.455649853376833
      first_break_force: 70613.11423462424
      strength_ratio: 1.2
      ultimate_force: 84735.73708154909
      first_break_probability: 0.0017105653607322603
      power_loss: 0.22499999999999976
      load_case_margin: 1.4728315891432922
      tailoring_margin: 2.763291252483313e-07
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 188334
      approx: 187949
      exact: 385
      failed: 0
  6:
    point: 7
    sweep_limit: 0.22699999999999998
    status: optimized
    power_loss: 0.22700000004634036
    critical_velocity: 39.39433754429311
    critical_velocity_approx: 48.57551088246301
    gap: 0.23305819847451492
    marginal: 1286.773878040465
    feasible: true
    energy_gain: 1.3716325548479473
    variables:
      cells: 70
      primary.length: 6.755714287317739
      primary.area: 2.4049066017635175e-05
      secondary.area: 2.8858879201877914e-05
      slack_ratio: 0.02727272971119528
    constraints:
      mass: 24.999846465051174
      length: 480.0000001122417
      elongation_at_failure: 26.305951259212968
      first_break_force: 72147.19805290553
      strength_ratio: 1.199999999198127
      ultimate_force: 86576.63760563375
      first_break_probability: 0.0032434771313951155
      power_loss: 0.22700000004634036
      load_case_margin: 1.5757735017717243
      tailoring_margin: 1.6473592601151665e-08
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 207969
      approx: 207584
      exact: 385
      failed: 0
  7:
    point: 8
    sweep_limit: 0.22899999999999998
    status: optimized
    power_loss: 0.22877308644220506
    critical_velocity: 41.645184266356836
    critical_velocity_approx: 50.82859341637507
    gap: 0.22051551246075468
    marginal: 1269.4512389882846
    feasible: true
    energy_gain: 1.3530884028238421
    variables:
      cells: 316
      primary.length: 1.4186708860759492
      primary.area: 2.4508692452482225e-05
      secondary.area: 2.9410430938800376e-05
      slack_ratio: 0.02727272741298996
    constraints:
      mass: 25.00000000048321
      length: 479.99999999999994
      elongation_at_failure: 25.512649457866893
      first_break_force: 73526.07735744667
      strength_ratio: 1.1999999998295179
      ultimate_force: 88231.29281640112
      first_break_probability: 0.009992809245204175
      power_loss: 0.22877308644220506
      load_case_margin: 1.6658073706542735
      tailoring_margin: 1.9898658415451465e-10
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 145823
      approx: 145438
      exact: 385
      failed: 0
rejected:
  1:
    point: 1
    sweep_limit: 0.215
    status: infeasible
    power_loss: 0.21591441505421405
    critical_velocity: 23.83278354791303
    critical_velocity_approx: 30.353011709593616
    gap: 0.2735823177587472
    feasible: false
    energy_gain: 5.086489327654069
    variables:
      cells: 24
      primary.length: 19.810771467825045
      primary.area: 2.1539609710520904e-05
      secondary.area: 2.5737599689567245e-05
      slack_ratio: 0.17025893817587726
    constraints:
      mass: 24.03310436706841
      length: 477.95851522780106
      elongation_at_failure: 96.17600678086433
      first_break_force: 64618.829131562714
      strength_ratio: 1.1948962880695027
      ultimate_force: 77212.79906870173
      first_break_probability: 0.010042621505124864
      power_loss: 0.21591441505421405
      load_case_margin: 0.9533113419165212
      tailoring_margin: 2.8326671472525367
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
    rejected: 'infeasible by the truth-steered job: length_min, strength_ratio_min, first_break_probability_max, power_loss_max, arrest_all_load_cases'
  9:
    point: 9
    sweep_limit: 0.23099999999999998
    status: optimized
    power_loss: 0.22877308644220506
    critical_velocity: 41.64518426635681
    critical_velocity_approx: 50.82859341637506
    gap: 0.22051551246075515
    feasible: true
    energy_gain: 1.353088402823841
    variables:
      cells: 316
      primary.length: 1.4186708860759492
      primary.area: 2.4508692452482218e-05
      secondary.area: 2.941043093880037e-05
      slack_ratio: 0.027272727412989972
    constraints:
      mass: 25.0000000004832
      length: 479.99999999999994
      elongation_at_failure: 25.512649457866893
      first_break_force: 73526.07735744666
      strength_ratio: 1.1999999998295179
      ultimate_force: 88231.29281640111
      first_break_probability: 0.009992809245204229
      power_loss: 0.22877308644220506
      load_case_margin: 1.6658073706542722
      tailoring_margin: 1.9898658415451465e-10
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 144557
      approx: 144172
      exact: 385
      failed: 0
    rejected: same design as point 8
  10:
    point: 10
    sweep_limit: 0.23299999999999998
    status: optimized
    power_loss: 0.22877308644220506
    critical_velocity: 41.64518426635681
    critical_velocity_approx: 50.82859341637506
    gap: 0.22051551246075515
    feasible: true
    energy_gain: 1.353088402823841
    variables:
      cells: 316
      primary.length: 1.4186708860759492
      primary.area: 2.4508692452482218e-05
      secondary.area: 2.941043093880037e-05
      slack_ratio: 0.027272727412989972
    constraints:
      mass: 25.0000000004832
      length: 479.99999999999994
      elongation_at_failure: 25.512649457866893
      first_break_force: 73526.07735744666
      strength_ratio: 1.1999999998295179
      ultimate_force: 88231.29281640111
      first_break_probability: 0.009992809245204229
      power_loss: 0.22877308644220506
      load_case_margin: 1.6658073706542722
      tailoring_margin: 1.9898658415451465e-10
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 144259
      approx: 143874
      exact: 385
      failed: 0
    rejected: same design as point 8
  11:
    point: 11
    sweep_limit: 0.235
    status: optimized
    power_loss: 0.22877308644220506
    critical_velocity: 41.64518426635691
    critical_velocity_approx: 50.828593416375156
    gap: 0.22051551246075465
    feasible: true
    energy_gain: 1.3530884028237955
    variables:
      cells: 316
      primary.length: 1.4186708860759494
      primary.area: 2.450869245248224e-05
      secondary.area: 2.94104309388004e-05
      slack_ratio: 0.027272727412988536
    constraints:
      mass: 25.00000000048321
      length: 480
      elongation_at_failure: 25.512649457866246
      first_break_force: 73526.07735744672
      strength_ratio: 1.199999999829518
      ultimate_force: 88231.2928164012
      first_break_probability: 0.009992809245204069
      power_loss: 0.22877308644220506
      load_case_margin: 1.6658073706542762
      tailoring_margin: 1.9898458575307032e-10
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 144169
      approx: 143784
      exact: 385
      failed: 0
    rejected: same design as point 8
algorithm: GN_ISRES
local_algorithm: LN_COBYLA
max_evaluations: 20000
relative_tolerance: 1e-06
seed: 1
feasibility_tolerance: 1e-09
tool_version: 0.1.0
nlopt_version: 2.7.1
libyaml_version: 0.2.5
input: problems/kite-100kw-power.yaml
input_sha256: 75ee987ddf2d59f5bb1101e1ea8ad63e45af0a42ba2ffbe91acef566715a455e
