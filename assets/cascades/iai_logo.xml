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
  <stageNum>13</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-2.6530683040618896e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -2.4298104643821716e-01</internalNodes>
          <leafValues>
            8.7654322385787964e-01 -9.8355603218078613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -2.6297914981842041e-01</internalNodes>
          <leafValues>
            7.1824920177459717e-01 -9.6199136972427368e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.2377905845642090e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 7.3597818613052368e-02</internalNodes>
          <leafValues>
            -9.4444441795349121e-01 7.0198673009872437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -6.5625384449958801e-02</internalNodes>
          <leafValues>
            6.5793991088867188e-01 -9.0720099210739136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 3.2314009964466095e-02</internalNodes>
          <leafValues>
            -9.1097879409790039e-01 6.1385476589202881e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-7.2164833545684814e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -2.4556133896112442e-02</internalNodes>
          <leafValues>
            6.1904764175415039e-01 -9.3406593799591064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -3.7217140197753906e-01</internalNodes>
          <leafValues>
            6.9293034076690674e-01 -8.6099618673324585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 1.6893173754215240e-01</internalNodes>
          <leafValues>
            -9.5670992136001587e-01 4.5782336592674255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 4.6936847269535065e-02</internalNodes>
          <leafValues>
            -8.3350843191146851e-01 6.1559045314788818e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.2643284797668457e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 9 -6.2137365341186523e-02</internalNodes>
          <leafValues>
            4.3413174152374268e-01 -8.6009174585342407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -2.2696179151535034e-01</internalNodes>
          <leafValues>
            4.2871204018592834e-01 -8.8550692796707153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -1.2857124209403992e-01</internalNodes>
          <leafValues>
            4.8127016425132751e-01 -9.0611767768859863e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-9.7119444608688354e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 2.1494878828525543e-01</internalNodes>
          <leafValues>
            -9.1964286565780640e-01 5.6521737575531006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -1.3281002640724182e-01</internalNodes>
          <leafValues>
            3.6113664507865906e-01 -8.7435436248779297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -1.4680881798267365e-01</internalNodes>
          <leafValues>
            4.5784658193588257e-01 -8.8839185237884521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 2.0869611762464046e-03</internalNodes>
          <leafValues>
            -8.3442342281341553e-01 4.7570362687110901e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.5441963672637939e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 16 1.1154828965663910e-01</internalNodes>
          <leafValues>
            -8.3443707227706909e-01 4.6687698364257812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -3.4139717463403940e-03</internalNodes>
          <leafValues>
            3.4686052799224854e-01 -7.8148019313812256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 3.1361177563667297e-02</internalNodes>
          <leafValues>
            -9.2060035467147827e-01 3.5340815782546997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 1.1955417692661285e-01</internalNodes>
          <leafValues>
            -7.2960865497589111e-01 3.5685107111930847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -1.2287417054176331e-01</internalNodes>
          <leafValues>
            4.4792142510414124e-01 -6.1902385950088501e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.1274219751358032e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 21 -1.2359770014882088e-02</internalNodes>
          <leafValues>
            5.1902586221694946e-01 -9.0713477134704590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -1.9339343998581171e-04</internalNodes>
          <leafValues>
            -7.3516631126403809e-01 3.3801272511482239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -7.0876948535442352e-02</internalNodes>
          <leafValues>
            3.3840405941009521e-01 -8.2813966274261475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -2.9295164346694946e-01</internalNodes>
          <leafValues>
            2.6985275745391846e-01 -8.9670395851135254e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.7963185310363770e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 6.9499006494879723e-03</internalNodes>
          <leafValues>
            -7.9979145526885986e-01 5.2839928865432739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -4.3684631236828864e-05</internalNodes>
          <leafValues>
            2.2481189668178558e-01 -9.2334651947021484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -5.0141796469688416e-02</internalNodes>
          <leafValues>
            3.9268848299980164e-01 -6.9005155563354492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.0712206858443096e-05</internalNodes>
          <leafValues>
            -8.2866173982620239e-01 3.1661456823348999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 2.1413187496364117e-03</internalNodes>
          <leafValues>
            -8.4790194034576416e-01 2.7088537812232971e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-8.4690982103347778e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 30 -1.0393170639872551e-02</internalNodes>
          <leafValues>
            7.1267604827880859e-01 -6.0168778896331787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -4.7113506298046559e-05</internalNodes>
          <leafValues>
            3.1223413348197937e-01 -7.3996925354003906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -1.1077739764004946e-03</internalNodes>
          <leafValues>
            -9.8547130823135376e-01 3.5299798846244812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 7.3069721111096442e-05</internalNodes>
          <leafValues>
            1.5492446720600128e-01 -9.1045415401458740e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-9.4923675060272217e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 34 -8.8069864432327449e-05</internalNodes>
          <leafValues>
            3.6091297864913940e-01 -8.4982120990753174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -7.1737746475264430e-04</internalNodes>
          <leafValues>
            4.5215672254562378e-01 -5.8025038242340088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -3.5398247838020325e-01</internalNodes>
          <leafValues>
            3.1403777003288269e-01 -7.9295945167541504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -2.6088041067123413e-01</internalNodes>
          <leafValues>
            3.7173748016357422e-01 -8.6561000347137451e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.7899831533432007e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 38 -4.0557628870010376e-01</internalNodes>
          <leafValues>
            1.3033707439899445e-01 -8.8615381717681885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1.1869318783283234e-02</internalNodes>
          <leafValues>
            -6.9678771495819092e-01 4.4462251663208008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -4.1732484532985836e-05</internalNodes>
          <leafValues>
            3.2444897294044495e-01 -7.4545758962631226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -7.7010309323668480e-03</internalNodes>
          <leafValues>
            2.8165513277053833e-01 -8.5998308658599854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 6.3417583703994751e-02</internalNodes>
          <leafValues>
            -8.1314569711685181e-01 2.5582829117774963e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-9.8452997207641602e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 43 -3.8387081585824490e-03</internalNodes>
          <leafValues>
            6.5088754892349243e-01 -5.6572377681732178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -3.6286967992782593e-01</internalNodes>
          <leafValues>
            2.1012021601200104e-01 -8.3190315961837769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -4.5830488204956055e-02</internalNodes>
          <leafValues>
            4.9968662858009338e-01 -6.0910093784332275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 6.0554899275302887e-02</internalNodes>
          <leafValues>
            -7.7382981777191162e-01 3.0649077892303467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -5.2779703401029110e-03</internalNodes>
          <leafValues>
            2.8317576646804810e-01 -8.5175025463104248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 8.4630958735942841e-03</internalNodes>
          <leafValues>
            -7.5083929300308228e-01 2.4260184168815613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -2.0463235676288605e-02</internalNodes>
          <leafValues>
            3.0151143670082092e-01 -8.5209387540817261e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.6330506801605225e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 50 2.5419623125344515e-03</internalNodes>
          <leafValues>
            -7.0618033409118652e-01 4.2857143282890320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 2.8146593831479549e-04</internalNodes>
          <leafValues>
            2.7805370092391968e-01 -7.8844630718231201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.0344065958634019e-04</internalNodes>
          <leafValues>
            -8.6378276348114014e-01 3.0279034376144409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -1.7034742995747365e-05</internalNodes>
          <leafValues>
            -7.4291819334030151e-01 3.4023728966712952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -3.7724580033682287e-04</internalNodes>
          <leafValues>
            2.8923004865646362e-01 -7.6479613780975342e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          8 0 9 21 -1.</_>
        <_>
          8 7 9 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 21 16 -1.</_>
        <_>
          10 5 7 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 10 10 -1.</_>
        <_>
          7 18 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 10 8 -1.</_>
        <_>
          5 5 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 14 8 -1.</_>
        <_>
          10 0 7 4 2.</_>
        <_>
          17 4 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 12 4 -1.</_>
        <_>
          6 4 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 9 24 -1.</_>
        <_>
          7 8 9 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 16 19 -1.</_>
        <_>
          16 3 8 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 10 14 -1.</_>
        <_>
          0 9 5 7 2.</_>
        <_>
          5 16 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 10 14 -1.</_>
        <_>
          14 10 5 7 2.</_>
        <_>
          19 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 13 18 -1.</_>
        <_>
          6 6 13 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 12 19 -1.</_>
        <_>
          6 3 6 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 9 16 -1.</_>
        <_>
          8 16 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 11 10 -1.</_>
        <_>
          4 5 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 18 15 -1.</_>
        <_>
          12 4 6 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 6 4 -1.</_>
        <_>
          14 17 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 12 8 -1.</_>
        <_>
          5 16 12 4 2.</_></rects>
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
          10 6 4 14 -1.</_>
        <_>
          10 13 4 7 2.</_></rects>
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
          8 0 7 10 -1.</_>
        <_>
          8 5 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 12 4 -1.</_>
        <_>
          10 17 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 20 2 -1.</_>
        <_>
          4 1 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 15 12 -1.</_>
        <_>
          6 4 5 12 3.</_></rects>
      <tilted>0</tilted></_>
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
          11 18 6 3 -1.</_>
        <_>
          14 18 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 4 -1.</_>
        <_>
          10 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 4 8 -1.</_>
        <_>
          10 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 4 2 -1.</_>
        <_>
          6 19 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 12 3 -1.</_>
        <_>
          16 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 3 6 -1.</_>
        <_>
          11 19 3 2 3.</_></rects>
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
          11 8 2 6 -1.</_>
        <_>
          11 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 20 6 4 -1.</_>
        <_>
          2 22 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 4 -1.</_>
        <_>
          10 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 1 10 -1.</_>
        <_>
          0 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 15 21 -1.</_>
        <_>
          1 7 15 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 21 17 -1.</_>
        <_>
          10 6 7 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 10 24 -1.</_>
        <_>
          6 8 10 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 8 4 -1.</_>
        <_>
          15 17 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 2 4 -1.</_>
        <_>
          11 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 12 3 -1.</_>
        <_>
          7 8 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 8 19 -1.</_>
        <_>
          19 5 4 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 8 2 -1.</_>
        <_>
          11 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 14 21 -1.</_>
        <_>
          2 7 14 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 12 9 -1.</_>
        <_>
          10 13 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 10 10 -1.</_>
        <_>
          19 1 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 1 12 -1.</_>
        <_>
          11 11 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 5 8 -1.</_>
        <_>
          10 20 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 8 -1.</_>
        <_>
          0 0 6 4 2.</_>
        <_>
          6 4 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 4 6 -1.</_>
        <_>
          8 18 2 3 2.</_>
        <_>
          10 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 1 -1.</_>
        <_>
          9 0 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 4 3 -1.</_>
        <_>
          14 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 14 1 -1.</_>
        <_>
          7 23 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 10 4 -1.</_>
        <_>
          6 10 10 2 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
