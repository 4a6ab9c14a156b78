<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>12</height>
  <width>32</width>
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
  <stageNum>17</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.25394893e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -1.10980459e-02</internalNodes>
          <leafValues>
            7.56862760e-01 -8.21359217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 1.29950438e-02</internalNodes>
          <leafValues>
            -9.06492889e-01 6.20550931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -3.01245488e-02</internalNodes>
          <leafValues>
            4.73903149e-01 -8.79254878e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.32564020e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 -3.09133492e-02</internalNodes>
          <leafValues>
            7.82082319e-01 -6.94764853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -2.39104778e-02</internalNodes>
          <leafValues>
            5.95824897e-01 -7.76937723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 3.65061290e-03</internalNodes>
          <leafValues>
            -7.59838581e-01 6.44094348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 6.45074397e-02</internalNodes>
          <leafValues>
            -8.22016180e-01 5.20388007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -6.68470114e-02</internalNodes>
          <leafValues>
            3.85513008e-01 -8.51968288e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.14191508e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 8 -5.44527695e-02</internalNodes>
          <leafValues>
            5.86466193e-01 -7.65873015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1.75572336e-02</internalNodes>
          <leafValues>
            -8.73948574e-01 4.94571179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.21506872e-02</internalNodes>
          <leafValues>
            6.75517559e-01 -6.38366342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 6.27488196e-02</internalNodes>
          <leafValues>
            -6.36147320e-01 5.41068494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -4.42578737e-03</internalNodes>
          <leafValues>
            5.95204413e-01 -5.85567832e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.37855601e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 13 -9.66315418e-02</internalNodes>
          <leafValues>
            4.34482753e-01 -7.41666675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 2.78504957e-02</internalNodes>
          <leafValues>
            -8.46435428e-01 3.90456825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -5.25333062e-02</internalNodes>
          <leafValues>
            6.35945737e-01 -6.47744775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 5.10057528e-03</internalNodes>
          <leafValues>
            -3.59701186e-01 6.06938958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.16449734e-02</internalNodes>
          <leafValues>
            6.73277497e-01 -4.29866970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 8.77731889e-02</internalNodes>
          <leafValues>
            -6.53510630e-01 4.09966767e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.85323834e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 19 -1.23798344e-02</internalNodes>
          <leafValues>
            2.88184434e-01 -7.80141830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -6.81114942e-02</internalNodes>
          <leafValues>
            5.10521710e-01 -5.98128855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 2.85688024e-02</internalNodes>
          <leafValues>
            -4.63226259e-01 6.12616956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 3.67860729e-03</internalNodes>
          <leafValues>
            -6.69654310e-01 3.92793208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 6.02171570e-02</internalNodes>
          <leafValues>
            -4.84413981e-01 6.57912850e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.98139739e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 -4.36492488e-02</internalNodes>
          <leafValues>
            5.49738228e-01 -5.78583777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -4.81619872e-02</internalNodes>
          <leafValues>
            7.63913155e-01 -3.80376339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -7.96107799e-02</internalNodes>
          <leafValues>
            3.65430087e-01 -6.76936626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.22695014e-01</internalNodes>
          <leafValues>
            -5.05619228e-01 3.95447880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 3.42820713e-04</internalNodes>
          <leafValues>
            -7.13274240e-01 2.67150164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 6.31054584e-03</internalNodes>
          <leafValues>
            -3.76606405e-01 5.71722329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -1.40327243e-02</internalNodes>
          <leafValues>
            4.69831944e-01 -4.02831316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -2.98646241e-02</internalNodes>
          <leafValues>
            5.68282127e-01 -3.80314827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 3.66117200e-03</internalNodes>
          <leafValues>
            -7.17102408e-01 3.05489570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 2.02808790e-02</internalNodes>
          <leafValues>
            -2.63039708e-01 7.04682052e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.30419827e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 34 5.58114313e-02</internalNodes>
          <leafValues>
            -5.41090310e-01 6.59164011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 4.89689177e-03</internalNodes>
          <leafValues>
            -5.36457479e-01 4.62048441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -1.06828824e-01</internalNodes>
          <leafValues>
            -8.44994068e-01 2.41658434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -9.02044214e-03</internalNodes>
          <leafValues>
            3.10570121e-01 -6.05404556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 3.05717308e-02</internalNodes>
          <leafValues>
            -4.02849644e-01 5.74803114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1.21448040e-02</internalNodes>
          <leafValues>
            -7.09337354e-01 3.25110197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 3.79623398e-02</internalNodes>
          <leafValues>
            -3.34727287e-01 6.19304538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 8.13332051e-02</internalNodes>
          <leafValues>
            -2.33791620e-01 7.99880207e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.05702651e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 -3.91669795e-02</internalNodes>
          <leafValues>
            4.03726697e-01 -6.19678319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 1.31001687e-02</internalNodes>
          <leafValues>
            -4.46743101e-01 5.33500612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 2.24185698e-02</internalNodes>
          <leafValues>
            -3.43038857e-01 5.19359052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -4.36788574e-02</internalNodes>
          <leafValues>
            1.97851047e-01 -7.92423368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 3.68780345e-02</internalNodes>
          <leafValues>
            -2.46590897e-01 7.72844315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 3.55984494e-02</internalNodes>
          <leafValues>
            -2.47009069e-01 6.59377873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1.31134652e-02</internalNodes>
          <leafValues>
            -3.35858613e-01 4.67580885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -5.60491986e-04</internalNodes>
          <leafValues>
            -7.84743547e-01 2.22769275e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.48640156e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 48 1.91082835e-01</internalNodes>
          <leafValues>
            -5.13866246e-01 5.41401267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 1.89137296e-03</internalNodes>
          <leafValues>
            -7.31987655e-01 1.71892375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.06416445e-03</internalNodes>
          <leafValues>
            -9.29770648e-01 2.37010807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -8.54798872e-03</internalNodes>
          <leafValues>
            4.59166318e-01 -3.97755504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 1.01075396e-02</internalNodes>
          <leafValues>
            -4.26398963e-01 4.60576415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -5.31402417e-04</internalNodes>
          <leafValues>
            3.40234309e-01 -4.81138557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -6.98487158e-04</internalNodes>
          <leafValues>
            -7.77961671e-01 2.05417633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -1.97367668e-02</internalNodes>
          <leafValues>
            5.88925838e-01 -2.81563044e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.22747123e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 56 -8.63422751e-02</internalNodes>
          <leafValues>
            4.31754887e-01 -5.20745158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 6.12044800e-03</internalNodes>
          <leafValues>
            -8.92348170e-01 1.65779650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 1.04200700e-02</internalNodes>
          <leafValues>
            -4.66574341e-01 4.13533181e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -2.22622119e-02</internalNodes>
          <leafValues>
            4.74160850e-01 -4.31688309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -3.39188101e-03</internalNodes>
          <leafValues>
            3.57934833e-01 -4.69262630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 9.07451287e-03</internalNodes>
          <leafValues>
            -7.88852930e-01 1.99620038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 2.86858249e-03</internalNodes>
          <leafValues>
            -3.27986956e-01 4.91682798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -2.60332935e-02</internalNodes>
          <leafValues>
            5.92447996e-01 -2.74448246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 1.70233296e-04</internalNodes>
          <leafValues>
            -8.49169075e-01 1.84624568e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.37309444e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 65 1.08459547e-01</internalNodes>
          <leafValues>
            -4.72346783e-01 8.51485133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -3.96558233e-02</internalNodes>
          <leafValues>
            5.01337171e-01 -4.07574683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 1.35442149e-03</internalNodes>
          <leafValues>
            -3.41947198e-01 4.86300915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -3.55462311e-04</internalNodes>
          <leafValues>
            3.01584125e-01 -4.89405125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -6.67897537e-02</internalNodes>
          <leafValues>
            4.41900730e-01 -3.84737492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 1.58672780e-03</internalNodes>
          <leafValues>
            -3.26495558e-01 3.71200979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 3.67966655e-04</internalNodes>
          <leafValues>
            2.34533995e-01 -5.92915237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -9.97073017e-04</internalNodes>
          <leafValues>
            -9.67871010e-01 7.55064934e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 1.26351439e-03</internalNodes>
          <leafValues>
            -3.37887734e-01 3.56418312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -6.08201325e-03</internalNodes>
          <leafValues>
            3.80374163e-01 -3.13699216e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.54984546e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 75 -3.31855491e-02</internalNodes>
          <leafValues>
            7.69230798e-02 -7.11171687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 1.74644776e-03</internalNodes>
          <leafValues>
            -5.67529142e-01 2.56283641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 8.36022943e-03</internalNodes>
          <leafValues>
            -3.39877427e-01 4.49345708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -1.04655934e-04</internalNodes>
          <leafValues>
            3.09088141e-01 -4.10860121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -7.97803700e-02</internalNodes>
          <leafValues>
            1.86897010e-01 -6.56353056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 6.21502660e-03</internalNodes>
          <leafValues>
            -3.53183836e-01 3.97039980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.55458849e-03</internalNodes>
          <leafValues>
            -3.44909012e-01 4.28574234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 4.64322604e-03</internalNodes>
          <leafValues>
            -3.15322548e-01 4.18449789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 1.82538107e-03</internalNodes>
          <leafValues>
            -8.29525411e-01 1.71328738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -9.71807726e-03</internalNodes>
          <leafValues>
            3.95829946e-01 -3.40711683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 5.93543425e-02</internalNodes>
          <leafValues>
            -1.93571538e-01 7.22994506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -2.31644437e-02</internalNodes>
          <leafValues>
            -8.02085519e-01 1.59894392e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.18825245e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 86 1.27314374e-01</internalNodes>
          <leafValues>
            -4.31884050e-01 8.50000024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 3.28180790e-02</internalNodes>
          <leafValues>
            -4.06541526e-01 4.16840345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 7.14831501e-02</internalNodes>
          <leafValues>
            -1.72654390e-01 7.79162765e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 4.75893088e-04</internalNodes>
          <leafValues>
            -7.50506639e-01 2.20071003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 8.44574906e-03</internalNodes>
          <leafValues>
            1.75749928e-01 -5.94503701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 1.57268601e-03</internalNodes>
          <leafValues>
            2.42327958e-01 -5.47959268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 1.24092497e-01</internalNodes>
          <leafValues>
            -1.79476798e-01 7.18937099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -5.40571706e-03</internalNodes>
          <leafValues>
            3.19032580e-01 -4.61612791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 4.13639995e-04</internalNodes>
          <leafValues>
            -4.03955042e-01 3.46432507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 1.47109181e-02</internalNodes>
          <leafValues>
            -2.72265375e-01 4.28429365e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.30780923e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 96 2.99702166e-03</internalNodes>
          <leafValues>
            -6.64935052e-01 6.75324649e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -2.91850977e-02</internalNodes>
          <leafValues>
            4.31837499e-01 -3.97665501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -1.46963187e-02</internalNodes>
          <leafValues>
            3.31013858e-01 -4.29163992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -2.50688661e-03</internalNodes>
          <leafValues>
            4.26474959e-01 -3.33350807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 3.45520750e-02</internalNodes>
          <leafValues>
            -4.28336173e-01 3.29145521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 9.33225849e-04</internalNodes>
          <leafValues>
            2.27189913e-01 -7.81612813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 8.68864078e-03</internalNodes>
          <leafValues>
            -4.52029586e-01 2.53637582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 4.76301648e-04</internalNodes>
          <leafValues>
            2.00072289e-01 -6.00367188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.17557049e-01</internalNodes>
          <leafValues>
            8.71512771e-01 -1.61084205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 1.15354219e-03</internalNodes>
          <leafValues>
            1.61480367e-01 -8.94343317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -9.70710826e-05</internalNodes>
          <leafValues>
            4.61156696e-01 -3.01635116e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.18948770e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 86 1.19411081e-01</internalNodes>
          <leafValues>
            -4.43113774e-01 6.47058845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 3.36452562e-04</internalNodes>
          <leafValues>
            -5.57551086e-01 1.96270525e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -3.26583278e-03</internalNodes>
          <leafValues>
            4.47520643e-01 -3.56805265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -8.89544189e-03</internalNodes>
          <leafValues>
            2.46408001e-01 -5.93569815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 8.69152136e-04</internalNodes>
          <leafValues>
            -3.50900620e-01 4.73658025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 4.53075254e-03</internalNodes>
          <leafValues>
            -6.94985390e-01 2.28353858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 8.96549970e-03</internalNodes>
          <leafValues>
            -5.26082337e-01 2.87623912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -1.70800765e-03</internalNodes>
          <leafValues>
            4.24618900e-01 -3.39955539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 1.08939651e-02</internalNodes>
          <leafValues>
            -2.50478983e-01 5.80715179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -5.32268174e-03</internalNodes>
          <leafValues>
            5.61802268e-01 -2.25322589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 3.28977418e-04</internalNodes>
          <leafValues>
            -3.17965299e-01 3.62903953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 9.23451444e-05</internalNodes>
          <leafValues>
            -4.37846273e-01 2.55411446e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.29425132e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 117 8.44152421e-02</internalNodes>
          <leafValues>
            -4.22575980e-01 7.84810126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 5.70835173e-02</internalNodes>
          <leafValues>
            -2.99830228e-01 7.12600350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -4.54781373e-04</internalNodes>
          <leafValues>
            4.46660459e-01 -3.32112670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 9.74866748e-02</internalNodes>
          <leafValues>
            -2.07237825e-01 7.29006410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 1.58122461e-03</internalNodes>
          <leafValues>
            -7.61435091e-01 1.71409503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.77364200e-02</internalNodes>
          <leafValues>
            6.74524546e-01 -2.33115345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 5.29335113e-03</internalNodes>
          <leafValues>
            -2.94906765e-01 4.88956749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -4.24955413e-03</internalNodes>
          <leafValues>
            6.35365307e-01 -1.81397319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -2.18294226e-04</internalNodes>
          <leafValues>
            -5.44803560e-01 2.68121928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 2.68906791e-04</internalNodes>
          <leafValues>
            -4.08195466e-01 3.63321006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 5.64935943e-03</internalNodes>
          <leafValues>
            -3.47481936e-01 3.69201988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.04773702e-04</internalNodes>
          <leafValues>
            -5.12445331e-01 2.55706668e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.46109462e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 128 1.71882391e-01</internalNodes>
          <leafValues>
            -4.37453747e-01 6.93121672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 1.55224316e-02</internalNodes>
          <leafValues>
            -5.65623760e-01 2.67277420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 1.82919949e-02</internalNodes>
          <leafValues>
            -4.63513911e-01 3.91192555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 2.46611820e-03</internalNodes>
          <leafValues>
            -5.25876939e-01 2.37373307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -1.65916327e-02</internalNodes>
          <leafValues>
            4.53320593e-01 -3.35141808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -3.17735155e-03</internalNodes>
          <leafValues>
            4.49634969e-01 -3.07262748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 3.95874667e-04</internalNodes>
          <leafValues>
            -6.99096441e-01 1.54704168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 1.07569769e-01</internalNodes>
          <leafValues>
            -1.43947542e-01 9.41233516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 9.13425907e-03</internalNodes>
          <leafValues>
            -2.34756842e-01 5.33475697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 3.19235562e-03</internalNodes>
          <leafValues>
            1.79756612e-01 -6.80597842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -2.69961893e-04</internalNodes>
          <leafValues>
            3.86238456e-01 -3.30086887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -7.60172606e-02</internalNodes>
          <leafValues>
            6.99326873e-01 -2.05616578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -5.62730478e-04</internalNodes>
          <leafValues>
            -6.56392872e-01 2.29264662e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          6 10 22 2 -1.</_>
        <_>
          6 11 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 23 4 -1.</_>
        <_>
          6 2 23 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 12 9 -1.</_>
        <_>
          26 1 6 9 2.</_></rects>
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
          7 8 22 4 -1.</_>
        <_>
          7 10 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 16 2 -1.</_>
        <_>
          6 1 16 1 2.</_></rects>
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
          18 0 14 12 -1.</_>
        <_>
          25 0 7 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 15 4 -1.</_>
        <_>
          14 8 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 9 8 -1.</_>
        <_>
          15 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 20 2 -1.</_>
        <_>
          3 11 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 12 6 -1.</_>
        <_>
          7 4 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 1 6 -1.</_>
        <_>
          14 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 12 9 -1.</_>
        <_>
          25 3 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 11 8 -1.</_>
        <_>
          7 4 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 15 3 -1.</_>
        <_>
          14 8 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 2 4 -1.</_>
        <_>
          20 7 2 2 2.</_></rects>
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
          0 0 14 11 -1.</_>
        <_>
          7 0 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 25 2 -1.</_>
        <_>
          2 11 25 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 10 10 -1.</_>
        <_>
          25 0 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 8 6 -1.</_>
        <_>
          16 4 4 3 2.</_>
        <_>
          20 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 20 2 -1.</_>
        <_>
          10 1 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 9 6 -1.</_>
        <_>
          8 5 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 8 6 -1.</_>
        <_>
          8 4 4 3 2.</_>
        <_>
          12 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 9 5 -1.</_>
        <_>
          17 6 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 16 8 -1.</_>
        <_>
          24 3 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 12 -1.</_>
        <_>
          6 0 6 12 2.</_></rects>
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
          13 6 7 3 -1.</_>
        <_>
          13 7 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 17 2 -1.</_>
        <_>
          8 11 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 15 1 -1.</_>
        <_>
          14 8 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 21 2 -1.</_>
        <_>
          6 1 21 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 20 3 -1.</_>
        <_>
          2 8 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 18 1 -1.</_>
        <_>
          6 8 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 28 9 -1.</_>
        <_>
          14 2 14 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 32 2 -1.</_>
        <_>
          0 11 32 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 6 6 -1.</_>
        <_>
          13 5 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 24 4 -1.</_>
        <_>
          0 2 24 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 9 6 -1.</_>
        <_>
          11 7 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 15 2 -1.</_>
        <_>
          21 7 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 11 4 -1.</_>
        <_>
          8 6 11 2 2.</_></rects>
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
          18 0 14 11 -1.</_>
        <_>
          25 0 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 12 1 -1.</_>
        <_>
          7 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 6 8 -1.</_>
        <_>
          11 4 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 5 -1.</_>
        <_>
          9 6 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 10 2 2 -1.</_>
        <_>
          29 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 15 5 -1.</_>
        <_>
          7 6 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 2 -1.</_>
        <_>
          12 1 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 6 2 -1.</_>
        <_>
          12 4 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 9 6 -1.</_>
        <_>
          17 2 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 21 3 -1.</_>
        <_>
          10 10 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 6 6 6 -1.</_>
        <_>
          26 9 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 8 3 2 -1.</_>
        <_>
          29 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 9 -1.</_>
        <_>
          9 5 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 12 3 -1.</_>
        <_>
          14 7 4 3 3.</_></rects>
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
          2 2 10 2 -1.</_>
        <_>
          7 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 28 2 -1.</_>
        <_>
          3 11 28 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 1 6 -1.</_>
        <_>
          17 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 17 8 -1.</_>
        <_>
          14 4 17 4 2.</_></rects>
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
          14 4 9 5 -1.</_>
        <_>
          17 4 3 5 3.</_></rects>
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
          16 8 15 2 -1.</_>
        <_>
          21 8 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 6 6 -1.</_>
        <_>
          9 4 3 3 2.</_>
        <_>
          12 7 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 2 -1.</_>
        <_>
          4 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 8 7 4 -1.</_>
        <_>
          25 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 8 12 -1.</_>
        <_>
          23 0 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 8 2 -1.</_>
        <_>
          10 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 2 -1.</_>
        <_>
          13 2 1 2 3.</_></rects>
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
          10 7 2 3 -1.</_>
        <_>
          10 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 6 7 -1.</_>
        <_>
          18 2 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 15 3 -1.</_>
        <_>
          13 9 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 8 1 -1.</_>
        <_>
          6 4 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 11 3 -1.</_>
        <_>
          6 10 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 0 1 8 -1.</_>
        <_>
          31 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 4 2 -1.</_>
        <_>
          20 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 3 8 -1.</_>
        <_>
          11 4 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 5 3 -1.</_>
        <_>
          14 7 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 10 4 -1.</_>
        <_>
          16 2 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 6 3 -1.</_>
        <_>
          12 6 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 9 7 -1.</_>
        <_>
          12 5 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 18 1 -1.</_>
        <_>
          13 0 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 15 2 -1.</_>
        <_>
          6 8 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 8 6 -1.</_>
        <_>
          19 8 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 21 1 -1.</_>
        <_>
          7 9 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 7 2 -1.</_>
        <_>
          13 1 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 12 -1.</_>
        <_>
          0 4 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 4 -1.</_>
        <_>
          14 0 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 22 6 -1.</_>
        <_>
          6 5 11 3 2.</_>
        <_>
          17 8 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 4 10 2 -1.</_>
        <_>
          27 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 4 2 -1.</_>
        <_>
          14 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 9 4 -1.</_>
        <_>
          17 7 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 4 -1.</_>
        <_>
          6 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 15 1 -1.</_>
        <_>
          14 10 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 20 2 -1.</_>
        <_>
          4 11 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 1 6 -1.</_>
        <_>
          13 7 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 7 8 -1.</_>
        <_>
          9 6 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 8 -1.</_>
        <_>
          1 0 1 4 2.</_>
        <_>
          2 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 22 2 -1.</_>
        <_>
          6 1 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 2 -1.</_>
        <_>
          16 1 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 10 6 -1.</_>
        <_>
          8 4 5 3 2.</_>
        <_>
          13 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 4 2 3 -1.</_>
        <_>
          31 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 5 4 -1.</_>
        <_>
          13 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 6 1 -1.</_>
        <_>
          10 11 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 1 6 -1.</_>
        <_>
          15 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 6 2 -1.</_>
        <_>
          18 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 23 2 -1.</_>
        <_>
          6 1 23 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 7 6 -1.</_>
        <_>
          17 6 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 1 4 -1.</_>
        <_>
          17 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 12 2 -1.</_>
        <_>
          7 7 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 6 1 -1.</_>
        <_>
          19 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 2 -1.</_>
        <_>
          8 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 6 2 -1.</_>
        <_>
          11 10 3 1 2.</_>
        <_>
          14 11 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 18 1 -1.</_>
        <_>
          7 9 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 21 1 -1.</_>
        <_>
          17 10 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 0 1 12 -1.</_>
        <_>
          30 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 10 4 -1.</_>
        <_>
          7 2 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 6 2 -1.</_>
        <_>
          12 8 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 3 6 -1.</_>
        <_>
          20 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 1 6 -1.</_>
        <_>
          10 6 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 3 1 -1.</_>
        <_>
          16 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 2 -1.</_>
        <_>
          2 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 10 3 -1.</_>
        <_>
          12 10 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 2 1 -1.</_>
        <_>
          18 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 15 3 -1.</_>
        <_>
          8 8 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 8 5 -1.</_>
        <_>
          7 0 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 17 6 -1.</_>
        <_>
          7 5 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 1 -1.</_>
        <_>
          10 2 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 15 8 -1.</_>
        <_>
          11 0 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 9 3 -1.</_>
        <_>
          18 4 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 4 -1.</_>
        <_>
          13 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 8 4 -1.</_>
        <_>
          19 8 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 9 3 -1.</_>
        <_>
          6 10 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 9 3 -1.</_>
        <_>
          15 0 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 2 4 4 -1.</_>
        <_>
          26 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 12 6 -1.</_>
        <_>
          6 3 6 3 2.</_>
        <_>
          12 6 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 5 1 6 -1.</_>
        <_>
          26 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
