<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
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
  <stageNum>15</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.07293916e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -1.30562577e-02</internalNodes>
          <leafValues>
            7.76247859e-01 -9.49947834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -6.80309022e-03</internalNodes>
          <leafValues>
            8.09924483e-01 -7.26383030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 7.32381130e-03</internalNodes>
          <leafValues>
            -8.82036090e-01 6.03391767e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.25197005e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 5.64349676e-03</internalNodes>
          <leafValues>
            -8.29166651e-01 5.79310358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.38400176e-02</internalNodes>
          <leafValues>
            -7.05919564e-01 7.21528411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -1.59770995e-02</internalNodes>
          <leafValues>
            7.70661056e-01 -5.12721002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 1.85805932e-03</internalNodes>
          <leafValues>
            -4.87544924e-01 8.35029602e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-8.89626026e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 7 1.63680334e-02</internalNodes>
          <leafValues>
            -6.40202701e-01 8.37078631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.23802722e-02</internalNodes>
          <leafValues>
            -5.87946713e-01 8.08970213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -1.21949594e-02</internalNodes>
          <leafValues>
            4.28476304e-01 -7.41689265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.13729183e-02</internalNodes>
          <leafValues>
            6.75220430e-01 -4.94000107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -3.42444051e-04</internalNodes>
          <leafValues>
            -9.00410056e-01 4.04992193e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.46089911e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 1.10725900e-02</internalNodes>
          <leafValues>
            -6.18090451e-01 8.03468227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 4.19779075e-03</internalNodes>
          <leafValues>
            -4.85436618e-01 7.77103126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -9.48135927e-03</internalNodes>
          <leafValues>
            4.67442125e-01 -9.13106501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 6.90783188e-03</internalNodes>
          <leafValues>
            -7.42359698e-01 4.20631886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 1.07419286e-02</internalNodes>
          <leafValues>
            -5.52259803e-01 5.08204222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 9.15705413e-03</internalNodes>
          <leafValues>
            -3.73101622e-01 8.39613914e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.18368030e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 18 9.75632295e-03</internalNodes>
          <leafValues>
            -6.36521757e-01 6.97435915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -7.76759814e-03</internalNodes>
          <leafValues>
            6.66142762e-01 -5.32254755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 2.29714103e-02</internalNodes>
          <leafValues>
            -4.34835851e-01 7.44182050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -2.40641763e-03</internalNodes>
          <leafValues>
            7.14566946e-01 -4.13693130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 4.58020438e-03</internalNodes>
          <leafValues>
            -8.59870017e-01 3.81196976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 1.65899508e-02</internalNodes>
          <leafValues>
            -3.61685634e-01 8.80490363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 9.86694731e-03</internalNodes>
          <leafValues>
            -2.96594471e-01 8.56783390e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.59970248e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 -1.07875112e-02</internalNodes>
          <leafValues>
            6.43564343e-01 -6.33802831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 2.20525428e-03</internalNodes>
          <leafValues>
            -5.73311985e-01 6.81734681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -7.28935236e-03</internalNodes>
          <leafValues>
            6.18184030e-01 -4.68517363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -2.21649255e-03</internalNodes>
          <leafValues>
            3.84926021e-01 -8.13704669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 1.01353005e-02</internalNodes>
          <leafValues>
            -3.04674178e-01 8.98144662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 9.71217267e-03</internalNodes>
          <leafValues>
            -3.43490779e-01 7.82782376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 1.93552359e-03</internalNodes>
          <leafValues>
            3.68529201e-01 -7.47532785e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.13018703e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 32 1.67130530e-02</internalNodes>
          <leafValues>
            -7.35085964e-01 4.84573513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -4.18350194e-03</internalNodes>
          <leafValues>
            4.70563173e-01 -5.63348949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 7.23123830e-03</internalNodes>
          <leafValues>
            -3.76408309e-01 6.80515110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 3.48387519e-04</internalNodes>
          <leafValues>
            -8.27994347e-01 3.50910962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 8.28500837e-04</internalNodes>
          <leafValues>
            -6.99480176e-01 3.38738441e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.59658217e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 37 4.97014867e-03</internalNodes>
          <leafValues>
            -5.85677743e-01 6.18528605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1.52221173e-02</internalNodes>
          <leafValues>
            -3.97166878e-01 7.96529114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1.00477580e-02</internalNodes>
          <leafValues>
            -6.00968301e-01 4.64354783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -1.30326487e-02</internalNodes>
          <leafValues>
            7.98471749e-01 -2.94977099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -1.73435290e-03</internalNodes>
          <leafValues>
            7.52933741e-01 -2.96591610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -1.29282977e-02</internalNodes>
          <leafValues>
            7.24444509e-01 -3.45397621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -1.23343039e-02</internalNodes>
          <leafValues>
            5.92245698e-01 -3.67682278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 2.83228909e-03</internalNodes>
          <leafValues>
            -2.57088393e-01 8.39844108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -8.65637034e-04</internalNodes>
          <leafValues>
            4.83644605e-01 -5.10166764e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.66730487e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 46 -2.03135367e-02</internalNodes>
          <leafValues>
            6.36828661e-01 -6.17058337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 1.26389945e-02</internalNodes>
          <leafValues>
            -3.98572206e-01 7.55670249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.74104013e-02</internalNodes>
          <leafValues>
            6.10282421e-01 -3.50723714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -2.15997454e-02</internalNodes>
          <leafValues>
            4.10245061e-01 -5.98135769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -6.60981005e-03</internalNodes>
          <leafValues>
            3.71040285e-01 -5.48869908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 3.15953558e-03</internalNodes>
          <leafValues>
            -3.86788756e-01 6.55017376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 3.82525325e-02</internalNodes>
          <leafValues>
            2.24463016e-01 -9.59122539e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.00073719e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 52 -2.05346122e-02</internalNodes>
          <leafValues>
            6.19318187e-01 -5.70707083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -8.58771615e-03</internalNodes>
          <leafValues>
            5.33999801e-01 -5.66852152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 2.09995955e-02</internalNodes>
          <leafValues>
            -4.96589810e-01 5.34787834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 1.14060268e-02</internalNodes>
          <leafValues>
            3.47048640e-01 -6.81085169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -1.53405173e-03</internalNodes>
          <leafValues>
            6.79203093e-01 -3.54319423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 3.36118042e-03</internalNodes>
          <leafValues>
            -5.44657171e-01 3.85650516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -1.54765428e-03</internalNodes>
          <leafValues>
            -7.28210270e-01 2.55032092e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.31595445e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 59 -4.57997248e-02</internalNodes>
          <leafValues>
            3.08771938e-01 -6.55670106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 9.78115667e-03</internalNodes>
          <leafValues>
            -4.56849098e-01 4.54299808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -2.36235140e-03</internalNodes>
          <leafValues>
            7.14320540e-01 -2.82689989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 8.08823667e-03</internalNodes>
          <leafValues>
            -4.03326750e-01 5.00818908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 3.62581667e-03</internalNodes>
          <leafValues>
            -5.84425926e-01 3.98988158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 1.41309705e-02</internalNodes>
          <leafValues>
            -3.19829971e-01 5.99672735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -7.21743796e-04</internalNodes>
          <leafValues>
            4.40275937e-01 -3.83916646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -9.13800206e-03</internalNodes>
          <leafValues>
            3.48484784e-01 -5.61891735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 1.16501823e-02</internalNodes>
          <leafValues>
            -4.14271504e-01 4.57101882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 5.92028257e-03</internalNodes>
          <leafValues>
            -2.92424411e-01 7.14214683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -3.48197371e-02</internalNodes>
          <leafValues>
            -6.25375092e-01 3.46765220e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.19439828e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 70 3.13795637e-03</internalNodes>
          <leafValues>
            -6.58431768e-01 2.51231521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -1.16747171e-02</internalNodes>
          <leafValues>
            4.35400367e-01 -4.65159148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 9.21405572e-03</internalNodes>
          <leafValues>
            -2.85856634e-01 6.51708364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.01764314e-03</internalNodes>
          <leafValues>
            4.15234715e-01 -4.53559816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -9.93837323e-03</internalNodes>
          <leafValues>
            3.35655540e-01 -6.25689149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 2.76606642e-02</internalNodes>
          <leafValues>
            -6.28392458e-01 2.58152992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -7.21552875e-03</internalNodes>
          <leafValues>
            -9.22897339e-01 1.67350680e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.23072851e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 77 3.28412205e-02</internalNodes>
          <leafValues>
            -6.47173464e-01 3.96887153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 2.34954134e-02</internalNodes>
          <leafValues>
            -3.95087153e-01 6.30263269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -1.18161310e-02</internalNodes>
          <leafValues>
            6.51285529e-01 -3.15753400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -1.82595346e-02</internalNodes>
          <leafValues>
            6.26462340e-01 -3.94587874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 2.62406562e-02</internalNodes>
          <leafValues>
            -1.70252904e-01 8.63476872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 1.93082280e-02</internalNodes>
          <leafValues>
            -2.34422773e-01 7.64007151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -3.73014336e-04</internalNodes>
          <leafValues>
            -7.77241647e-01 3.10074508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 3.92709393e-03</internalNodes>
          <leafValues>
            -3.44858170e-01 6.16474509e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.24442697e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 84 6.19645789e-02</internalNodes>
          <leafValues>
            -5.11848330e-01 6.86131358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 1.31560881e-02</internalNodes>
          <leafValues>
            -4.41485167e-01 6.02790117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 1.20793935e-02</internalNodes>
          <leafValues>
            3.52289617e-01 -7.11194754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 2.36307196e-02</internalNodes>
          <leafValues>
            -4.37385052e-01 4.65552151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -2.79138942e-04</internalNodes>
          <leafValues>
            2.43872270e-01 -7.16458082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 2.42523337e-03</internalNodes>
          <leafValues>
            -3.92477185e-01 4.73974049e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.31888485e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 90 5.52967843e-03</internalNodes>
          <leafValues>
            -5.19561827e-01 7.78625965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -9.79580451e-04</internalNodes>
          <leafValues>
            2.81706840e-01 -7.20089853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 8.19529034e-03</internalNodes>
          <leafValues>
            -6.74760520e-01 3.30718249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -2.23562447e-03</internalNodes>
          <leafValues>
            7.61786878e-01 -3.35235268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 1.84719749e-02</internalNodes>
          <leafValues>
            -1.98630184e-01 8.35410357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 1.07047837e-02</internalNodes>
          <leafValues>
            -2.46220499e-01 7.14498937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 2.00722413e-03</internalNodes>
          <leafValues>
            -2.59995490e-01 6.74552739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -1.72361918e-02</internalNodes>
          <leafValues>
            6.68102503e-01 -3.00736129e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          14 3 3 8 -1.</_>
        <_>
          14 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 6 1 -1.</_>
        <_>
          14 9 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 15 6 -1.</_>
        <_>
          7 3 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 2 4 -1.</_>
        <_>
          14 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 8 7 -1.</_>
        <_>
          20 10 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 21 4 -1.</_>
        <_>
          4 18 21 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 1 3 -1.</_>
        <_>
          14 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 2 6 -1.</_>
        <_>
          14 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 1 9 -1.</_>
        <_>
          15 4 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 10 11 -1.</_>
        <_>
          14 7 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 5 6 -1.</_>
        <_>
          18 5 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 23 2 -1.</_>
        <_>
          7 3 23 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 4 6 -1.</_>
        <_>
          10 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 2 7 -1.</_>
        <_>
          12 5 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 4 9 -1.</_>
        <_>
          13 8 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 8 4 -1.</_>
        <_>
          20 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 15 6 -1.</_>
        <_>
          9 16 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 1 6 -1.</_>
        <_>
          15 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 3 8 -1.</_>
        <_>
          21 7 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 3 4 -1.</_>
        <_>
          15 7 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 7 6 -1.</_>
        <_>
          9 3 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 3 1 -1.</_>
        <_>
          14 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 5 8 -1.</_>
        <_>
          13 12 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 3 13 -1.</_>
        <_>
          19 2 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 3 9 -1.</_>
        <_>
          20 6 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 6 4 -1.</_>
        <_>
          15 14 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 1 3 -1.</_>
        <_>
          16 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 3 6 -1.</_>
        <_>
          10 11 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 18 -1.</_>
        <_>
          7 0 6 9 2.</_>
        <_>
          13 9 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 4 -1.</_>
        <_>
          18 7 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 3 4 -1.</_>
        <_>
          17 7 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 6 4 -1.</_>
        <_>
          15 1 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 14 6 -1.</_>
        <_>
          6 14 7 3 2.</_>
        <_>
          13 17 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 5 6 -1.</_>
        <_>
          14 14 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 2 5 -1.</_>
        <_>
          17 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 12 4 -1.</_>
        <_>
          14 3 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 29 2 -1.</_>
        <_>
          0 2 29 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 2 2 -1.</_>
        <_>
          16 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 5 -1.</_>
        <_>
          18 7 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 26 6 -1.</_>
        <_>
          2 16 26 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 4 12 -1.</_>
        <_>
          8 6 2 6 2.</_>
        <_>
          10 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 2 2 -1.</_>
        <_>
          14 6 1 1 2.</_>
        <_>
          15 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 5 6 -1.</_>
        <_>
          19 5 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 12 4 -1.</_>
        <_>
          2 3 6 2 2.</_>
        <_>
          8 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 1 3 -1.</_>
        <_>
          15 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 2 3 -1.</_>
        <_>
          16 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 14 4 -1.</_>
        <_>
          6 12 7 2 2.</_>
        <_>
          13 14 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 30 4 -1.</_>
        <_>
          1 18 30 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 16 8 -1.</_>
        <_>
          0 2 8 4 2.</_>
        <_>
          8 6 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 18 4 -1.</_>
        <_>
          12 13 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 4 2 -1.</_>
        <_>
          11 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 8 8 -1.</_>
        <_>
          17 5 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 6 4 -1.</_>
        <_>
          13 7 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 4 4 -1.</_>
        <_>
          13 5 2 2 2.</_>
        <_>
          15 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 20 6 -1.</_>
        <_>
          11 11 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 3 8 -1.</_>
        <_>
          16 11 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 2 2 -1.</_>
        <_>
          12 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 10 3 -1.</_>
        <_>
          11 4 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 7 4 6 -1.</_>
        <_>
          28 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 24 3 -1.</_>
        <_>
          12 13 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 9 4 -1.</_>
        <_>
          16 12 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 2 2 -1.</_>
        <_>
          14 9 1 1 2.</_>
        <_>
          15 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 1 6 -1.</_>
        <_>
          15 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 22 4 -1.</_>
        <_>
          6 2 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 4 12 -1.</_>
        <_>
          9 3 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 16 1 -1.</_>
        <_>
          20 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 18 6 -1.</_>
        <_>
          13 13 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 4 4 -1.</_>
        <_>
          12 9 2 2 2.</_>
        <_>
          14 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 8 3 7 -1.</_>
        <_>
          23 8 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 15 10 -1.</_>
        <_>
          15 0 5 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 3 3 -1.</_>
        <_>
          14 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 8 6 -1.</_>
        <_>
          4 17 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 2 6 -1.</_>
        <_>
          17 5 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 14 10 2 -1.</_>
        <_>
          27 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 6 6 -1.</_>
        <_>
          13 9 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 18 16 -1.</_>
        <_>
          11 0 9 8 2.</_>
        <_>
          20 8 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 4 6 -1.</_>
        <_>
          15 10 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 8 14 -1.</_>
        <_>
          17 3 4 7 2.</_>
        <_>
          21 10 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 4 6 -1.</_>
        <_>
          17 3 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 4 4 -1.</_>
        <_>
          14 9 2 2 2.</_>
        <_>
          16 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 5 4 -1.</_>
        <_>
          9 5 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 3 9 -1.</_>
        <_>
          18 4 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 3 9 -1.</_>
        <_>
          19 4 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 4 2 2 -1.</_>
        <_>
          30 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 6 15 -1.</_>
        <_>
          21 3 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 3 8 -1.</_>
        <_>
          20 7 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 3 12 -1.</_>
        <_>
          2 6 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 12 9 -1.</_>
        <_>
          3 14 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 12 8 8 -1.</_>
        <_>
          21 16 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 2 3 -1.</_>
        <_>
          13 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 2 3 -1.</_>
        <_>
          13 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 3 -1.</_>
        <_>
          17 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 7 8 -1.</_>
        <_>
          13 12 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 2 4 -1.</_>
        <_>
          19 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 3 8 -1.</_>
        <_>
          19 4 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 6 -1.</_>
        <_>
          17 8 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 2 3 -1.</_>
        <_>
          15 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 8 -1.</_>
        <_>
          7 6 3 4 2.</_>
        <_>
          10 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
