<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>12</height>
  <width>36</width>
  <stageParams>
    <boostType>GAB</boostType>
    <maxDepth>1</maxDepth></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>CORE</mode></featureParams>
  <stageNum>15</stageNum>
  <stages>
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.8552352190017700e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 4.7394279390573502e-03</internalNodes>
          <leafValues>
            -5.0965523719787598e-01 6.3748914003372192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -1.6329932212829590e-01</internalNodes>
          <leafValues>
            9.0189975500106812e-01 -2.9449483752250671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 7.5636953115463257e-02</internalNodes>
          <leafValues>
            -3.1232488155364990e-01 8.8373005390167236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -4.7056078910827637e-03</internalNodes>
          <leafValues>
            9.3796491622924805e-01 -1.2962540984153748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 1.0739383101463318e-01</internalNodes>
          <leafValues>
            -3.8633117079734802e-01 7.5689244270324707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -3.8198847323656082e-03</internalNodes>
          <leafValues>
            4.3139892816543579e-01 -5.0604957342147827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -2.8555703163146973e-01</internalNodes>
          <leafValues>
            6.0793322324752808e-01 -2.9270666837692261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 5.1704463548958302e-03</internalNodes>
          <leafValues>
            -2.1843264997005463e-01 8.7600332498550415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.4869201928377151e-02</internalNodes>
          <leafValues>
            -1.5375848114490509e-01 7.8287678956985474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -7.3450254276394844e-03</internalNodes>
          <leafValues>
            8.1566154956817627e-01 -1.5918637812137604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.4120883308351040e-02</internalNodes>
          <leafValues>
            6.4097559452056885e-01 -1.9461800158023834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 1.7402149969711900e-03</internalNodes>
          <leafValues>
            -2.6358500123023987e-01 6.1751544475555420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -1.5886092558503151e-02</internalNodes>
          <leafValues>
            7.5907868146896362e-01 -1.5115992724895477e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.6462565660476685e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 13 -1.6331174969673157e-01</internalNodes>
          <leafValues>
            9.1163921356201172e-01 -2.6914370059967041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 1.0177165269851685e-01</internalNodes>
          <leafValues>
            -3.4843066334724426e-01 8.9263910055160522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 8.2695186138153076e-03</internalNodes>
          <leafValues>
            -1.4177642762660980e-01 9.1802120208740234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -3.9407256990671158e-03</internalNodes>
          <leafValues>
            9.2190599441528320e-01 -2.5425648689270020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -7.8722601756453514e-03</internalNodes>
          <leafValues>
            8.5410988330841064e-01 -1.3655976951122284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 4.7467593103647232e-03</internalNodes>
          <leafValues>
            -1.8601481616497040e-01 8.0330467224121094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -1.2142343074083328e-01</internalNodes>
          <leafValues>
            7.5941026210784912e-01 -1.8035781383514404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 3.4162956289947033e-03</internalNodes>
          <leafValues>
            -2.1002978086471558e-01 7.2376352548599243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 1.6640777885913849e-01</internalNodes>
          <leafValues>
            2.1105119585990906e-01 -7.6347464323043823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -7.1340827271342278e-03</internalNodes>
          <leafValues>
            7.4791443347930908e-01 -2.1828074753284454e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 2.5376908481121063e-02</internalNodes>
          <leafValues>
            -1.3873848319053650e-01 7.2224730253219604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 2.0158628467470407e-04</internalNodes>
          <leafValues>
            2.5788703560829163e-01 -4.6384260058403015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 1.0837161913514137e-02</internalNodes>
          <leafValues>
            -2.1654072403907776e-01 5.4341447353363037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -2.6628416962921619e-03</internalNodes>
          <leafValues>
            3.6188668012619019e-01 -3.4834372997283936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 6.8058841861784458e-03</internalNodes>
          <leafValues>
            -2.2707244753837585e-01 5.3327935934066772e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.8618117570877075e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 -1.0464085638523102e-01</internalNodes>
          <leafValues>
            -9.1566681861877441e-01 2.3721392452716827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -5.7247316837310791e-01</internalNodes>
          <leafValues>
            8.6071777343750000e-01 -2.6159611344337463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -2.8036184608936310e-02</internalNodes>
          <leafValues>
            8.4840738773345947e-01 -2.9402920603752136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -2.5559139251708984e-01</internalNodes>
          <leafValues>
            7.7503073215484619e-01 -1.4798520505428314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 5.2017956972122192e-02</internalNodes>
          <leafValues>
            -2.5754767656326294e-01 6.3582348823547363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 6.1562314629554749e-02</internalNodes>
          <leafValues>
            -1.7566116154193878e-01 6.8719673156738281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 1.2562787160277367e-02</internalNodes>
          <leafValues>
            -2.3364284634590149e-01 6.9040668010711670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -6.5012124832719564e-04</internalNodes>
          <leafValues>
            4.0052267909049988e-01 -2.6493230462074280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -1.1220246553421021e-01</internalNodes>
          <leafValues>
            5.3581172227859497e-01 -1.9042302668094635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -2.6919353008270264e-01</internalNodes>
          <leafValues>
            4.3850445747375488e-01 -3.3107990026473999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 6.7146152257919312e-02</internalNodes>
          <leafValues>
            -2.4658110737800598e-01 4.9501726031303406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -7.4861049652099609e-03</internalNodes>
          <leafValues>
            7.3153394460678101e-01 -1.3952843844890594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -1.3617628253996372e-02</internalNodes>
          <leafValues>
            5.1821380853652954e-01 -2.0551560819149017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -4.7101518139243126e-03</internalNodes>
          <leafValues>
            4.4932761788368225e-01 -2.6062113046646118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -1.7844600370153785e-04</internalNodes>
          <leafValues>
            -6.1600071191787720e-01 1.6467534005641937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 1.6713654622435570e-04</internalNodes>
          <leafValues>
            1.2455818057060242e-01 -7.1264451742172241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1.8978102889377624e-04</internalNodes>
          <leafValues>
            1.4248204231262207e-01 -5.9108501672744751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -1.8814991926774383e-04</internalNodes>
          <leafValues>
            -5.6374138593673706e-01 1.5175108611583710e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.9059358835220337e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 39 1.3687864411622286e-03</internalNodes>
          <leafValues>
            -4.3390110135078430e-01 4.1195890307426453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 1.2921176850795746e-02</internalNodes>
          <leafValues>
            -1.9704085588455200e-01 8.1201374530792236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 4.3515416979789734e-01</internalNodes>
          <leafValues>
            -2.0798884332180023e-01 8.2986736297607422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -3.8229045271873474e-01</internalNodes>
          <leafValues>
            7.1641141176223755e-01 -1.7363463342189789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 2.9324792325496674e-02</internalNodes>
          <leafValues>
            -1.4724870026111603e-01 7.6196652650833130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 2.2471630573272705e-01</internalNodes>
          <leafValues>
            -1.8941599130630493e-01 5.3447556495666504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -3.1418716907501221e-01</internalNodes>
          <leafValues>
            4.9743455648422241e-01 -2.5064888596534729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.4234887063503265e-01</internalNodes>
          <leafValues>
            5.6203359365463257e-01 -1.9148106873035431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -2.3519814014434814e-02</internalNodes>
          <leafValues>
            6.2882214784622192e-01 -1.6604609787464142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -3.2432518899440765e-02</internalNodes>
          <leafValues>
            6.5333926677703857e-01 -1.4155800640583038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.9862044136971235e-03</internalNodes>
          <leafValues>
            3.3771184086799622e-01 -3.8897863030433655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.4636093750596046e-02</internalNodes>
          <leafValues>
            5.0049841403961182e-01 -1.8876810371875763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.8998654559254646e-04</internalNodes>
          <leafValues>
            -5.4094833135604858e-01 1.8181887269020081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -3.0327278375625610e-01</internalNodes>
          <leafValues>
            6.2648773193359375e-01 -1.6700674593448639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -2.8784740716218948e-03</internalNodes>
          <leafValues>
            6.7997312545776367e-01 -1.2805303931236267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 1.5364540740847588e-03</internalNodes>
          <leafValues>
            -1.4650435745716095e-01 5.0953859090805054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 2.2333340719342232e-02</internalNodes>
          <leafValues>
            -1.3354314863681793e-01 5.8809125423431396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 1.3164352625608444e-02</internalNodes>
          <leafValues>
            -1.8588756024837494e-01 4.2032143473625183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 5.2433270029723644e-03</internalNodes>
          <leafValues>
            -1.4449129998683929e-01 6.3505601882934570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -1.8430895579513162e-04</internalNodes>
          <leafValues>
            -4.1420057415962219e-01 1.9840289652347565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -6.2914323061704636e-03</internalNodes>
          <leafValues>
            3.3303359150886536e-01 -2.7808296680450439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 2.4359254166483879e-02</internalNodes>
          <leafValues>
            1.1591528356075287e-01 -7.6711744070053101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -1.5800163149833679e-02</internalNodes>
          <leafValues>
            -7.2408509254455566e-01 9.6048109233379364e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.6171386241912842e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 57 -1.6267141327261925e-03</internalNodes>
          <leafValues>
            -6.8455362319946289e-01 2.9838550090789795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 2.8017219156026840e-03</internalNodes>
          <leafValues>
            -4.3821364641189575e-01 3.8914003968238831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 3.6974376998841763e-03</internalNodes>
          <leafValues>
            -2.0339141786098480e-01 7.1701145172119141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 1.0950025171041489e-02</internalNodes>
          <leafValues>
            -2.4811410903930664e-01 6.9776326417922974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 1.8260867800563574e-03</internalNodes>
          <leafValues>
            -1.8503369390964508e-01 5.7616484165191650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -4.2879158258438110e-01</internalNodes>
          <leafValues>
            4.6341556310653687e-01 -2.7564436197280884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 4.9671763554215431e-04</internalNodes>
          <leafValues>
            2.7079910039901733e-01 -4.7805258631706238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -1.7189424484968185e-02</internalNodes>
          <leafValues>
            6.5161359310150146e-01 -1.7826661467552185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 2.2373176179826260e-03</internalNodes>
          <leafValues>
            -2.1381518244743347e-01 4.9855932593345642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -3.0354887247085571e-01</internalNodes>
          <leafValues>
            6.0523855686187744e-01 -1.4521075785160065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.6553416848182678e-01</internalNodes>
          <leafValues>
            -2.4187079071998596e-01 4.4086742401123047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -1.7134346067905426e-02</internalNodes>
          <leafValues>
            -8.2296282052993774e-01 1.3467775285243988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 2.4006824940443039e-02</internalNodes>
          <leafValues>
            1.0026600211858749e-01 -8.0380839109420776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 8.3548063412308693e-03</internalNodes>
          <leafValues>
            1.0856059193611145e-01 -6.8887770175933838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 3.8126278668642044e-03</internalNodes>
          <leafValues>
            -1.7936079204082489e-01 4.5376345515251160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -1.6982274246402085e-04</internalNodes>
          <leafValues>
            -4.4081270694732666e-01 1.9799593091011047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -1.4770385622978210e-01</internalNodes>
          <leafValues>
            -7.5529509782791138e-01 9.7846195101737976e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -7.4340112041682005e-04</internalNodes>
          <leafValues>
            -5.3563487529754639e-01 1.5241914987564087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.5062619058880955e-04</internalNodes>
          <leafValues>
            1.8880023062229156e-01 -4.2934823036193848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 2.3624459281563759e-03</internalNodes>
          <leafValues>
            -2.4273025989532471e-01 2.9737734794616699e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-2.0103731155395508e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 49 3.2355012372136116e-03</internalNodes>
          <leafValues>
            -2.1155831217765808e-01 7.0941007137298584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.6591988503932953e-02</internalNodes>
          <leafValues>
            8.3006030321121216e-01 -2.5523731112480164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -9.4544433522969484e-04</internalNodes>
          <leafValues>
            4.1732823848724365e-01 -2.9838892817497253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.2494477033615112e-01</internalNodes>
          <leafValues>
            -1.9477130472660065e-01 6.3964521884918213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 1.6432525217533112e-01</internalNodes>
          <leafValues>
            -2.5027742981910706e-01 5.2404373884201050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -5.7041589170694351e-02</internalNodes>
          <leafValues>
            5.7249355316162109e-01 -1.9511821866035461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 6.1362903565168381e-02</internalNodes>
          <leafValues>
            -1.6431429982185364e-01 6.8842101097106934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -1.1055410839617252e-02</internalNodes>
          <leafValues>
            5.7434660196304321e-01 -1.7954158782958984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -4.5915696769952774e-02</internalNodes>
          <leafValues>
            8.0153959989547729e-01 -1.0594336688518524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 5.2267413586378098e-02</internalNodes>
          <leafValues>
            1.2531957030296326e-01 -7.4709331989288330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 1.7025876150000840e-04</internalNodes>
          <leafValues>
            1.2814810872077942e-01 -5.1434487104415894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -9.0895220637321472e-02</internalNodes>
          <leafValues>
            3.8574734330177307e-01 -1.8846365809440613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -2.5676029920578003e-01</internalNodes>
          <leafValues>
            3.5041433572769165e-01 -2.3706506192684174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 7.8528754413127899e-02</internalNodes>
          <leafValues>
            -2.2349455952644348e-01 3.8819092512130737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 2.0342182368040085e-02</internalNodes>
          <leafValues>
            -1.7061789333820343e-01 4.6208205819129944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -3.4688548184931278e-03</internalNodes>
          <leafValues>
            2.1187895536422729e-01 -3.8727271556854248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -2.3798111826181412e-02</internalNodes>
          <leafValues>
            -5.6233519315719604e-01 1.2753336131572723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.4835127512924373e-04</internalNodes>
          <leafValues>
            1.3093139231204987e-01 -4.9829605221748352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -1.6799943114165217e-04</internalNodes>
          <leafValues>
            -5.4112499952316284e-01 1.4135347306728363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.6345016658306122e-02</internalNodes>
          <leafValues>
            5.6581199169158936e-01 -1.2164685130119324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 2.2796695120632648e-03</internalNodes>
          <leafValues>
            -1.8661610782146454e-01 4.0939304232597351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 1.0941774817183614e-03</internalNodes>
          <leafValues>
            -2.0895010232925415e-01 3.8473156094551086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -1.7461790412198752e-04</internalNodes>
          <leafValues>
            -5.0328373908996582e-01 1.5219755470752716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 3.1461028847843409e-03</internalNodes>
          <leafValues>
            -1.7441615462303162e-01 3.8137546181678772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -1.1781530920416117e-03</internalNodes>
          <leafValues>
            5.5814099311828613e-01 -1.3886533677577972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -3.6470249295234680e-02</internalNodes>
          <leafValues>
            6.3405382633209229e-01 -1.3408717513084412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 6.7637823522090912e-03</internalNodes>
          <leafValues>
            -1.5311433374881744e-01 4.2267316579818726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.9299138337373734e-02</internalNodes>
          <leafValues>
            -8.1175750494003296e-01 8.5421979427337646e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 1.7428398132324219e-04</internalNodes>
          <leafValues>
            1.4500528573989868e-01 -3.9566212892532349e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.6097030639648438e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 98 -2.8004722669720650e-02</internalNodes>
          <leafValues>
            8.1964313983917236e-01 -2.2507889568805695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -5.2235368639230728e-03</internalNodes>
          <leafValues>
            7.9211455583572388e-01 -2.7088811993598938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -2.0617170631885529e-01</internalNodes>
          <leafValues>
            7.0451474189758301e-01 -1.5267752110958099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 2.7625299990177155e-02</internalNodes>
          <leafValues>
            -1.8227054178714752e-01 6.0964721441268921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -2.7937102131545544e-03</internalNodes>
          <leafValues>
            6.4892858266830444e-01 -1.6794812679290771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 1.4837929047644138e-02</internalNodes>
          <leafValues>
            -2.4236866831779480e-01 4.6024939417839050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 3.5212023067288101e-04</internalNodes>
          <leafValues>
            -2.5884369015693665e-01 4.1342714428901672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -1.8417174578644335e-04</internalNodes>
          <leafValues>
            -5.3680181503295898e-01 1.8662448227405548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 7.9258950427174568e-03</internalNodes>
          <leafValues>
            1.1220428347587585e-01 -7.5100731849670410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 7.5596896931529045e-04</internalNodes>
          <leafValues>
            1.1961594223976135e-01 -6.0550272464752197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -3.6701776087284088e-02</internalNodes>
          <leafValues>
            -5.0230741500854492e-01 1.3135929405689240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -3.1864829361438751e-02</internalNodes>
          <leafValues>
            4.0899795293807983e-01 -2.0142115652561188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -3.3062972943298519e-04</internalNodes>
          <leafValues>
            3.6319473385810852e-01 -2.2432722151279449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -3.4574428573250771e-03</internalNodes>
          <leafValues>
            5.4686897993087769e-01 -1.3720317184925079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -1.2364485301077366e-02</internalNodes>
          <leafValues>
            4.6917271614074707e-01 -1.8167239427566528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -3.5287400241941214e-03</internalNodes>
          <leafValues>
            2.1377131342887878e-01 -3.9611896872520447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -8.7972460314631462e-03</internalNodes>
          <leafValues>
            4.3805578351020813e-01 -1.6887006163597107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -1.1568119749426842e-02</internalNodes>
          <leafValues>
            5.5466753244400024e-01 -1.4374119043350220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 2.1755753550678492e-03</internalNodes>
          <leafValues>
            -1.4023454487323761e-01 5.1468259096145630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 1.5964981867000461e-04</internalNodes>
          <leafValues>
            1.6449239850044250e-01 -4.9128514528274536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 2.1115322597324848e-03</internalNodes>
          <leafValues>
            -2.6699775457382202e-01 2.9737222194671631e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.7591403722763062e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 40 1.2163944542407990e-02</internalNodes>
          <leafValues>
            -1.9915436208248138e-01 7.4763858318328857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 6.1290246248245239e-01</internalNodes>
          <leafValues>
            -2.0204611122608185e-01 8.6617457866668701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -1.3830987736582756e-03</internalNodes>
          <leafValues>
            4.1010433435440063e-01 -2.4008217453956604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -2.6436247862875462e-03</internalNodes>
          <leafValues>
            6.0667896270751953e-01 -1.5865553915500641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 1.8756074830889702e-02</internalNodes>
          <leafValues>
            -2.8071495890617371e-01 5.5490571260452271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 8.4457742050290108e-03</internalNodes>
          <leafValues>
            -1.8402063846588135e-01 4.8045161366462708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -3.0646744370460510e-01</internalNodes>
          <leafValues>
            5.5075091123580933e-01 -1.7791290581226349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 4.5884680002927780e-02</internalNodes>
          <leafValues>
            -1.9105596840381622e-01 4.2872658371925354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 1.3673257082700729e-02</internalNodes>
          <leafValues>
            -1.4986090362071991e-01 5.3572398424148560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 1.7040243744850159e-01</internalNodes>
          <leafValues>
            1.3301777839660645e-01 -6.4022880792617798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -1.9942682236433029e-02</internalNodes>
          <leafValues>
            -5.2538758516311646e-01 1.1678320914506912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -6.4099417068064213e-04</internalNodes>
          <leafValues>
            2.7788621187210083e-01 -2.5983780622482300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 3.2531052827835083e-02</internalNodes>
          <leafValues>
            8.7183713912963867e-02 -7.3392897844314575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 2.2876319289207458e-01</internalNodes>
          <leafValues>
            5.7972636073827744e-02 -9.6451413631439209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -4.2437712545506656e-04</internalNodes>
          <leafValues>
            -5.5610603094100952e-01 9.7033180296421051e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -5.6887150276452303e-04</internalNodes>
          <leafValues>
            -5.4334253072738647e-01 9.6586868166923523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 1.0240864008665085e-02</internalNodes>
          <leafValues>
            8.5333354771137238e-02 -6.4862054586410522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.6374740516766906e-04</internalNodes>
          <leafValues>
            1.4588421583175659e-01 -3.9004796743392944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 8.0478552263230085e-04</internalNodes>
          <leafValues>
            1.1781012266874313e-01 -5.0940048694610596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -4.7216238453984261e-04</internalNodes>
          <leafValues>
            -4.4879531860351562e-01 1.6782969236373901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 7.9243361949920654e-02</internalNodes>
          <leafValues>
            1.4398588240146637e-01 -3.9719462394714355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 2.5122219324111938e-01</internalNodes>
          <leafValues>
            -1.4854858815670013e-01 4.4093999266624451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 1.2411420047283173e-01</internalNodes>
          <leafValues>
            -1.7796032130718231e-01 3.6165937781333923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -1.8631812185049057e-02</internalNodes>
          <leafValues>
            3.3711233735084534e-01 -2.0973926782608032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -8.6978531908243895e-04</internalNodes>
          <leafValues>
            3.0941331386566162e-01 -1.8900755047798157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 2.4591328576207161e-02</internalNodes>
          <leafValues>
            -1.5266597270965576e-01 4.0036955475807190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -1.0847856290638447e-02</internalNodes>
          <leafValues>
            5.9899920225143433e-01 -1.0589432716369629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -1.5898153651505709e-03</internalNodes>
          <leafValues>
            5.1012694835662842e-01 -1.2565849721431732e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.7357146739959717e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 5.5622495710849762e-03</internalNodes>
          <leafValues>
            -3.9738234877586365e-01 3.6512073874473572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -1.9425845146179199e-01</internalNodes>
          <leafValues>
            6.4590042829513550e-01 -2.1081835031509399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -3.1112615019083023e-02</internalNodes>
          <leafValues>
            7.1153873205184937e-01 -2.0848146080970764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 1.0774474591016769e-02</internalNodes>
          <leafValues>
            -1.5488819777965546e-01 7.3382461071014404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -6.8684360012412071e-03</internalNodes>
          <leafValues>
            6.8886798620223999e-01 -1.4429630339145660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 1.8025025725364685e-02</internalNodes>
          <leafValues>
            1.4162705838680267e-01 -7.0332050323486328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 2.2060696780681610e-01</internalNodes>
          <leafValues>
            -1.8332792818546295e-01 4.8822879791259766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.2768706679344177e-01</internalNodes>
          <leafValues>
            -2.3395325243473053e-01 4.4144329428672791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 4.8822902143001556e-02</internalNodes>
          <leafValues>
            -1.8327893316745758e-01 3.8077861070632935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -3.5130620002746582e-02</internalNodes>
          <leafValues>
            5.9073567390441895e-01 -1.3581325113773346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 1.8593607819639146e-04</internalNodes>
          <leafValues>
            1.6983780264854431e-01 -4.1489231586456299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.9095858442597091e-04</internalNodes>
          <leafValues>
            -5.8044105768203735e-01 1.5743486583232880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -3.2478454522788525e-03</internalNodes>
          <leafValues>
            1.8629367649555206e-01 -4.1371217370033264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 2.3641707375645638e-03</internalNodes>
          <leafValues>
            -2.0362202823162079e-01 3.1549024581909180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -4.2765839025378227e-03</internalNodes>
          <leafValues>
            3.8331672549247742e-01 -1.2959724664688110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 3.4501831978559494e-02</internalNodes>
          <leafValues>
            -1.1289677023887634e-01 4.5507967472076416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -2.0055159926414490e-02</internalNodes>
          <leafValues>
            5.3909468650817871e-01 -1.2771216034889221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -3.4037459641695023e-02</internalNodes>
          <leafValues>
            4.8039245605468750e-01 -1.0316697508096695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 7.8206006437540054e-03</internalNodes>
          <leafValues>
            -1.6392108798027039e-01 4.3330359458923340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -2.3311083205044270e-03</internalNodes>
          <leafValues>
            4.2347887158393860e-01 -1.2143142521381378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -8.0319657921791077e-02</internalNodes>
          <leafValues>
            -6.4283257722854614e-01 1.0467007756233215e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 1.2733161449432373e-01</internalNodes>
          <leafValues>
            7.0797607302665710e-02 -7.1188122034072876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -5.4519250988960266e-02</internalNodes>
          <leafValues>
            4.5810583233833313e-01 -1.3910199701786041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -7.0933910319581628e-04</internalNodes>
          <leafValues>
            -3.5617434978485107e-01 1.9138725101947784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 4.3332315981388092e-03</internalNodes>
          <leafValues>
            -1.4440648257732391e-01 4.2168974876403809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -1.6342147137038410e-04</internalNodes>
          <leafValues>
            -5.5734366178512573e-01 1.0158390551805496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 1.1184378527104855e-03</internalNodes>
          <leafValues>
            -2.0378671586513519e-01 2.5693470239639282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -6.0926997102797031e-03</internalNodes>
          <leafValues>
            5.0524801015853882e-01 -1.2237089127302170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 1.4896379434503615e-04</internalNodes>
          <leafValues>
            1.6771124303340912e-01 -3.6254292726516724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -1.4925436698831618e-04</internalNodes>
          <leafValues>
            -3.3919066190719604e-01 2.0733575522899628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -3.0326080322265625e-01</internalNodes>
          <leafValues>
            4.9876189231872559e-01 -1.2382793426513672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 1.5242799418047071e-04</internalNodes>
          <leafValues>
            1.6594883799552917e-01 -4.0481218695640564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -9.2484224587678909e-03</internalNodes>
          <leafValues>
            5.0486397743225098e-01 -1.2401628494262695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -1.0606411844491959e-02</internalNodes>
          <leafValues>
            4.3641486763954163e-01 -1.3201616704463959e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.7618452310562134e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 120 1.4700752217322588e-03</internalNodes>
          <leafValues>
            -3.5633626580238342e-01 3.7417656183242798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 4.2793646454811096e-02</internalNodes>
          <leafValues>
            -1.6633778810501099e-01 6.5855205059051514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 9.2363329604268074e-03</internalNodes>
          <leafValues>
            -2.3000271618366241e-01 6.7617100477218628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -1.9093047012574971e-04</internalNodes>
          <leafValues>
            -6.5262216329574585e-01 1.6780480742454529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1.8217943608760834e-02</internalNodes>
          <leafValues>
            1.0805751383304596e-01 -7.3766738176345825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 3.1331919133663177e-02</internalNodes>
          <leafValues>
            -1.9594076275825500e-01 5.2354991436004639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -3.6600999534130096e-02</internalNodes>
          <leafValues>
            6.6522657871246338e-01 -1.5764567255973816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 1.6269856691360474e-01</internalNodes>
          <leafValues>
            -9.8328873515129089e-02 6.1096030473709106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -5.7394234463572502e-03</internalNodes>
          <leafValues>
            3.7281966209411621e-01 -2.1802766621112823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -1.9973394274711609e-01</internalNodes>
          <leafValues>
            4.5657533407211304e-01 -2.1523678302764893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -9.6365797799080610e-04</internalNodes>
          <leafValues>
            3.7720882892608643e-01 -2.4552847445011139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -4.6219888329505920e-01</internalNodes>
          <leafValues>
            6.3027018308639526e-01 -1.0790495574474335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 9.0588696300983429e-02</internalNodes>
          <leafValues>
            -1.8474213778972626e-01 4.3921372294425964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 7.5233675539493561e-02</internalNodes>
          <leafValues>
            -1.8073162436485291e-01 3.4257423877716064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 2.2702194750308990e-02</internalNodes>
          <leafValues>
            -1.6692392528057098e-01 3.6001139879226685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -1.6328823403455317e-04</internalNodes>
          <leafValues>
            -4.6974441409111023e-01 1.2481523305177689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 3.9484370499849319e-03</internalNodes>
          <leafValues>
            -1.5297529101371765e-01 4.1497766971588135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 1.4297428727149963e-01</internalNodes>
          <leafValues>
            6.1914727091789246e-02 -9.5182782411575317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 4.4264182448387146e-02</internalNodes>
          <leafValues>
            -1.3882611691951752e-01 5.0399851799011230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -4.1144218295812607e-02</internalNodes>
          <leafValues>
            4.8693189024925232e-01 -1.0489784926176071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -1.1284835636615753e-02</internalNodes>
          <leafValues>
            -6.7842054367065430e-01 8.9867144823074341e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -1.4294269494712353e-03</internalNodes>
          <leafValues>
            2.3768492043018341e-01 -1.9831526279449463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 4.2073752731084824e-02</internalNodes>
          <leafValues>
            5.8270391076803207e-02 -9.3104553222656250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 1.6468690591864288e-04</internalNodes>
          <leafValues>
            7.3987677693367004e-02 -5.5311697721481323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 2.2877700626850128e-02</internalNodes>
          <leafValues>
            5.3642258048057556e-02 -7.1924805641174316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 6.4477068372070789e-04</internalNodes>
          <leafValues>
            -2.2886040806770325e-01 2.6278561353683472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -7.0025812601670623e-04</internalNodes>
          <leafValues>
            -3.4182205796241760e-01 1.4485339820384979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -2.4488060735166073e-03</internalNodes>
          <leafValues>
            3.6420774459838867e-01 -1.5771387517452240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 4.2668264359235764e-03</internalNodes>
          <leafValues>
            -1.5556113421916962e-01 2.9321673512458801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 5.8625137899070978e-04</internalNodes>
          <leafValues>
            -1.8543459475040436e-01 3.0747988820075989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -5.2776455413550138e-04</internalNodes>
          <leafValues>
            -3.9802572131156921e-01 1.4153109490871429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.0010953992605209e-02</internalNodes>
          <leafValues>
            -5.4172265529632568e-01 9.2285282909870148e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.6403719186782837e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 31 -9.6497742924839258e-04</internalNodes>
          <leafValues>
            3.7824830412864685e-01 -3.7946572899818420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -9.2124208807945251e-02</internalNodes>
          <leafValues>
            6.7276281118392944e-01 -1.5117873251438141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 7.2941678762435913e-01</internalNodes>
          <leafValues>
            -1.3131141662597656e-01 8.3088964223861694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -3.6663264036178589e-01</internalNodes>
          <leafValues>
            5.6918263435363770e-01 -1.2470957636833191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 7.4672070331871510e-03</internalNodes>
          <leafValues>
            -1.5667337179183960e-01 5.7971900701522827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -1.4758108183741570e-02</internalNodes>
          <leafValues>
            -7.0493608713150024e-01 1.2518028914928436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -7.4389250949025154e-03</internalNodes>
          <leafValues>
            5.7404232025146484e-01 -1.4401988685131073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 3.0149534344673157e-02</internalNodes>
          <leafValues>
            -1.7945632338523865e-01 4.3932795524597168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -7.8135401010513306e-02</internalNodes>
          <leafValues>
            4.3222269415855408e-01 -1.7567576467990875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 4.0692351758480072e-02</internalNodes>
          <leafValues>
            -1.3478195667266846e-01 5.5114752054214478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 4.0872050449252129e-03</internalNodes>
          <leafValues>
            -1.1325207352638245e-01 5.4576468467712402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 8.6628290591761470e-04</internalNodes>
          <leafValues>
            -1.4913296699523926e-01 3.8933363556861877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 8.8862879201769829e-03</internalNodes>
          <leafValues>
            1.1313404142856598e-01 -6.5689957141876221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -3.7671620957553387e-03</internalNodes>
          <leafValues>
            2.4047626554965973e-01 -2.5021472573280334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 1.8426862079650164e-03</internalNodes>
          <leafValues>
            -1.7471826076507568e-01 3.3665961027145386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -1.9055220484733582e-01</internalNodes>
          <leafValues>
            3.4824350476264954e-01 -2.0653823018074036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -7.2022922337055206e-02</internalNodes>
          <leafValues>
            6.6319626569747925e-01 -9.9362678825855255e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 1.9982926547527313e-02</internalNodes>
          <leafValues>
            9.3970939517021179e-02 -6.9039195775985718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -1.5853175427764654e-03</internalNodes>
          <leafValues>
            2.4217753112316132e-01 -2.1987821161746979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 1.0713305091485381e-03</internalNodes>
          <leafValues>
            9.9091812968254089e-02 -5.2580869197845459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 1.2693421915173531e-02</internalNodes>
          <leafValues>
            -1.4110659062862396e-01 3.9286476373672485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -1.4376358012668788e-04</internalNodes>
          <leafValues>
            -2.9798066616058350e-01 2.0312391221523285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -5.2839762065559626e-04</internalNodes>
          <leafValues>
            -4.0865612030029297e-01 1.3312022387981415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -1.2952175457030535e-03</internalNodes>
          <leafValues>
            2.8713300824165344e-01 -1.8789923191070557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -2.6775952428579330e-03</internalNodes>
          <leafValues>
            4.4177341461181641e-01 -1.2128751724958420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -2.7579303830862045e-02</internalNodes>
          <leafValues>
            3.4334799647331238e-01 -1.7989897727966309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 1.1656658351421356e-01</internalNodes>
          <leafValues>
            1.3961912691593170e-01 -3.9031556248664856e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 1.5509771183133125e-02</internalNodes>
          <leafValues>
            -1.9459927082061768e-01 2.8768351674079895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -1.8596708774566650e-01</internalNodes>
          <leafValues>
            6.2756198644638062e-01 -1.0168287158012390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -1.8880452262237668e-04</internalNodes>
          <leafValues>
            -3.8905796408653259e-01 1.5751741826534271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 1.2013703584671021e-02</internalNodes>
          <leafValues>
            7.6392099261283875e-02 -6.8018430471420288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -3.7044100463390350e-02</internalNodes>
          <leafValues>
            -8.4464460611343384e-01 4.7383513301610947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 1.3974308967590332e-02</internalNodes>
          <leafValues>
            -8.5920102894306183e-02 6.0056376457214355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 2.7495289687067270e-03</internalNodes>
          <leafValues>
            -1.4932778477668762e-01 3.4237715601921082e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-1.4795812368392944e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 6.3109919428825378e-03</internalNodes>
          <leafValues>
            -3.5693567991256714e-01 3.1743609905242920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -3.2788805663585663e-02</internalNodes>
          <leafValues>
            5.6294983625411987e-01 -1.7779964208602905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 6.0060331597924232e-03</internalNodes>
          <leafValues>
            -2.2409093379974365e-01 6.0789191722869873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 9.1997906565666199e-03</internalNodes>
          <leafValues>
            1.3254512846469879e-01 -7.1379864215850830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 4.6197762712836266e-03</internalNodes>
          <leafValues>
            -1.5453332662582397e-01 5.6069147586822510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 2.0646456629037857e-02</internalNodes>
          <leafValues>
            -1.9860139489173889e-01 5.0960516929626465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -9.5043599605560303e-02</internalNodes>
          <leafValues>
            4.5123597979545593e-01 -2.2740942239761353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -2.3391824215650558e-02</internalNodes>
          <leafValues>
            6.9728004932403564e-01 -1.2492052465677261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 1.8879414710681885e-04</internalNodes>
          <leafValues>
            1.3995297253131866e-01 -4.5316550135612488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.3247762108221650e-03</internalNodes>
          <leafValues>
            -4.0636479854583740e-01 1.2629231810569763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 1.5874383097980171e-04</internalNodes>
          <leafValues>
            8.6250685155391693e-02 -5.4025715589523315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -1.8357408698648214e-03</internalNodes>
          <leafValues>
            2.9684379696846008e-01 -1.9067956507205963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -3.4347765147686005e-02</internalNodes>
          <leafValues>
            3.3801847696304321e-01 -1.4777025580406189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -2.2803388535976410e-02</internalNodes>
          <leafValues>
            4.8241910338401794e-01 -1.2362564355134964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -4.0590544231235981e-03</internalNodes>
          <leafValues>
            5.0600367784500122e-01 -9.0624406933784485e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 1.9416371360421181e-02</internalNodes>
          <leafValues>
            -1.1907467991113663e-01 4.1860514879226685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -6.3856452703475952e-02</internalNodes>
          <leafValues>
            5.0267708301544189e-01 -1.1997770518064499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -4.8709963448345661e-03</internalNodes>
          <leafValues>
            2.3525448143482208e-01 -2.0462767779827118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -3.7449818104505539e-02</internalNodes>
          <leafValues>
            3.1434941291809082e-01 -1.6668996214866638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -1.4108810573816299e-03</internalNodes>
          <leafValues>
            3.0593937635421753e-01 -1.9466657936573029e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 1.2774986214935780e-02</internalNodes>
          <leafValues>
            -1.0846357792615891e-01 4.2795762419700623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -1.4438623562455177e-02</internalNodes>
          <leafValues>
            4.0365236997604370e-01 -1.2353414297103882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -9.4948301557451487e-04</internalNodes>
          <leafValues>
            -4.9967929720878601e-01 1.0213986039161682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -1.6735922545194626e-02</internalNodes>
          <leafValues>
            -6.4284449815750122e-01 5.9722065925598145e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -5.3327530622482300e-03</internalNodes>
          <leafValues>
            3.3626782894134521e-01 -1.4616449177265167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -1.8986292707268149e-04</internalNodes>
          <leafValues>
            -3.7817972898483276e-01 1.2585069239139557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 1.7615580873098224e-04</internalNodes>
          <leafValues>
            1.2814193964004517e-01 -3.5142081975936890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 2.2582627832889557e-02</internalNodes>
          <leafValues>
            7.6666757464408875e-02 -5.5308246612548828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -6.3301151385530829e-04</internalNodes>
          <leafValues>
            2.0573234558105469e-01 -2.1760377287864685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -1.2565618380904198e-03</internalNodes>
          <leafValues>
            2.4407692253589630e-01 -2.1151621639728546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.6542381048202515e-01</internalNodes>
          <leafValues>
            -1.7005267739295959e-01 3.7367615103721619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 1.6273578512482345e-04</internalNodes>
          <leafValues>
            2.2316367924213409e-01 -2.8489890694618225e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 1.1183199286460876e-01</internalNodes>
          <leafValues>
            -8.2254640758037567e-02 5.4045814275741577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -1.5919259749352932e-04</internalNodes>
          <leafValues>
            -4.8895996809005737e-01 1.0083708167076111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 3.6721378564834595e-02</internalNodes>
          <leafValues>
            -1.1901962757110596e-01 3.8607588410377502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 1.9598331302404404e-02</internalNodes>
          <leafValues>
            -1.0582161694765091e-01 5.1324391365051270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -1.3429801166057587e-01</internalNodes>
          <leafValues>
            -7.0713406801223755e-01 8.1672213971614838e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -5.0911940634250641e-03</internalNodes>
          <leafValues>
            -3.5628628730773926e-01 1.3946692645549774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 6.0176348779350519e-04</internalNodes>
          <leafValues>
            -1.3873717188835144e-01 3.7618339061737061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 1.2649523094296455e-02</internalNodes>
          <leafValues>
            -1.0423412919044495e-01 4.4642639160156250e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.5449651479721069e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 31 -6.5019377507269382e-04</internalNodes>
          <leafValues>
            2.8742912411689758e-01 -3.8112974166870117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -3.2927603460848331e-03</internalNodes>
          <leafValues>
            -5.1373392343521118e-01 2.0037980377674103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 1.8296536291018128e-04</internalNodes>
          <leafValues>
            2.1279658377170563e-01 -4.1130292415618896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -5.3130844607949257e-03</internalNodes>
          <leafValues>
            4.7675606608390808e-01 -1.7318594455718994e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -6.3631892204284668e-01</internalNodes>
          <leafValues>
            7.9080438613891602e-01 -1.1260270327329636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -3.5191399510949850e-03</internalNodes>
          <leafValues>
            3.8641598820686340e-01 -1.4763255417346954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -1.1241832748055458e-02</internalNodes>
          <leafValues>
            5.2607071399688721e-01 -1.3307808339595795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -1.1058161966502666e-02</internalNodes>
          <leafValues>
            4.0494805574417114e-01 -1.4237907528877258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 3.2870344817638397e-02</internalNodes>
          <leafValues>
            -1.3672764599323273e-01 4.6010893583297729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -9.7444117069244385e-02</internalNodes>
          <leafValues>
            4.4393411278724670e-01 -1.6174477338790894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -3.8487192243337631e-02</internalNodes>
          <leafValues>
            5.1107794046401978e-01 -1.2003708630800247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 9.2231063172221184e-03</internalNodes>
          <leafValues>
            -1.6208882629871368e-01 4.2034804821014404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 8.1736780703067780e-02</internalNodes>
          <leafValues>
            -1.9279429316520691e-01 3.4603655338287354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 4.3394854292273521e-03</internalNodes>
          <leafValues>
            -1.7123897373676300e-01 3.6870887875556946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -1.8881458090618253e-03</internalNodes>
          <leafValues>
            4.2500129342079163e-01 -1.5087503194808960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 1.0563296265900135e-02</internalNodes>
          <leafValues>
            6.6051043570041656e-02 -9.0315777063369751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 1.5325194690376520e-03</internalNodes>
          <leafValues>
            -1.7140999436378479e-01 3.1653764843940735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 7.0267537375912070e-04</internalNodes>
          <leafValues>
            1.3759018480777740e-01 -4.1070094704627991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -8.7346144020557404e-02</internalNodes>
          <leafValues>
            4.4683924317359924e-01 -1.5641421079635620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -9.3198940157890320e-03</internalNodes>
          <leafValues>
            6.6036915779113770e-01 -6.9793328642845154e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 1.4823198318481445e-02</internalNodes>
          <leafValues>
            9.2542678117752075e-02 -6.0134297609329224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -7.1236860752105713e-01</internalNodes>
          <leafValues>
            7.2509402036666870e-01 -7.6722279191017151e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -2.9787059873342514e-02</internalNodes>
          <leafValues>
            3.6212217807769775e-01 -1.1969471722841263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 8.6376979015767574e-04</internalNodes>
          <leafValues>
            -2.0373541116714478e-01 2.9156187176704407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 1.9512791186571121e-02</internalNodes>
          <leafValues>
            1.6236226260662079e-01 -3.0044692754745483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 1.3295248150825500e-01</internalNodes>
          <leafValues>
            -1.1398091912269592e-01 3.8700485229492188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -1.2554939836263657e-02</internalNodes>
          <leafValues>
            4.0750154852867126e-01 -1.2300905585289001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 2.7553583495318890e-03</internalNodes>
          <leafValues>
            -1.3362282514572144e-01 3.1744417548179626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -3.3210823312401772e-03</internalNodes>
          <leafValues>
            2.3017422854900360e-01 -2.2102266550064087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 1.9000133033841848e-04</internalNodes>
          <leafValues>
            8.8077500462532043e-02 -6.0185188055038452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.8372404156252742e-04</internalNodes>
          <leafValues>
            -4.1816028952598572e-01 9.7392521798610687e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -3.9803108666092157e-04</internalNodes>
          <leafValues>
            2.4596579372882843e-01 -1.8164160847663879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 1.1449074372649193e-02</internalNodes>
          <leafValues>
            -1.9510264694690704e-01 2.9150289297103882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 3.4557441249489784e-03</internalNodes>
          <leafValues>
            -1.7296813428401947e-01 2.9040139913558960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 1.7981600016355515e-02</internalNodes>
          <leafValues>
            -5.4929438978433609e-02 8.3732521533966064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -4.7261800616979599e-02</internalNodes>
          <leafValues>
            -7.6404470205307007e-01 6.9344714283943176e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 1.5304400585591793e-04</internalNodes>
          <leafValues>
            7.4369415640830994e-02 -4.9814185500144958e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>39</maxWeakCount>
      <stageThreshold>-1.5714815855026245e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 170 1.1093914508819580e-03</internalNodes>
          <leafValues>
            -3.2365328073501587e-01 3.9433678984642029e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 4.7068417072296143e-02</internalNodes>
          <leafValues>
            -1.5362258255481720e-01 5.5450761318206787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -3.3966854214668274e-02</internalNodes>
          <leafValues>
            5.8490699529647827e-01 -2.1221582591533661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 1.7490245401859283e-02</internalNodes>
          <leafValues>
            -1.1691279709339142e-01 6.1201822757720947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -3.0300825834274292e-01</internalNodes>
          <leafValues>
            4.9047973752021790e-01 -1.8679052591323853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 1.8213428556919098e-02</internalNodes>
          <leafValues>
            1.1585009098052979e-01 -6.4801466464996338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -9.1187372803688049e-02</internalNodes>
          <leafValues>
            4.3269068002700806e-01 -1.9978570938110352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 3.2676570117473602e-02</internalNodes>
          <leafValues>
            -1.5288257598876953e-01 4.4355362653732300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -2.1346971392631531e-02</internalNodes>
          <leafValues>
            4.2945128679275513e-01 -1.2840496003627777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -2.3545767180621624e-03</internalNodes>
          <leafValues>
            5.2360218763351440e-01 -1.1782845109701157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 1.2180713564157486e-01</internalNodes>
          <leafValues>
            -7.6264955103397369e-02 6.2548005580902100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 2.1510934829711914e-01</internalNodes>
          <leafValues>
            -1.6132855415344238e-01 3.1901022791862488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 1.4915838837623596e-03</internalNodes>
          <leafValues>
            -1.0811842232942581e-01 5.5197376012802124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -2.3492414038628340e-03</internalNodes>
          <leafValues>
            1.5761148929595947e-01 -3.3705601096153259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -1.2226495891809464e-02</internalNodes>
          <leafValues>
            -5.5644661188125610e-01 8.7635986506938934e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -1.5921745216473937e-04</internalNodes>
          <leafValues>
            -3.6657768487930298e-01 1.2154215574264526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.4695184654556215e-04</internalNodes>
          <leafValues>
            1.8145219981670380e-01 -3.7276586890220642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -3.0915759271010756e-04</internalNodes>
          <leafValues>
            2.8160107135772705e-01 -1.6134583950042725e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 1.6345934709534049e-03</internalNodes>
          <leafValues>
            1.2944267690181732e-01 -3.6992126703262329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -1.0741940140724182e-01</internalNodes>
          <leafValues>
            -9.0376496315002441e-01 5.2212797105312347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 1.8364962306804955e-04</internalNodes>
          <leafValues>
            1.1072764545679092e-01 -3.6913162469863892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -2.4021033197641373e-02</internalNodes>
          <leafValues>
            5.2735847234725952e-01 -8.2342170178890228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 3.6100232973694801e-03</internalNodes>
          <leafValues>
            -8.6679920554161072e-02 4.5779433846473694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -6.9177232217043638e-04</internalNodes>
          <leafValues>
            2.8419438004493713e-01 -1.8745984137058258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.9080386846326292e-04</internalNodes>
          <leafValues>
            9.3285799026489258e-02 -4.5885881781578064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -1.5735359920654446e-04</internalNodes>
          <leafValues>
            -3.8713410496711731e-01 1.0792215913534164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -9.4330613501369953e-04</internalNodes>
          <leafValues>
            -3.0856123566627502e-01 1.3216933608055115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 4.9165810924023390e-04</internalNodes>
          <leafValues>
            1.1930944770574570e-01 -4.1875287890434265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 6.3609238713979721e-03</internalNodes>
          <leafValues>
            -1.6547983884811401e-01 2.8528401255607605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 1.2149536982178688e-02</internalNodes>
          <leafValues>
            -1.7726480960845947e-01 3.5637134313583374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 4.9294224008917809e-03</internalNodes>
          <leafValues>
            -1.2646634876728058e-01 3.6041617393493652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -1.2913651764392853e-01</internalNodes>
          <leafValues>
            5.6819969415664673e-01 -9.1240942478179932e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -8.0930779222398996e-04</internalNodes>
          <leafValues>
            2.5168630480766296e-01 -1.9509947299957275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 3.5387189127504826e-03</internalNodes>
          <leafValues>
            -1.2885452806949615e-01 3.5304728150367737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -1.1309038847684860e-02</internalNodes>
          <leafValues>
            5.4908484220504761e-01 -8.8276512920856476e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -8.2434434443712234e-04</internalNodes>
          <leafValues>
            2.7605018019676208e-01 -1.5402260422706604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 6.8524897098541260e-02</internalNodes>
          <leafValues>
            1.2828953564167023e-01 -3.4970748424530029e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 1.6556549817323685e-03</internalNodes>
          <leafValues>
            -1.9195175170898438e-01 2.4769935011863708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 2.9599602567031980e-04</internalNodes>
          <leafValues>
            -1.3528664410114288e-01 3.2957562804222107e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-1.4188476800918579e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 120 2.3235743865370750e-03</internalNodes>
          <leafValues>
            -2.9972019791603088e-01 3.4236204624176025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 2.4865765124559402e-02</internalNodes>
          <leafValues>
            -1.7136903107166290e-01 5.3243613243103027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 2.4117879569530487e-02</internalNodes>
          <leafValues>
            -2.2194968163967133e-01 6.2530535459518433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 9.9208857864141464e-03</internalNodes>
          <leafValues>
            1.2745963037014008e-01 -7.6871997117996216e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 1.7266006907448173e-03</internalNodes>
          <leafValues>
            -1.5780375897884369e-01 4.3242403864860535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -3.6417090892791748e-01</internalNodes>
          <leafValues>
            6.1992335319519043e-01 -1.3680322468280792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -5.6126639246940613e-03</internalNodes>
          <leafValues>
            -6.8812847137451172e-01 1.0368813574314117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -1.3584110885858536e-02</internalNodes>
          <leafValues>
            4.2049974203109741e-01 -1.4293929934501648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 4.9858726561069489e-03</internalNodes>
          <leafValues>
            -1.6870881617069244e-01 3.7199020385742188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 7.2512730956077576e-02</internalNodes>
          <leafValues>
            1.6182981431484222e-01 -3.6843875050544739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -1.0393651900812984e-03</internalNodes>
          <leafValues>
            -3.7816756963729858e-01 1.6424432396888733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -1.1769080534577370e-02</internalNodes>
          <leafValues>
            3.7110644578933716e-01 -1.6827130317687988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 4.8801666707731783e-04</internalNodes>
          <leafValues>
            1.2719137966632843e-01 -4.5602813363075256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -6.1528561636805534e-03</internalNodes>
          <leafValues>
            1.7356562614440918e-01 -3.2597714662551880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -5.8696611085906625e-04</internalNodes>
          <leafValues>
            3.5567790269851685e-01 -1.3620188832283020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.6507144272327423e-01</internalNodes>
          <leafValues>
            -1.7315024137496948e-01 3.2963606715202332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 2.1164944767951965e-01</internalNodes>
          <leafValues>
            -1.6934214532375336e-01 3.9972367882728577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 1.2429378926753998e-02</internalNodes>
          <leafValues>
            -1.1201977729797363e-01 4.8616179823875427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -1.0513269808143377e-03</internalNodes>
          <leafValues>
            3.0823168158531189e-01 -1.5653465688228607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -2.7542870491743088e-02</internalNodes>
          <leafValues>
            -8.4276741743087769e-01 6.3604608178138733e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -1.7770481645129621e-04</internalNodes>
          <leafValues>
            -4.0455728769302368e-01 1.0887335240840912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -9.4872098416090012e-03</internalNodes>
          <leafValues>
            -8.8176047801971436e-01 4.4423315674066544e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -4.9902152270078659e-02</internalNodes>
          <leafValues>
            3.0169266462326050e-01 -1.5221777558326721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 2.2527111694216728e-02</internalNodes>
          <leafValues>
            -2.0057238638401031e-01 2.7854311466217041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -4.7930264845490456e-03</internalNodes>
          <leafValues>
            4.5138716697692871e-01 -9.7931921482086182e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 1.5941866149660200e-04</internalNodes>
          <leafValues>
            1.6193503141403198e-01 -2.9399541020393372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -1.5248685667756945e-04</internalNodes>
          <leafValues>
            -2.8837206959724426e-01 1.7839872837066650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -5.8921426534652710e-04</internalNodes>
          <leafValues>
            5.2550381422042847e-01 -9.0782552957534790e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 1.5535187907516956e-02</internalNodes>
          <leafValues>
            8.1490106880664825e-02 -6.7841815948486328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 2.3962471634149551e-02</internalNodes>
          <leafValues>
            -1.4094668626785278e-01 3.9681515097618103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -9.9717639386653900e-02</internalNodes>
          <leafValues>
            4.3145474791526794e-01 -1.0770180076360703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -3.7945766001939774e-02</internalNodes>
          <leafValues>
            5.4745346307754517e-01 -8.5893459618091583e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 1.6142018139362335e-03</internalNodes>
          <leafValues>
            -1.5337389707565308e-01 2.9167059063911438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 1.5851741773076355e-04</internalNodes>
          <leafValues>
            1.0716334730386734e-01 -4.0491181612014771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 2.2896546125411987e-01</internalNodes>
          <leafValues>
            4.0653556585311890e-02 -9.4269245862960815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -6.5735084936022758e-03</internalNodes>
          <leafValues>
            -5.1234304904937744e-01 6.9353245198726654e-02</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          34 1 2 9 -1.</_>
        <_>
          34 4 2 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 27 8 -1.</_>
        <_>
          2 2 27 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 0 19 4 -1.</_>
        <_>
          5 2 19 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          33 2 2 4 -1.</_>
        <_>
          34 2 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 4 25 8 -1.</_>
        <_>
          5 8 25 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 3 10 -1.</_>
        <_>
          0 5 3 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 2 17 10 -1.</_>
        <_>
          9 7 17 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          33 1 2 4 -1.</_>
        <_>
          34 1 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 6 7 -1.</_>
        <_>
          3 1 2 7 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 4 6 2 -1.</_>
        <_>
          3 4 2 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 12 3 -1.</_>
        <_>
          4 1 12 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          17 7 3 4 -1.</_>
        <_>
          17 8 3 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          21 0 9 3 -1.</_>
        <_>
          21 1 9 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 29 4 -1.</_>
        <_>
          6 2 29 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 27 4 -1.</_>
        <_>
          3 2 27 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 4 5 -1.</_>
        <_>
          2 2 2 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 31 6 -1.</_>
        <_>
          2 2 31 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          17 1 3 2 -1.</_>
        <_>
          17 2 3 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 32 5 -1.</_>
        <_>
          18 0 16 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 8 1 -1.</_>
        <_>
          2 3 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          29 1 6 8 -1.</_>
        <_>
          31 1 2 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 4 2 8 -1.</_>
        <_>
          1 4 1 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 4 1 8 -1.</_>
        <_>
          16 8 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          14 8 7 4 -1.</_>
        <_>
          14 10 7 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 0 10 4 -1.</_>
        <_>
          15 1 10 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 1 30 3 -1.</_>
        <_>
          21 1 15 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 4 34 8 -1.</_>
        <_>
          1 8 34 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 31 8 -1.</_>
        <_>
          3 2 31 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          14 0 16 4 -1.</_>
        <_>
          14 2 16 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 6 24 4 -1.</_>
        <_>
          3 8 24 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          27 5 9 2 -1.</_>
        <_>
          30 5 3 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 5 1 4 -1.</_>
        <_>
          1 7 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 26 4 -1.</_>
        <_>
          6 2 26 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 2 20 10 -1.</_>
        <_>
          9 7 20 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 3 9 -1.</_>
        <_>
          1 0 1 9 3.</_></rects></_>
    <_>
      <rects>
        <_>
          26 3 9 8 -1.</_>
        <_>
          29 3 3 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 9 28 1 -1.</_>
        <_>
          11 9 14 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 6 2 1 -1.</_>
        <_>
          1 6 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 10 3 1 -1.</_>
        <_>
          33 10 1 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 4 6 -1.</_>
        <_>
          0 5 4 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 3 9 -1.</_>
        <_>
          1 2 1 9 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 32 12 -1.</_>
        <_>
          4 3 32 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 6 4 -1.</_>
        <_>
          3 3 3 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 2 28 10 -1.</_>
        <_>
          4 7 28 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          13 2 22 10 -1.</_>
        <_>
          13 7 22 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          22 0 9 9 -1.</_>
        <_>
          25 3 3 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          19 0 14 3 -1.</_>
        <_>
          19 1 14 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          17 3 1 3 -1.</_>
        <_>
          17 4 1 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 15 9 -1.</_>
        <_>
          5 3 5 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          33 2 2 2 -1.</_>
        <_>
          34 2 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 8 3 2 -1.</_>
        <_>
          18 9 3 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 0 19 2 -1.</_>
        <_>
          7 1 19 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 12 4 -1.</_>
        <_>
          5 2 4 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 7 2 3 -1.</_>
        <_>
          1 7 1 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 18 5 -1.</_>
        <_>
          6 1 6 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 3 10 -1.</_>
        <_>
          1 6 3 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 26 1 -1.</_>
        <_>
          14 0 13 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 4 19 2 -1.</_>
        <_>
          4 5 19 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          35 1 1 9 -1.</_>
        <_>
          35 4 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          5 6 1 6 -1.</_>
        <_>
          5 9 1 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 3 4 -1.</_>
        <_>
          3 2 3 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 7 4 2 -1.</_>
        <_>
          18 8 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 2 27 10 -1.</_>
        <_>
          5 7 27 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          20 3 4 4 -1.</_>
        <_>
          20 4 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 8 3 -1.</_>
        <_>
          2 3 4 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          21 0 15 9 -1.</_>
        <_>
          26 3 5 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          1 3 2 6 -1.</_>
        <_>
          1 6 2 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 30 1 -1.</_>
        <_>
          18 0 15 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 10 36 2 -1.</_>
        <_>
          0 11 36 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 2 5 -1.</_>
        <_>
          1 0 1 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 4 23 8 -1.</_>
        <_>
          4 6 23 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 3 8 3 -1.</_>
        <_>
          15 4 8 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 8 18 4 -1.</_>
        <_>
          9 9 18 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 5 4 4 -1.</_>
        <_>
          34 5 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 9 5 3 -1.</_>
        <_>
          16 10 5 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          13 0 19 9 -1.</_>
        <_>
          13 3 19 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          22 0 10 4 -1.</_>
        <_>
          22 2 10 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 6 8 -1.</_>
        <_>
          3 1 3 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 8 4 -1.</_>
        <_>
          3 1 4 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          21 4 2 8 -1.</_>
        <_>
          21 8 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 36 2 -1.</_>
        <_>
          9 0 18 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          26 3 1 2 -1.</_>
        <_>
          26 4 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 19 4 -1.</_>
        <_>
          2 2 19 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 22 10 -1.</_>
        <_>
          1 7 22 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 4 22 8 -1.</_>
        <_>
          6 8 22 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 0 6 4 -1.</_>
        <_>
          7 2 6 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          31 2 4 6 -1.</_>
        <_>
          31 5 4 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 10 2 2 -1.</_>
        <_>
          2 10 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 11 4 1 -1.</_>
        <_>
          2 11 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 8 4 4 -1.</_>
        <_>
          3 10 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 8 10 1 -1.</_>
        <_>
          16 8 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          24 2 10 1 -1.</_>
        <_>
          29 2 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 11 3 1 -1.</_>
        <_>
          4 11 1 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 9 18 3 -1.</_>
        <_>
          9 10 18 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          32 0 2 4 -1.</_>
        <_>
          33 0 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          28 1 8 7 -1.</_>
        <_>
          30 1 4 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 3 5 4 -1.</_>
        <_>
          1 5 5 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          20 4 4 2 -1.</_>
        <_>
          20 5 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 4 6 -1.</_>
        <_>
          3 2 2 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          31 2 4 2 -1.</_>
        <_>
          32 2 2 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          25 3 8 1 -1.</_>
        <_>
          29 3 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 22 1 -1.</_>
        <_>
          23 0 11 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 3 11 2 -1.</_>
        <_>
          12 4 11 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          26 6 7 6 -1.</_>
        <_>
          26 9 7 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 3 6 1 -1.</_>
        <_>
          6 3 3 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          14 6 9 1 -1.</_>
        <_>
          17 6 3 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          27 2 9 3 -1.</_>
        <_>
          30 2 3 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          30 0 4 12 -1.</_>
        <_>
          30 6 4 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          26 0 8 4 -1.</_>
        <_>
          26 1 8 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 6 4 -1.</_>
        <_>
          3 1 2 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 8 14 4 -1.</_>
        <_>
          11 9 14 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 31 12 -1.</_>
        <_>
          1 3 31 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 4 5 8 -1.</_>
        <_>
          7 8 5 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 10 1 -1.</_>
        <_>
          5 3 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 15 4 -1.</_>
        <_>
          12 2 15 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          30 6 4 6 -1.</_>
        <_>
          30 9 4 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 36 10 -1.</_>
        <_>
          0 5 36 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 33 1 -1.</_>
        <_>
          11 0 11 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 36 6 -1.</_>
        <_>
          0 4 36 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          15 3 5 2 -1.</_>
        <_>
          15 4 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 1 9 -1.</_>
        <_>
          0 5 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          34 0 2 10 -1.</_>
        <_>
          35 0 1 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 4 33 8 -1.</_>
        <_>
          12 4 11 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          5 1 18 9 -1.</_>
        <_>
          11 4 6 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          6 3 21 8 -1.</_>
        <_>
          6 7 21 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 1 20 4 -1.</_>
        <_>
          26 1 10 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 8 8 1 -1.</_>
        <_>
          22 8 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 0 12 3 -1.</_>
        <_>
          9 1 4 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          31 3 3 2 -1.</_>
        <_>
          32 3 1 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 27 4 -1.</_>
        <_>
          2 2 27 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          31 2 4 7 -1.</_>
        <_>
          33 2 2 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 7 1 4 -1.</_>
        <_>
          3 9 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 2 4 6 -1.</_>
        <_>
          32 4 4 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 1 15 9 -1.</_>
        <_>
          16 4 5 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 15 6 -1.</_>
        <_>
          4 2 15 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          16 6 6 4 -1.</_>
        <_>
          16 7 6 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 9 12 1 -1.</_>
        <_>
          8 9 6 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          20 0 9 3 -1.</_>
        <_>
          20 1 9 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 8 9 -1.</_>
        <_>
          3 2 4 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 12 1 -1.</_>
        <_>
          3 3 6 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          13 3 4 5 -1.</_>
        <_>
          15 3 2 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 3 28 2 -1.</_>
        <_>
          16 3 14 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 32 4 -1.</_>
        <_>
          17 0 16 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          24 2 12 3 -1.</_>
        <_>
          28 3 4 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          4 3 10 3 -1.</_>
        <_>
          4 4 10 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          10 5 8 3 -1.</_>
        <_>
          14 5 4 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 11 2 1 -1.</_>
        <_>
          1 11 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 8 6 3 -1.</_>
        <_>
          16 9 6 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 2 11 -1.</_>
        <_>
          1 1 1 11 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 2 3 -1.</_>
        <_>
          1 0 1 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 7 14 1 -1.</_>
        <_>
          14 7 7 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          26 0 8 4 -1.</_>
        <_>
          26 2 8 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          33 1 3 8 -1.</_>
        <_>
          34 1 1 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          17 4 1 2 -1.</_>
        <_>
          17 5 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 4 7 -1.</_>
        <_>
          2 0 2 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 9 9 -1.</_>
        <_>
          4 5 3 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          11 2 11 10 -1.</_>
        <_>
          11 7 11 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 3 8 2 -1.</_>
        <_>
          8 3 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 0 15 12 -1.</_>
        <_>
          21 4 5 4 9.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 15 8 -1.</_>
        <_>
          4 2 15 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 4 18 8 -1.</_>
        <_>
          16 8 18 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 12 3 -1.</_>
        <_>
          6 2 6 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 2 2 -1.</_>
        <_>
          1 1 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 10 32 2 -1.</_>
        <_>
          3 11 32 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 0 6 9 -1.</_>
        <_>
          16 3 6 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          22 1 3 9 -1.</_>
        <_>
          23 4 1 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          17 9 6 3 -1.</_>
        <_>
          19 10 2 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          2 11 24 1 -1.</_>
        <_>
          10 11 8 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 11 30 1 -1.</_>
        <_>
          18 11 15 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          33 2 3 8 -1.</_>
        <_>
          33 4 3 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          35 3 1 6 -1.</_>
        <_>
          35 5 1 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          14 2 7 3 -1.</_>
        <_>
          14 3 7 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          30 1 4 2 -1.</_>
        <_>
          30 2 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          23 4 12 1 -1.</_>
        <_>
          27 4 4 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          27 4 9 6 -1.</_>
        <_>
          30 6 3 2 9.</_></rects></_>
    <_>
      <rects>
        <_>
          16 0 18 9 -1.</_>
        <_>
          22 3 6 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          2 3 3 7 -1.</_>
        <_>
          3 3 1 7 3.</_></rects></_>
    <_>
      <rects>
        <_>
          21 0 10 6 -1.</_>
        <_>
          21 2 10 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 14 4 -1.</_>
        <_>
          3 2 14 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 1 1 2 -1.</_>
        <_>
          18 2 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          13 9 15 3 -1.</_>
        <_>
          18 10 5 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          17 6 1 4 -1.</_>
        <_>
          17 8 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 2 30 8 -1.</_>
        <_>
          6 6 30 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 30 2 -1.</_>
        <_>
          0 1 30 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 9 20 2 -1.</_>
        <_>
          7 9 10 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 6 3 6 -1.</_>
        <_>
          3 9 3 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          19 7 8 2 -1.</_>
        <_>
          23 7 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 20 3 -1.</_>
        <_>
          10 2 10 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 15 6 -1.</_>
        <_>
          17 2 5 2 9.</_></rects></_>
    <_>
      <rects>
        <_>
          32 10 3 2 -1.</_>
        <_>
          33 10 1 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 18 1 -1.</_>
        <_>
          9 0 9 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          31 7 3 3 -1.</_>
        <_>
          32 8 1 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          13 8 4 4 -1.</_>
        <_>
          13 9 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          23 0 7 4 -1.</_>
        <_>
          23 2 7 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 3 1 2 -1.</_>
        <_>
          6 4 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 3 11 2 -1.</_>
        <_>
          2 4 11 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 9 16 1 -1.</_>
        <_>
          20 9 8 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 1 3 9 -1.</_>
        <_>
          17 4 1 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          30 2 6 3 -1.</_>
        <_>
          33 2 3 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 1 8 1 -1.</_>
        <_>
          19 1 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 1 5 6 -1.</_>
        <_>
          9 4 5 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 2 6 9 -1.</_>
        <_>
          9 5 2 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          10 7 3 4 -1.</_>
        <_>
          10 8 3 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 6 4 -1.</_>
        <_>
          2 1 2 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 9 15 2 -1.</_>
        <_>
          11 10 15 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 10 23 2 -1.</_>
        <_>
          6 11 23 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          23 3 2 2 -1.</_>
        <_>
          23 4 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          24 3 4 2 -1.</_>
        <_>
          24 4 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 5 6 -1.</_>
        <_>
          1 4 5 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          6 9 13 2 -1.</_>
        <_>
          6 10 13 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 3 8 3 -1.</_>
        <_>
          7 3 4 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          26 1 9 2 -1.</_>
        <_>
          26 2 9 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          33 10 2 1 -1.</_>
        <_>
          34 10 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 6 16 1 -1.</_>
        <_>
          20 6 8 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          13 3 10 9 -1.</_>
        <_>
          13 6 10 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          10 0 16 4 -1.</_>
        <_>
          14 0 8 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          24 4 6 1 -1.</_>
        <_>
          27 4 3 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          20 3 13 4 -1.</_>
        <_>
          20 5 13 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 4 1 4 -1.</_>
        <_>
          32 5 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 0 4 3 -1.</_>
        <_>
          7 1 4 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          25 0 7 3 -1.</_>
        <_>
          25 1 7 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          17 3 6 8 -1.</_>
        <_>
          17 7 6 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          29 2 6 3 -1.</_>
        <_>
          31 2 2 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          2 4 22 8 -1.</_>
        <_>
          2 8 22 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          19 0 1 4 -1.</_>
        <_>
          19 2 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          13 6 9 1 -1.</_>
        <_>
          16 6 3 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          7 8 10 1 -1.</_>
        <_>
          12 8 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 5 10 2 -1.</_>
        <_>
          4 6 10 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          20 2 9 9 -1.</_>
        <_>
          23 5 3 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 3 6 -1.</_>
        <_>
          0 4 3 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 29 12 -1.</_>
        <_>
          3 6 29 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          13 0 2 9 -1.</_>
        <_>
          13 3 2 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          2 6 16 1 -1.</_>
        <_>
          10 6 8 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 2 24 9 -1.</_>
        <_>
          13 2 8 9 3.</_></rects></_>
    <_>
      <rects>
        <_>
          15 0 9 9 -1.</_>
        <_>
          18 3 3 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          22 11 2 1 -1.</_>
        <_>
          23 11 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 16 3 -1.</_>
        <_>
          8 1 8 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 4 1 6 -1.</_>
        <_>
          18 7 1 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          19 1 3 8 -1.</_>
        <_>
          19 3 3 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 4 9 5 -1.</_>
        <_>
          3 4 3 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          16 3 6 8 -1.</_>
        <_>
          16 7 6 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 17 3 -1.</_>
        <_>
          1 1 17 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          31 7 4 2 -1.</_>
        <_>
          32 7 2 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 2 28 10 -1.</_>
        <_>
          5 7 28 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 2 1 2 -1.</_>
        <_>
          32 3 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 3 8 -1.</_>
        <_>
          0 5 3 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 7 6 1 -1.</_>
        <_>
          7 7 3 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          19 5 17 2 -1.</_>
        <_>
          19 6 17 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 4 13 8 -1.</_>
        <_>
          11 6 13 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          20 3 1 3 -1.</_>
        <_>
          20 4 1 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 6 14 1 -1.</_>
        <_>
          18 6 7 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 9 4 -1.</_>
        <_>
          0 4 9 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 3 6 2 -1.</_>
        <_>
          6 4 6 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          13 3 1 8 -1.</_>
        <_>
          13 7 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 3 12 4 -1.</_>
        <_>
          7 3 6 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 10 33 2 -1.</_>
        <_>
          1 11 33 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 1 6 10 -1.</_>
        <_>
          17 6 6 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 2 5 3 -1.</_>
        <_>
          2 3 5 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          21 8 12 1 -1.</_>
        <_>
          27 8 6 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 5 33 7 -1.</_>
        <_>
          12 5 11 7 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 7 18 1 -1.</_>
        <_>
          9 7 9 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          29 4 4 1 -1.</_>
        <_>
          31 4 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 2 4 4 -1.</_>
        <_>
          34 2 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          27 6 9 3 -1.</_>
        <_>
          30 6 3 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 6 35 6 -1.</_>
        <_>
          1 9 35 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          27 0 1 8 -1.</_>
        <_>
          27 4 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          23 1 3 6 -1.</_>
        <_>
          23 4 3 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 3 17 3 -1.</_>
        <_>
          16 4 17 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          21 3 3 3 -1.</_>
        <_>
          21 4 3 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          7 2 21 10 -1.</_>
        <_>
          7 7 21 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 4 10 -1.</_>
        <_>
          2 0 2 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 9 3 3 -1.</_>
        <_>
          17 10 1 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 24 3 -1.</_>
        <_>
          20 1 8 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          27 7 6 3 -1.</_>
        <_>
          29 7 2 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 2 12 -1.</_>
        <_>
          1 0 1 12 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 8 2 1 -1.</_>
        <_>
          3 8 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          25 1 7 8 -1.</_>
        <_>
          25 5 7 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 2 4 10 -1.</_>
        <_>
          16 7 4 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 14 4 -1.</_>
        <_>
          1 1 14 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 8 2 3 -1.</_>
        <_>
          16 9 2 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          17 0 4 1 -1.</_>
        <_>
          18 0 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 9 7 2 -1.</_>
        <_>
          17 10 7 1 2.</_></rects></_></features></cascade>
</opencv_storage>
