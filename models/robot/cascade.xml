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
  <stageNum>15</stageNum>
  <stages>
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.5993936061859131e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -2.2070622444152832e-01</internalNodes>
          <leafValues>
            8.2810384035110474e-01 -9.1848117113113403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 5.9919700026512146e-02</internalNodes>
          <leafValues>
            -8.6895602941513062e-01 8.0803614854812622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.7694277688860893e-02</internalNodes>
          <leafValues>
            8.2749885320663452e-01 -6.9713187217712402e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.7603030204772949e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 4.3516926467418671e-02</internalNodes>
          <leafValues>
            -6.7976379394531250e-01 9.0858417749404907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -1.3601672649383545e-01</internalNodes>
          <leafValues>
            6.1905759572982788e-01 -8.6499398946762085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -6.3805907964706421e-02</internalNodes>
          <leafValues>
            5.6987237930297852e-01 -9.6748286485671997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 9.9493758752942085e-03</internalNodes>
          <leafValues>
            -7.8541660308837891e-01 4.6083843708038330e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.6444698572158813e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 7 -6.6365152597427368e-02</internalNodes>
          <leafValues>
            9.5146161317825317e-01 -6.4386588335037231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.3387678191065788e-02</internalNodes>
          <leafValues>
            5.8193695545196533e-01 -9.0359050035476685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.4495959281921387e-02</internalNodes>
          <leafValues>
            6.8202787637710571e-01 -8.0366450548171997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -7.2214878164231777e-03</internalNodes>
          <leafValues>
            8.4117460250854492e-01 -4.5189049839973450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -1.6735799610614777e-02</internalNodes>
          <leafValues>
            4.6822324395179749e-01 -7.1546983718872070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -4.0547586977481842e-02</internalNodes>
          <leafValues>
            6.9031929969787598e-01 -5.0036132335662842e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.6630090475082397e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 13 -7.7038779854774475e-02</internalNodes>
          <leafValues>
            9.0780526399612427e-01 -6.0226714611053467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 3.0747253447771072e-02</internalNodes>
          <leafValues>
            -7.6127874851226807e-01 5.3251248598098755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -5.2275903522968292e-02</internalNodes>
          <leafValues>
            3.9194896817207336e-01 -8.9887648820877075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -1.7874622717499733e-02</internalNodes>
          <leafValues>
            3.5384491086006165e-01 -7.4355286359786987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.3402006588876247e-02</internalNodes>
          <leafValues>
            7.1216338872909546e-01 -4.5286744832992554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -1.6114749014377594e-02</internalNodes>
          <leafValues>
            3.7872800230979919e-01 -6.9566977024078369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -1.1196210980415344e-02</internalNodes>
          <leafValues>
            3.1970885396003723e-01 -6.4962637424468994e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.5969244241714478e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 20 -5.9718795120716095e-02</internalNodes>
          <leafValues>
            8.6509025096893311e-01 -6.6681849956512451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -6.6590080969035625e-03</internalNodes>
          <leafValues>
            5.5776315927505493e-01 -6.3350147008895874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -9.9381670355796814e-02</internalNodes>
          <leafValues>
            3.9583450555801392e-01 -8.0509185791015625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -1.8020218610763550e-01</internalNodes>
          <leafValues>
            4.0234649181365967e-01 -6.4702373743057251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -6.9804927334189415e-03</internalNodes>
          <leafValues>
            7.0528900623321533e-01 -3.8688227534294128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -7.9377163201570511e-03</internalNodes>
          <leafValues>
            5.1790946722030640e-01 -4.7821468114852905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -3.5585429519414902e-02</internalNodes>
          <leafValues>
            2.7268141508102417e-01 -8.1838691234588623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -1.7352482303977013e-02</internalNodes>
          <leafValues>
            7.4673855304718018e-01 -3.4036770462989807e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.6990437507629395e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 27 -4.1310772299766541e-02</internalNodes>
          <leafValues>
            8.1607419252395630e-01 -6.3176870346069336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.2316456995904446e-02</internalNodes>
          <leafValues>
            3.9759653806686401e-01 -7.8116315603256226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 9.1331591829657555e-04</internalNodes>
          <leafValues>
            -8.1250298023223877e-01 3.5015812516212463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -6.2151481397449970e-03</internalNodes>
          <leafValues>
            4.5589849352836609e-01 -4.5576772093772888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -5.5130165070295334e-02</internalNodes>
          <leafValues>
            3.5127755999565125e-01 -5.4651927947998047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 7.3740435764193535e-03</internalNodes>
          <leafValues>
            -8.6541891098022461e-01 1.9679269194602966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -8.1976344808936119e-03</internalNodes>
          <leafValues>
            5.1030534505844116e-01 -4.0409073233604431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -7.9815573990345001e-03</internalNodes>
          <leafValues>
            4.4304034113883972e-01 -3.7136128544807434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 2.3830202408134937e-03</internalNodes>
          <leafValues>
            1.8082663416862488e-01 -8.5535806417465210e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-2.2900531291961670e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 35 -5.8705758303403854e-02</internalNodes>
          <leafValues>
            7.1618759632110596e-01 -6.2320810556411743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 5.7932420168071985e-04</internalNodes>
          <leafValues>
            -6.9808053970336914e-01 3.7022399902343750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -2.8364920988678932e-02</internalNodes>
          <leafValues>
            4.5083180069923401e-01 -5.9735953807830811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -2.6773972436785698e-02</internalNodes>
          <leafValues>
            3.0943474173545837e-01 -7.4498194456100464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.1731838807463646e-02</internalNodes>
          <leafValues>
            2.5876241922378540e-01 -6.1611378192901611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 3.3983020111918449e-03</internalNodes>
          <leafValues>
            -2.6143455505371094e-01 6.0363185405731201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -9.0533588081598282e-03</internalNodes>
          <leafValues>
            5.5331939458847046e-01 -2.7158263325691223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 3.2989151775836945e-02</internalNodes>
          <leafValues>
            -7.7539587020874023e-01 2.3375923931598663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -1.4192978851497173e-03</internalNodes>
          <leafValues>
            2.4097661674022675e-01 -5.3689777851104736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -8.3610489964485168e-03</internalNodes>
          <leafValues>
            2.4716341495513916e-01 -5.0438517332077026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -3.1853872351348400e-03</internalNodes>
          <leafValues>
            2.4437701702117920e-01 -4.8884171247482300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 1.4529093168675900e-03</internalNodes>
          <leafValues>
            1.7165103554725647e-01 -6.7470914125442505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1.5907057968433946e-04</internalNodes>
          <leafValues>
            2.0688709616661072e-01 -4.9143680930137634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -6.8904820363968611e-04</internalNodes>
          <leafValues>
            -6.8406367301940918e-01 1.5495592355728149e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-2.0544636249542236e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 48 -3.3278137445449829e-02</internalNodes>
          <leafValues>
            7.2522306442260742e-01 -5.4920494556427002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -1.2598114088177681e-02</internalNodes>
          <leafValues>
            4.7168496251106262e-01 -4.0951660275459290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.5013491734862328e-02</internalNodes>
          <leafValues>
            2.1971747279167175e-01 -8.9627009630203247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -2.3088801652193069e-02</internalNodes>
          <leafValues>
            4.6907874941825867e-01 -4.3831723928451538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -9.5885358750820160e-03</internalNodes>
          <leafValues>
            3.9606884121894836e-01 -4.2585876584053040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -2.5345399975776672e-02</internalNodes>
          <leafValues>
            2.6079055666923523e-01 -6.6437667608261108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -9.8015721887350082e-03</internalNodes>
          <leafValues>
            3.4848544001579285e-01 -4.4784811139106750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -8.9419219875708222e-04</internalNodes>
          <leafValues>
            -7.4926316738128662e-01 1.5454646944999695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 1.9128455314785242e-03</internalNodes>
          <leafValues>
            1.6237318515777588e-01 -6.6128826141357422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 6.1521874158643186e-05</internalNodes>
          <leafValues>
            2.2736853361129761e-01 -4.4426906108856201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 2.7923295274376869e-03</internalNodes>
          <leafValues>
            -1.9623027741909027e-01 5.2343374490737915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -1.3707403559237719e-04</internalNodes>
          <leafValues>
            -6.1040002107620239e-01 1.6920869052410126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 1.3565628323704004e-03</internalNodes>
          <leafValues>
            -4.1715878248214722e-01 2.6074624061584473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 1.9410032546147704e-03</internalNodes>
          <leafValues>
            1.7108182609081268e-01 -6.0117244720458984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -9.9948942661285400e-03</internalNodes>
          <leafValues>
            1.4379879832267761e-01 -6.8577748537063599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 1.4281303156167269e-03</internalNodes>
          <leafValues>
            1.4347571134567261e-01 -5.8376258611679077e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-2.2416744232177734e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 62 -6.0491692274808884e-03</internalNodes>
          <leafValues>
            6.7931479215621948e-01 -4.7369661927223206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 1.0070078074932098e-02</internalNodes>
          <leafValues>
            -6.3571465015411377e-01 3.3654284477233887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -1.6449154354631901e-03</internalNodes>
          <leafValues>
            6.2589412927627563e-01 -4.0692016482353210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -6.9602616131305695e-03</internalNodes>
          <leafValues>
            2.3651869595050812e-01 -6.6718405485153198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -1.8228569626808167e-01</internalNodes>
          <leafValues>
            2.4660353362560272e-01 -6.2468153238296509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 6.2224245630204678e-03</internalNodes>
          <leafValues>
            -1.9387538731098175e-01 6.2757557630538940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -5.2093934267759323e-02</internalNodes>
          <leafValues>
            1.7314898967742920e-01 -7.4028408527374268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -1.7728441953659058e-01</internalNodes>
          <leafValues>
            3.3454626798629761e-01 -3.8322097063064575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -4.9928821623325348e-02</internalNodes>
          <leafValues>
            3.3090186119079590e-01 -3.0335229635238647e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -8.3720972761511803e-03</internalNodes>
          <leafValues>
            2.2712482511997223e-01 -4.4952049851417542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -1.1402356904000044e-03</internalNodes>
          <leafValues>
            2.3812955617904663e-01 -4.2280963063240051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -2.6353052817285061e-03</internalNodes>
          <leafValues>
            4.7271889448165894e-01 -2.4897234141826630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.2066524475812912e-02</internalNodes>
          <leafValues>
            -6.8795382976531982e-01 1.3512103259563446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 6.9118458777666092e-03</internalNodes>
          <leafValues>
            -1.6801209747791290e-01 5.4334181547164917e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 2.4682451039552689e-03</internalNodes>
          <leafValues>
            -6.7369055747985840e-01 1.5303154289722443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 7.3910407081712037e-05</internalNodes>
          <leafValues>
            1.5686403214931488e-01 -4.9996906518936157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 1.7443813849240541e-03</internalNodes>
          <leafValues>
            1.2308551371097565e-01 -6.7101973295211792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -1.1333510279655457e-02</internalNodes>
          <leafValues>
            -7.3618066310882568e-01 8.1711299717426300e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 1.9340508151799440e-04</internalNodes>
          <leafValues>
            1.4483757317066193e-01 -4.4564050436019897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -7.2964197024703026e-03</internalNodes>
          <leafValues>
            -9.0423637628555298e-01 6.7364498972892761e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 3.4641116508282721e-04</internalNodes>
          <leafValues>
            -3.7270584702491760e-01 1.7729002237319946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.0461515523493290e-03</internalNodes>
          <leafValues>
            1.3926392793655396e-01 -5.1230370998382568e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-2.1485884189605713e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 81 -4.7762855887413025e-02</internalNodes>
          <leafValues>
            6.3880139589309692e-01 -4.6974042057991028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 9.5223672688007355e-03</internalNodes>
          <leafValues>
            -2.6676109433174133e-01 6.9507676362991333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -7.4221715331077576e-03</internalNodes>
          <leafValues>
            2.5494825839996338e-01 -7.5237548351287842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -9.8409894853830338e-03</internalNodes>
          <leafValues>
            5.0746691226959229e-01 -3.3812782168388367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -1.2006447650492191e-03</internalNodes>
          <leafValues>
            2.5836536288261414e-01 -5.1684218645095825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -2.5177460908889771e-01</internalNodes>
          <leafValues>
            5.2469044923782349e-01 -2.7846798300743103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.2993521522730589e-03</internalNodes>
          <leafValues>
            1.8230852484703064e-01 -7.3504137992858887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -2.0070541650056839e-03</internalNodes>
          <leafValues>
            2.1130411326885223e-01 -4.8518154025077820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 3.8136169314384460e-02</internalNodes>
          <leafValues>
            -7.6154524087905884e-01 1.2502917647361755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -8.2455411553382874e-02</internalNodes>
          <leafValues>
            1.6578847169876099e-01 -5.3814744949340820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -9.5721937716007233e-02</internalNodes>
          <leafValues>
            3.0581149458885193e-01 -3.0813762545585632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.8187169916927814e-03</internalNodes>
          <leafValues>
            1.0608856379985809e-01 -8.1541031599044800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 6.8269815528765321e-05</internalNodes>
          <leafValues>
            1.2954863905906677e-01 -5.2924156188964844e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 3.7841759622097015e-03</internalNodes>
          <leafValues>
            -1.6342510282993317e-01 5.4683607816696167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -1.2588223908096552e-03</internalNodes>
          <leafValues>
            -6.9108021259307861e-01 1.4381040632724762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -1.9183306721970439e-04</internalNodes>
          <leafValues>
            -5.5000615119934082e-01 1.4040400087833405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 3.2400784548372030e-03</internalNodes>
          <leafValues>
            -6.4557325839996338e-01 9.1787524521350861e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -2.9456252232193947e-03</internalNodes>
          <leafValues>
            1.7311522364616394e-01 -3.8237535953521729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 1.8022481352090836e-02</internalNodes>
          <leafValues>
            1.2722031772136688e-01 -5.9362757205963135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 8.9139037299901247e-04</internalNodes>
          <leafValues>
            -3.4782019257545471e-01 1.7591883242130280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -4.8765572719275951e-03</internalNodes>
          <leafValues>
            3.0470615625381470e-01 -2.3048995435237885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -2.0058653317391872e-03</internalNodes>
          <leafValues>
            2.9172039031982422e-01 -2.4538454413414001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -5.1739867776632309e-03</internalNodes>
          <leafValues>
            1.5958468616008759e-01 -4.9552714824676514e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>26</maxWeakCount>
      <stageThreshold>-1.9722230434417725e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 48 -4.2002774775028229e-02</internalNodes>
          <leafValues>
            5.3655380010604858e-01 -4.5465400815010071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -1.8819155171513557e-02</internalNodes>
          <leafValues>
            5.0457346439361572e-01 -4.2806673049926758e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -2.1400267258286476e-02</internalNodes>
          <leafValues>
            4.1990461945533752e-01 -3.4788817167282104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -4.0785381570458412e-03</internalNodes>
          <leafValues>
            1.9011761248111725e-01 -7.4767094850540161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -1.0814387351274490e-02</internalNodes>
          <leafValues>
            1.3660199940204620e-01 -6.2287282943725586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -3.4332115203142166e-02</internalNodes>
          <leafValues>
            1.5891057252883911e-01 -6.0830253362655640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -3.8064636290073395e-02</internalNodes>
          <leafValues>
            1.0112705826759338e-01 -7.5549888610839844e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -1.7697692383080721e-03</internalNodes>
          <leafValues>
            4.7735184431076050e-01 -2.0060513913631439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 8.5261490312404931e-05</internalNodes>
          <leafValues>
            2.0364832878112793e-01 -4.6418562531471252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -6.1663059750571847e-04</internalNodes>
          <leafValues>
            -7.1991497278213501e-01 1.1360604315996170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 3.9302073419094086e-03</internalNodes>
          <leafValues>
            -1.7254342138767242e-01 5.2916836738586426e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 6.2580380472354591e-05</internalNodes>
          <leafValues>
            2.2422921657562256e-01 -3.8307973742485046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -1.5362294390797615e-02</internalNodes>
          <leafValues>
            -5.5244660377502441e-01 1.3461115956306458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 4.4433976290747523e-04</internalNodes>
          <leafValues>
            -3.9011046290397644e-01 1.9323368370532990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -4.8615122213959694e-03</internalNodes>
          <leafValues>
            3.7871971726417542e-01 -2.1988944709300995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 4.0054670535027981e-04</internalNodes>
          <leafValues>
            1.2303023040294647e-01 -5.9985512495040894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -5.3562788525596261e-04</internalNodes>
          <leafValues>
            -6.1640489101409912e-01 9.7502343356609344e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 8.7985256686806679e-04</internalNodes>
          <leafValues>
            -3.4860756993293762e-01 2.0296436548233032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 8.6532731074839830e-04</internalNodes>
          <leafValues>
            -1.8679548799991608e-01 4.0873691439628601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -4.6267514117062092e-03</internalNodes>
          <leafValues>
            3.8699120283126831e-01 -1.7677837610244751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -2.3965770378708839e-03</internalNodes>
          <leafValues>
            2.8316655755043030e-01 -2.7415090799331665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 1.7758007161319256e-03</internalNodes>
          <leafValues>
            1.0558222234249115e-01 -6.3881677389144897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -4.2715165764093399e-03</internalNodes>
          <leafValues>
            1.6435471177101135e-01 -3.8613566756248474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -1.1650049127638340e-03</internalNodes>
          <leafValues>
            -6.2494242191314697e-01 1.0326849669218063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -9.1140784323215485e-02</internalNodes>
          <leafValues>
            -8.3474117517471313e-01 6.1701100319623947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -7.6729425927624106e-05</internalNodes>
          <leafValues>
            -5.3340274095535278e-01 8.7972007691860199e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-1.8251597881317139e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 121 -9.8050042986869812e-02</internalNodes>
          <leafValues>
            5.0959938764572144e-01 -4.3963870406150818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -1.5982590615749359e-02</internalNodes>
          <leafValues>
            4.5258432626724243e-01 -4.3204653263092041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -4.6717073768377304e-02</internalNodes>
          <leafValues>
            5.0628554821014404e-01 -3.0713993310928345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 7.0217391476035118e-04</internalNodes>
          <leafValues>
            -6.7069780826568604e-01 2.1541789174079895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -9.2000479344278574e-04</internalNodes>
          <leafValues>
            2.4386595189571381e-01 -3.8621950149536133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -3.5263925790786743e-02</internalNodes>
          <leafValues>
            1.2922275066375732e-01 -6.9428610801696777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 2.0686589414253831e-04</internalNodes>
          <leafValues>
            1.4473596215248108e-01 -5.6837940216064453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -7.2672860696911812e-03</internalNodes>
          <leafValues>
            2.6072937250137329e-01 -3.3903840184211731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.1884565901709720e-04</internalNodes>
          <leafValues>
            -4.3749308586120605e-01 1.8479157984256744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 7.4751265347003937e-03</internalNodes>
          <leafValues>
            -8.2382845878601074e-01 8.6766682565212250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 4.0123891085386276e-03</internalNodes>
          <leafValues>
            -1.8592326343059540e-01 4.9790239334106445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -3.9635226130485535e-03</internalNodes>
          <leafValues>
            3.9286038279533386e-01 -1.8017244338989258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -3.3028546720743179e-02</internalNodes>
          <leafValues>
            1.3260835409164429e-01 -5.4647177457809448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -2.9150643968023360e-04</internalNodes>
          <leafValues>
            1.5246820449829102e-01 -4.1991978883743286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 3.8691295776516199e-03</internalNodes>
          <leafValues>
            1.4909049868583679e-01 -4.1556787490844727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -7.3403880000114441e-02</internalNodes>
          <leafValues>
            2.3270100355148315e-01 -3.3860465884208679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -7.9767480492591858e-03</internalNodes>
          <leafValues>
            -6.0316103696823120e-01 9.7200818359851837e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -5.9299929998815060e-03</internalNodes>
          <leafValues>
            2.3207964003086090e-01 -2.9916819930076599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 6.3563507865183055e-05</internalNodes>
          <leafValues>
            1.6022945940494537e-01 -3.7541577219963074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -2.7189953470951878e-05</internalNodes>
          <leafValues>
            -2.4688044190406799e-01 2.7801069617271423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 3.8128201849758625e-03</internalNodes>
          <leafValues>
            -1.0247117280960083e-01 5.9438675642013550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 3.0114366381894797e-05</internalNodes>
          <leafValues>
            1.5216276049613953e-01 -3.8953191041946411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 2.2951059509068727e-03</internalNodes>
          <leafValues>
            7.2771698236465454e-02 -6.9209885597229004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -2.5671515613794327e-02</internalNodes>
          <leafValues>
            -6.3747167587280273e-01 7.9716645181179047e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -9.8415939137339592e-03</internalNodes>
          <leafValues>
            -7.0732611417770386e-01 6.9839239120483398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -1.0769104119390249e-03</internalNodes>
          <leafValues>
            -2.6412519812583923e-01 1.8740822374820709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 1.4225885272026062e-01</internalNodes>
          <leafValues>
            -8.3553656935691833e-02 7.9087698459625244e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.9534579515457153e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 142 4.6468819491565228e-03</internalNodes>
          <leafValues>
            -3.8601753115653992e-01 5.8970320224761963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -6.4544887281954288e-03</internalNodes>
          <leafValues>
            4.8852527141571045e-01 -3.2263368368148804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 -2.8120684623718262e-01</internalNodes>
          <leafValues>
            2.2077928483486176e-01 -5.6304335594177246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 3.9301495999097824e-03</internalNodes>
          <leafValues>
            -2.5868460536003113e-01 3.9236995577812195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -9.0459070634096861e-04</internalNodes>
          <leafValues>
            2.1791461110115051e-01 -4.6572354435920715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -4.1011441498994827e-03</internalNodes>
          <leafValues>
            3.2708269357681274e-01 -2.7669107913970947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -2.2075831890106201e-02</internalNodes>
          <leafValues>
            2.0092369616031647e-01 -5.4066634178161621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -4.6441011363640428e-04</internalNodes>
          <leafValues>
            1.6717398166656494e-01 -4.8264369368553162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -3.5888105630874634e-02</internalNodes>
          <leafValues>
            1.3544432818889618e-01 -5.8282250165939331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -1.4565796300303191e-04</internalNodes>
          <leafValues>
            1.9687214493751526e-01 -3.9142817258834839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -2.8071114793419838e-03</internalNodes>
          <leafValues>
            8.8904544711112976e-02 -7.9735475778579712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 3.2774196006357670e-03</internalNodes>
          <leafValues>
            -1.7873486876487732e-01 4.1980805993080139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -2.5329297780990601e-01</internalNodes>
          <leafValues>
            2.2067041695117950e-01 -2.5991451740264893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1.3082646764814854e-03</internalNodes>
          <leafValues>
            -1.1287465691566467e-01 5.2363121509552002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 6.4929103245958686e-04</internalNodes>
          <leafValues>
            9.5408238470554352e-02 -6.2741374969482422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -1.4911663311067969e-04</internalNodes>
          <leafValues>
            -4.0856042504310608e-01 1.2654806673526764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 2.6106997393071651e-03</internalNodes>
          <leafValues>
            7.9295501112937927e-02 -6.5276384353637695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -3.4446053206920624e-02</internalNodes>
          <leafValues>
            -4.5385709404945374e-01 1.1609334498643875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.0442932136356831e-02</internalNodes>
          <leafValues>
            6.7664325237274170e-02 -7.7256244421005249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -2.7668913389788941e-05</internalNodes>
          <leafValues>
            -3.2051822543144226e-01 1.6321855783462524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 3.2338415621779859e-05</internalNodes>
          <leafValues>
            1.5146139264106750e-01 -3.3384624123573303e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -5.8239595091436058e-05</internalNodes>
          <leafValues>
            -3.7947636842727661e-01 1.3003994524478912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 1.2997821904718876e-03</internalNodes>
          <leafValues>
            9.3367017805576324e-02 -5.3928357362747192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 4.2102392762899399e-04</internalNodes>
          <leafValues>
            -1.5420345962047577e-01 3.4472161531448364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -4.5123486779630184e-04</internalNodes>
          <leafValues>
            -5.5732506513595581e-01 9.8640784621238708e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.1701943352818489e-02</internalNodes>
          <leafValues>
            -5.4676824808120728e-01 8.4551282227039337e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -1.2108922936022282e-02</internalNodes>
          <leafValues>
            -5.4871046543121338e-01 8.6388550698757172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 9.0747475624084473e-02</internalNodes>
          <leafValues>
            1.4352649450302124e-01 -3.5905906558036804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 1.4877746812999249e-02</internalNodes>
          <leafValues>
            -4.1122707724571228e-01 1.3774390518665314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 2.8366158949211240e-04</internalNodes>
          <leafValues>
            -3.4882122278213501e-01 1.5077979862689972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 3.0375708593055606e-04</internalNodes>
          <leafValues>
            1.1353563517332077e-01 -5.0010251998901367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -3.2101832330226898e-03</internalNodes>
          <leafValues>
            9.8784238100051880e-02 -5.2405542135238647e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -2.5937741156667471e-04</internalNodes>
          <leafValues>
            -4.5467478036880493e-01 1.1048111319541931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -4.1540330275893211e-03</internalNodes>
          <leafValues>
            3.0112758278846741e-01 -1.8014071881771088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 1.2762827100232244e-04</internalNodes>
          <leafValues>
            2.0530930161476135e-01 -3.0035835504531860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 1.0572419269010425e-03</internalNodes>
          <leafValues>
            9.0840853750705719e-02 -5.4164642095565796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -6.8561115767806768e-04</internalNodes>
          <leafValues>
            -4.8125547170639038e-01 9.2234335839748383e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-1.9170509576797485e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 172 -2.1386803127825260e-03</internalNodes>
          <leafValues>
            6.4960902929306030e-01 -3.6026793718338013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -2.5457651354372501e-03</internalNodes>
          <leafValues>
            5.0429099798202515e-01 -3.0480384826660156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -4.3241791427135468e-02</internalNodes>
          <leafValues>
            2.2331824898719788e-01 -6.7495381832122803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -5.6107770651578903e-03</internalNodes>
          <leafValues>
            1.4905063807964325e-01 -5.9162253141403198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 2.0063314586877823e-03</internalNodes>
          <leafValues>
            -2.0892621576786041e-01 4.5140540599822998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -1.6669850447215140e-04</internalNodes>
          <leafValues>
            2.0561710000038147e-01 -4.5956525206565857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -2.4183463305234909e-02</internalNodes>
          <leafValues>
            1.8158408999443054e-01 -4.2685148119926453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -1.4448007941246033e-01</internalNodes>
          <leafValues>
            3.1513673067092896e-01 -2.4076455831527710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -6.7403363063931465e-03</internalNodes>
          <leafValues>
            2.0105029642581940e-01 -3.4629550576210022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 2.9300227761268616e-03</internalNodes>
          <leafValues>
            -7.2085738182067871e-01 8.8415615260601044e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -2.9251822270452976e-03</internalNodes>
          <leafValues>
            1.2836711108684540e-01 -4.7515824437141418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -6.0557224787771702e-03</internalNodes>
          <leafValues>
            2.9499813914299011e-01 -2.3834639787673950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -5.0439098849892616e-03</internalNodes>
          <leafValues>
            -6.8839842081069946e-01 1.0491337627172470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 6.6214590333402157e-04</internalNodes>
          <leafValues>
            1.0178842395544052e-01 -5.1717019081115723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 9.8943593911826611e-05</internalNodes>
          <leafValues>
            1.1771561950445175e-01 -4.6424746513366699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 9.2142197536304593e-04</internalNodes>
          <leafValues>
            9.6229009330272675e-02 -6.1161524057388306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -1.1887211439898238e-04</internalNodes>
          <leafValues>
            -5.6095492839813232e-01 9.9305517971515656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -2.2284379228949547e-02</internalNodes>
          <leafValues>
            -5.2331197261810303e-01 9.5469497144222260e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 6.3133588992059231e-04</internalNodes>
          <leafValues>
            -1.5306514501571655e-01 3.8498324155807495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 6.3220497395377606e-05</internalNodes>
          <leafValues>
            1.7214198410511017e-01 -3.5630741715431213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -5.4470062255859375e-02</internalNodes>
          <leafValues>
            -7.1381419897079468e-01 8.2262240350246429e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 1.2010138016194105e-03</internalNodes>
          <leafValues>
            -1.1262563616037369e-01 6.0540288686752319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -3.1494480936089531e-05</internalNodes>
          <leafValues>
            -2.0681293308734894e-01 2.6021116971969604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.5021089348010719e-04</internalNodes>
          <leafValues>
            -3.7474146485328674e-01 1.4258466660976410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -4.7795465216040611e-03</internalNodes>
          <leafValues>
            2.4572792649269104e-01 -1.9447338581085205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -5.1330043934285641e-03</internalNodes>
          <leafValues>
            3.0784803628921509e-01 -1.6946427524089813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 5.7108118198812008e-04</internalNodes>
          <leafValues>
            -3.6340910196304321e-01 1.5899527072906494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 6.6226144554093480e-05</internalNodes>
          <leafValues>
            1.7367114126682281e-01 -3.6751362681388855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -2.9689068469451740e-05</internalNodes>
          <leafValues>
            -3.0202162265777588e-01 1.8171927332878113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -4.2504481971263885e-03</internalNodes>
          <leafValues>
            4.9453669786453247e-01 -1.3963776826858521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -7.2797960601747036e-03</internalNodes>
          <leafValues>
            3.7224549055099487e-01 -1.3574171066284180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -8.2748581189662218e-04</internalNodes>
          <leafValues>
            1.6801302134990692e-01 -3.5074824094772339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 2.1123043261468410e-03</internalNodes>
          <leafValues>
            -1.3441874086856842e-01 3.9261797070503235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 2.4767061695456505e-03</internalNodes>
          <leafValues>
            -4.6056246757507324e-01 1.2772725522518158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.2107877060770988e-02</internalNodes>
          <leafValues>
            -5.8209031820297241e-01 8.2855075597763062e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -2.8000887483358383e-02</internalNodes>
          <leafValues>
            -3.6032921075820923e-01 1.5131625533103943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -3.5566019505495206e-05</internalNodes>
          <leafValues>
            -2.1754309535026550e-01 2.3640479147434235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -7.8360113548114896e-04</internalNodes>
          <leafValues>
            1.5672427415847778e-01 -3.4652298688888550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 5.8980658650398254e-04</internalNodes>
          <leafValues>
            7.6378837227821350e-02 -6.2521779537200928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -6.7123752087354660e-03</internalNodes>
          <leafValues>
            2.8751823306083679e-01 -1.7418865859508514e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.9166039228439331e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 196 -1.0816001892089844e-01</internalNodes>
          <leafValues>
            5.1137101650238037e-01 -4.7192388772964478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -1.3614683412015438e-02</internalNodes>
          <leafValues>
            3.4553521871566772e-01 -5.1139187812805176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -3.0454024672508240e-02</internalNodes>
          <leafValues>
            4.2239496111869812e-01 -3.1443095207214355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -6.9106742739677429e-02</internalNodes>
          <leafValues>
            3.8556569814682007e-01 -2.8126803040504456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -4.9330311594530940e-04</internalNodes>
          <leafValues>
            1.6962398588657379e-01 -4.9340856075286865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -2.4530101567506790e-02</internalNodes>
          <leafValues>
            1.4219081401824951e-01 -5.6321746110916138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -2.4745505303144455e-02</internalNodes>
          <leafValues>
            9.3517065048217773e-02 -7.1333265304565430e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 7.0572388358414173e-04</internalNodes>
          <leafValues>
            -1.6445097327232361e-01 4.7528737783432007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.4082213640213013e-03</internalNodes>
          <leafValues>
            1.5065447986125946e-01 -4.5883876085281372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 5.2456767298281193e-03</internalNodes>
          <leafValues>
            -3.9534500241279602e-01 1.7525869607925415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 1.3469830155372620e-01</internalNodes>
          <leafValues>
            -9.8516471683979034e-02 7.9119890928268433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 3.2399073243141174e-02</internalNodes>
          <leafValues>
            1.5452817082405090e-01 -4.7931733727455139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -2.0541585981845856e-02</internalNodes>
          <leafValues>
            2.7853468060493469e-01 -2.6503306627273560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 3.5275137634016573e-05</internalNodes>
          <leafValues>
            1.1998932808637619e-01 -4.9908033013343811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -3.4858869184972718e-05</internalNodes>
          <leafValues>
            -5.1794695854187012e-01 9.7772091627120972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -2.1731916815042496e-02</internalNodes>
          <leafValues>
            6.1914926767349243e-01 -9.2345282435417175e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -7.6031200587749481e-03</internalNodes>
          <leafValues>
            -3.0553311109542847e-01 2.1291272342205048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -2.0434460020624101e-04</internalNodes>
          <leafValues>
            -5.5960756540298462e-01 1.0685124248266220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 5.6555680930614471e-03</internalNodes>
          <leafValues>
            -1.3576193153858185e-01 4.6553927659988403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 2.0169443450868130e-03</internalNodes>
          <leafValues>
            1.0005541890859604e-01 -7.2888696193695068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 7.7204778790473938e-04</internalNodes>
          <leafValues>
            -3.5266768932342529e-01 1.3981483876705170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -6.2041892670094967e-04</internalNodes>
          <leafValues>
            1.1278373003005981e-01 -4.4998234510421753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -1.4072356279939413e-03</internalNodes>
          <leafValues>
            2.9884621500968933e-01 -2.0645248889923096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 8.8291121646761894e-03</internalNodes>
          <leafValues>
            -8.8880911469459534e-02 6.1463361978530884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -1.0764203034341335e-03</internalNodes>
          <leafValues>
            -5.3678023815155029e-01 1.1739762872457504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -3.0114030232653022e-04</internalNodes>
          <leafValues>
            2.1754114329814911e-01 -2.3276196420192719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -4.6812050277367234e-04</internalNodes>
          <leafValues>
            -4.6557581424713135e-01 1.1499552428722382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 1.1125400196760893e-03</internalNodes>
          <leafValues>
            8.4539391100406647e-02 -5.7679504156112671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 9.9876034073531628e-04</internalNodes>
          <leafValues>
            -9.7056962549686432e-02 5.2844744920730591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 2.4305101484060287e-02</internalNodes>
          <leafValues>
            1.0774645209312439e-01 -5.1042473316192627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1.6574033070355654e-03</internalNodes>
          <leafValues>
            -9.4344154000282288e-02 6.6617262363433838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 3.2346393709303811e-05</internalNodes>
          <leafValues>
            1.6457214951515198e-01 -3.0559441447257996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -3.1165258405962959e-05</internalNodes>
          <leafValues>
            -2.9524242877960205e-01 1.8307209014892578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -3.0229580588638783e-03</internalNodes>
          <leafValues>
            4.7423076629638672e-01 -1.4519797265529633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -2.6712657927419059e-05</internalNodes>
          <leafValues>
            -2.3286417126655579e-01 2.7123191952705383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -1.8374899029731750e-01</internalNodes>
          <leafValues>
            5.1841986179351807e-01 -1.0558107495307922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 2.1120461169630289e-03</internalNodes>
          <leafValues>
            -2.2066338360309601e-01 2.1841584146022797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 2.3327365051954985e-03</internalNodes>
          <leafValues>
            7.6406538486480713e-02 -7.2263389825820923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 2.0682509057223797e-03</internalNodes>
          <leafValues>
            -1.5461038053035736e-01 3.4277942776679993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 5.8602448552846909e-04</internalNodes>
          <leafValues>
            9.7411356866359711e-02 -5.4556095600128174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -8.9187650009989738e-03</internalNodes>
          <leafValues>
            5.1048535108566284e-01 -9.9702268838882446e-02</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          0 3 20 15 -1.</_>
        <_>
          5 3 10 15 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 14 11 6 -1.</_>
        <_>
          4 17 11 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 6 18 -1.</_>
        <_>
          2 0 2 18 3.</_></rects></_>
    <_>
      <rects>
        <_>
          16 1 4 16 -1.</_>
        <_>
          18 1 2 16 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 8 20 11 -1.</_>
        <_>
          5 8 10 11 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 5 20 -1.</_>
        <_>
          6 5 5 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          10 16 2 4 -1.</_>
        <_>
          10 18 2 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 4 16 -1.</_>
        <_>
          2 1 2 16 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 6 20 2 -1.</_>
        <_>
          5 6 10 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 12 5 8 -1.</_>
        <_>
          8 14 5 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 1 3 10 -1.</_>
        <_>
          17 1 1 10 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 11 16 9 -1.</_>
        <_>
          4 11 8 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 15 9 -1.</_>
        <_>
          0 4 15 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 3 8 14 -1.</_>
        <_>
          2 3 4 14 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 14 7 6 -1.</_>
        <_>
          12 17 7 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 7 20 5 -1.</_>
        <_>
          5 7 10 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 11 4 9 -1.</_>
        <_>
          6 14 4 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          15 4 4 14 -1.</_>
        <_>
          16 4 2 14 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 0 5 16 -1.</_>
        <_>
          7 4 5 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 11 12 9 -1.</_>
        <_>
          11 11 4 9 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 5 9 15 -1.</_>
        <_>
          3 5 3 15 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 5 16 1 -1.</_>
        <_>
          8 5 8 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 8 16 12 -1.</_>
        <_>
          3 12 16 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 2 4 8 -1.</_>
        <_>
          2 2 2 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 16 19 3 -1.</_>
        <_>
          1 17 19 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 2 20 -1.</_>
        <_>
          12 5 2 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 4 4 11 -1.</_>
        <_>
          16 4 2 11 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 4 4 9 -1.</_>
        <_>
          2 4 2 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 9 18 2 -1.</_>
        <_>
          8 9 6 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          5 15 1 4 -1.</_>
        <_>
          5 17 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 2 13 4 -1.</_>
        <_>
          5 3 13 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 14 20 6 -1.</_>
        <_>
          5 14 10 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          10 6 2 14 -1.</_>
        <_>
          10 13 2 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 4 16 1 -1.</_>
        <_>
          4 4 8 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          10 8 5 6 -1.</_>
        <_>
          10 11 5 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 7 9 9 -1.</_>
        <_>
          3 7 3 9 3.</_></rects></_>
    <_>
      <rects>
        <_>
          10 17 1 2 -1.</_>
        <_>
          10 18 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 10 12 4 -1.</_>
        <_>
          12 10 4 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          5 0 3 18 -1.</_>
        <_>
          6 6 1 6 9.</_></rects></_>
    <_>
      <rects>
        <_>
          0 14 15 5 -1.</_>
        <_>
          5 14 5 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          10 0 6 5 -1.</_>
        <_>
          12 0 2 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          7 6 6 14 -1.</_>
        <_>
          7 13 6 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 14 9 6 -1.</_>
        <_>
          9 14 3 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 14 8 -1.</_>
        <_>
          7 1 7 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 7 9 12 -1.</_>
        <_>
          14 7 3 12 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 10 9 4 -1.</_>
        <_>
          4 12 9 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 0 8 4 -1.</_>
        <_>
          12 2 8 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 9 3 6 -1.</_>
        <_>
          9 12 3 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 2 8 5 -1.</_>
        <_>
          2 2 4 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 2 9 6 -1.</_>
        <_>
          6 4 9 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          12 5 3 15 -1.</_>
        <_>
          12 10 3 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 2 12 4 -1.</_>
        <_>
          11 2 6 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 12 12 2 -1.</_>
        <_>
          3 12 6 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 11 16 9 -1.</_>
        <_>
          8 11 8 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 7 4 6 -1.</_>
        <_>
          7 10 4 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 5 4 8 -1.</_>
        <_>
          4 9 4 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 14 2 -1.</_>
        <_>
          0 1 14 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 1 6 6 -1.</_>
        <_>
          6 1 2 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          18 5 2 14 -1.</_>
        <_>
          19 5 1 14 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 17 11 3 -1.</_>
        <_>
          4 18 11 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 18 6 2 -1.</_>
        <_>
          3 18 3 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 10 8 4 -1.</_>
        <_>
          8 12 8 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 5 3 3 -1.</_>
        <_>
          2 5 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 16 2 4 -1.</_>
        <_>
          8 18 2 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 7 3 1 -1.</_>
        <_>
          17 7 1 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          13 0 1 18 -1.</_>
        <_>
          13 6 1 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          5 2 12 1 -1.</_>
        <_>
          8 2 6 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 5 9 15 -1.</_>
        <_>
          2 10 9 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 20 10 -1.</_>
        <_>
          5 0 10 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 17 9 -1.</_>
        <_>
          1 4 17 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 12 12 8 -1.</_>
        <_>
          3 12 6 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 14 8 6 -1.</_>
        <_>
          10 14 4 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 10 3 7 -1.</_>
        <_>
          17 10 1 7 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 10 1 9 -1.</_>
        <_>
          0 13 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 2 9 8 -1.</_>
        <_>
          11 2 3 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          12 7 3 12 -1.</_>
        <_>
          12 13 3 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 2 10 -1.</_>
        <_>
          1 1 1 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 6 4 -1.</_>
        <_>
          2 2 6 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 18 4 2 -1.</_>
        <_>
          8 19 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 17 7 3 -1.</_>
        <_>
          6 18 7 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 19 12 1 -1.</_>
        <_>
          8 19 4 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 6 6 6 -1.</_>
        <_>
          2 6 2 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 2 12 2 -1.</_>
        <_>
          7 2 4 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 11 5 8 -1.</_>
        <_>
          9 13 5 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 8 4 6 -1.</_>
        <_>
          16 8 2 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 14 8 5 -1.</_>
        <_>
          5 14 4 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 15 9 -1.</_>
        <_>
          7 3 5 3 9.</_></rects></_>
    <_>
      <rects>
        <_>
          8 6 6 9 -1.</_>
        <_>
          8 9 6 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 10 7 10 -1.</_>
        <_>
          4 15 7 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          14 0 6 12 -1.</_>
        <_>
          16 4 2 4 9.</_></rects></_>
    <_>
      <rects>
        <_>
          6 2 8 12 -1.</_>
        <_>
          6 6 8 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 13 2 6 -1.</_>
        <_>
          1 13 1 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          10 2 6 8 -1.</_>
        <_>
          12 2 2 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 7 5 6 -1.</_>
        <_>
          8 9 5 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          15 16 2 4 -1.</_>
        <_>
          16 16 1 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 9 11 10 -1.</_>
        <_>
          9 14 11 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 13 2 6 -1.</_>
        <_>
          18 16 2 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 16 18 4 -1.</_>
        <_>
          1 17 18 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 3 10 -1.</_>
        <_>
          2 1 1 10 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 11 12 8 -1.</_>
        <_>
          12 11 4 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 12 9 3 -1.</_>
        <_>
          14 12 3 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          7 8 1 12 -1.</_>
        <_>
          7 11 1 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 8 18 2 -1.</_>
        <_>
          8 8 6 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 6 15 14 -1.</_>
        <_>
          5 6 5 14 3.</_></rects></_>
    <_>
      <rects>
        <_>
          10 5 8 15 -1.</_>
        <_>
          10 10 8 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 1 1 2 -1.</_>
        <_>
          4 2 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          10 14 6 6 -1.</_>
        <_>
          12 14 2 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          10 7 2 6 -1.</_>
        <_>
          10 10 2 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 14 2 -1.</_>
        <_>
          6 1 14 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 4 1 16 -1.</_>
        <_>
          0 8 1 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 18 4 2 -1.</_>
        <_>
          6 19 4 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 8 3 3 -1.</_>
        <_>
          2 8 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 8 2 4 -1.</_>
        <_>
          9 10 2 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 9 4 4 -1.</_>
        <_>
          6 11 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          11 1 4 6 -1.</_>
        <_>
          12 1 2 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          16 5 3 3 -1.</_>
        <_>
          17 5 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 8 6 9 -1.</_>
        <_>
          3 11 6 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 14 12 6 -1.</_>
        <_>
          6 14 6 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 10 8 2 -1.</_>
        <_>
          8 10 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 17 15 3 -1.</_>
        <_>
          8 18 5 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          18 0 2 17 -1.</_>
        <_>
          19 0 1 17 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 8 12 -1.</_>
        <_>
          2 0 4 12 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 2 6 6 -1.</_>
        <_>
          6 4 2 2 9.</_></rects></_>
    <_>
      <rects>
        <_>
          12 1 8 6 -1.</_>
        <_>
          14 1 4 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 12 6 8 -1.</_>
        <_>
          9 12 2 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 18 2 2 -1.</_>
        <_>
          1 18 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 15 12 5 -1.</_>
        <_>
          11 15 6 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 17 4 2 -1.</_>
        <_>
          1 17 2 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 1 8 6 -1.</_>
        <_>
          6 1 4 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 10 3 3 -1.</_>
        <_>
          2 10 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          2 6 18 6 -1.</_>
        <_>
          8 8 6 2 9.</_></rects></_>
    <_>
      <rects>
        <_>
          3 13 8 7 -1.</_>
        <_>
          5 13 4 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 7 2 10 -1.</_>
        <_>
          0 12 2 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 3 20 -1.</_>
        <_>
          3 5 3 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 10 4 8 -1.</_>
        <_>
          15 14 4 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 16 12 3 -1.</_>
        <_>
          5 17 12 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 2 9 1 -1.</_>
        <_>
          12 2 3 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          13 1 5 2 -1.</_>
        <_>
          13 2 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 10 12 6 -1.</_>
        <_>
          3 12 12 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 8 18 6 -1.</_>
        <_>
          0 11 18 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 4 5 12 -1.</_>
        <_>
          8 7 5 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 11 13 6 -1.</_>
        <_>
          3 14 13 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 2 12 10 -1.</_>
        <_>
          6 2 6 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 1 10 3 -1.</_>
        <_>
          5 2 10 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          16 5 3 7 -1.</_>
        <_>
          17 5 1 7 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 10 8 10 -1.</_>
        <_>
          6 10 4 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 16 16 -1.</_>
        <_>
          2 4 16 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 12 6 8 -1.</_>
        <_>
          3 12 2 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 7 3 12 -1.</_>
        <_>
          11 11 3 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          10 0 6 16 -1.</_>
        <_>
          12 0 2 16 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 20 12 -1.</_>
        <_>
          5 1 10 12 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 0 4 5 -1.</_>
        <_>
          9 0 2 5 2.</_></rects></_>
    <_>
      <rects>
        <_>
          14 8 2 4 -1.</_>
        <_>
          14 10 2 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          5 12 2 1 -1.</_>
        <_>
          6 12 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 17 1 3 -1.</_>
        <_>
          0 18 1 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          18 5 2 15 -1.</_>
        <_>
          18 10 2 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 9 16 8 -1.</_>
        <_>
          1 11 16 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 4 3 -1.</_>
        <_>
          1 1 4 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 14 2 -1.</_>
        <_>
          4 1 14 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          17 16 2 3 -1.</_>
        <_>
          18 16 1 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 6 6 9 -1.</_>
        <_>
          6 9 6 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          5 1 2 3 -1.</_>
        <_>
          6 1 1 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 7 2 6 -1.</_>
        <_>
          8 10 2 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 5 1 12 -1.</_>
        <_>
          0 9 1 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 2 16 9 -1.</_>
        <_>
          11 2 8 9 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 1 12 10 -1.</_>
        <_>
          14 1 6 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 19 4 1 -1.</_>
        <_>
          9 19 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 9 18 9 -1.</_>
        <_>
          0 12 18 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 4 14 -1.</_>
        <_>
          1 0 2 14 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 15 1 2 -1.</_>
        <_>
          8 16 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          10 9 6 4 -1.</_>
        <_>
          12 9 2 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 4 2 2 -1.</_>
        <_>
          8 5 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 2 4 4 -1.</_>
        <_>
          14 2 2 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 6 18 7 -1.</_>
        <_>
          6 6 6 7 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 13 4 6 -1.</_>
        <_>
          8 15 4 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          13 0 1 20 -1.</_>
        <_>
          13 5 1 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 9 18 -1.</_>
        <_>
          3 0 3 18 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 11 9 8 -1.</_>
        <_>
          0 15 9 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 13 12 6 -1.</_>
        <_>
          6 13 6 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 2 16 4 -1.</_>
        <_>
          3 3 16 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 18 5 2 -1.</_>
        <_>
          0 19 5 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 12 4 1 -1.</_>
        <_>
          14 12 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 12 2 8 -1.</_>
        <_>
          1 12 1 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 6 3 9 -1.</_>
        <_>
          12 9 3 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          12 8 1 2 -1.</_>
        <_>
          12 9 1 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 6 19 8 -1.</_>
        <_>
          0 8 19 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 18 18 2 -1.</_>
        <_>
          6 18 6 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          12 2 3 3 -1.</_>
        <_>
          13 2 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          3 0 5 3 -1.</_>
        <_>
          3 1 5 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          7 0 6 3 -1.</_>
        <_>
          7 1 6 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 11 3 3 -1.</_>
        <_>
          2 12 1 1 9.</_></rects></_>
    <_>
      <rects>
        <_>
          5 1 6 5 -1.</_>
        <_>
          7 1 2 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 3 2 16 -1.</_>
        <_>
          8 11 2 8 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 0 10 2 -1.</_>
        <_>
          4 1 10 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 9 4 4 -1.</_>
        <_>
          7 10 4 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          1 1 16 4 -1.</_>
        <_>
          1 2 16 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 8 20 -1.</_>
        <_>
          2 0 4 20 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 16 16 3 -1.</_>
        <_>
          7 16 8 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 2 10 6 -1.</_>
        <_>
          2 4 10 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          11 0 9 8 -1.</_>
        <_>
          14 0 3 8 3.</_></rects></_>
    <_>
      <rects>
        <_>
          2 12 8 7 -1.</_>
        <_>
          4 12 4 7 2.</_></rects></_>
    <_>
      <rects>
        <_>
          12 5 6 15 -1.</_>
        <_>
          12 10 6 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          12 1 3 2 -1.</_>
        <_>
          13 1 1 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          10 16 1 4 -1.</_>
        <_>
          10 18 1 2 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 12 10 6 -1.</_>
        <_>
          4 15 10 3 2.</_></rects></_>
    <_>
      <rects>
        <_>
          0 8 2 12 -1.</_>
        <_>
          0 14 2 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          7 14 12 6 -1.</_>
        <_>
          11 14 4 6 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 1 2 16 -1.</_>
        <_>
          1 1 1 16 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 6 12 14 -1.</_>
        <_>
          14 6 6 14 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 3 6 16 -1.</_>
        <_>
          5 3 2 16 3.</_></rects></_>
    <_>
      <rects>
        <_>
          7 2 9 5 -1.</_>
        <_>
          10 2 3 5 3.</_></rects></_>
    <_>
      <rects>
        <_>
          6 8 9 4 -1.</_>
        <_>
          9 8 3 4 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 11 16 1 -1.</_>
        <_>
          5 11 8 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          15 11 4 1 -1.</_>
        <_>
          16 11 2 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          8 1 12 14 -1.</_>
        <_>
          11 1 6 14 2.</_></rects></_>
    <_>
      <rects>
        <_>
          10 4 3 10 -1.</_>
        <_>
          11 4 1 10 3.</_></rects></_>
    <_>
      <rects>
        <_>
          4 17 6 2 -1.</_>
        <_>
          6 17 2 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          8 6 4 6 -1.</_>
        <_>
          9 6 2 6 2.</_></rects></_>
    <_>
      <rects>
        <_>
          3 8 6 8 -1.</_>
        <_>
          3 10 6 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          6 0 3 3 -1.</_>
        <_>
          7 0 1 3 3.</_></rects></_>
    <_>
      <rects>
        <_>
          0 0 14 4 -1.</_>
        <_>
          7 0 7 4 2.</_></rects></_>
    <_>
      <rects>
        <_>
          9 0 10 3 -1.</_>
        <_>
          9 1 10 1 3.</_></rects></_>
    <_>
      <rects>
        <_>
          1 0 13 2 -1.</_>
        <_>
          1 1 13 1 2.</_></rects></_>
    <_>
      <rects>
        <_>
          2 0 16 10 -1.</_>
        <_>
          6 0 8 10 2.</_></rects></_>
    <_>
      <rects>
        <_>
          18 0 2 14 -1.</_>
        <_>
          19 0 1 14 2.</_></rects></_>
    <_>
      <rects>
        <_>
          4 11 9 6 -1.</_>
        <_>
          4 13 9 2 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 0 6 12 -1.</_>
        <_>
          11 0 2 12 3.</_></rects></_>
    <_>
      <rects>
        <_>
          9 12 6 2 -1.</_>
        <_>
          11 12 2 2 3.</_></rects></_></features></cascade>
</opencv_storage>
