<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.95000005e-01</minHitRate>
    <maxFalseAlarm>5.00000000e-01</maxFalseAlarm>
    <weightTrimRate>9.50000000e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>13</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.20731902e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -9.10393670e-02</internalNodes>
          <leafValues>
            9.41176474e-01 -9.75903630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -3.31005044e-02</internalNodes>
          <leafValues>
            8.86866033e-01 -9.09941554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -3.47098075e-02</internalNodes>
          <leafValues>
            6.78526103e-01 -9.90494251e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-8.53093326e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 -7.49143586e-02</internalNodes>
          <leafValues>
            7.53571451e-01 -8.99999976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -2.28591114e-01</internalNodes>
          <leafValues>
            8.29520643e-01 -7.35123515e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 9.96422861e-03</internalNodes>
          <leafValues>
            -6.85317636e-01 7.82030165e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.80413461e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 6 7.45623261e-02</internalNodes>
          <leafValues>
            -8.08630407e-01 8.48101258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.88474225e-02</internalNodes>
          <leafValues>
            -7.24359393e-01 6.01509333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -5.90353310e-02</internalNodes>
          <leafValues>
            6.01597071e-01 -8.15092802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.92726979e-02</internalNodes>
          <leafValues>
            4.91613537e-01 -9.62273836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.22160584e-01</internalNodes>
          <leafValues>
            8.82782280e-01 -5.39164424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -2.82873809e-02</internalNodes>
          <leafValues>
            5.91498911e-01 -7.07356334e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.45000219e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 -2.17794254e-01</internalNodes>
          <leafValues>
            7.31160879e-01 -7.80743539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 3.69914472e-02</internalNodes>
          <leafValues>
            -7.55846083e-01 5.36141396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -6.64288457e-03</internalNodes>
          <leafValues>
            6.82851493e-01 -6.60613418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 5.17281666e-02</internalNodes>
          <leafValues>
            -7.95512378e-01 4.52908754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -9.24540311e-03</internalNodes>
          <leafValues>
            2.94292152e-01 -9.26968336e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.31337082e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 17 -2.58846551e-01</internalNodes>
          <leafValues>
            8.55072439e-01 -7.22912967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 1.39568746e-02</internalNodes>
          <leafValues>
            -5.84182739e-01 5.74962020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -5.34694418e-02</internalNodes>
          <leafValues>
            4.33205038e-01 -7.70547688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -1.01990551e-01</internalNodes>
          <leafValues>
            5.69754899e-01 -7.47064829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -8.23141634e-02</internalNodes>
          <leafValues>
            3.53919446e-01 -8.51560056e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.35611963e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 22 -1.78259611e-01</internalNodes>
          <leafValues>
            7.64705896e-01 -7.04035878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 2.29561632e-03</internalNodes>
          <leafValues>
            -8.35040450e-01 2.53883004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -5.84980080e-05</internalNodes>
          <leafValues>
            4.59884107e-01 -7.33089387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 9.47509706e-03</internalNodes>
          <leafValues>
            -6.03527665e-01 4.98721749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 1.36755705e-02</internalNodes>
          <leafValues>
            -6.86485052e-01 4.30650324e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-9.76729155e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 27 -1.83893070e-01</internalNodes>
          <leafValues>
            7.95396447e-01 -6.71018302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 3.21643278e-02</internalNodes>
          <leafValues>
            -4.49715942e-01 7.86755323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.86477192e-02</internalNodes>
          <leafValues>
            5.93961954e-01 -4.40742821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 5.67356646e-02</internalNodes>
          <leafValues>
            -7.38089740e-01 5.13492227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -1.59130767e-02</internalNodes>
          <leafValues>
            2.88132906e-01 -8.34526122e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.42066061e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 32 -1.16097495e-01</internalNodes>
          <leafValues>
            6.12903237e-01 -6.93023264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 5.42534181e-05</internalNodes>
          <leafValues>
            -5.85039079e-01 4.64671165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -5.67985978e-03</internalNodes>
          <leafValues>
            4.27885205e-01 -6.60143197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 7.60261947e-03</internalNodes>
          <leafValues>
            -5.75819612e-01 4.47086871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 2.44122967e-02</internalNodes>
          <leafValues>
            -8.66759598e-01 3.04850429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -2.00752914e-02</internalNodes>
          <leafValues>
            4.77405757e-01 -5.67945421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -1.89629849e-03</internalNodes>
          <leafValues>
            4.17134702e-01 -5.65976858e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.24346054e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 39 -2.04147875e-01</internalNodes>
          <leafValues>
            3.73493969e-01 -7.05943704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -8.21912661e-03</internalNodes>
          <leafValues>
            3.23729694e-01 -7.40036607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 1.94267595e-05</internalNodes>
          <leafValues>
            2.57158250e-01 -8.84956360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -2.62679590e-04</internalNodes>
          <leafValues>
            3.29122156e-01 -7.01986372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -4.26407997e-03</internalNodes>
          <leafValues>
            3.21083218e-01 -6.70299649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -2.02414751e-01</internalNodes>
          <leafValues>
            4.07866597e-01 -6.26495540e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.73466980e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 45 9.90203954e-03</internalNodes>
          <leafValues>
            -6.72195137e-01 4.44660187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.15321760e-04</internalNodes>
          <leafValues>
            3.28869224e-01 -6.62349343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.15121588e-01</internalNodes>
          <leafValues>
            5.91865301e-01 -3.80393684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -5.75374300e-03</internalNodes>
          <leafValues>
            3.47561538e-01 -7.60109246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 8.54726508e-03</internalNodes>
          <leafValues>
            -3.61990601e-01 7.27940440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 1.89568661e-03</internalNodes>
          <leafValues>
            -4.79948461e-01 5.53612411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 2.32751854e-02</internalNodes>
          <leafValues>
            -5.58914959e-01 4.39595670e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.82625389e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 52 -1.87217109e-02</internalNodes>
          <leafValues>
            2.22535208e-01 -7.44578302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -1.29382621e-04</internalNodes>
          <leafValues>
            3.16801906e-01 -6.88640118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 6.23656553e-04</internalNodes>
          <leafValues>
            -8.38169158e-01 2.50016034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 1.04846172e-02</internalNodes>
          <leafValues>
            -4.82215881e-01 5.16153038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 1.03143062e-02</internalNodes>
          <leafValues>
            -8.16211283e-01 3.10608506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -1.33300520e-04</internalNodes>
          <leafValues>
            -8.91804755e-01 1.63450733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -9.70672583e-04</internalNodes>
          <leafValues>
            3.50639522e-01 -5.52151680e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-9.25251901e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 59 -7.60951312e-03</internalNodes>
          <leafValues>
            7.20496893e-01 -5.68144500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 8.12980384e-02</internalNodes>
          <leafValues>
            -5.05988717e-01 4.34726149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 3.08098597e-03</internalNodes>
          <leafValues>
            -2.97282994e-01 6.98504806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -1.20838022e-05</internalNodes>
          <leafValues>
            -7.03681648e-01 4.16365474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -2.81253569e-02</internalNodes>
          <leafValues>
            2.09131077e-01 -9.41181362e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.24482572e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 63 -1.14204437e-02</internalNodes>
          <leafValues>
            2.33870968e-01 -7.96482384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -9.76661406e-03</internalNodes>
          <leafValues>
            4.45203692e-01 -5.71211278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -4.37480485e-05</internalNodes>
          <leafValues>
            -6.87452435e-01 3.47076356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -2.79102474e-03</internalNodes>
          <leafValues>
            3.09332490e-01 -6.50770068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -2.14193404e-01</internalNodes>
          <leafValues>
            6.69429660e-01 -3.55818689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 8.76944792e-03</internalNodes>
          <leafValues>
            -8.33133459e-01 3.17593604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -1.83701835e-04</internalNodes>
          <leafValues>
            -7.56560683e-01 2.68368393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -3.70327709e-03</internalNodes>
          <leafValues>
            3.87042850e-01 -5.94175279e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          10 3 4 15 -1.</_>
        <_>
          10 8 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 12 2 -1.</_>
        <_>
          10 8 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 5 8 -1.</_>
        <_>
          9 8 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 2 18 -1.</_>
        <_>
          11 7 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 21 5 -1.</_>
        <_>
          8 8 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 11 4 -1.</_>
        <_>
          7 21 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 12 3 -1.</_>
        <_>
          16 9 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 3 9 -1.</_>
        <_>
          12 14 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 9 12 -1.</_>
        <_>
          10 6 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 7 9 -1.</_>
        <_>
          7 8 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 14 4 -1.</_>
        <_>
          7 8 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 12 -1.</_>
        <_>
          7 0 3 6 2.</_>
        <_>
          10 6 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 21 4 -1.</_>
        <_>
          8 8 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 16 -1.</_>
        <_>
          7 6 3 8 2.</_>
        <_>
          10 14 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 3 6 -1.</_>
        <_>
          13 18 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 12 10 -1.</_>
        <_>
          9 3 6 5 2.</_>
        <_>
          15 8 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 15 7 -1.</_>
        <_>
          8 13 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 24 4 -1.</_>
        <_>
          8 8 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 7 4 -1.</_>
        <_>
          8 21 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 13 12 -1.</_>
        <_>
          11 9 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 12 10 -1.</_>
        <_>
          10 3 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 9 12 -1.</_>
        <_>
          5 8 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 21 3 -1.</_>
        <_>
          9 9 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 11 2 -1.</_>
        <_>
          3 14 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 1 4 -1.</_>
        <_>
          7 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 6 10 -1.</_>
        <_>
          18 13 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 24 -1.</_>
        <_>
          13 0 2 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 4 18 -1.</_>
        <_>
          10 7 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 14 1 -1.</_>
        <_>
          17 11 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 3 9 -1.</_>
        <_>
          10 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 14 12 -1.</_>
        <_>
          1 8 7 6 2.</_>
        <_>
          8 14 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 5 6 -1.</_>
        <_>
          10 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 21 2 -1.</_>
        <_>
          8 8 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 1 3 -1.</_>
        <_>
          11 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 8 8 -1.</_>
        <_>
          2 17 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 6 9 -1.</_>
        <_>
          18 15 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 2 14 -1.</_>
        <_>
          11 14 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 14 6 -1.</_>
        <_>
          9 18 7 3 2.</_>
        <_>
          16 21 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 6 4 -1.</_>
        <_>
          9 8 3 2 2.</_>
        <_>
          12 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 15 6 -1.</_>
        <_>
          9 8 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 4 7 -1.</_>
        <_>
          11 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 1 2 -1.</_>
        <_>
          13 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 10 1 6 -1.</_>
        <_>
          19 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 9 8 -1.</_>
        <_>
          9 15 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 17 18 -1.</_>
        <_>
          7 7 17 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 2 6 -1.</_>
        <_>
          10 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 14 1 4 -1.</_>
        <_>
          19 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 14 4 -1.</_>
        <_>
          7 7 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 4 8 -1.</_>
        <_>
          11 4 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 2 4 -1.</_>
        <_>
          11 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 5 4 -1.</_>
        <_>
          7 10 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 12 7 -1.</_>
        <_>
          17 16 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 11 8 -1.</_>
        <_>
          12 18 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 11 1 4 -1.</_>
        <_>
          19 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 6 2 -1.</_>
        <_>
          7 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 15 6 6 -1.</_>
        <_>
          19 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 8 7 -1.</_>
        <_>
          13 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 1 3 -1.</_>
        <_>
          8 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 2 8 -1.</_>
        <_>
          4 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 12 2 -1.</_>
        <_>
          1 19 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 2 4 -1.</_>
        <_>
          11 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 2 1 -1.</_>
        <_>
          9 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 6 9 -1.</_>
        <_>
          10 4 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 4 15 -1.</_>
        <_>
          6 6 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 6 5 -1.</_>
        <_>
          6 16 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 2 1 -1.</_>
        <_>
          10 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 4 9 -1.</_>
        <_>
          9 13 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 18 12 -1.</_>
        <_>
          6 6 18 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 12 6 -1.</_>
        <_>
          12 6 6 3 2.</_>
        <_>
          18 9 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 1 2 -1.</_>
        <_>
          16 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 2 11 -1.</_>
        <_>
          11 1 1 11 2.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
