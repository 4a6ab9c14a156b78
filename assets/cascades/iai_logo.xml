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
  <stageNum>11</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-2.07846940e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -2.88458318e-01</internalNodes>
          <leafValues>
            9.12568331e-01 -9.69727576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 5.89610264e-02</internalNodes>
          <leafValues>
            -9.49504912e-01 7.61880636e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.19416618e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 -7.81982690e-02</internalNodes>
          <leafValues>
            7.92027712e-01 -9.52232599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.36586741e-01</internalNodes>
          <leafValues>
            7.88091660e-01 -9.33908165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 1.91124976e-01</internalNodes>
          <leafValues>
            -8.14229012e-01 6.91974580e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.09871089e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -4.37771901e-02</internalNodes>
          <leafValues>
            5.86538434e-01 -9.01746750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -7.30344951e-02</internalNodes>
          <leafValues>
            6.43483698e-01 -9.11679387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -4.13220286e-01</internalNodes>
          <leafValues>
            7.32154489e-01 -7.73569942e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-7.60106981e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 8 -9.93015319e-02</internalNodes>
          <leafValues>
            5.42056084e-01 -8.99777293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -5.12935445e-02</internalNodes>
          <leafValues>
            5.47761381e-01 -7.98340440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -2.23897919e-01</internalNodes>
          <leafValues>
            5.39938509e-01 -8.40173423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -2.37881437e-01</internalNodes>
          <leafValues>
            4.32082355e-01 -9.73142326e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-5.03706336e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 -4.43402022e-01</internalNodes>
          <leafValues>
            7.19237447e-01 -9.08618927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 5.32928705e-02</internalNodes>
          <leafValues>
            -9.50578272e-01 4.04912561e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-8.31443071e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 14 -1.45187318e-01</internalNodes>
          <leafValues>
            4.70332861e-01 -9.24617171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -6.47358270e-03</internalNodes>
          <leafValues>
            5.28709471e-01 -7.80581594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -3.82377088e-01</internalNodes>
          <leafValues>
            3.93864304e-01 -9.24986660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 2.11550847e-01</internalNodes>
          <leafValues>
            -7.43623674e-01 4.89451319e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.13605928e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 18 -8.31662267e-02</internalNodes>
          <leafValues>
            4.90494311e-01 -7.08086789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 7.45942956e-03</internalNodes>
          <leafValues>
            -7.89118886e-01 4.63130116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -4.32800770e-01</internalNodes>
          <leafValues>
            5.58200479e-01 -6.79459333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -1.38096418e-02</internalNodes>
          <leafValues>
            3.73325348e-01 -7.91271448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -1.26654236e-02</internalNodes>
          <leafValues>
            2.67500967e-01 -7.94982791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 1.32893324e-02</internalNodes>
          <leafValues>
            -8.34326804e-01 3.99779469e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.78091276e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 23 7.90879317e-03</internalNodes>
          <leafValues>
            -8.21510315e-01 3.87387395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -2.29774453e-02</internalNodes>
          <leafValues>
            2.72824883e-01 -8.72254908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -8.48317650e-05</internalNodes>
          <leafValues>
            2.57292986e-01 -9.22726035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 1.23713180e-01</internalNodes>
          <leafValues>
            -7.71782875e-01 3.30631346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 3.24817549e-04</internalNodes>
          <leafValues>
            3.56309503e-01 -7.17737436e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.48431706e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 28 -6.58558216e-03</internalNodes>
          <leafValues>
            7.02531636e-01 -5.57189524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -3.56440316e-04</internalNodes>
          <leafValues>
            -8.00719261e-01 2.77978569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -1.31480664e-01</internalNodes>
          <leafValues>
            4.69502538e-01 -5.92586100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -9.10590898e-05</internalNodes>
          <leafValues>
            3.47598344e-01 -8.68975639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 8.65575508e-04</internalNodes>
          <leafValues>
            1.37490302e-01 -9.60118353e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.50427628e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 33 3.15978825e-01</internalNodes>
          <leafValues>
            -7.12754548e-01 3.37726533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -1.12076188e-02</internalNodes>
          <leafValues>
            4.05402362e-01 -6.97712064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -4.90740798e-02</internalNodes>
          <leafValues>
            3.65834594e-01 -8.94303977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -3.45326320e-04</internalNodes>
          <leafValues>
            -7.07004666e-01 3.58525217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 5.66521659e-04</internalNodes>
          <leafValues>
            2.47360379e-01 -9.01976824e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.55121899e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 38 -1.51339788e-02</internalNodes>
          <leafValues>
            1.84743747e-01 -8.77318144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -4.33286332e-05</internalNodes>
          <leafValues>
            3.65514487e-01 -7.77399898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 1.74403307e-04</internalNodes>
          <leafValues>
            4.10564095e-01 -7.88694382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 8.60310160e-04</internalNodes>
          <leafValues>
            2.30492830e-01 -9.56030488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.50557756e-02</internalNodes>
          <leafValues>
            -5.37557840e-01 6.74226344e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          8 0 8 24 -1.</_>
        <_>
          8 8 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 10 7 -1.</_>
        <_>
          19 6 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 10 11 -1.</_>
        <_>
          5 5 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 11 10 -1.</_>
        <_>
          6 5 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 8 16 -1.</_>
        <_>
          9 16 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 12 11 -1.</_>
        <_>
          10 11 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 8 8 -1.</_>
        <_>
          8 4 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 10 24 -1.</_>
        <_>
          7 8 10 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 11 -1.</_>
        <_>
          5 4 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 10 12 -1.</_>
        <_>
          14 11 5 6 2.</_>
        <_>
          19 17 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 18 -1.</_>
        <_>
          7 6 12 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 21 22 -1.</_>
        <_>
          10 0 7 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 11 24 -1.</_>
        <_>
          6 8 11 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 13 8 -1.</_>
        <_>
          9 15 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 15 10 -1.</_>
        <_>
          1 5 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 6 4 -1.</_>
        <_>
          10 17 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 24 18 -1.</_>
        <_>
          8 3 8 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 11 14 -1.</_>
        <_>
          5 16 11 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 8 -1.</_>
        <_>
          8 4 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 6 7 -1.</_>
        <_>
          14 17 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 4 16 -1.</_>
        <_>
          6 0 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 14 8 -1.</_>
        <_>
          10 16 7 4 2.</_>
        <_>
          17 20 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 2 12 -1.</_>
        <_>
          11 13 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 10 3 -1.</_>
        <_>
          14 18 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 13 4 -1.</_>
        <_>
          4 4 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 8 4 -1.</_>
        <_>
          8 9 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 10 12 -1.</_>
        <_>
          19 5 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 2 -1.</_>
        <_>
          9 0 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 7 3 -1.</_>
        <_>
          8 19 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 14 2 -1.</_>
        <_>
          7 22 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 8 10 -1.</_>
        <_>
          8 5 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 5 4 -1.</_>
        <_>
          10 10 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 22 6 -1.</_>
        <_>
          2 8 22 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 13 16 -1.</_>
        <_>
          4 16 13 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 9 7 -1.</_>
        <_>
          11 17 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 6 8 -1.</_>
        <_>
          9 4 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 2 -1.</_>
        <_>
          4 1 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 6 10 -1.</_>
        <_>
          13 0 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 12 6 -1.</_>
        <_>
          10 17 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 2 4 -1.</_>
        <_>
          11 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 9 2 -1.</_>
        <_>
          10 0 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 13 6 -1.</_>
        <_>
          0 10 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 12 4 -1.</_>
        <_>
          12 1 6 2 2.</_>
        <_>
          18 3 6 2 2.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
