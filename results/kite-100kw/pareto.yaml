name: kite-100kw
status: complete
sweep:
  minimize: mass
  maximize: energy_to_failure
  points: 25
  range: [22, 28]
  replaces: mass_max
finished: 25
exported: 21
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
    point: 6
    sweep_limit: 23.25
    status: optimized
    mass: 23.25000000000005
    energy_to_failure: 3061481.7894604555
    energy_to_failure_approx: 3061481.7894604555
    gap: 0
    marginal: 2011568.826227422
    feasible: true
    energy_gain: 3.138293160522181
    variables:
      cells: 24
      primary.length: 19.895833333333336
      primary.area: 2.1576830098201336e-05
      secondary.area: 2.5892196117841678e-05
      slack_ratio: 0.08834001205820576
    constraints:
      mass: 23.25000000000005
      length: 480.00000000000006
      elongation_at_failure: 56.40595025791069
      first_break_force: 64730.49029460401
      strength_ratio: 1.2000000000000035
      ultimate_force: 77676.58835352503
      first_break_probability: 0.009703426502443543
      load_case_margin: 1.001580766996907
      tailoring_margin: 1.2149845202110827
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 272519
      approx: 272134
      exact: 385
      failed: 0
  5:
    point: 7
    sweep_limit: 23.5
    status: optimized
    mass: 23.500000022688663
    energy_to_failure: 3544476.6559191556
    energy_to_failure_approx: 3544476.655919156
    gap: 1.313765987230021e-16
    marginal: 1931979.2904990732
    feasible: true
    energy_gain: 3.5947529170714785
    variables:
      cells: 25
      primary.length: 19.09599998146282
      primary.area: 2.1617460213121253e-05
      secondary.area: 2.5940952230700085e-05
      slack_ratio: 0.1055519880288214
    constraints:
      mass: 23.500000022688663
      length: 479.99999953657056
      elongation_at_failure: 64.83736160163409
      first_break_force: 64852.38063936376
      strength_ratio: 1.1999999988414263
      ultimate_force: 77822.85669210025
      first_break_probability: 0.009734341759027527
      load_case_margin: 1.0015978982935436
      tailoring_margin: 1.494820761947298
    stop_reason:
      global: MAXEVAL_REACHED
      local: FTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 283901
      approx: 283516
      exact: 385
      failed: 0
  6:
    point: 8
    sweep_limit: 23.75
    status: optimized
    mass: 23.750000000000068
    energy_to_failure: 4028660.4267772725
    energy_to_failure_approx: 4028660.4267772725
    gap: 0
    marginal: 1936735.2591996822
    feasible: true
    energy_gain: 4.042796077397533
    variables:
      cells: 26
      primary.length: 18.357692307692307
      primary.area: 2.1654240794857482e-05
      secondary.area: 2.5985088953828806e-05
      slack_ratio: 0.12305581583729398
    constraints:
      mass: 23.750000000000068
      length: 480
      elongation_at_failure: 73.40833466925362
      first_break_force: 64962.722384572444
      strength_ratio: 1.1999999999999922
      ultimate_force: 77955.26686148642
      first_break_probability: 0.009785047948621953
      load_case_margin: 1.0013566161099041
      tailoring_margin: 1.7583564681487582
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 287221
      approx: 286836
      exact: 385
      failed: 0
  7:
    point: 9
    sweep_limit: 24
    status: optimized
    mass: 24.00000000000038
    energy_to_failure: 4508358.950023814
    energy_to_failure_approx: 4508358.950023812
    gap: -4.1315369292436624e-16
    marginal: 1918794.092983767
    feasible: true
    energy_gain: 4.477050901759689
    variables:
      cells: 27
      primary.length: 17.674074074074074
      primary.area: 2.169009087372953e-05
      secondary.area: 2.6028109048477268e-05
      slack_ratio: 0.14059366657817365
    constraints:
      mass: 24.00000000000038
      length: 480
      elongation_at_failure: 81.99239441151312
      first_break_force: 65070.27262118859
      strength_ratio: 1.2000000000000846
      ultimate_force: 78084.3271454318
      first_break_probability: 0.00983049146006813
      load_case_margin: 1.0011567534387824
      tailoring_margin: 2.002842675428113
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 272038
      approx: 271653
      exact: 385
      failed: 0
  8:
    point: 10
    sweep_limit: 24.25
    status: optimized
    mass: 24.250000018199867
    energy_to_failure: 4986066.745296287
    energy_to_failure_approx: 4986066.745296288
    gap: 1.867850195736071e-16
    marginal: 1910831.041985319
    feasible: true
    energy_gain: 4.900395491699311
    variables:
      cells: 28
      primary.length: 17.039285701419832
      primary.area: 2.1724255640180148e-05
      secondary.area: 2.6069106748651057e-05
      slack_ratio: 0.15823682456873847
    constraints:
      mass: 24.250000018199867
      length: 479.9999996397553
      elongation_at_failure: 90.62446531619193
      first_break_force: 65172.766920540445
      strength_ratio: 1.1999999990993881
      ultimate_force: 78207.32024595317
      first_break_probability: 0.009878439317016903
      load_case_margin: 1.0014981964798495
      tailoring_margin: 2.23153467045528
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 265855
      approx: 265470
      exact: 385
      failed: 0
  9:
    point: 11
    sweep_limit: 24.5
    status: optimized
    mass: 24.50000000838521
    energy_to_failure: 5455212.402419477
    energy_to_failure_approx: 5455212.402419477
    gap: 0
    marginal: 1876582.7021648106
    feasible: true
    energy_gain: 5.306771246795883
    variables:
      cells: 29
      primary.length: 16.448275856404067
      primary.area: 2.176023289420886e-05
      secondary.area: 2.61122794641136e-05
      slack_ratio: 0.17566590534924487
    constraints:
      mass: 24.50000000838521
      length: 479.9999998357179
      elongation_at_failure: 99.1480231511243
      first_break_force: 65280.69868262658
      strength_ratio: 1.1999999995892952
      ultimate_force: 78336.8383923408
      first_break_probability: 0.009898088010657708
      load_case_margin: 1.0013938891229075
      tailoring_margin: 2.440811928211053
    stop_reason:
      global: MAXEVAL_REACHED
      local: XTOL_REACHED
      integer: whole counts profiled
      exact_polish: not needed
    evaluations:
      total: 193957
      approx: 193572
      exact: 385
      failed: 0
  10:
    point: 12
    sweep_limit: 24.75
    status: optimized
    mass: 24.75000000401741
    energy_to_failure: 5659415.7754970575
    energy_to_failure_approx: 5659415.775497057
    gap: -1.6456161051953845e-16
    marginal: 816813.5065810418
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
  11:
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
  12:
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
  13:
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
  14:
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
  15:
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
  16:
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
  17:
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
  18:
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
  19:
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
  20:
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
  21:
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
input_sha256: e59bfcdf35bfb3c89b011049cadc219825378fdf33bbc078861808a2fbd03450
