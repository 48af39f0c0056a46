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
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-8.6656910181045532e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 5.2063219249248505e-02</internalNodes>
          <leafValues>
            -2.8260868787765503e-01 9.2857140302658081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -2.0982913672924042e-01</internalNodes>
          <leafValues>
            9.0853613615036011e-01 -4.3663430213928223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 3.2758247107267380e-03</internalNodes>
          <leafValues>
            -3.1010171771049500e-01 6.3483500480651855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 2.5608469732105732e-03</internalNodes>
          <leafValues>
            -1.9937485456466675e-01 8.1962144374847412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.4324890226125717e-02</internalNodes>
          <leafValues>
            -3.3598381280899048e-01 7.4914085865020752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -8.7636411190032959e-03</internalNodes>
          <leafValues>
            8.6933457851409912e-01 -2.4680146574974060e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-6.3331228494644165e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 6 -3.9901765994727612e-03</internalNodes>
          <leafValues>
            4.6134662628173828e-01 -5.7993727922439575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -1.0591560602188110e-01</internalNodes>
          <leafValues>
            8.8093703985214233e-01 -2.8476804494857788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 6.6834524273872375e-02</internalNodes>
          <leafValues>
            -3.3747547864913940e-01 9.1095113754272461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -3.7541516125202179e-02</internalNodes>
          <leafValues>
            9.3479025363922119e-01 -1.6841103136539459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 4.3752774945460260e-04</internalNodes>
          <leafValues>
            2.9286620020866394e-01 -8.6009609699249268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 1.6707237809896469e-02</internalNodes>
          <leafValues>
            -3.0811628699302673e-01 7.1626836061477661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 8.0059394240379333e-03</internalNodes>
          <leafValues>
            -2.8875324130058289e-01 7.5780457258224487e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-6.0897380113601685e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 13 7.6266517862677574e-04</internalNodes>
          <leafValues>
            2.9404315352439880e-01 -8.2093822956085205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -2.1755072474479675e-01</internalNodes>
          <leafValues>
            8.2123982906341553e-01 -3.0626815557479858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 5.1160246133804321e-02</internalNodes>
          <leafValues>
            -3.7429526448249817e-01 8.4197020530700684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -7.7602276578545570e-03</internalNodes>
          <leafValues>
            9.6841818094253540e-01 -1.5664111077785492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 4.4958196580410004e-02</internalNodes>
          <leafValues>
            -1.9595387578010559e-01 8.1265735626220703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 2.6968505233526230e-02</internalNodes>
          <leafValues>
            2.4947221577167511e-01 -8.7846875190734863e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.3160765171051025e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 19 -2.4515879340469837e-03</internalNodes>
          <leafValues>
            -6.7519992589950562e-01 2.7682799100875854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -1.6948074102401733e-02</internalNodes>
          <leafValues>
            8.8484001159667969e-01 -2.2398318350315094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -1.0594734922051430e-02</internalNodes>
          <leafValues>
            8.9884495735168457e-01 -2.1330383419990540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -1.5164712443947792e-02</internalNodes>
          <leafValues>
            7.4050748348236084e-01 -1.6031859815120697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 6.2979280482977629e-04</internalNodes>
          <leafValues>
            -2.7858316898345947e-01 5.7721865177154541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 7.6444214209914207e-03</internalNodes>
          <leafValues>
            -2.0476436614990234e-01 6.7206615209579468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -1.2308592349290848e-01</internalNodes>
          <leafValues>
            7.9133969545364380e-01 -2.5573903322219849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -3.4812799096107483e-01</internalNodes>
          <leafValues>
            5.4171478748321533e-01 -2.5970286130905151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 7.3612937703728676e-03</internalNodes>
          <leafValues>
            -1.9034409523010254e-01 9.6468615531921387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 5.3539493819698691e-04</internalNodes>
          <leafValues>
            2.4503752589225769e-01 -8.1815463304519653e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.7339107990264893e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 29 5.4208305664360523e-03</internalNodes>
          <leafValues>
            -1.9937096536159515e-01 9.2239290475845337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -3.0753772705793381e-02</internalNodes>
          <leafValues>
            9.6639305353164673e-01 -2.1264474093914032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -2.3213005624711514e-04</internalNodes>
          <leafValues>
            -6.1322110891342163e-01 3.0184429883956909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 4.1232980787754059e-02</internalNodes>
          <leafValues>
            -1.7312189936637878e-01 9.5727318525314331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.4672956429421902e-02</internalNodes>
          <leafValues>
            -3.0246406793594360e-01 6.4999169111251831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 2.4877999722957611e-01</internalNodes>
          <leafValues>
            2.2994704544544220e-01 -8.4147006273269653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 1.3223199173808098e-02</internalNodes>
          <leafValues>
            -2.7860647439956665e-01 6.2257510423660278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -6.0786092653870583e-03</internalNodes>
          <leafValues>
            7.8526705503463745e-01 -2.5441607832908630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -7.1018148446455598e-04</internalNodes>
          <leafValues>
            -6.7641359567642212e-01 2.3229061067104340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 3.4537225961685181e-02</internalNodes>
          <leafValues>
            -1.7314080893993378e-01 8.6683666706085205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.5038138255476952e-02</internalNodes>
          <leafValues>
            6.3432079553604126e-01 -1.9170458614826202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 1.6720651183277369e-04</internalNodes>
          <leafValues>
            1.9618207216262817e-01 -7.2391903400421143e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-9.9650067090988159e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 41 -2.9124240390956402e-03</internalNodes>
          <leafValues>
            5.7160967588424683e-01 -3.0297920107841492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -1.4535127580165863e-01</internalNodes>
          <leafValues>
            8.5684525966644287e-01 -1.8598568439483643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 3.0574370175600052e-02</internalNodes>
          <leafValues>
            -2.6597672700881958e-01 6.6519582271575928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 1.4861682057380676e-01</internalNodes>
          <leafValues>
            -2.7334201335906982e-01 6.3170063495635986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 2.3192880675196648e-02</internalNodes>
          <leafValues>
            -1.7392115294933319e-01 9.2295670509338379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -6.7287579178810120e-02</internalNodes>
          <leafValues>
            8.4293007850646973e-01 -9.0794473886489868e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.1896793730556965e-03</internalNodes>
          <leafValues>
            4.8758900165557861e-01 -2.5570505857467651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.9056099699810147e-04</internalNodes>
          <leafValues>
            -7.4676799774169922e-01 1.5602321922779083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.1098907329142094e-02</internalNodes>
          <leafValues>
            5.7984983921051025e-01 -2.2724637389183044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1.1271365918219090e-02</internalNodes>
          <leafValues>
            -1.8366841971874237e-01 6.2541913986206055e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-9.9951988458633423e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 49 -1.7904460430145264e-01</internalNodes>
          <leafValues>
            8.4287434816360474e-01 -2.3782642185688019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -2.9992830753326416e-01</internalNodes>
          <leafValues>
            8.4083408117294312e-01 -2.8057888150215149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -7.4465768411755562e-03</internalNodes>
          <leafValues>
            8.4039324522018433e-01 -1.3243210315704346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 1.9549916684627533e-01</internalNodes>
          <leafValues>
            -1.7792159318923950e-01 6.1281204223632812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 1.6702307038940489e-04</internalNodes>
          <leafValues>
            1.7919304966926575e-01 -7.6620787382125854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -1.4164775609970093e-01</internalNodes>
          <leafValues>
            7.2310805320739746e-01 -2.0822753012180328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -1.6599874943494797e-03</internalNodes>
          <leafValues>
            -5.4485106468200684e-01 2.5031393766403198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 1.9027040980290622e-04</internalNodes>
          <leafValues>
            2.0892092585563660e-01 -6.3942414522171021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 5.2066834177821875e-04</internalNodes>
          <leafValues>
            1.9166727364063263e-01 -5.6448954343795776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 2.3738960921764374e-01</internalNodes>
          <leafValues>
            -2.1012532711029053e-01 6.0356110334396362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 9.8191034048795700e-03</internalNodes>
          <leafValues>
            -1.2074064463376999e-01 9.0163725614547729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -4.7303289175033569e-02</internalNodes>
          <leafValues>
            7.0740765333175659e-01 -1.2865507602691650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 1.0158319026231766e-02</internalNodes>
          <leafValues>
            -2.4768981337547302e-01 5.1523858308792114e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-8.0639070272445679e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 62 8.3126738667488098e-02</internalNodes>
          <leafValues>
            -2.6881068944931030e-01 8.5028791427612305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 6.1866879463195801e-01</internalNodes>
          <leafValues>
            -2.6006495952606201e-01 9.3540221452713013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 5.5598691105842590e-03</internalNodes>
          <leafValues>
            -6.3466034829616547e-02 8.7515324354171753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -5.3041089326143265e-02</internalNodes>
          <leafValues>
            9.6352005004882812e-01 -1.2907770276069641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -4.2439554817974567e-04</internalNodes>
          <leafValues>
            -6.5595966577529907e-01 2.2272954881191254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 5.6667070835828781e-02</internalNodes>
          <leafValues>
            -1.5833038091659546e-01 7.9485934972763062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 4.6452604234218597e-02</internalNodes>
          <leafValues>
            -2.2508256137371063e-01 5.9354239702224731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 2.1522928029298782e-02</internalNodes>
          <leafValues>
            -2.2634109854698181e-01 5.9858518838882446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -9.1479532420635223e-03</internalNodes>
          <leafValues>
            2.5382050871849060e-01 -5.0405174493789673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -3.1337760388851166e-02</internalNodes>
          <leafValues>
            5.8221632242202759e-01 -1.9830280542373657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 9.3485636170953512e-04</internalNodes>
          <leafValues>
            -2.5441092252731323e-01 4.6313834190368652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 5.4364902898669243e-03</internalNodes>
          <leafValues>
            -2.1114087104797363e-01 5.0094741582870483e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-8.6793375015258789e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 74 6.2261767685413361e-02</internalNodes>
          <leafValues>
            2.4662251770496368e-01 -6.4751702547073364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -3.6082081496715546e-02</internalNodes>
          <leafValues>
            8.2663106918334961e-01 -1.9434154033660889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 1.8329480290412903e-01</internalNodes>
          <leafValues>
            -2.4355995655059814e-01 7.3069906234741211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 1.4353711158037186e-03</internalNodes>
          <leafValues>
            -2.1237042546272278e-01 5.9286814928054810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -6.8283751606941223e-03</internalNodes>
          <leafValues>
            8.8355422019958496e-01 -1.2970997393131256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 2.9763346537947655e-03</internalNodes>
          <leafValues>
            -2.9480707645416260e-01 3.9107975363731384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -2.2428584634326398e-04</internalNodes>
          <leafValues>
            -7.7803933620452881e-01 1.4470416307449341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 1.2750557623803616e-02</internalNodes>
          <leafValues>
            -2.5072008371353149e-01 4.4936808943748474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -3.3044889569282532e-02</internalNodes>
          <leafValues>
            5.8998173475265503e-01 -2.5979992747306824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -2.6533544063568115e-01</internalNodes>
          <leafValues>
            5.3430229425430298e-01 -2.3833554983139038e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.1104426383972168e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 55 2.1122060716152191e-03</internalNodes>
          <leafValues>
            3.5851573944091797e-01 -4.8015731573104858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -4.8967212438583374e-01</internalNodes>
          <leafValues>
            7.7707201242446899e-01 -1.7651997506618500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 6.7554235458374023e-02</internalNodes>
          <leafValues>
            -2.2199027240276337e-01 6.2711733579635620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 3.7332572974264622e-03</internalNodes>
          <leafValues>
            -2.1705900132656097e-01 5.7225465774536133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -3.1613590545020998e-04</internalNodes>
          <leafValues>
            3.3700534701347351e-01 -3.1719562411308289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -6.9709343370050192e-04</internalNodes>
          <leafValues>
            -6.7825675010681152e-01 1.5444797277450562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 1.6967737674713135e-01</internalNodes>
          <leafValues>
            -2.4319241940975189e-01 3.9090213179588318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -1.2541887164115906e-01</internalNodes>
          <leafValues>
            6.0454261302947998e-01 -2.5399267673492432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 2.2361110895872116e-02</internalNodes>
          <leafValues>
            -9.7960293292999268e-02 8.0150121450424194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -2.7221655845642090e-01</internalNodes>
          <leafValues>
            3.7475174665451050e-01 -2.9645490646362305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 3.5406695678830147e-04</internalNodes>
          <leafValues>
            -2.5703859329223633e-01 3.7299239635467529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 3.2252222299575806e-02</internalNodes>
          <leafValues>
            -1.2054086476564407e-01 8.1932401657104492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -7.4565974064171314e-03</internalNodes>
          <leafValues>
            6.9230270385742188e-01 -1.3691611588001251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.4290896069724113e-04</internalNodes>
          <leafValues>
            -5.5319225788116455e-01 2.4882720410823822e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.0233290195465088e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 1.3991195708513260e-02</internalNodes>
          <leafValues>
            -1.9582396745681763e-01 7.4117666482925415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.9553649947047234e-02</internalNodes>
          <leafValues>
            7.8631073236465454e-01 -2.3688724637031555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 2.0751163363456726e-02</internalNodes>
          <leafValues>
            -1.2762740254402161e-01 7.7632910013198853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -6.3507743179798126e-03</internalNodes>
          <leafValues>
            8.3998608589172363e-01 -1.6658753156661987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -7.8592973295599222e-04</internalNodes>
          <leafValues>
            4.5195114612579346e-01 -2.2802409529685974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -2.4805766344070435e-01</internalNodes>
          <leafValues>
            6.8325084447860718e-01 -1.4905479550361633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 1.1443941853940487e-02</internalNodes>
          <leafValues>
            -2.7011013031005859e-01 5.1859778165817261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 1.1556280776858330e-02</internalNodes>
          <leafValues>
            2.2993886470794678e-01 -4.7954812645912170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 2.0869076251983643e-03</internalNodes>
          <leafValues>
            -2.1894988417625427e-01 4.8368281126022339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 3.5118620144203305e-04</internalNodes>
          <leafValues>
            2.0650790631771088e-01 -4.2879047989845276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 1.6921712085604668e-03</internalNodes>
          <leafValues>
            -1.6035662591457367e-01 5.9763950109481812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -1.7310418479610234e-04</internalNodes>
          <leafValues>
            -5.1789784431457520e-01 1.9006566703319550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 1.7373263835906982e-04</internalNodes>
          <leafValues>
            1.7379263043403625e-01 -6.0690635442733765e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 5.9667095774784684e-04</internalNodes>
          <leafValues>
            -2.9772499203681946e-01 3.3922389149665833e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.2593919038772583e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 100 -1.9035377772524953e-03</internalNodes>
          <leafValues>
            -5.1981896162033081e-01 2.6934763789176941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -1.7627010121941566e-02</internalNodes>
          <leafValues>
            7.5032120943069458e-01 -1.6841740906238556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -4.7319275140762329e-01</internalNodes>
          <leafValues>
            8.1231015920639038e-01 -1.4763191342353821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 2.7174764545634389e-04</internalNodes>
          <leafValues>
            2.0260177552700043e-01 -5.8792531490325928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 7.5539061799645424e-03</internalNodes>
          <leafValues>
            -3.1800931692123413e-01 3.5164970159530640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.4856293564662337e-03</internalNodes>
          <leafValues>
            3.3673027157783508e-01 -2.9681253433227539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 2.4313858011737466e-04</internalNodes>
          <leafValues>
            1.3786093890666962e-01 -7.3563909530639648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 5.1501076668500900e-03</internalNodes>
          <leafValues>
            -1.5704628825187683e-01 6.5268301963806152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -3.2355494797229767e-02</internalNodes>
          <leafValues>
            5.8137536048889160e-01 -1.8601831793785095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -8.2600617315620184e-04</internalNodes>
          <leafValues>
            -6.2514954805374146e-01 1.7627947032451630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -2.2786381305195391e-04</internalNodes>
          <leafValues>
            -4.9488276243209839e-01 1.7637723684310913e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 6.6975927911698818e-03</internalNodes>
          <leafValues>
            -1.8238162994384766e-01 5.5203396081924438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -8.5989004001021385e-03</internalNodes>
          <leafValues>
            4.1867002844810486e-01 -2.1495516598224640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 2.0830551511608064e-04</internalNodes>
          <leafValues>
            1.5381081402301788e-01 -5.9125745296478271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 2.6173559017479420e-03</internalNodes>
          <leafValues>
            1.2248762696981430e-01 -6.6317993402481079e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.2254343032836914e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 103 2.9904465191066265e-03</internalNodes>
          <leafValues>
            -4.0462428331375122e-01 3.7433156371116638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -1.4707521768286824e-03</internalNodes>
          <leafValues>
            3.8361793756484985e-01 -2.8840437531471252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 2.4081118404865265e-02</internalNodes>
          <leafValues>
            -2.7844905853271484e-01 4.6797189116477966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 2.6692345272749662e-03</internalNodes>
          <leafValues>
            -2.7975100278854370e-01 5.3244155645370483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -2.4354040622711182e-01</internalNodes>
          <leafValues>
            6.5221357345581055e-01 -1.6449761390686035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 3.9946429431438446e-02</internalNodes>
          <leafValues>
            -1.3752631843090057e-01 7.2486883401870728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 2.4375726934522390e-04</internalNodes>
          <leafValues>
            1.8735785782337189e-01 -6.0998612642288208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -2.2642808035016060e-03</internalNodes>
          <leafValues>
            -5.5350297689437866e-01 1.6273885965347290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -3.6495856940746307e-02</internalNodes>
          <leafValues>
            4.9846905469894409e-01 -1.7928799986839294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 1.7109744658228010e-04</internalNodes>
          <leafValues>
            1.9754709303379059e-01 -4.7503724694252014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 2.7169780805706978e-02</internalNodes>
          <leafValues>
            -1.8453021347522736e-01 5.3747659921646118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 2.2500261664390564e-02</internalNodes>
          <leafValues>
            1.2830395996570587e-01 -7.5204873085021973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 1.7664873739704490e-03</internalNodes>
          <leafValues>
            -1.8212068080902100e-01 5.1044845581054688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -2.3265826166607440e-04</internalNodes>
          <leafValues>
            -5.7634264230728149e-01 1.6763132810592651e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-9.2137217521667480e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 103 2.4135354906320572e-02</internalNodes>
          <leafValues>
            1.5114012360572815e-01 -8.0641406774520874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 4.4309742748737335e-02</internalNodes>
          <leafValues>
            -1.7078390717506409e-01 8.1402939558029175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 1.4165516942739487e-02</internalNodes>
          <leafValues>
            -1.4657276868820190e-01 7.9029160737991333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -1.3986468547955155e-04</internalNodes>
          <leafValues>
            -4.0057176351547241e-01 2.6547187566757202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.8459098413586617e-02</internalNodes>
          <leafValues>
            -8.5296195745468140e-01 1.2370325624942780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.9423437118530273e-01</internalNodes>
          <leafValues>
            -1.3770037889480591e-01 8.8678860664367676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -4.3575100600719452e-02</internalNodes>
          <leafValues>
            6.3550370931625366e-01 -1.4122363924980164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 2.4003062397241592e-02</internalNodes>
          <leafValues>
            -1.9500093162059784e-01 4.7735106945037842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -3.3851657062768936e-02</internalNodes>
          <leafValues>
            8.2313561439514160e-01 -1.1236264556646347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 1.5782031416893005e-01</internalNodes>
          <leafValues>
            -2.0481798052787781e-01 4.5715090632438660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -2.2892805282026529e-03</internalNodes>
          <leafValues>
            3.8124167919158936e-01 -2.5874611735343933e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 3.6685787141323090e-02</internalNodes>
          <leafValues>
            -2.4478049576282501e-01 3.8612118363380432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 7.8172180801630020e-03</internalNodes>
          <leafValues>
            -2.2893944382667542e-01 4.4319134950637817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -3.8503231480717659e-03</internalNodes>
          <leafValues>
            2.4524857103824615e-01 -4.4069623947143555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 1.3834590208716691e-04</internalNodes>
          <leafValues>
            1.9311119616031647e-01 -4.8407131433486938e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.1945924758911133e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 128 4.1586421430110931e-02</internalNodes>
          <leafValues>
            -1.5615679323673248e-01 7.0975750684738159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 6.0651433467864990e-01</internalNodes>
          <leafValues>
            -1.9524160027503967e-01 7.2886854410171509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -2.6012049056589603e-03</internalNodes>
          <leafValues>
            5.5185484886169434e-01 -1.6416941583156586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 6.5450901165604591e-03</internalNodes>
          <leafValues>
            -1.4937493205070496e-01 7.0533299446105957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -1.4693556586280465e-03</internalNodes>
          <leafValues>
            -4.5664864778518677e-01 2.0229722559452057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -7.5228083878755569e-03</internalNodes>
          <leafValues>
            3.2131606340408325e-01 -2.9762169718742371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 1.0124347172677517e-02</internalNodes>
          <leafValues>
            -1.2883329391479492e-01 7.7015846967697144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 2.3149341344833374e-01</internalNodes>
          <leafValues>
            1.1281641572713852e-01 -9.8685622215270996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 1.1145822703838348e-02</internalNodes>
          <leafValues>
            8.3405449986457825e-02 -8.3666253089904785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -3.8568226154893637e-03</internalNodes>
          <leafValues>
            5.3840678930282593e-01 -1.7442889511585236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -3.2851785421371460e-02</internalNodes>
          <leafValues>
            5.6111598014831543e-01 -1.5295034646987915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 1.4708954095840454e-01</internalNodes>
          <leafValues>
            -1.5817078948020935e-01 5.7407701015472412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -1.7263450718019158e-04</internalNodes>
          <leafValues>
            -5.0967192649841309e-01 1.5965630114078522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -6.8722262978553772e-02</internalNodes>
          <leafValues>
            6.4781415462493896e-01 -1.2136835604906082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 1.5788979828357697e-02</internalNodes>
          <leafValues>
            -1.3343383371829987e-01 4.9132391810417175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 2.7323461836203933e-04</internalNodes>
          <leafValues>
            1.6932815313339233e-01 -4.9350339174270630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 2.3153051733970642e-02</internalNodes>
          <leafValues>
            -1.1559058725833893e-01 6.8823546171188354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 1.0389328002929688e-02</internalNodes>
          <leafValues>
            -1.2744671106338501e-01 5.4747402667999268e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          5 0 19 4 -1.</_>
        <_>
          5 2 19 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 31 9 -1.</_>
        <_>
          2 3 31 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          35 1 1 9 -1.</_>
        <_>
          35 4 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          19 0 1 4 -1.</_>
        <_>
          19 2 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 7 14 4 -1.</_>
        <_>
          11 9 14 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          29 2 6 3 -1.</_>
        <_>
          32 2 3 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 3 10 -1.</_>
        <_>
          1 6 3 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 32 6 -1.</_>
        <_>
          0 2 32 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 15 4 -1.</_>
        <_>
          12 2 15 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          28 1 8 7 -1.</_>
        <_>
          30 1 4 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 3 1 3 -1.</_>
        <_>
          17 4 1 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 0 8 4 -1.</_>
        <_>
          8 2 8 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 4 2 8 -1.</_>
        <_>
          6 8 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          14 4 9 2 -1.</_>
        <_>
          14 5 9 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 31 8 -1.</_>
        <_>
          3 2 31 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 22 4 -1.</_>
        <_>
          1 2 22 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 4 5 -1.</_>
        <_>
          2 2 2 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 16 8 -1.</_>
        <_>
          4 2 8 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 30 1 -1.</_>
        <_>
          18 0 15 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 3 27 2 -1.</_>
        <_>
          3 4 27 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 2 4 4 -1.</_>
        <_>
          34 2 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 4 6 2 -1.</_>
        <_>
          3 4 2 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          20 0 9 3 -1.</_>
        <_>
          20 1 9 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          17 8 1 4 -1.</_>
        <_>
          17 9 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 3 4 -1.</_>
        <_>
          3 2 3 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          14 0 20 4 -1.</_>
        <_>
          14 2 20 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 2 21 10 -1.</_>
        <_>
          7 7 21 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          33 2 2 4 -1.</_>
        <_>
          34 2 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 2 5 -1.</_>
        <_>
          1 0 1 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 4 8 1 -1.</_>
        <_>
          2 4 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 4 6 -1.</_>
        <_>
          3 2 2 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 2 3 -1.</_>
        <_>
          1 0 1 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          31 2 4 9 -1.</_>
        <_>
          33 2 2 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 0 6 4 -1.</_>
        <_>
          7 2 6 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 36 10 -1.</_>
        <_>
          0 5 36 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          21 4 2 8 -1.</_>
        <_>
          21 8 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          29 8 4 4 -1.</_>
        <_>
          29 10 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          34 0 2 10 -1.</_>
        <_>
          35 0 1 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          29 1 6 10 -1.</_>
        <_>
          31 1 2 10 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 4 20 2 -1.</_>
        <_>
          6 4 10 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 2 2 -1.</_>
        <_>
          1 1 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 9 10 3 -1.</_>
        <_>
          12 10 10 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          18 0 6 12 -1.</_>
        <_>
          20 4 2 4 9.</_></rects></_>
    <_>
      <rects>
        <_>
          16 0 12 4 -1.</_>
        <_>
          16 2 12 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 4 25 8 -1.</_>
        <_>
          5 8 25 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          27 2 9 6 -1.</_>
        <_>
          30 2 3 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 8 3 3 -1.</_>
        <_>
          9 9 3 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          33 10 2 1 -1.</_>
        <_>
          34 10 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 10 23 2 -1.</_>
        <_>
          6 11 23 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 27 4 -1.</_>
        <_>
          3 2 27 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 6 28 6 -1.</_>
        <_>
          4 9 28 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 8 1 -1.</_>
        <_>
          2 3 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 9 12 -1.</_>
        <_>
          9 4 3 4 9.</_></rects></_>
    <_>
      <rects>
        <_>
          0 6 2 1 -1.</_>
        <_>
          1 6 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 0 29 6 -1.</_>
        <_>
          7 2 29 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 3 28 4 -1.</_>
        <_>
          4 4 28 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          20 3 1 3 -1.</_>
        <_>
          20 4 1 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 3 15 2 -1.</_>
        <_>
          11 4 15 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 1 15 9 -1.</_>
        <_>
          16 4 5 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          33 1 3 8 -1.</_>
        <_>
          34 1 1 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 0 24 4 -1.</_>
        <_>
          9 1 24 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 11 4 -1.</_>
        <_>
          12 1 11 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 6 22 6 -1.</_>
        <_>
          11 9 22 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 0 25 12 -1.</_>
        <_>
          8 4 25 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 3 2 5 -1.</_>
        <_>
          2 3 1 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 6 4 -1.</_>
        <_>
          3 3 3 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 3 5 2 -1.</_>
        <_>
          15 4 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 34 2 -1.</_>
        <_>
          1 1 34 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 6 23 6 -1.</_>
        <_>
          7 9 23 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          26 0 8 4 -1.</_>
        <_>
          26 2 8 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          29 0 6 12 -1.</_>
        <_>
          29 6 6 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          24 2 12 3 -1.</_>
        <_>
          28 3 4 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          24 3 4 8 -1.</_>
        <_>
          26 3 2 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 10 1 -1.</_>
        <_>
          5 3 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 4 16 8 -1.</_>
        <_>
          9 4 8 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 4 7 -1.</_>
        <_>
          2 0 2 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 14 12 -1.</_>
        <_>
          1 3 14 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          24 5 10 1 -1.</_>
        <_>
          29 5 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 8 14 4 -1.</_>
        <_>
          11 9 14 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 0 5 6 -1.</_>
        <_>
          11 2 5 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          6 3 21 8 -1.</_>
        <_>
          6 7 21 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 7 34 4 -1.</_>
        <_>
          0 9 34 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          23 4 12 1 -1.</_>
        <_>
          26 4 6 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 5 1 4 -1.</_>
        <_>
          1 7 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 27 8 -1.</_>
        <_>
          3 2 27 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 21 8 -1.</_>
        <_>
          1 2 21 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          31 4 4 3 -1.</_>
        <_>
          33 4 2 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 2 17 10 -1.</_>
        <_>
          9 7 17 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 6 7 -1.</_>
        <_>
          3 1 2 7 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 7 2 3 -1.</_>
        <_>
          1 7 1 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          27 2 9 3 -1.</_>
        <_>
          30 2 3 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          2 2 3 5 -1.</_>
        <_>
          3 2 1 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          25 8 3 3 -1.</_>
        <_>
          25 9 3 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 29 4 -1.</_>
        <_>
          6 2 29 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 4 36 1 -1.</_>
        <_>
          9 4 18 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 0 20 11 -1.</_>
        <_>
          13 0 10 11 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 8 16 1 -1.</_>
        <_>
          11 8 8 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 10 7 2 -1.</_>
        <_>
          2 11 7 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 11 4 1 -1.</_>
        <_>
          2 11 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 10 2 2 -1.</_>
        <_>
          2 10 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 3 11 4 -1.</_>
        <_>
          4 5 11 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 5 4 4 -1.</_>
        <_>
          34 5 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 21 9 -1.</_>
        <_>
          7 3 7 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          34 1 2 9 -1.</_>
        <_>
          34 4 2 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 11 33 1 -1.</_>
        <_>
          12 11 11 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          26 3 1 2 -1.</_>
        <_>
          26 4 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 8 11 -1.</_>
        <_>
          2 0 4 11 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 2 12 -1.</_>
        <_>
          1 0 1 12 2.</_></rects></_>
    <_>
      <rects>
        <_>
          32 10 3 2 -1.</_>
        <_>
          33 10 1 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          26 0 3 3 -1.</_>
        <_>
          27 1 1 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          21 0 9 3 -1.</_>
        <_>
          21 1 9 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 3 22 2 -1.</_>
        <_>
          1 4 22 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 9 9 3 -1.</_>
        <_>
          15 10 9 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          20 2 5 10 -1.</_>
        <_>
          20 7 5 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 3 28 3 -1.</_>
        <_>
          4 4 28 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 8 9 -1.</_>
        <_>
          3 2 4 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 3 3 9 -1.</_>
        <_>
          10 6 1 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          3 11 30 1 -1.</_>
        <_>
          18 11 15 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 7 1 4 -1.</_>
        <_>
          3 9 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          28 3 8 8 -1.</_>
        <_>
          30 3 4 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 26 1 -1.</_>
        <_>
          14 0 13 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 12 5 -1.</_>
        <_>
          3 1 6 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 12 6 -1.</_>
        <_>
          5 1 4 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          21 0 15 9 -1.</_>
        <_>
          26 3 5 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          12 3 11 8 -1.</_>
        <_>
          12 7 11 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 0 3 6 -1.</_>
        <_>
          15 3 3 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 3 10 -1.</_>
        <_>
          0 5 3 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 4 2 8 -1.</_>
        <_>
          1 4 1 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          31 2 4 7 -1.</_>
        <_>
          33 2 2 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 31 12 -1.</_>
        <_>
          1 3 31 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 4 10 1 -1.</_>
        <_>
          7 4 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          31 3 3 8 -1.</_>
        <_>
          32 3 1 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 3 22 2 -1.</_>
        <_>
          3 4 22 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 3 4 8 -1.</_>
        <_>
          16 5 4 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 3 3 7 -1.</_>
        <_>
          3 3 1 7 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 36 6 -1.</_>
        <_>
          0 4 36 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 22 1 -1.</_>
        <_>
          23 0 11 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 4 8 4 -1.</_>
        <_>
          21 4 4 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 8 7 -1.</_>
        <_>
          2 0 4 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          24 0 6 12 -1.</_>
        <_>
          26 4 2 4 9.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 24 4 -1.</_>
        <_>
          12 1 24 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          22 0 8 4 -1.</_>
        <_>
          22 1 8 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 9 3 2 -1.</_>
        <_>
          16 9 1 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 6 18 1 -1.</_>
        <_>
          20 6 9 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 6 4 -1.</_>
        <_>
          3 1 2 4 3.</_></rects></_></features></cascade>
</opencv_storage>
