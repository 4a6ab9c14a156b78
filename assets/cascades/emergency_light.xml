<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>12</height>
  <width>32</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000476837158e-01</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>18</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-2.5629347562789917e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -8.7391380220651627e-03</internalNodes>
          <leafValues>
            6.7636364698410034e-01 -8.4040403366088867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 5.1522560417652130e-02</internalNodes>
          <leafValues>
            -8.9451205730438232e-01 5.8411055803298950e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.6691731214523315e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 -2.8425041586160660e-02</internalNodes>
          <leafValues>
            6.0404038429260254e-01 -7.2631579637527466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -3.7276066839694977e-02</internalNodes>
          <leafValues>
            4.0330216288566589e-01 -9.0783506631851196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 4.5595385134220123e-02</internalNodes>
          <leafValues>
            -8.1958067417144775e-01 4.3178284168243408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -1.0597587563097477e-02</internalNodes>
          <leafValues>
            6.6982305049896240e-01 -5.2657884359359741e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.4380229711532593e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 6 -3.7965282797813416e-02</internalNodes>
          <leafValues>
            7.5358164310455322e-01 -6.0705292224884033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 8.1156822852790356e-04</internalNodes>
          <leafValues>
            -8.3393818140029907e-01 2.9826226830482483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.2724287807941437e-02</internalNodes>
          <leafValues>
            6.0059434175491333e-01 -5.6551599502563477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1.6878845170140266e-02</internalNodes>
          <leafValues>
            -4.1452822089195251e-01 6.7802816629409790e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 3.6911906208842993e-03</internalNodes>
          <leafValues>
            -5.0642037391662598e-01 5.9608459472656250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 3.4624293446540833e-02</internalNodes>
          <leafValues>
            -6.4290815591812134e-01 3.5723230242729187e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.3230361938476562e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 8.8542476296424866e-02</internalNodes>
          <leafValues>
            -5.4480570554733276e-01 8.1362009048461914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 5.1447562873363495e-03</internalNodes>
          <leafValues>
            -5.5655622482299805e-01 6.3262355327606201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 5.5373192299157381e-04</internalNodes>
          <leafValues>
            -7.7171409130096436e-01 3.2193750143051147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -1.3616721145808697e-02</internalNodes>
          <leafValues>
            5.0254839658737183e-01 -5.1171261072158813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 1.0472599416971207e-02</internalNodes>
          <leafValues>
            -8.2157379388809204e-01 1.8263818323612213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.5584664419293404e-02</internalNodes>
          <leafValues>
            6.8622308969497681e-01 -3.2420766353607178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 3.3476002514362335e-02</internalNodes>
          <leafValues>
            -3.5492348670959473e-01 5.9222233295440674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -5.8557996526360512e-03</internalNodes>
          <leafValues>
            5.4398435354232788e-01 -3.7696000933647156e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.7685288190841675e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 20 3.8182459771633148e-02</internalNodes>
          <leafValues>
            -5.6925678253173828e-01 6.0112357139587402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 2.7547098696231842e-02</internalNodes>
          <leafValues>
            -5.0238597393035889e-01 4.6049019694328308e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 1.4883598778396845e-03</internalNodes>
          <leafValues>
            -6.7282295227050781e-01 3.9567315578460693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -2.2196805104613304e-02</internalNodes>
          <leafValues>
            -8.6989974975585938e-01 2.2804006934165955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 9.8531879484653473e-03</internalNodes>
          <leafValues>
            -5.0491440296173096e-01 3.5867872834205627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 1.6791433095932007e-02</internalNodes>
          <leafValues>
            -2.3896774649620056e-01 7.0951277017593384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 7.5367474928498268e-03</internalNodes>
          <leafValues>
            -4.7109717130661011e-01 4.1397649049758911e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.7180075645446777e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 27 -5.7282164692878723e-02</internalNodes>
          <leafValues>
            3.3958724141120911e-01 -6.3654416799545288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 4.9948234111070633e-02</internalNodes>
          <leafValues>
            -6.4800572395324707e-01 3.1469571590423584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.1293056607246399e-01</internalNodes>
          <leafValues>
            3.1135040521621704e-01 -5.7671064138412476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -1.1150823906064034e-02</internalNodes>
          <leafValues>
            6.5316694974899292e-01 -2.8287264704704285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 4.5712133869528770e-03</internalNodes>
          <leafValues>
            -3.0962759256362915e-01 5.1563984155654907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 2.6078816503286362e-02</internalNodes>
          <leafValues>
            -6.8971437215805054e-01 2.5736835598945618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.7765630036592484e-02</internalNodes>
          <leafValues>
            6.1000329256057739e-01 -3.3422127366065979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -1.0247504542348906e-04</internalNodes>
          <leafValues>
            2.4610531330108643e-01 -7.7134865522384644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 1.5471193939447403e-02</internalNodes>
          <leafValues>
            -3.9334252476692200e-01 5.0040745735168457e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.1281967163085938e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 36 -7.3527465574443340e-03</internalNodes>
          <leafValues>
            3.2083332538604736e-01 -5.7924526929855347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 6.2168292701244354e-02</internalNodes>
          <leafValues>
            -3.2478463649749756e-01 6.9709718227386475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1.9170681480318308e-03</internalNodes>
          <leafValues>
            -7.0082324743270874e-01 2.3031869530677795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1.2405389919877052e-02</internalNodes>
          <leafValues>
            2.2316473722457886e-01 -8.0590957403182983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -1.2984652072191238e-02</internalNodes>
          <leafValues>
            3.8484060764312744e-01 -4.8108369112014771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 2.8426749631762505e-02</internalNodes>
          <leafValues>
            1.3460929691791534e-01 -8.9707940816879272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.7576961545273662e-04</internalNodes>
          <leafValues>
            1.6070383787155151e-01 -6.8055194616317749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 7.7279955148696899e-02</internalNodes>
          <leafValues>
            -2.7181518077850342e-01 5.3980904817581177e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.4607459306716919e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 44 5.5822122842073441e-02</internalNodes>
          <leafValues>
            -4.8460292816162109e-01 4.5098039507865906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 8.5031092166900635e-03</internalNodes>
          <leafValues>
            -3.7056410312652588e-01 5.0181084871292114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 7.3524340987205505e-03</internalNodes>
          <leafValues>
            -8.2168704271316528e-01 1.5684664249420166e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 6.3789710402488708e-03</internalNodes>
          <leafValues>
            -3.1409615278244019e-01 5.1726645231246948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 4.1277526179328561e-04</internalNodes>
          <leafValues>
            2.6083680987358093e-01 -6.4386844635009766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 5.3441338241100311e-03</internalNodes>
          <leafValues>
            -3.0071714520454407e-01 4.5549473166465759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.0816694702953100e-03</internalNodes>
          <leafValues>
            -9.0114438533782959e-01 1.6107387840747833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 6.7475825548171997e-02</internalNodes>
          <leafValues>
            -2.3983247578144073e-01 7.0835244655609131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 7.9015880823135376e-02</internalNodes>
          <leafValues>
            -2.9934167861938477e-01 4.7884508967399597e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.0942339897155762e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 53 5.5067352950572968e-02</internalNodes>
          <leafValues>
            -4.5454546809196472e-01 5.8441555500030518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 6.4836859703063965e-02</internalNodes>
          <leafValues>
            -3.9636573195457458e-01 4.3541049957275391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -4.4449195265769958e-02</internalNodes>
          <leafValues>
            2.7941691875457764e-01 -7.6955080032348633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 3.1921744812279940e-03</internalNodes>
          <leafValues>
            -3.4286239743232727e-01 5.4953217506408691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 4.4597749365493655e-04</internalNodes>
          <leafValues>
            3.7335583567619324e-01 -4.3070086836814880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 6.0493126511573792e-04</internalNodes>
          <leafValues>
            -6.9909763336181641e-01 2.3789463937282562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 1.8310004088561982e-04</internalNodes>
          <leafValues>
            1.3173408806324005e-01 -7.9674780368804932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 5.9129757573828101e-04</internalNodes>
          <leafValues>
            3.1817844510078430e-01 -4.5653045177459717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 5.5019643157720566e-02</internalNodes>
          <leafValues>
            -2.9404139518737793e-01 7.7526253461837769e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.4872157573699951e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 62 2.4173600599169731e-02</internalNodes>
          <leafValues>
            -5.6767284870147705e-01 2.3976607620716095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 2.1758092567324638e-02</internalNodes>
          <leafValues>
            -2.8983962535858154e-01 5.4775482416152954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 4.6307295560836792e-03</internalNodes>
          <leafValues>
            -5.0089591741561890e-01 2.8299358487129211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 7.2800680063664913e-03</internalNodes>
          <leafValues>
            -3.1366360187530518e-01 4.6956825256347656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -5.2942961454391479e-02</internalNodes>
          <leafValues>
            4.5483702421188354e-01 -3.2237982749938965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.3093024492263794e-02</internalNodes>
          <leafValues>
            4.7178632020950317e-01 -2.8157895803451538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -1.0041758650913835e-03</internalNodes>
          <leafValues>
            -9.4624751806259155e-01 1.5165318548679352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.1430913209915161e-01</internalNodes>
          <leafValues>
            -3.3760556578636169e-01 3.7196132540702820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -9.0021729469299316e-02</internalNodes>
          <leafValues>
            6.0076195001602173e-01 -2.0110948383808136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 8.8218860328197479e-03</internalNodes>
          <leafValues>
            -3.1278711557388306e-01 3.7240055203437805e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 2.4515554308891296e-02</internalNodes>
          <leafValues>
            -3.8133504986763000e-01 3.0987650156021118e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.0082132816314697e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 73 -2.0365478098392487e-01</internalNodes>
          <leafValues>
            6.5269458293914795e-01 -4.1442096233367920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 2.3609342053532600e-02</internalNodes>
          <leafValues>
            -3.1351208686828613e-01 5.9807431697845459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -9.9806170910596848e-03</internalNodes>
          <leafValues>
            5.0238025188446045e-01 -2.0835031569004059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -2.4426390882581472e-03</internalNodes>
          <leafValues>
            2.5049915909767151e-01 -5.7856321334838867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 3.0550506198778749e-04</internalNodes>
          <leafValues>
            -7.9271805286407471e-01 1.5003360807895660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -2.4778069928288460e-04</internalNodes>
          <leafValues>
            2.6029181480407715e-01 -4.4579854607582092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 8.6832754313945770e-03</internalNodes>
          <leafValues>
            -3.2008898258209229e-01 3.8879033923149109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 1.2175841256976128e-03</internalNodes>
          <leafValues>
            2.2951422631740570e-01 -5.9790146350860596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 5.1308609545230865e-03</internalNodes>
          <leafValues>
            -2.8188955783843994e-01 4.1140815615653992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 2.6185280876234174e-04</internalNodes>
          <leafValues>
            2.7629134058952332e-01 -4.3238389492034912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 2.3745340295135975e-03</internalNodes>
          <leafValues>
            -3.6953556537628174e-01 3.2175457477569580e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.3678140640258789e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 84 3.6342865787446499e-03</internalNodes>
          <leafValues>
            -5.9400230646133423e-01 8.1723622977733612e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 2.1569994091987610e-01</internalNodes>
          <leafValues>
            -1.9852429628372192e-01 7.5647252798080444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 2.9923599213361740e-02</internalNodes>
          <leafValues>
            -5.6693047285079956e-01 2.0560051500797272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -1.1359997093677521e-02</internalNodes>
          <leafValues>
            3.8943377137184143e-01 -4.6396067738533020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 1.7333880066871643e-02</internalNodes>
          <leafValues>
            1.4711906015872955e-01 -7.2320455312728882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.9639452919363976e-02</internalNodes>
          <leafValues>
            3.8227829337120056e-01 -3.6277082562446594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.7412358522415161e-01</internalNodes>
          <leafValues>
            -1.4433901011943817e-01 8.3742409944534302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -5.9756665723398328e-04</internalNodes>
          <leafValues>
            -5.4549467563629150e-01 2.4732348322868347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 1.1814040772151202e-04</internalNodes>
          <leafValues>
            2.3909682035446167e-01 -4.5548298954963684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 3.3417498343624175e-04</internalNodes>
          <leafValues>
            1.9054691493511200e-01 -6.0217142105102539e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2144284248352051e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 94 3.8771072286181152e-04</internalNodes>
          <leafValues>
            -8.2608693838119507e-01 -8.9755214750766754e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 1.6265985369682312e-01</internalNodes>
          <leafValues>
            -2.3425312340259552e-01 5.5514943599700928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 3.9876438677310944e-03</internalNodes>
          <leafValues>
            1.5230834484100342e-01 -7.0966160297393799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -1.4662967994809151e-02</internalNodes>
          <leafValues>
            -9.2921233177185059e-01 9.9145784974098206e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 2.1197660826146603e-03</internalNodes>
          <leafValues>
            -5.4127544164657593e-01 1.6487903892993927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -8.5210194811224937e-03</internalNodes>
          <leafValues>
            2.6352196931838989e-01 -3.9619016647338867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 5.4858843795955181e-03</internalNodes>
          <leafValues>
            -3.8658413290977478e-01 2.7813100814819336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 6.8503548391163349e-04</internalNodes>
          <leafValues>
            1.5326613187789917e-01 -7.2629570960998535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 4.8545288154855371e-04</internalNodes>
          <leafValues>
            1.1637350916862488e-01 -6.2400025129318237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -3.6910761264152825e-04</internalNodes>
          <leafValues>
            -7.5891959667205811e-01 1.1232436448335648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 7.3965168558061123e-03</internalNodes>
          <leafValues>
            -2.6367121934890747e-01 3.8358098268508911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -3.3524038735777140e-04</internalNodes>
          <leafValues>
            3.5116177797317505e-01 -2.7362576127052307e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.0873543024063110e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 106 2.6889420114457607e-03</internalNodes>
          <leafValues>
            -7.5838923454284668e-01 -1.1070448160171509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -5.1298640668392181e-02</internalNodes>
          <leafValues>
            2.8750523924827576e-01 -4.1928657889366150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 3.0730180442333221e-02</internalNodes>
          <leafValues>
            -6.9638621807098389e-01 1.6243614256381989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 7.6484233431983739e-05</internalNodes>
          <leafValues>
            2.9130375385284424e-01 -4.3898141384124756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -6.6300178878009319e-04</internalNodes>
          <leafValues>
            -9.9253183603286743e-01 1.2632945179939270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 1.1966851161560044e-04</internalNodes>
          <leafValues>
            1.2787649035453796e-01 -6.2934803962707520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 8.9554779697209597e-04</internalNodes>
          <leafValues>
            1.3290320336818695e-01 -6.6644906997680664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 3.4377691335976124e-03</internalNodes>
          <leafValues>
            1.2965896725654602e-01 -6.2805026769638062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 3.4001716412603855e-03</internalNodes>
          <leafValues>
            -2.9989013075828552e-01 3.0991753935813904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -3.3605364151299000e-03</internalNodes>
          <leafValues>
            6.6179764270782471e-01 -1.5612085163593292e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.0984594821929932e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 115 1.4945568144321442e-01</internalNodes>
          <leafValues>
            -4.2616680264472961e-01 4.1630899906158447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -2.7577015571296215e-03</internalNodes>
          <leafValues>
            2.3417697846889496e-01 -5.1223182678222656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -4.3937340378761292e-03</internalNodes>
          <leafValues>
            3.6221951246261597e-01 -3.4893274307250977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 2.8663778211921453e-03</internalNodes>
          <leafValues>
            -3.0502998828887939e-01 4.1364672780036926e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.1248438060283661e-01</internalNodes>
          <leafValues>
            6.7033380270004272e-01 -1.7906987667083740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 1.2675474397838116e-02</internalNodes>
          <leafValues>
            -2.9713964462280273e-01 4.0769281983375549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 2.0035984562127851e-05</internalNodes>
          <leafValues>
            3.2738751173019409e-01 -3.7395310401916504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 2.1360385289881378e-04</internalNodes>
          <leafValues>
            -8.4012871980667114e-01 1.5922269225120544e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.9989073916804045e-04</internalNodes>
          <leafValues>
            -8.9582985639572144e-01 9.6430420875549316e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 5.0823669880628586e-04</internalNodes>
          <leafValues>
            1.8495602905750275e-01 -4.9111455678939819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -6.6367313265800476e-03</internalNodes>
          <leafValues>
            4.0909737348556519e-01 -2.7449005842208862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 1.6265284270048141e-02</internalNodes>
          <leafValues>
            -2.3454749584197998e-01 4.7955131530761719e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2250696420669556e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 125 5.0115915946662426e-03</internalNodes>
          <leafValues>
            -6.0292327404022217e-01 4.8678722232580185e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 7.3146566748619080e-02</internalNodes>
          <leafValues>
            -3.2948282361030579e-01 3.6152198910713196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 2.0141448825597763e-02</internalNodes>
          <leafValues>
            -1.7430651187896729e-01 6.0242569446563721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 5.2099977619946003e-04</internalNodes>
          <leafValues>
            -3.2735145092010498e-01 2.9994165897369385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -3.6597152939066291e-04</internalNodes>
          <leafValues>
            -6.4185947179794312e-01 1.5866690874099731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 2.6265972337569110e-05</internalNodes>
          <leafValues>
            2.8006374835968018e-01 -3.7529605627059937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 6.0276195406913757e-02</internalNodes>
          <leafValues>
            -1.7671474814414978e-01 6.3647216558456421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -2.2508460097014904e-04</internalNodes>
          <leafValues>
            -5.5483692884445190e-01 2.1711827814579010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -1.0447604581713676e-02</internalNodes>
          <leafValues>
            5.9467792510986328e-01 -2.0747600495815277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 1.3433139771223068e-02</internalNodes>
          <leafValues>
            -2.6474016904830933e-01 3.4626528620719910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 1.0170366149395704e-03</internalNodes>
          <leafValues>
            -1.6854551434516907e-01 5.8944493532180786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 4.1719123721122742e-02</internalNodes>
          <leafValues>
            -2.8575709462165833e-01 4.3131920695304871e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.0939325094223022e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 136 7.3369454185012728e-05</internalNodes>
          <leafValues>
            1.1270125210285187e-01 -5.3312945365905762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -5.3443592041730881e-02</internalNodes>
          <leafValues>
            3.4312695264816284e-01 -3.5221979022026062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.3599192607216537e-04</internalNodes>
          <leafValues>
            2.5586289167404175e-01 -4.5279568433761597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.9620128441601992e-03</internalNodes>
          <leafValues>
            -5.7101124525070190e-01 2.1157807111740112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 1.3445664662867785e-03</internalNodes>
          <leafValues>
            -5.2863788604736328e-01 1.9321586191654205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 2.6749650714918971e-04</internalNodes>
          <leafValues>
            -3.1620872020721436e-01 3.8122838735580444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -8.9297725935466588e-05</internalNodes>
          <leafValues>
            3.6740624904632568e-01 -3.6586800217628479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 7.1412156103178859e-04</internalNodes>
          <leafValues>
            1.7119860649108887e-01 -6.5367186069488525e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -8.4143975982442498e-04</internalNodes>
          <leafValues>
            -5.4737877845764160e-01 2.0771944522857666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -8.9756734669208527e-02</internalNodes>
          <leafValues>
            6.9773995876312256e-01 -2.3440831899642944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 1.0322630405426025e-03</internalNodes>
          <leafValues>
            -2.3955096304416656e-01 4.3125253915786743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 1.4499032497406006e-01</internalNodes>
          <leafValues>
            -1.4799255132675171e-01 8.0847299098968506e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.2610499858856201e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 146 2.3003976047039032e-01</internalNodes>
          <leafValues>
            -4.1599413752555847e-01 6.0451978445053101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 1.8894358072429895e-03</internalNodes>
          <leafValues>
            1.6147296130657196e-01 -5.2422153949737549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -4.3227418791502714e-04</internalNodes>
          <leafValues>
            -2.7793407440185547e-01 3.8812640309333801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 4.4761653989553452e-03</internalNodes>
          <leafValues>
            -1.8696022033691406e-01 5.9503382444381714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 8.7219122797250748e-03</internalNodes>
          <leafValues>
            1.3461543619632721e-01 -7.5935131311416626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1.3228298630565405e-03</internalNodes>
          <leafValues>
            -2.3123347759246826e-01 4.8300811648368835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 1.5578542649745941e-01</internalNodes>
          <leafValues>
            -2.0142276585102081e-01 6.4871585369110107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 1.6477210447192192e-02</internalNodes>
          <leafValues>
            -3.9999151229858398e-01 3.0986046791076660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -1.3177769142203033e-04</internalNodes>
          <leafValues>
            2.4013960361480713e-01 -4.9685466289520264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -1.9495869055390358e-02</internalNodes>
          <leafValues>
            7.0593148469924927e-01 -1.7689554393291473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.2245149351656437e-02</internalNodes>
          <leafValues>
            -1.7301760613918304e-01 6.1634236574172974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -2.2037874441593885e-04</internalNodes>
          <leafValues>
            -7.3511922359466553e-01 1.4936237037181854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 3.8247548043727875e-02</internalNodes>
          <leafValues>
            -2.5013029575347900e-01 4.8338624835014343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 2.0169785420875996e-04</internalNodes>
          <leafValues>
            2.3462100327014923e-01 -5.6438636779785156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -4.4764295220375061e-02</internalNodes>
          <leafValues>
            7.3261690139770508e-01 -1.5750081837177277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -2.3273285478353500e-02</internalNodes>
          <leafValues>
            3.8977947831153870e-01 -2.4661155045032501e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          4 10 23 2 -1.</_>
        <_>
          4 11 23 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 18 8 -1.</_>
        <_>
          7 4 18 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 12 2 -1.</_>
        <_>
          14 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 14 11 -1.</_>
        <_>
          25 0 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 12 -1.</_>
        <_>
          7 0 7 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 6 7 -1.</_>
        <_>
          12 2 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 15 1 -1.</_>
        <_>
          13 9 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 4 -1.</_>
        <_>
          16 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 17 2 -1.</_>
        <_>
          9 11 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 6 8 -1.</_>
        <_>
          21 2 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 1 6 -1.</_>
        <_>
          10 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 14 11 -1.</_>
        <_>
          7 1 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 15 2 -1.</_>
        <_>
          7 8 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 4 4 -1.</_>
        <_>
          18 5 2 2 2.</_>
        <_>
          20 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 4 -1.</_>
        <_>
          13 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 24 2 -1.</_>
        <_>
          0 11 24 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 9 8 -1.</_>
        <_>
          16 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 3 6 -1.</_>
        <_>
          14 8 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 11 6 -1.</_>
        <_>
          9 7 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 6 6 -1.</_>
        <_>
          18 2 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 15 1 -1.</_>
        <_>
          7 8 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 6 11 -1.</_>
        <_>
          20 1 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 10 2 -1.</_>
        <_>
          11 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 22 1 -1.</_>
        <_>
          12 0 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 18 3 -1.</_>
        <_>
          4 10 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 9 1 -1.</_>
        <_>
          21 8 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 5 6 -1.</_>
        <_>
          9 6 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 15 2 -1.</_>
        <_>
          13 9 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 14 7 -1.</_>
        <_>
          7 4 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 14 11 -1.</_>
        <_>
          25 1 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 6 5 -1.</_>
        <_>
          19 4 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 3 7 -1.</_>
        <_>
          20 5 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 8 -1.</_>
        <_>
          0 4 18 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 6 5 -1.</_>
        <_>
          12 4 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 14 2 -1.</_>
        <_>
          1 11 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 8 4 -1.</_>
        <_>
          16 5 4 2 2.</_>
        <_>
          20 7 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 4 4 -1.</_>
        <_>
          10 5 2 2 2.</_>
        <_>
          12 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 12 2 -1.</_>
        <_>
          21 8 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 11 2 -1.</_>
        <_>
          11 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 0 2 12 -1.</_>
        <_>
          30 4 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 20 2 -1.</_>
        <_>
          10 11 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 24 1 -1.</_>
        <_>
          19 0 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 7 2 2 -1.</_>
        <_>
          29 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 9 10 -1.</_>
        <_>
          8 1 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 18 1 -1.</_>
        <_>
          20 8 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 2 4 -1.</_>
        <_>
          10 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 20 4 -1.</_>
        <_>
          9 2 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 6 3 -1.</_>
        <_>
          13 7 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 3 2 -1.</_>
        <_>
          0 7 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 3 11 -1.</_>
        <_>
          11 1 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 2 4 -1.</_>
        <_>
          13 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 8 6 -1.</_>
        <_>
          15 4 4 3 2.</_>
        <_>
          19 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 12 -1.</_>
        <_>
          8 0 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 15 1 -1.</_>
        <_>
          6 8 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 10 6 -1.</_>
        <_>
          15 4 5 3 2.</_>
        <_>
          20 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 14 10 -1.</_>
        <_>
          25 2 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 1 4 -1.</_>
        <_>
          11 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 9 2 -1.</_>
        <_>
          16 4 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 1 4 -1.</_>
        <_>
          15 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 10 11 2 -1.</_>
        <_>
          21 11 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 6 2 -1.</_>
        <_>
          15 3 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 12 2 -1.</_>
        <_>
          13 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 6 8 -1.</_>
        <_>
          10 4 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 6 3 -1.</_>
        <_>
          20 7 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 24 2 -1.</_>
        <_>
          8 1 24 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 7 3 -1.</_>
        <_>
          13 7 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 10 6 -1.</_>
        <_>
          7 4 5 3 2.</_>
        <_>
          12 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 6 4 -1.</_>
        <_>
          18 6 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 2 4 -1.</_>
        <_>
          17 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 10 -1.</_>
        <_>
          6 0 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 18 3 -1.</_>
        <_>
          6 4 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 12 3 -1.</_>
        <_>
          10 10 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 11 6 -1.</_>
        <_>
          5 6 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 18 3 -1.</_>
        <_>
          13 7 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 6 6 -1.</_>
        <_>
          18 5 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 9 6 -1.</_>
        <_>
          18 3 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 10 4 -1.</_>
        <_>
          18 10 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 1 4 -1.</_>
        <_>
          16 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 2 3 8 -1.</_>
        <_>
          29 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 13 3 -1.</_>
        <_>
          17 10 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 0 3 4 -1.</_>
        <_>
          29 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 3 7 -1.</_>
        <_>
          11 5 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 2 3 -1.</_>
        <_>
          15 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 5 1 4 -1.</_>
        <_>
          21 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 14 1 -1.</_>
        <_>
          7 1 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 21 3 -1.</_>
        <_>
          7 8 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 17 8 -1.</_>
        <_>
          15 5 17 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 14 3 -1.</_>
        <_>
          24 1 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 8 -1.</_>
        <_>
          0 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 9 8 -1.</_>
        <_>
          12 1 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 10 10 -1.</_>
        <_>
          14 2 5 5 2.</_>
        <_>
          19 7 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 2 1 9 -1.</_>
        <_>
          31 5 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 1 1 6 -1.</_>
        <_>
          30 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 2 -1.</_>
        <_>
          17 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 1 4 -1.</_>
        <_>
          17 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 12 5 -1.</_>
        <_>
          7 6 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 0 1 10 -1.</_>
        <_>
          29 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 10 -1.</_>
        <_>
          0 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 2 -1.</_>
        <_>
          11 1 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 12 1 -1.</_>
        <_>
          15 10 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 13 3 -1.</_>
        <_>
          8 10 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 6 2 3 -1.</_>
        <_>
          31 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 3 2 -1.</_>
        <_>
          15 1 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 2 2 1 -1.</_>
        <_>
          30 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 18 1 -1.</_>
        <_>
          13 11 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 5 1 6 -1.</_>
        <_>
          25 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 16 2 -1.</_>
        <_>
          11 1 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 13 8 -1.</_>
        <_>
          5 4 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 1 2 -1.</_>
        <_>
          16 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 1 4 -1.</_>
        <_>
          16 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 10 2 -1.</_>
        <_>
          0 11 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 6 2 -1.</_>
        <_>
          21 10 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 2 8 -1.</_>
        <_>
          3 4 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 3 -1.</_>
        <_>
          5 0 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 2 -1.</_>
        <_>
          6 1 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 12 4 -1.</_>
        <_>
          21 7 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 12 1 -1.</_>
        <_>
          25 3 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 2 9 -1.</_>
        <_>
          20 4 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 3 5 -1.</_>
        <_>
          10 4 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 12 6 -1.</_>
        <_>
          7 5 6 3 2.</_>
        <_>
          13 8 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 16 2 -1.</_>
        <_>
          8 0 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 1 2 -1.</_>
        <_>
          15 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 2 4 -1.</_>
        <_>
          2 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 3 9 -1.</_>
        <_>
          8 5 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 11 6 -1.</_>
        <_>
          0 6 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 1 6 -1.</_>
        <_>
          10 8 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 9 12 -1.</_>
        <_>
          21 0 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 6 -1.</_>
        <_>
          2 3 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 1 3 -1.</_>
        <_>
          18 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 1 2 -1.</_>
        <_>
          17 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 21 1 -1.</_>
        <_>
          12 6 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 1 2 -1.</_>
        <_>
          18 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 12 1 -1.</_>
        <_>
          11 5 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 18 3 -1.</_>
        <_>
          7 10 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 1 2 -1.</_>
        <_>
          16 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 12 6 -1.</_>
        <_>
          13 7 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 5 2 -1.</_>
        <_>
          14 4 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 1 2 -1.</_>
        <_>
          19 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 9 6 -1.</_>
        <_>
          14 5 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 1 -1.</_>
        <_>
          17 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 8 10 2 -1.</_>
        <_>
          19 8 5 1 2.</_>
        <_>
          24 9 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 6 2 6 -1.</_>
        <_>
          30 6 1 3 2.</_>
        <_>
          31 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 3 3 -1.</_>
        <_>
          16 9 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 9 8 -1.</_>
        <_>
          16 3 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 3 -1.</_>
        <_>
          17 1 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 4 9 -1.</_>
        <_>
          14 4 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 15 4 -1.</_>
        <_>
          6 7 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 12 2 -1.</_>
        <_>
          5 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 4 -1.</_>
        <_>
          16 2 2 2 2.</_>
        <_>
          18 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 2 3 -1.</_>
        <_>
          17 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 2 -1.</_>
        <_>
          17 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 3 -1.</_>
        <_>
          18 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 22 8 -1.</_>
        <_>
          6 4 11 4 2.</_>
        <_>
          17 8 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 7 6 -1.</_>
        <_>
          8 6 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 8 4 4 -1.</_>
        <_>
          25 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 10 2 -1.</_>
        <_>
          12 7 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 13 3 -1.</_>
        <_>
          19 10 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 3 1 2 -1.</_>
        <_>
          22 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 9 6 -1.</_>
        <_>
          17 6 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 2 -1.</_>
        <_>
          0 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 10 6 -1.</_>
        <_>
          14 6 5 3 2.</_>
        <_>
          19 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 12 1 -1.</_>
        <_>
          14 10 4 1 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
