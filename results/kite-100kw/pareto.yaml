name: kite-100kw
status: complete
sweep:
  minimize: mass
  maximize: energy_to_failure
  points: 25
  range: [22, 28]
  replaces: mass_max
finished: 25
exported: 20
front:
  1:
    point: 3
    sweep_limit: 22.5
    status: optimized
    mass: 22.50000000139581
    energy_to_failure: 1338701.0655242896
    energy_to_failure_approx: 1338701.0655242899
    gap: 1.739228044632083e-16
    feasible: true
    energy_gain: 1.4180314989488711
    variables:
      cells: 24
      primary.length: 19.89583333333333
      primary.area: 2.1544213845043147e-05
      secondary.area: 2.585305661566936e-05
      slack_ratio: 0.02893732049474706
    constraints:
      mass: 22.50000000139581
      length: 479.9999999999999
      elongation_at_failure: 27.267503739078762
      first_break_force: 64632.64153512944
      strength_ratio: 1.2000000000750821
      ultimate_force: 77559.16984700809
      first_break_probability: 0.010000000005705582
      load_case_margin: 1.0251061904063195
      tailoring_margin: 0.03311846931309903
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 248596
      approx: 248211
      exact: 385
      failed: 0
  2:
    point: 4
    sweep_limit: 22.75
    status: optimized
    mass: 22.750000000005024
    energy_to_failure: 1959514.908933317
    energy_to_failure_approx: 1959514.9089333173
    gap: 1.1882055226648593e-16
    marginal: 2483255.387450836
    feasible: true
    energy_gain: 2.052825142691593
    variables:
      cells: 24
      primary.length: 19.89583333333333
      primary.area: 2.154421384566416e-05
      secondary.area: 2.5853056614784094e-05
      slack_ratio: 0.04970797192998257
    constraints:
      mass: 22.750000000005024
      length: 479.9999999999999
      elongation_at_failure: 37.45598032832005
      first_break_force: 64632.64153699248
      strength_ratio: 1.1999999999994013
      ultimate_force: 77559.16984435228
      first_break_probability: 0.009999999999969497
      load_case_margin: 1.0137090865709042
      tailoring_margin: 0.4463678884933101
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
  3:
    point: 5
    sweep_limit: 23
    status: optimized
    mass: 23.000000019652227
    energy_to_failure: 2558589.622435306
    energy_to_failure_approx: 2558589.6224353057
    gap: -1.8199920894876274e-16
    marginal: 2396298.6656856914
    feasible: true
    energy_gain: 2.651292142721928
    variables:
      cells: 24
      primary.length: 19.895833345443453
      primary.area: 2.1544213856265737e-05
      secondary.area: 2.5853056614274417e-05
      slack_ratio: 0.07047862355412476
    constraints:
      mass: 23.000000019652227
      length: 480.0000002906429
      elongation_at_failure: 47.644457039194364
      first_break_force: 64632.64156879721
      strength_ratio: 1.1999999993852424
      ultimate_force: 77559.16984282325
      first_break_probability: 0.009999999902046275
      load_case_margin: 1.0029451586027698
      tailoring_margin: 0.8596173119552001
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 265028
      approx: 264643
      exact: 385
      failed: 0
  4:
    point: 7
    sweep_limit: 23.5
    status: optimized
    mass: 23.500000000000004
    energy_to_failure: 3005654.6188356746
    energy_to_failure_approx: 3005654.6188356746
    gap: 0
    marginal: 894130.0279440221
    feasible: true
    energy_gain: 3.048288017684407
    variables:
      cells: 32
      primary.length: 14.896875000000001
      primary.area: 2.187577724240345e-05
      secondary.area: 2.625093269088413e-05
      slack_ratio: 0.08351258925117282
    constraints:
      mass: 23.500000000000004
      length: 480.00000000000006
      elongation_at_failure: 53.96460236609211
      first_break_force: 65627.33172721034
      strength_ratio: 1.1999999999999997
      ultimate_force: 78752.7980726524
      first_break_probability: 0.009824722468748362
      load_case_margin: 1.0777775789294355
      tailoring_margin: 0.8377981939101566
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 278493
      approx: 278108
      exact: 385
      failed: 0
  5:
    point: 8
    sweep_limit: 23.75
    status: optimized
    mass: 23.750000014855136
    energy_to_failure: 3519722.4945495264
    energy_to_failure_approx: 3519722.494549527
    gap: 1.3230056858994993e-16
    marginal: 2056271.380670674
    feasible: true
    energy_gain: 3.5320723958299354
    variables:
      cells: 33
      primary.length: 14.442424242113749
      primary.area: 2.191110715761401e-05
      secondary.area: 2.6293328588461986e-05
      slack_ratio: 0.10100549477457586
    constraints:
      mass: 23.750000014855136
      length: 479.9999999897537
      elongation_at_failure: 62.5199486592868
      first_break_force: 65733.32147284203
      strength_ratio: 1.1999999999692015
      ultimate_force: 78879.98576538595
      first_break_probability: 0.009810041808408648
      load_case_margin: 1.077006100752588
      tailoring_margin: 1.0648799088068333
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 287559
      approx: 287174
      exact: 385
      failed: 0
  6:
    point: 9
    sweep_limit: 24
    status: optimized
    mass: 24.000000000000444
    energy_to_failure: 4027518.8438396985
    energy_to_failure_approx: 4027518.8438396975
    gap: -2.3123978079953254e-16
    marginal: 2031185.517851227
    feasible: true
    energy_gain: 3.9995499629796263
    variables:
      cells: 34
      primary.length: 14.01470588235294
      primary.area: 2.194610493814287e-05
      secondary.area: 2.6335325925759794e-05
      slack_ratio: 0.11848024083308002
    constraints:
      mass: 24.000000000000444
      length: 479.99999999999994
      elongation_at_failure: 71.06281750285913
      first_break_force: 65838.31481442861
      strength_ratio: 1.1999999999994693
      ultimate_force: 79005.97777727939
      first_break_probability: 0.009789886889617835
      load_case_margin: 1.0765784260818207
      tailoring_margin: 1.2782464768090613
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 271000
      approx: 270615
      exact: 385
      failed: 0
  7:
    point: 10
    sweep_limit: 24.25
    status: optimized
    mass: 24.250000022477963
    energy_to_failure: 4530562.738583987
    energy_to_failure_approx: 4530562.738583988
    gap: 2.0556443610944466e-16
    marginal: 2012175.3980623137
    feasible: true
    energy_gain: 4.452718013862419
    variables:
      cells: 36
      primary.length: 13.230555567681272
      primary.area: 2.198544265553477e-05
      secondary.area: 2.6382531186451798e-05
      slack_ratio: 0.1356540653302037
    constraints:
      mass: 24.250000022477963
      length: 480.0000004365258
      elongation_at_failure: 79.44024161923511
      first_break_force: 65956.32796660431
      strength_ratio: 1.1999999999913613
      ultimate_force: 79147.59355935539
      first_break_probability: 0.009999999999473983
      load_case_margin: 1.077712825409834
      tailoring_margin: 1.4339453156690902
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 266552
      approx: 266167
      exact: 385
      failed: 0
  8:
    point: 11
    sweep_limit: 24.5
    status: optimized
    mass: 24.50000000169576
    energy_to_failure: 4825940.23254775
    energy_to_failure_approx: 4825940.232547751
    gap: 1.9298261680373258e-16
    marginal: 1181510.0740725796
    feasible: true
    energy_gain: 4.694622130656889
    variables:
      cells: 41
      primary.length: 11.604878048780488
      primary.area: 2.212887226677841e-05
      secondary.area: 2.655464671895823e-05
      slack_ratio: 0.14385673310662841
    constraints:
      mass: 24.50000000169576
      length: 480
      elongation_at_failure: 83.37704064536318
      first_break_force: 66386.61680033524
      strength_ratio: 1.1999999999468627
      ultimate_force: 79663.94015687468
      first_break_probability: 0.009999999997276625
      load_case_margin: 1.1087514895506434
      tailoring_margin: 1.3529431701407368
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 222811
      approx: 222426
      exact: 385
      failed: 0
  9:
    point: 12
    sweep_limit: 24.75
    status: optimized
    mass: 24.75000000401741
    energy_to_failure: 5659415.7754970575
    energy_to_failure_approx: 5659415.775497057
    gap: -1.6456161051953845e-16
    marginal: 3333902.1408366333
    feasible: true
    energy_gain: 5.449807782927371
    variables:
      cells: 35
      primary.length: 13.61142857142857
      primary.area: 2.1971074340390953e-05
      secondary.area: 2.6365289201749583e-05
      slack_ratio: 0.17763507323488478
    constraints:
      mass: 24.75000000401741
      length: 480
      elongation_at_failure: 99.99999999474436
      first_break_force: 65913.22302117286
      strength_ratio: 1.1999999996941635
      ultimate_force: 79095.86760524876
      first_break_probability: 0.009850915616143657
      load_case_margin: 1.0525953895557765
      tailoring_margin: 2.0466463318963375
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 205645
      approx: 205260
      exact: 385
      failed: 0
  10:
    point: 13
    sweep_limit: 25
    status: optimized
    mass: 25.00000000001137
    energy_to_failure: 5821610.74624144
    energy_to_failure_approx: 5821610.746241443
    gap: 4.799303570150722e-16
    marginal: 648779.893373683
    feasible: true
    energy_gain: 5.549935578080983
    variables:
      cells: 44
      primary.length: 10.806818181818183
      primary.area: 2.2207144726663003e-05
      secondary.area: 2.664857367196607e-05
      slack_ratio: 0.17777294653603826
    constraints:
      mass: 25.00000000001137
      length: 480.00000000000006
      elongation_at_failure: 99.89805283963935
      first_break_force: 66621.43417998901
      strength_ratio: 1.19999999999867
      ultimate_force: 79945.7210158982
      first_break_probability: 0.009999999999943002
      load_case_margin: 1.1102322396883912
      tailoring_margin: 1.6264285059023722
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 141570
      approx: 141186
      exact: 384
      failed: 0
  11:
    point: 14
    sweep_limit: 25.25
    status: optimized
    mass: 25.24999999999993
    energy_to_failure: 5966842.933108243
    energy_to_failure_approx: 5966842.933108243
    gap: 0
    marginal: 580928.7474937951
    feasible: true
    energy_gain: 5.632069567224298
    variables:
      cells: 54
      primary.length: 8.787037037037035
      primary.area: 2.2440660609069524e-05
      secondary.area: 2.6928792730883297e-05
      slack_ratio: 0.1783676342626629
    constraints:
      mass: 25.24999999999993
      length: 479.9999999999999
      elongation_at_failure: 100.00000000000013
      first_break_force: 67321.98182720857
      strength_ratio: 1.1999999999999942
      ultimate_force: 80786.37819264989
      first_break_probability: 0.009956171933340108
      load_case_margin: 1.166401357260027
      tailoring_margin: 1.327676543828232
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 91939
      approx: 91556
      exact: 383
      failed: 0
  12:
    point: 15
    sweep_limit: 25.5
    status: optimized
    mass: 25.500000001577263
    energy_to_failure: 6098358.476599592
    energy_to_failure_approx: 6098358.476599589
    gap: -4.581507850952598e-16
    marginal: 526062.1706462919
    feasible: true
    energy_gain: 5.699772954900663
    variables:
      cells: 67
      primary.length: 7.062686567164177
      primary.area: 2.2681264362530715e-05
      secondary.area: 2.7217517234512186e-05
      slack_ratio: 0.17887132753202567
    constraints:
      mass: 25.500000001577263
      length: 479.9999999999999
      elongation_at_failure: 100.00000001447667
      first_break_force: 68043.79308759214
      strength_ratio: 1.1999999999768676
      ultimate_force: 81652.55170353656
      first_break_probability: 0.00998011916695508
      load_case_margin: 1.222346661566073
      tailoring_margin: 1.0706933976522386
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 90394
      approx: 90011
      exact: 383
      failed: 0
  13:
    point: 16
    sweep_limit: 25.75
    status: optimized
    mass: 25.7499999871546
    energy_to_failure: 6219287.145153528
    energy_to_failure_approx: 6219287.145153529
    gap: 1.4974747955498813e-16
    marginal: 483714.70212156355
    feasible: true
    energy_gain: 5.756362862139879
    variables:
      cells: 83
      primary.length: 5.681927710843374
      primary.area: 2.292710979485238e-05
      secondary.area: 2.7512531752156786e-05
      slack_ratio: 0.17949422756088726
    constraints:
      mass: 25.7499999871546
      length: 480.00000000000006
      elongation_at_failure: 100.00000004512083
      first_break_force: 68781.32938455715
      strength_ratio: 1.1999999999273319
      ultimate_force: 82537.59525647036
      first_break_probability: 0.009965548408388567
      load_case_margin: 1.277898592474763
      tailoring_margin: 0.8649115606734494
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 89844
      approx: 89461
      exact: 383
      failed: 0
  14:
    point: 17
    sweep_limit: 26
    status: optimized
    mass: 25.999999999060503
    energy_to_failure: 6333176.574289545
    energy_to_failure_approx: 6333176.574289547
    gap: 2.941091452893698e-16
    marginal: 455557.694848765
    feasible: true
    energy_gain: 5.805411859975193
    variables:
      cells: 103
      primary.length: 4.559223300970874
      primary.area: 2.3180075660088304e-05
      secondary.area: 2.7816090777243967e-05
      slack_ratio: 0.18027777249583132
    constraints:
      mass: 25.999999999060503
      length: 480
      elongation_at_failure: 100.00000000000978
      first_break_force: 69540.22698026491
      strength_ratio: 1.1999999993588462
      ultimate_force: 83448.2723317319
      first_break_probability: 0.009930184338895545
      load_case_margin: 1.333644382470573
      tailoring_margin: 0.6975841673472781
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 88286
      approx: 87903
      exact: 383
      failed: 0
  15:
    point: 18
    sweep_limit: 26.25
    status: optimized
    mass: 26.25000000000016
    energy_to_failure: 6445351.920738198
    energy_to_failure_approx: 6445351.920738195
    gap: -4.334856743596457e-16
    marginal: 448701.38410810777
    feasible: true
    energy_gain: 5.851970315336867
    variables:
      cells: 130
      primary.length: 3.591538461538461
      primary.area: 2.3445209276996177e-05
      secondary.area: 2.8134251132395422e-05
      slack_ratio: 0.18134502764718327
    constraints:
      mass: 26.25000000000016
      length: 479.99999999999994
      elongation_at_failure: 100.00000000000037
      first_break_force: 70335.62783098854
      strength_ratio: 1.2000000000000004
      ultimate_force: 84402.75339718627
      first_break_probability: 0.00998312606395025
      load_case_margin: 1.3915529355145326
      tailoring_margin: 0.5533565926525654
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 89918
      approx: 89535
      exact: 383
      failed: 0
  16:
    point: 19
    sweep_limit: 26.5
    status: optimized
    mass: 26.499999999999954
    energy_to_failure: 6555256.966070031
    energy_to_failure_approx: 6555256.966070032
    gap: 1.4207262650968503e-16
    marginal: 439620.18132769415
    feasible: true
    energy_gain: 5.8956084663397235
    variables:
      cells: 165
      primary.length: 2.8084848484848477
      primary.area: 2.3725330950634547e-05
      secondary.area: 2.8470397140761375e-05
      slack_ratio: 0.18274490380962935
    constraints:
      mass: 26.499999999999954
      length: 479.9999999999999
      elongation_at_failure: 99.99999999999909
      first_break_force: 71175.99285190363
      strength_ratio: 1.1999999999999968
      ultimate_force: 85411.19142228413
      first_break_probability: 0.009991758907050535
      load_case_margin: 1.4513126594653114
      tailoring_margin: 0.4366412521648508
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 90348
      approx: 89965
      exact: 383
      failed: 0
  17:
    point: 20
    sweep_limit: 26.75
    status: optimized
    mass: 26.74999999994014
    energy_to_failure: 6667844.594315058
    energy_to_failure_approx: 6667844.594315061
    gap: 5.586948294562926e-16
    marginal: 450350.51308785536
    feasible: true
    energy_gain: 5.940821040431071
    variables:
      cells: 213
      primary.length: 2.153051643192488
      primary.area: 2.4030079216748916e-05
      secondary.area: 2.8836095059889227e-05
      slack_ratio: 0.18469652467955955
    constraints:
      mass: 26.74999999994014
      length: 479.99999999999994
      elongation_at_failure: 99.99999999875757
      first_break_force: 72090.23765024675
      strength_ratio: 1.199999999991283
      ultimate_force: 86508.28517966768
      first_break_probability: 0.00999261037123402
      load_case_margin: 1.51448253345458
      tailoring_margin: 0.3389415656843814
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 88879
      approx: 88496
      exact: 383
      failed: 0
  18:
    point: 21
    sweep_limit: 27
    status: optimized
    mass: 27.00000000000091
    energy_to_failure: 6790311.962058029
    energy_to_failure_approx: 6790311.962058036
    gap: 9.600822552388996e-16
    marginal: 489869.47085281025
    feasible: true
    energy_gain: 5.993917349223861
    variables:
      cells: 284
      primary.length: 1.5897887323943658
      primary.area: 2.437946212343371e-05
      secondary.area: 2.925535454812245e-05
      slack_ratio: 0.18765439387244676
    constraints:
      mass: 27.00000000000091
      length: 479.9999999999999
      elongation_at_failure: 99.99999999999999
      first_break_force: 73138.38637030113
      strength_ratio: 1.200000000000082
      ultimate_force: 87766.06364436734
      first_break_probability: 0.009982551265794327
      load_case_margin: 1.5850551573098495
      tailoring_margin: 0.254972966442864
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 87266
      approx: 86883
      exact: 383
      failed: 0
  19:
    point: 22
    sweep_limit: 27.25
    status: optimized
    mass: 27.250000011948522
    energy_to_failure: 6937076.007618265
    energy_to_failure_approx: 6937076.007618265
    gap: 0
    marginal: 587056.1541852661
    feasible: true
    energy_gain: 6.067289716540924
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 2.4820387351026474e-05
      secondary.area: 2.978446479286589e-05
      slack_ratio: 0.19268109083895008
    constraints:
      mass: 27.250000011948522
      length: 480
      elongation_at_failure: 100.00000000547946
      first_break_force: 74461.16205307942
      strength_ratio: 1.1999999988571541
      ultimate_force: 89353.39437859767
      first_break_probability: 0.009824919726617806
      load_case_margin: 1.6718734956071577
      tailoring_margin: 0.18190784783195355
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 85191
      approx: 84808
      exact: 383
      failed: 0
  20:
    point: 23
    sweep_limit: 27.5
    status: optimized
    mass: 27.43710028873361
    energy_to_failure: 6987105.169097262
    energy_to_failure_approx: 6987105.169097258
    gap: -6.664581053785726e-16
    marginal: 267392.23660509574
    feasible: true
    energy_gain: 6.069373395064324
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 2.5000000010262517e-05
      secondary.area: 3e-05
      slack_ratio: 0.19266618748487874
    constraints:
      mass: 27.43710028873361
      length: 480
      elongation_at_failure: 99.99999999585339
      first_break_force: 75000.00003078755
      strength_ratio: 1.1999999995073993
      ultimate_force: 90000
      first_break_probability: 0.008511133726630407
      load_case_margin: 1.706072057672524
      tailoring_margin: 0.18189145786831348
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 84827
      approx: 84444
      exact: 383
      failed: 0
rejected:
  1:
    point: 1
    sweep_limit: 22
    status: infeasible
    mass: 22.184111816918744
    energy_to_failure: 1285960.3172291927
    energy_to_failure_approx: 1285960.3172291927
    gap: 0
    feasible: false
    energy_gain: 1.3815617747918192
    variables:
      cells: 24
      primary.length: 19.72857433150993
      primary.area: 2.1535162365255182e-05
      secondary.area: 2.562607869463217e-05
      slack_ratio: 0.02763058320959185
    constraints:
      mass: 22.184111816918744
      length: 475.98578395623827
      elongation_at_failure: 26.40265852945815
      first_break_force: 64605.487095765544
      strength_ratio: 1.1899644989896743
      ultimate_force: 76878.23608389651
      first_break_probability: 0.010083971873479581
      load_case_margin: 1.033006734290469
      tailoring_margin: 0.007059987450401928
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
    rejected: 'infeasible by the truth-steered job: mass_max, length_min, strength_ratio_min, first_break_probability_max'
  2:
    point: 2
    sweep_limit: 22.25
    status: infeasible
    mass: 22.338159979933756
    energy_to_failure: 1282335.8945161374
    energy_to_failure_approx: 1282335.8945161377
    gap: 1.815675944575531e-16
    feasible: false
    energy_gain: 1.3681672459484244
    variables:
      cells: 24
      primary.length: 19.8168531501502
      primary.area: 2.1539928172555834e-05
      secondary.area: 2.5745818042592397e-05
      slack_ratio: 0.027286690123842744
    constraints:
      mass: 22.338159979933756
      length: 478.10447560360484
      elongation_at_failure: 26.35279379877975
      first_break_force: 64619.784517667504
      strength_ratio: 1.1952601622597476
      ultimate_force: 77237.4541277772
      first_break_probability: 0.01003966732779567
      load_case_margin: 1.0292809513088057
      tailoring_margin: 0.00027669977011046676
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: XTOL_REACHED
    evaluations:
      total: 254583
      approx: 254124
      exact: 459
      failed: 0
    rejected: 'infeasible by the truth-steered job: mass_max, length_min, strength_ratio_min, first_break_probability_max'
  6:
    point: 6
    sweep_limit: 23.25
    status: optimized
    mass: 23.000000019652227
    energy_to_failure: 2558589.622435306
    energy_to_failure_approx: 2558589.6224353057
    gap: -1.8199920894876274e-16
    feasible: true
    design_of_point: 5
    energy_gain: 2.651292142721928
    variables:
      cells: 24
      primary.length: 19.895833345443453
      primary.area: 2.1544213856265737e-05
      secondary.area: 2.5853056614274417e-05
      slack_ratio: 0.07047862355412476
    constraints:
      mass: 23.000000019652227
      length: 480.0000002906429
      elongation_at_failure: 47.644457039194364
      first_break_force: 64632.64156879721
      strength_ratio: 1.1999999993852424
      ultimate_force: 77559.16984282325
      first_break_probability: 0.009999999902046275
      load_case_margin: 1.2215413079401995
      tailoring_margin: 0.8596173119552001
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
    rejected: same design as point 5
  24:
    point: 24
    sweep_limit: 27.75
    status: optimized
    mass: 27.437100293505083
    energy_to_failure: 6987105.172308256
    energy_to_failure_approx: 6987105.17230826
    gap: 5.331664840578361e-16
    feasible: true
    energy_gain: 6.069373396798064
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 2.5000000021147083e-05
      secondary.area: 3.0000000000000004e-05
      slack_ratio: 0.19266618749288714
    constraints:
      mass: 27.437100293505083
      length: 480
      elongation_at_failure: 99.99999999947242
      first_break_force: 75000.00006344126
      strength_ratio: 1.1999999989849401
      ultimate_force: 90000.00000000001
      first_break_probability: 0.008511133652834709
      load_case_margin: 1.70607205953026
      tailoring_margin: 0.18189145787712085
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 88016
      approx: 87633
      exact: 383
      failed: 0
    rejected: same design as point 23
  25:
    point: 25
    sweep_limit: 28
    status: optimized
    mass: 27.437100284451184
    energy_to_failure: 6987105.166628543
    energy_to_failure_approx: 6987105.1666285535
    gap: 1.4662078323509077e-15
    feasible: true
    energy_gain: 6.0693733938671794
    variables:
      cells: 400
      primary.length: 1.09975
      primary.area: 2.5000000000002668e-05
      secondary.area: 3e-05
      slack_ratio: 0.19266618749405248
    constraints:
      mass: 27.437100284451184
      length: 480
      elongation_at_failure: 99.99999999999906
      first_break_force: 75000.000000008
      strength_ratio: 1.1999999999998718
      ultimate_force: 90000
      first_break_probability: 0.00851113379619063
      load_case_margin: 1.7060720559214138
      tailoring_margin: 0.1818914578784025
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 112424
      approx: 112040
      exact: 384
      failed: 0
    rejected: same design as point 23
algorithm: GN_ISRES
local_algorithm: LN_COBYLA
max_evaluations: 20000
relative_tolerance: 1e-06
seed: 1
feasibility_tolerance: 1e-09
tool_version: 0.1.0
nlopt_version: 2.7.1
libyaml_version: 0.2.5
input: problems/kite-100kw.yaml
input_sha256: df7fc0018bab01e2745f82d9713a35c8865346e21bbd221dc289b8c45afca8e9
