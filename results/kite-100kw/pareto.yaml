name: kite-100kw
status: complete
sweep:
  minimize: mass
  maximize: energy_to_failure
  points: 25
  range: [16, 28]
  replaces: mass_max
finished: 25
exported: 23
front:
  1:
    point: 1
    sweep_limit: 16
    status: optimized
    mass: 15.99999961314789
    energy_to_failure: 1709584.5195727255
    energy_to_failure_approx: 1709584.5195727255
    gap: 0
    feasible: true
    energy_gain: 2.5465686688517972
    variables:
      cells: 63
      primary.length: 7.517460317460317
      primary.area: 1.5000000000000002e-05
      secondary.area: 1.800000001025547e-05
      slack_ratio: 0.06539226824211872
    constraints:
      mass: 15.99999961314789
      length: 480
      length: 480
      elongation_at_failure: 44.820538425270286
      first_break_force: 45000.00000000001
      strength_ratio: 1.2000000006836977
      ultimate_force: 54000.00003076641
      tailoring_margin: 0.2865621365572032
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
  2:
    point: 2
    sweep_limit: 16.5
    status: optimized
    mass: 16.496762536437487
    energy_to_failure: 2949684.158839619
    energy_to_failure_approx: 2949684.1588396197
    gap: 3.157363719178168e-16
    feasible: true
    energy_gain: 4.2614910428879345
    variables:
      cells: 170
      primary.length: 2.7230090099697843
      primary.area: 1.5000042732186207e-05
      secondary.area: 1.8000555366288494e-05
      slack_ratio: 0.1253979462942202
    constraints:
      mass: 16.496762536437487
      length: 480.0115316948634
      length: 480.0115316948634
      elongation_at_failure: 72.49599841233035
      first_break_force: 45000.12819655862
      strength_ratio: 1.2000336057486
      ultimate_force: 54001.666098865484
      tailoring_margin: 0.26719585550078373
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
  3:
    point: 3
    sweep_limit: 17
    status: optimized
    mass: 16.99991769842795
    energy_to_failure: 4014422.9165216647
    energy_to_failure_approx: 4014422.916521665
    gap: 1.1599706782045174e-16
    feasible: true
    energy_gain: 5.6280907477146584
    variables:
      cells: 57
      primary.length: 8.319311777449975
      primary.area: 1.5052292496270983e-05
      secondary.area: 1.806301781680542e-05
      slack_ratio: 0.17856609308680696
    constraints:
      mass: 16.99991769842795
      length: 480.0007713146486
      length: 480.0007713146486
      elongation_at_failure: 99.99991317647299
      first_break_force: 45156.87748881295
      strength_ratio: 1.2000177262885576
      ultimate_force: 54189.053450416264
      tailoring_margin: 1.2586566800671204
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 11940
      approx: 11937
      exact: 3
      failed: 0
  4:
    point: 4
    sweep_limit: 17.5
    status: optimized
    mass: 17.49999990087298
    energy_to_failure: 4327598.733643422
    energy_to_failure_approx: 4327598.733643426
    gap: 8.608215612739072e-16
    feasible: true
    energy_gain: 5.893777356346713
    variables:
      cells: 400
      primary.length: 1.0997500000060179
      primary.area: 1.5464232514265318e-05
      secondary.area: 1.8557079017118388e-05
      slack_ratio: 0.19345740380980708
    constraints:
      mass: 17.49999990087298
      length: 480.00000000240715
      length: 480.00000000240715
      elongation_at_failure: 99.99999436739571
      first_break_force: 46392.697542795955
      strength_ratio: 1.2000000000000004
      ultimate_force: 55671.237051355165
      tailoring_margin: 0.1827615980226537
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12748
      approx: 12745
      exact: 3
      failed: 0
  5:
    point: 5
    sweep_limit: 18
    status: optimized
    mass: 17.999997329053087
    energy_to_failure: 4451675.16193093
    energy_to_failure_approx: 4451675.161930922
    gap: -1.673657741391021e-15
    feasible: true
    energy_gain: 5.894348542750697
    variables:
      cells: 325
      primary.length: 1.3766154013894607
      primary.area: 1.594491685139133e-05
      secondary.area: 1.9133907755135974e-05
      slack_ratio: 0.18997341507341778
    constraints:
      mass: 17.999997329053087
      length: 480.00000545157474
      length: 480.00000545157474
      elongation_at_failure: 99.9999973237911
      first_break_force: 47834.75055417399
      strength_ratio: 1.2000004724682134
      ultimate_force: 57401.72326540792
      tailoring_margin: 0.223976272643089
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
  6:
    point: 6
    sweep_limit: 18.5
    status: optimized
    mass: 18.499980680032866
    energy_to_failure: 4595297.834425786
    energy_to_failure_approx: 4595297.834425787
    gap: 4.053371982283511e-16
    feasible: true
    energy_gain: 5.920074563754624
    variables:
      cells: 399
      primary.length: 1.1027568922305766
      primary.area: 1.642337762173249e-05
      secondary.area: 1.9708109218975984e-05
      slack_ratio: 0.19333123354417917
    constraints:
      mass: 18.499980680032866
      length: 480.00000000000006
      length: 480.00000000000006
      elongation_at_failure: 99.99999629087222
      first_break_force: 49270.13286519747
      strength_ratio: 1.200003414212246
      ultimate_force: 59124.327656927955
      tailoring_margin: 0.18312216230435818
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 10440
      approx: 10437
      exact: 3
      failed: 0
  7:
    point: 7
    sweep_limit: 19
    status: optimized
    mass: 18.999999999859057
    energy_to_failure: 4729362.096068335
    energy_to_failure_approx: 4729362.096068339
    gap: 9.846175400586432e-16
    feasible: true
    energy_gain: 5.932445436340252
    variables:
      cells: 400
      primary.length: 1.099750000000837
      primary.area: 1.690317407819739e-05
      secondary.area: 2.0283808893877602e-05
      slack_ratio: 0.19333802032792644
    constraints:
      mass: 18.999999999859057
      length: 480.0000000003348
      length: 480.0000000003348
      elongation_at_failure: 99.9999999994396
      first_break_force: 50709.52223459217
      strength_ratio: 1.2000000000024098
      ultimate_force: 60851.42668163281
      tailoring_margin: 0.18263030603759423
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 10873
      approx: 10870
      exact: 3
      failed: 0
  8:
    point: 8
    sweep_limit: 19.5
    status: optimized
    mass: 19.499999999822013
    energy_to_failure: 4847079.617446574
    energy_to_failure_approx: 4847079.617446564
    gap: -2.113550659224999e-15
    feasible: true
    energy_gain: 5.924208421377665
    variables:
      cells: 327
      primary.length: 1.3675840978593272
      primary.area: 1.7362552868455838e-05
      secondary.area: 2.0835063448976626e-05
      slack_ratio: 0.18996912365849025
    constraints:
      mass: 19.499999999822013
      length: 480
      length: 480
      elongation_at_failure: 99.99999999978782
      first_break_force: 52087.65860536751
      strength_ratio: 1.2000000003933535
      ultimate_force: 62505.19034692988
      tailoring_margin: 0.22250100447618706
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 13417
      approx: 13414
      exact: 3
      failed: 0
  9:
    point: 9
    sweep_limit: 20
    status: optimized
    mass: 19.99999999499626
    energy_to_failure: 4997142.837497108
    energy_to_failure_approx: 4997142.83749711
    gap: 3.7274202675461046e-16
    feasible: true
    energy_gain: 5.954928549507233
    variables:
      cells: 400
      primary.length: 1.0997500000032427
      primary.area: 1.7862562711598264e-05
      secondary.area: 2.1435075257067675e-05
      slack_ratio: 0.19325841515534878
    constraints:
      mass: 19.99999999499626
      length: 480.0000000012971
      length: 480.0000000012971
      elongation_at_failure: 99.99999997524586
      first_break_force: 53587.68813479479
      strength_ratio: 1.200000000176333
      ultimate_force: 64305.225771203026
      tailoring_margin: 0.18254276024945104
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 13365
      approx: 13363
      exact: 2
      failed: 0
  10:
    point: 10
    sweep_limit: 20.5
    status: optimized
    mass: 20.499999999999865
    energy_to_failure: 5131014.77564827
    energy_to_failure_approx: 5131014.77564827
    gap: 0
    feasible: true
    energy_gain: 5.965326121282174
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 1.834228532268258e-05
      secondary.area: 2.201074238721919e-05
      slack_ratio: 0.1932186103040857
    constraints:
      mass: 20.499999999999865
      length: 480
      length: 480
      elongation_at_failure: 99.99999999999403
      first_break_force: 55026.85596804774
      strength_ratio: 1.2000000000000053
      ultimate_force: 66032.22716165757
      tailoring_margin: 0.18249898486373634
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
  11:
    point: 11
    sweep_limit: 21
    status: optimized
    mass: 20.999999949570245
    energy_to_failure: 5264874.087862839
    energy_to_failure_approx: 5264874.087862838
    gap: -1.7689360829396941e-16
    feasible: true
    energy_gain: 5.975214256923472
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 1.8822026527958507e-05
      secondary.area: 2.2586432450572707e-05
      slack_ratio: 0.19317879401739
    constraints:
      mass: 20.999999949570245
      length: 480
      length: 480
      elongation_at_failure: 99.99999557398235
      first_break_force: 56466.07958387552
      strength_ratio: 1.2000000327819376
      ultimate_force: 67759.29735171812
      tailoring_margin: 0.1824551969024428
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12822
      approx: 12820
      exact: 2
      failed: 0
  12:
    point: 12
    sweep_limit: 21.5
    status: optimized
    mass: 21.4999999361191
    energy_to_failure: 5272845.644377233
    energy_to_failure_approx: 5272845.644377235
    gap: 3.532523564798853e-16
    feasible: true
    energy_gain: 5.845092475862659
    variables:
      cells: 143
      primary.length: 3.255944920692683
      primary.area: 1.9136117311100983e-05
      secondary.area: 2.2963362529524114e-05
      slack_ratio: 0.18198704412655442
    constraints:
      mass: 21.4999999361191
      length: 480.00012365905366
      length: 480.00012365905366
      elongation_at_failure: 99.99994745010868
      first_break_force: 57408.35193330295
      strength_ratio: 1.2000011369183508
      ultimate_force: 68890.08758857234
      tailoring_margin: 0.5037412941186566
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12426
      approx: 12423
      exact: 3
      failed: 0
  13:
    point: 13
    sweep_limit: 22
    status: optimized
    mass: 21.99999999920736
    energy_to_failure: 5532556.66715269
    energy_to_failure_approx: 5532556.667152685
    gap: -8.416746819285453e-16
    feasible: true
    energy_gain: 5.993603056298024
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 1.9781566267273895e-05
      secondary.area: 2.3737879601237404e-05
      slack_ratio: 0.19309918616986135
    constraints:
      mass: 21.99999999920736
      length: 480
      length: 480
      elongation_at_failure: 99.99999998978998
      first_break_force: 59344.69880182169
      strength_ratio: 1.2000000040698864
      ultimate_force: 71213.63880371221
      tailoring_margin: 0.18236764817212323
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12693
      approx: 12690
      exact: 3
      failed: 0
  14:
    point: 14
    sweep_limit: 22.5
    status: optimized
    mass: 22.499999996960966
    energy_to_failure: 5666379.182599328
    energy_to_failure_approx: 5666379.182599329
    gap: 1.6435938093861457e-16
    feasible: true
    energy_gain: 6.002164616452953
    variables:
      cells: 400
      primary.length: 1.0997500001916851
      primary.area: 2.0261364308220945e-05
      secondary.area: 2.4313637354185114e-05
      slack_ratio: 0.1930593711110926
    constraints:
      mass: 22.499999996960966
      length: 480.00000007667404
      length: 480.00000007667404
      elongation_at_failure: 99.99999825105266
      first_break_force: 60784.09292466284
      strength_ratio: 1.200000009097116
      ultimate_force: 72940.91206255535
      tailoring_margin: 0.18232386159302116
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12281
      approx: 12278
      exact: 3
      failed: 0
  15:
    point: 15
    sweep_limit: 23
    status: optimized
    mass: 22.9999999999986
    energy_to_failure: 5800189.566114086
    energy_to_failure_approx: 5800189.566114091
    gap: 9.634056583837798e-16
    feasible: true
    energy_gain: 6.01034136198815
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 2.0741181293515092e-05
      secondary.area: 2.488941755222609e-05
      slack_ratio: 0.19301956229474274
    constraints:
      mass: 22.9999999999986
      length: 480
      length: 480
      elongation_at_failure: 99.99999999998879
      first_break_force: 62223.54388054528
      strength_ratio: 1.2000000000003848
      ultimate_force: 74668.25265667828
      tailoring_margin: 0.18228008181546168
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12098
      approx: 12095
      exact: 3
      failed: 0
  16:
    point: 17
    sweep_limit: 24
    status: optimized
    mass: 23.999999999960977
    energy_to_failure: 6067772.963708987
    energy_to_failure_approx: 6067772.963708985
    gap: -4.604601623292435e-16
    feasible: true
    energy_gain: 6.025635651470806
    variables:
      cells: 400
      primary.length: 1.0997500000000537
      primary.area: 2.1700871764359037e-05
      secondary.area: 2.6041046117233686e-05
      slack_ratio: 0.19293993212986293
    constraints:
      mass: 23.999999999960977
      length: 480.00000000002154
      length: 480.00000000002154
      elongation_at_failure: 99.99999999926027
      first_break_force: 65102.61529307711
      strength_ratio: 1.2000000000001307
      ultimate_force: 78123.13835170105
      tailoring_margin: 0.18219250854164387
    stop_reason:
      global: MAXEVAL_REACHED
      local: ROUNDOFF_LIMITED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12114
      approx: 12112
      exact: 2
      failed: 0
  17:
    point: 18
    sweep_limit: 24.5
    status: optimized
    mass: 24.49999999996639
    energy_to_failure: 6201546.0721241655
    energy_to_failure_approx: 6201546.07212415
    gap: -2.552989784213626e-15
    feasible: true
    energy_gain: 6.032796519149471
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 2.2180745311901677e-05
      secondary.area: 2.661689437468602e-05
      slack_ratio: 0.19290011469925142
    constraints:
      mass: 24.49999999996639
      length: 480
      length: 480
      elongation_at_failure: 99.99999999936331
      first_break_force: 66542.23593570503
      strength_ratio: 1.2000000000182145
      ultimate_force: 79850.68312405807
      tailoring_margin: 0.1821487193223201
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
  18:
    point: 19
    sweep_limit: 25
    status: optimized
    mass: 24.99997011246107
    energy_to_failure: 6289188.553916562
    energy_to_failure_approx: 6289188.553916565
    gap: 4.442493176812937e-16
    feasible: true
    energy_gain: 5.995700255936114
    variables:
      cells: 317
      primary.length: 1.4138801261829654
      primary.area: 2.254836681240049e-05
      secondary.area: 2.705816737200965e-05
      slack_ratio: 0.18918589360542065
    constraints:
      mass: 24.99997011246107
      length: 480.00000000000006
      length: 480.00000000000006
      elongation_at_failure: 99.9997737493403
      first_break_force: 67645.10043720147
      strength_ratio: 1.200005641079468
      ultimate_force: 81174.50211602895
      tailoring_margin: 0.22892580804515197
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12686
      approx: 12683
      exact: 3
      failed: 0
  19:
    point: 20
    sweep_limit: 25.5
    status: optimized
    mass: 25.499999765425343
    energy_to_failure: 6469054.361600613
    energy_to_failure_approx: 6469054.361600621
    gap: 1.1517263854125906e-15
    feasible: true
    energy_gain: 6.046240406657885
    variables:
      cells: 400
      primary.length: 1.099750004984101
      primary.area: 2.314054884083975e-05
      secondary.area: 2.776865884577024e-05
      slack_ratio: 0.19282045382143478
    constraints:
      mass: 25.499999765425343
      length: 480.0000019936404
      length: 480.0000019936404
      elongation_at_failure: 99.99999081543196
      first_break_force: 69421.64652251925
      strength_ratio: 1.2000000102315007
      ultimate_force: 83305.97653731072
      tailoring_margin: 0.18206111309704784
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 11929
      approx: 11926
      exact: 3
      failed: 0
  20:
    point: 21
    sweep_limit: 26
    status: optimized
    mass: 25.99999999880412
    energy_to_failure: 6602790.883371679
    energy_to_failure_approx: 6602790.883371682
    gap: 4.2314950953281e-16
    feasible: true
    energy_gain: 6.052558310035762
    variables:
      cells: 400
      primary.length: 1.0997500000086755
      primary.area: 2.3620479224629236e-05
      secondary.area: 2.8344575080885522e-05
      slack_ratio: 0.19278065298796326
    constraints:
      mass: 25.99999999880412
      length: 480.00000000347023
      length: 480.00000000347023
      elongation_at_failure: 99.99999999133443
      first_break_force: 70861.4376738877
      strength_ratio: 1.2000000004796871
      ultimate_force: 85033.72524265657
      tailoring_margin: 0.18201734130676656
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12296
      approx: 12294
      exact: 2
      failed: 0
  21:
    point: 22
    sweep_limit: 26.5
    status: optimized
    mass: 26.499999999999993
    energy_to_failure: 6736514.278154905
    energy_to_failure_approx: 6736514.2781548975
    gap: -1.1059993773166176e-15
    feasible: true
    energy_gain: 6.058626048906614
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 2.4100428303739558e-05
      secondary.area: 2.8920513964487483e-05
      slack_ratio: 0.19274082931161063
    constraints:
      mass: 26.499999999999993
      length: 480
      length: 480
      elongation_at_failure: 99.99999999999996
      first_break_force: 72301.28491121867
      strength_ratio: 1.2000000000000006
      ultimate_force: 86761.54189346245
      tailoring_margin: 0.18197354521726192
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12047
      approx: 12045
      exact: 2
      failed: 0
  22:
    point: 23
    sweep_limit: 27
    status: optimized
    mass: 26.998231186769015
    energy_to_failure: 6868482.671982937
    energy_to_failure_approx: 6868482.6719829375
    gap: 1.3559364114208428e-16
    feasible: true
    energy_gain: 6.06331710707837
    variables:
      cells: 399
      primary.length: 1.1027568935700518
      primary.area: 2.4574586417608604e-05
      secondary.area: 2.949427419011865e-05
      slack_ratio: 0.1926564095304758
    constraints:
      mass: 26.998231186769015
      length: 480.0000005344507
      length: 480.0000005344507
      elongation_at_failure: 99.99999928080345
      first_break_force: 73723.75925282581
      strength_ratio: 1.2001941228595778
      ultimate_force: 88482.82257035596
      tailoring_margin: 0.18237799569373112
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 11964
      approx: 11961
      exact: 3
      failed: 0
  23:
    point: 24
    sweep_limit: 27.5
    status: optimized
    mass: 27.43710028445006
    energy_to_failure: 6987105.166627894
    energy_to_failure_approx: 6987105.166627899
    gap: 6.664581056141108e-16
    feasible: true
    energy_gain: 6.069373393866863
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 2.4999999999999998e-05
      secondary.area: 3e-05
      slack_ratio: 0.19266618749405454
    constraints:
      mass: 27.43710028445006
      length: 480
      length: 480
      elongation_at_failure: 99.99999999999999
      first_break_force: 75000
      strength_ratio: 1.2
      ultimate_force: 90000
      tailoring_margin: 0.18189145787840472
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12404
      approx: 12402
      exact: 2
      failed: 0
rejected:
  16:
    point: 16
    sweep_limit: 23.5
    status: optimized
    mass: 23.49999999989484
    energy_to_failure: 5631241.287062977
    energy_to_failure_approx: 5631241.287062978
    gap: 1.6538495282648737e-16
    feasible: true
    energy_gain: 5.711117050025598
    variables:
      cells: 71
      primary.length: 6.659154929577465
      primary.area: 2.0889531150933907e-05
      secondary.area: 2.5067437381166884e-05
      slack_ratio: 0.17905248734845083
    constraints:
      mass: 23.49999999989484
      length: 480
      length: 480
      elongation_at_failure: 99.99999999999946
      first_break_force: 62668.593452801724
      strength_ratio: 1.2000000000022113
      ultimate_force: 75202.31214350065
      tailoring_margin: 1.0107249375183398
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: XTOL_REACHED
      exact_polish: not needed
    evaluations:
      total: 12604
      approx: 12601
      exact: 3
      failed: 0
    rejected: dominated by point 14
  25:
    point: 25
    sweep_limit: 28
    status: optimized
    mass: 27.43710088361403
    energy_to_failure: 6987103.702957998
    energy_to_failure_approx: 6987103.702958004
    gap: 7.997498942698121e-16
    feasible: true
    energy_gain: 6.069371989903575
    variables:
      cells: 400
      primary.length: 1.0997501157588205
      primary.area: 2.4999996102648267e-05
      secondary.area: 2.999999993405217e-05
      slack_ratio: 0.19266615333814097
    constraints:
      mass: 27.43710088361403
      length: 480.0000463035282
      length: 480.0000463035282
      elongation_at_failure: 99.99999499022454
      first_break_force: 74999.9883079448
      strength_ratio: 1.2000001844349988
      ultimate_force: 89999.99980215651
      tailoring_margin: 0.1818914394611864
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
    rejected: dominated by point 24
algorithm: GN_ISRES
local_algorithm: LN_COBYLA
max_evaluations: 20000
relative_tolerance: 1e-06
seed: 1
tool_version: 0.1.0
nlopt_version: 2.7.1
libyaml_version: 0.2.5
input: problems/kite-100kw.yaml
input_sha256: 3840144f2eb0fcf13aebdc804a8f3e3a996716e1381c2aa1e39ae894b6777809
