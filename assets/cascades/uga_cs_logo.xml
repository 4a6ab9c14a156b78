<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>24</width>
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
  <stageNum>12</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-3.3091306686401367e-02</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -6.1859115958213806e-02</internalNodes>
          <leafValues>
            9.3772894144058228e-01 -9.7786718606948853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -5.0294112414121628e-02</internalNodes>
          <leafValues>
            9.4477587938308716e-01 -9.4652581214904785e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.7470408678054810e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 7.5798146426677704e-02</internalNodes>
          <leafValues>
            -8.0819368362426758e-01 8.7553650140762329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 7.1388054639101028e-03</internalNodes>
          <leafValues>
            -7.3344600200653076e-01 7.9811394214630127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -6.1025585979223251e-02</internalNodes>
          <leafValues>
            5.6693559885025024e-01 -8.8222146034240723e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.5763719081878662e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -2.0786207914352417e-01</internalNodes>
          <leafValues>
            8.5593217611312866e-01 -8.0898874998092651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -7.6068788766860962e-02</internalNodes>
          <leafValues>
            7.2507882118225098e-01 -6.8750470876693726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 1.0721320286393166e-02</internalNodes>
          <leafValues>
            -8.7372726202011108e-01 5.5757296085357666e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.1722302436828613e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -2.2952735424041748e-01</internalNodes>
          <leafValues>
            8.5922330617904663e-01 -7.2163122892379761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 3.9766479283571243e-02</internalNodes>
          <leafValues>
            -6.5282768011093140e-01 5.6380707025527954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -1.8549388274550438e-02</internalNodes>
          <leafValues>
            5.0619339942932129e-01 -7.6053494215011597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.1235171929001808e-02</internalNodes>
          <leafValues>
            5.7190227508544922e-01 -9.0957278013229370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -2.2439733147621155e-02</internalNodes>
          <leafValues>
            6.0560804605484009e-01 -6.0353809595108032e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.1565666198730469e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 -2.4481067061424255e-01</internalNodes>
          <leafValues>
            5.0930625200271606e-01 -8.0189675092697144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -8.2540571689605713e-02</internalNodes>
          <leafValues>
            3.6881726980209351e-01 -9.3106049299240112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -6.3387025147676468e-03</internalNodes>
          <leafValues>
            5.7437622547149658e-01 -6.6444623470306396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -1.0892723686993122e-02</internalNodes>
          <leafValues>
            6.2317490577697754e-01 -5.8575737476348877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -1.7524782568216324e-02</internalNodes>
          <leafValues>
            5.8777183294296265e-01 -5.7970023155212402e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-9.7731953859329224e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 17 1.7169281840324402e-02</internalNodes>
          <leafValues>
            -7.0384997129440308e-01 4.8007589578628540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 2.1578560117632151e-03</internalNodes>
          <leafValues>
            -8.6919426918029785e-01 3.1826362013816833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -6.1308771371841431e-02</internalNodes>
          <leafValues>
            3.3072569966316223e-01 -9.1687816381454468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -3.3499221899546683e-04</internalNodes>
          <leafValues>
            3.2514497637748718e-01 -8.6666697263717651e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.7171282768249512e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 21 1.7517229542136192e-02</internalNodes>
          <leafValues>
            -6.3765543699264526e-01 6.2318837642669678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 2.3944793269038200e-02</internalNodes>
          <leafValues>
            -7.1624523401260376e-01 4.7657796740531921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -6.2204813584685326e-03</internalNodes>
          <leafValues>
            3.9717397093772888e-01 -7.2822582721710205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 -7.7516280114650726e-02</internalNodes>
          <leafValues>
            3.5538718104362488e-01 -7.1861678361892700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 8.9480765163898468e-03</internalNodes>
          <leafValues>
            -4.5333287119865417e-01 7.1186757087707520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 8.7401792407035828e-03</internalNodes>
          <leafValues>
            -7.5365239381790161e-01 4.1111642122268677e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.4427244663238525e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 26 -1.5801075100898743e-01</internalNodes>
          <leafValues>
            4.1653665900230408e-01 -8.0867630243301392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.4805831015110016e-03</internalNodes>
          <leafValues>
            -5.5394703149795532e-01 4.8520895838737488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.5223860973492265e-03</internalNodes>
          <leafValues>
            5.0027632713317871e-01 -6.0067814588546753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -2.5422633625566959e-03</internalNodes>
          <leafValues>
            3.6520916223526001e-01 -7.9844230413436890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -7.5455443002283573e-03</internalNodes>
          <leafValues>
            1.8018966913223267e-01 -8.2109111547470093e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.0490524768829346e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 31 -2.7861222624778748e-03</internalNodes>
          <leafValues>
            5.7248157262802124e-01 -6.1165046691894531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -3.6998992436565459e-04</internalNodes>
          <leafValues>
            3.7581065297126770e-01 -7.0186501741409302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 4.4714048504829407e-02</internalNodes>
          <leafValues>
            -8.3712249994277954e-01 2.8957512974739075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -1.4757107011973858e-02</internalNodes>
          <leafValues>
            4.9577301740646362e-01 -5.7530045509338379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -3.7493606214411557e-04</internalNodes>
          <leafValues>
            2.7823057770729065e-01 -7.5233560800552368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 1.0924429261649493e-05</internalNodes>
          <leafValues>
            3.2758191227912903e-01 -7.8311562538146973e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.8601350784301758e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 37 1.0249838232994080e-02</internalNodes>
          <leafValues>
            -6.9892472028732300e-01 3.1147539615631104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -9.0133026242256165e-02</internalNodes>
          <leafValues>
            5.6933021545410156e-01 -5.4452228546142578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -6.7674741148948669e-03</internalNodes>
          <leafValues>
            3.0955860018730164e-01 -7.3978227376937866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 7.1560731157660484e-03</internalNodes>
          <leafValues>
            -5.4520833492279053e-01 4.0904513001441956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -2.3692600429058075e-02</internalNodes>
          <leafValues>
            3.4290054440498352e-01 -6.3803541660308838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.3785690069198608e-02</internalNodes>
          <leafValues>
            -1. 2.6608365774154663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 7.8007499687373638e-03</internalNodes>
          <leafValues>
            -5.4146486520767212e-01 3.8937783241271973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 1.1576052929740399e-04</internalNodes>
          <leafValues>
            -4.8193448781967163e-01 5.3237825632095337e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.7942135334014893e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 45 2.0780228078365326e-03</internalNodes>
          <leafValues>
            -7.9266750812530518e-01 2.2296395897865295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.3124935328960419e-02</internalNodes>
          <leafValues>
            4.0897372364997864e-01 -6.1986112594604492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -5.1679823081940413e-04</internalNodes>
          <leafValues>
            3.7269595265388489e-01 -6.3093549013137817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 2.6463259928277694e-05</internalNodes>
          <leafValues>
            -7.0056819915771484e-01 3.5794201493263245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -1.1226635426282883e-02</internalNodes>
          <leafValues>
            5.5423438549041748e-01 -4.9697974324226379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.4628440840169787e-04</internalNodes>
          <leafValues>
            4.0153589844703674e-01 -6.4054656028747559e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.3969957828521729e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 51 -3.2526066061109304e-03</internalNodes>
          <leafValues>
            3.2069510221481323e-01 -7.3098123073577881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -6.0720863984897733e-05</internalNodes>
          <leafValues>
            -7.8775388002395630e-01 3.3010521531105042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -3.6825411370955408e-04</internalNodes>
          <leafValues>
            3.8073277473449707e-01 -6.3130867481231689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -2.4247134570032358e-03</internalNodes>
          <leafValues>
            4.4177320599555969e-01 -5.2340698242187500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 3.6144538316875696e-03</internalNodes>
          <leafValues>
            -6.0751003026962280e-01 3.6109095811843872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 1.7901733372127637e-05</internalNodes>
          <leafValues>
            -5.4012864828109741e-01 4.3223011493682861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 9.1386828571557999e-03</internalNodes>
          <leafValues>
            -5.6136387586593628e-01 4.8026087880134583e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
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
          4 8 15 2 -1.</_>
        <_>
          9 8 5 2 3.</_></rects>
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
          9 19 7 4 -1.</_>
        <_>
          9 21 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 4 12 -1.</_>
        <_>
          10 9 4 4 3.</_></rects>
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
          11 0 3 12 -1.</_>
        <_>
          11 6 3 6 2.</_></rects>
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
          11 11 4 9 -1.</_>
        <_>
          11 14 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 8 -1.</_>
        <_>
          10 5 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 4 4 -1.</_>
        <_>
          9 7 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 9 -1.</_>
        <_>
          7 17 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 21 5 -1.</_>
        <_>
          9 8 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 13 12 -1.</_>
        <_>
          1 8 13 4 3.</_></rects>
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
          3 16 6 5 -1.</_>
        <_>
          6 16 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 4 10 -1.</_>
        <_>
          12 8 2 5 2.</_>
        <_>
          14 13 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 4 6 -1.</_>
        <_>
          9 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 10 2 -1.</_>
        <_>
          4 14 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 9 17 -1.</_>
        <_>
          10 2 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 1 6 -1.</_>
        <_>
          16 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 3 6 -1.</_>
        <_>
          9 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 6 12 -1.</_>
        <_>
          17 9 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 9 8 -1.</_>
        <_>
          0 16 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 3 4 -1.</_>
        <_>
          9 19 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 6 8 -1.</_>
        <_>
          13 12 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 5 15 -1.</_>
        <_>
          9 8 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 5 2 -1.</_>
        <_>
          7 10 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 7 2 -1.</_>
        <_>
          9 5 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 9 6 -1.</_>
        <_>
          8 15 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 5 4 -1.</_>
        <_>
          11 9 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 3 2 -1.</_>
        <_>
          8 19 3 1 2.</_></rects>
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
          10 8 4 14 -1.</_>
        <_>
          10 15 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 8 9 -1.</_>
        <_>
          13 18 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 3 4 -1.</_>
        <_>
          4 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 2 2 -1.</_>
        <_>
          13 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 6 7 -1.</_>
        <_>
          18 15 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 10 -1.</_>
        <_>
          9 7 4 5 2.</_></rects>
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
          1 8 10 6 -1.</_>
        <_>
          1 8 5 3 2.</_>
        <_>
          6 11 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 15 5 -1.</_>
        <_>
          7 16 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 6 6 -1.</_>
        <_>
          8 13 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 14 4 -1.</_>
        <_>
          9 20 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 1 3 -1.</_>
        <_>
          12 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 7 2 -1.</_>
        <_>
          6 15 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 7 10 -1.</_>
        <_>
          3 16 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 1 8 -1.</_>
        <_>
          3 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 2 -1.</_>
        <_>
          18 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 3 6 -1.</_>
        <_>
          11 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 1 4 -1.</_>
        <_>
          17 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 8 2 -1.</_>
        <_>
          9 14 4 1 2.</_>
        <_>
          13 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 4 1 -1.</_>
        <_>
          15 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 1 6 -1.</_>
        <_>
          19 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 6 8 -1.</_>
        <_>
          10 15 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 7 2 -1.</_>
        <_>
          7 13 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 4 1 -1.</_>
        <_>
          9 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 15 4 -1.</_>
        <_>
          6 20 15 2 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
