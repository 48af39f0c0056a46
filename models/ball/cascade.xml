<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <maxDepth>1</maxDepth></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>CORE</mode></featureParams>
  <stageNum>11</stageNum>
  <stages>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-7.4615284800529480e-02</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 4.1808504611253738e-02</internalNodes>
          <leafValues>
            -9.6257984638214111e-01 8.8730311393737793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 3.4096497297286987e-01</internalNodes>
          <leafValues>
            -9.6191740036010742e-01 8.9237809181213379e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.1541765928268433e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 -9.5910429954528809e-03</internalNodes>
          <leafValues>
            9.1187858581542969e-01 -9.4117337465286255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 6.7416331730782986e-03</internalNodes>
          <leafValues>
            -9.4536018371582031e-01 8.2590591907501221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.8482642769813538e-01</internalNodes>
          <leafValues>
            -9.3406492471694946e-01 7.3235791921615601e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-2.0324356555938721e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -3.8761217147111893e-03</internalNodes>
          <leafValues>
            8.6930656433105469e-01 -9.3534016609191895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 7.2634652256965637e-02</internalNodes>
          <leafValues>
            -8.3392369747161865e-01 7.8213661909103394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -7.9345088452100754e-03</internalNodes>
          <leafValues>
            6.4618074893951416e-01 -8.9204007387161255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 7.2151971980929375e-03</internalNodes>
          <leafValues>
            -8.2719379663467407e-01 6.2886935472488403e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.4909870624542236e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -5.3506903350353241e-03</internalNodes>
          <leafValues>
            7.8064566850662231e-01 -8.8360166549682617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.3499477505683899e-01</internalNodes>
          <leafValues>
            -8.9548075199127197e-01 6.1751967668533325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 6.3440740108489990e-02</internalNodes>
          <leafValues>
            -8.2818913459777832e-01 7.2161048650741577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -8.8787060230970383e-03</internalNodes>
          <leafValues>
            5.3152573108673096e-01 -8.8737750053405762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 2.7406319975852966e-01</internalNodes>
          <leafValues>
            -8.9258652925491333e-01 4.9066260457038879e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.6868547201156616e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 2.8903380036354065e-02</internalNodes>
          <leafValues>
            -9.3548178672790527e-01 7.7952259778976440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -1.8619715701788664e-03</internalNodes>
          <leafValues>
            6.8294167518615723e-01 -8.8857775926589966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 3.6842462141066790e-03</internalNodes>
          <leafValues>
            -7.5491678714752197e-01 6.1225664615631104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -1.1291820555925369e-02</internalNodes>
          <leafValues>
            5.0191295146942139e-01 -8.3187842369079590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 1.3673132658004761e-01</internalNodes>
          <leafValues>
            -9.4591897726058960e-01 3.9020964503288269e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-2.0764596462249756e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 17 2.7494027744978666e-03</internalNodes>
          <leafValues>
            -8.4417504072189331e-01 7.1543198823928833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 1.0814339853823185e-02</internalNodes>
          <leafValues>
            -7.1597725152969360e-01 7.2636467218399048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 1.0476449131965637e-01</internalNodes>
          <leafValues>
            -8.8385927677154541e-01 4.4814547896385193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 8.6261574178934097e-03</internalNodes>
          <leafValues>
            -7.1906614303588867e-01 5.2437168359756470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -9.8017398267984390e-03</internalNodes>
          <leafValues>
            6.9547784328460693e-01 -5.2926933765411377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 8.6252942681312561e-02</internalNodes>
          <leafValues>
            -8.3816510438919067e-01 3.7245064973831177e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.6803152561187744e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 23 1.8434363603591919e-01</internalNodes>
          <leafValues>
            -8.1390440464019775e-01 6.8497347831726074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -9.4563997117802501e-04</internalNodes>
          <leafValues>
            6.2933808565139771e-01 -7.6132518053054810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -1.3235513120889664e-02</internalNodes>
          <leafValues>
            4.6997049450874329e-01 -7.9192215204238892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 7.3184794746339321e-03</internalNodes>
          <leafValues>
            -9.6060794591903687e-01 3.3326515555381775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 6.2095094472169876e-04</internalNodes>
          <leafValues>
            -7.6013869047164917e-01 3.8555276393890381e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-2.1645207405090332e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 27 3.8952217437326908e-03</internalNodes>
          <leafValues>
            -8.1513261795043945e-01 6.8939095735549927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 8.5279699414968491e-03</internalNodes>
          <leafValues>
            -8.6110556125640869e-01 4.6463775634765625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 4.4331098906695843e-03</internalNodes>
          <leafValues>
            -6.8691116571426392e-01 4.4159203767776489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 1.4906110009178519e-03</internalNodes>
          <leafValues>
            -6.5872973203659058e-01 4.8060458898544312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 1.6609036922454834e-01</internalNodes>
          <leafValues>
            -8.5205113887786865e-01 3.3582004904747009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 4.0823105722665787e-02</internalNodes>
          <leafValues>
            -9.8071116209030151e-01 2.1779718995094299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 3.7550512701272964e-02</internalNodes>
          <leafValues>
            -7.9594260454177856e-01 3.0374199151992798e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-2.3717472553253174e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 34 -4.3422542512416840e-03</internalNodes>
          <leafValues>
            6.9515216350555420e-01 -7.9478764533996582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -1.8756942590698600e-03</internalNodes>
          <leafValues>
            4.3457424640655518e-01 -8.7129557132720947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 4.0476348251104355e-02</internalNodes>
          <leafValues>
            -5.8057802915573120e-01 5.4482597112655640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -9.2790083726868033e-04</internalNodes>
          <leafValues>
            3.3909180760383606e-01 -7.6783490180969238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 3.3903438597917557e-03</internalNodes>
          <leafValues>
            -6.3119858503341675e-01 3.8086313009262085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -3.7154410965740681e-03</internalNodes>
          <leafValues>
            2.5543424487113953e-01 -7.1884262561798096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -2.7804276905953884e-03</internalNodes>
          <leafValues>
            -9.4288414716720581e-01 1.5507441759109497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -1.6125999391078949e-02</internalNodes>
          <leafValues>
            -9.7278714179992676e-01 1.4877755939960480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 3.8669794797897339e-02</internalNodes>
          <leafValues>
            -7.2385746240615845e-01 2.3362109065055847e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-2.3862502574920654e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 43 2.0105992257595062e-01</internalNodes>
          <leafValues>
            -6.5686219930648804e-01 7.6472926139831543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 1.3606375455856323e-01</internalNodes>
          <leafValues>
            -7.4079787731170654e-01 5.5446553230285645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -6.1972392722964287e-04</internalNodes>
          <leafValues>
            4.2512992024421692e-01 -7.3890143632888794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.2308777077123523e-03</internalNodes>
          <leafValues>
            3.2676315307617188e-01 -7.4197852611541748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -6.1672204174101353e-04</internalNodes>
          <leafValues>
            4.0565901994705200e-01 -5.7762670516967773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 4.0196990594267845e-03</internalNodes>
          <leafValues>
            -7.3176807165145874e-01 2.7965348958969116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 1.1454260908067226e-02</internalNodes>
          <leafValues>
            -8.5000050067901611e-01 2.1234980225563049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 3.1039223540574312e-04</internalNodes>
          <leafValues>
            -7.1734929084777832e-01 2.4022836983203888e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-2.0096035003662109e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 50 6.1718036886304617e-04</internalNodes>
          <leafValues>
            -6.9040995836257935e-01 6.5635728836059570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 1.5229569748044014e-02</internalNodes>
          <leafValues>
            -7.8949046134948730e-01 4.2323079705238342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -8.3951801061630249e-03</internalNodes>
          <leafValues>
            3.5761278867721558e-01 -8.0009400844573975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 1.2445556931197643e-03</internalNodes>
          <leafValues>
            -5.5707842111587524e-01 4.5607349276542664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -3.0995567794889212e-04</internalNodes>
          <leafValues>
            3.9374798536300659e-01 -6.2045007944107056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 1.2980773113667965e-02</internalNodes>
          <leafValues>
            -6.3716310262680054e-01 3.4422680735588074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -1.7108455300331116e-02</internalNodes>
          <leafValues>
            -8.8858449459075928e-01 2.0975559949874878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 4.4046398252248764e-03</internalNodes>
          <leafValues>
            -7.6574093103408813e-01 1.9153177738189697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 1.7623715102672577e-03</internalNodes>
          <leafValues>
            -7.5864285230636597e-01 1.8775562942028046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 5.4507527238456532e-05</internalNodes>
          <leafValues>
            -7.3220789432525635e-01 1.8755951523780823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -1.1268006637692451e-02</internalNodes>
          <leafValues>
            -9.4345581531524658e-01 1.4785294234752655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 6.4216822385787964e-02</internalNodes>
          <leafValues>
            -9.7411239147186279e-01 1.4747613668441772e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          4 0 14 4 -1.</_>
        <_>
          4 2 14 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 20 15 -1.</_>
        <_>
          5 3 10 15 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 17 13 2 -1.</_>
        <_>
          4 18 13 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 12 4 8 -1.</_>
        <_>
          2 12 2 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 14 20 -1.</_>
        <_>
          6 5 14 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 9 2 11 -1.</_>
        <_>
          18 9 1 11 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 17 16 2 -1.</_>
        <_>
          4 18 16 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 2 17 -1.</_>
        <_>
          2 0 1 17 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 18 8 -1.</_>
        <_>
          0 4 18 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 18 3 -1.</_>
        <_>
          7 1 6 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 17 17 2 -1.</_>
        <_>
          0 18 17 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 19 18 -1.</_>
        <_>
          0 6 19 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 4 16 -1.</_>
        <_>
          2 1 2 16 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 17 6 1 -1.</_>
        <_>
          15 17 3 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 1 7 3 -1.</_>
        <_>
          8 2 7 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          15 1 4 9 -1.</_>
        <_>
          17 1 2 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 4 17 16 -1.</_>
        <_>
          1 8 17 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 17 4 3 -1.</_>
        <_>
          6 17 2 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 6 6 12 -1.</_>
        <_>
          2 6 2 12 3.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 18 12 -1.</_>
        <_>
          2 3 18 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 13 8 7 -1.</_>
        <_>
          8 13 4 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 0 2 17 -1.</_>
        <_>
          19 0 1 17 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 16 10 -1.</_>
        <_>
          6 0 8 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 7 20 -1.</_>
        <_>
          0 5 7 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 10 2 2 -1.</_>
        <_>
          19 10 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 3 15 8 -1.</_>
        <_>
          3 5 15 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 0 2 2 -1.</_>
        <_>
          9 1 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 1 2 6 -1.</_>
        <_>
          3 1 1 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 5 4 12 -1.</_>
        <_>
          16 8 4 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 16 9 3 -1.</_>
        <_>
          5 17 9 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 12 2 4 -1.</_>
        <_>
          2 12 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 15 15 -1.</_>
        <_>
          4 5 15 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 7 19 12 -1.</_>
        <_>
          1 10 19 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 12 10 -1.</_>
        <_>
          7 0 6 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 0 2 7 -1.</_>
        <_>
          17 0 1 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 12 4 4 -1.</_>
        <_>
          0 14 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 5 8 -1.</_>
        <_>
          6 2 5 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          13 17 6 1 -1.</_>
        <_>
          16 17 3 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 5 20 4 -1.</_>
        <_>
          0 7 20 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 14 19 2 -1.</_>
        <_>
          0 15 19 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 14 7 6 -1.</_>
        <_>
          6 16 7 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 3 5 8 -1.</_>
        <_>
          8 7 5 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 15 6 -1.</_>
        <_>
          9 0 5 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 20 6 -1.</_>
        <_>
          5 0 10 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 16 6 -1.</_>
        <_>
          2 3 16 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 13 2 2 -1.</_>
        <_>
          18 13 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 15 1 4 -1.</_>
        <_>
          5 17 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 8 3 4 -1.</_>
        <_>
          11 10 3 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 8 16 8 -1.</_>
        <_>
          2 10 16 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 17 4 2 -1.</_>
        <_>
          4 17 2 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 3 1 2 -1.</_>
        <_>
          3 4 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 15 2 -1.</_>
        <_>
          1 2 15 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 1 2 18 -1.</_>
        <_>
          18 1 1 18 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 12 2 2 -1.</_>
        <_>
          2 12 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 9 4 4 -1.</_>
        <_>
          6 11 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 10 9 9 -1.</_>
        <_>
          10 10 3 9 3.</_></rects></_>
    <_>
      <rects>
        <_>
          5 4 5 8 -1.</_>
        <_>
          5 8 5 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 6 6 -1.</_>
        <_>
          0 5 6 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 12 13 6 -1.</_>
        <_>
          2 14 13 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          15 7 5 9 -1.</_>
        <_>
          15 10 5 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 2 3 8 -1.</_>
        <_>
          9 6 3 4 2.</_></rects></_></features></cascade>
</opencv_storage>
