<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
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
  <stageNum>16</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-4.3886759877204895e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -1.9911907613277435e-02</internalNodes>
          <leafValues>
            7.2635138034820557e-01 -9.3881857395172119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 9.4902347773313522e-03</internalNodes>
          <leafValues>
            -9.1108411550521851e-01 4.9995097517967224e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.1480791568756104e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 2 -1.5346671454608440e-02</internalNodes>
          <leafValues>
            7.6639342308044434e-01 -7.9277569055557251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.1678288690745831e-02</internalNodes>
          <leafValues>
            6.4649444818496704e-01 -7.4550676345825195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -9.0323425829410553e-03</internalNodes>
          <leafValues>
            6.2347453832626343e-01 -6.8419212102890015e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.3402677774429321e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 -2.3341355845332146e-02</internalNodes>
          <leafValues>
            7.4457830190658569e-01 -6.8355554342269897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 1.8701370805501938e-02</internalNodes>
          <leafValues>
            -6.2133997678756714e-01 6.5236437320709229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.3693067487329245e-03</internalNodes>
          <leafValues>
            -4.0590524673461914e-01 7.4155735969543457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.2259840965270996e-02</internalNodes>
          <leafValues>
            4.7668793797492981e-01 -7.2080028057098389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.8087884187698364e-02</internalNodes>
          <leafValues>
            -8.4121632575988770e-01 3.7644287943840027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 1.3732485473155975e-02</internalNodes>
          <leafValues>
            -4.3257221579551697e-01 8.5536956787109375e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.0926010608673096e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 11 1.6251869499683380e-02</internalNodes>
          <leafValues>
            -6.4298093318939209e-01 7.3056995868682861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 8.9893043041229248e-03</internalNodes>
          <leafValues>
            -5.3844618797302246e-01 7.3837018013000488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 1.0487610474228859e-02</internalNodes>
          <leafValues>
            -4.1460877656936646e-01 7.2787028551101685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -1.4635635539889336e-02</internalNodes>
          <leafValues>
            5.0343483686447144e-01 -5.8659130334854126e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.0517516136169434e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 15 9.9908411502838135e-03</internalNodes>
          <leafValues>
            -6.4787513017654419e-01 7.4160206317901611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 1.2228630483150482e-02</internalNodes>
          <leafValues>
            -4.6531116962432861e-01 8.4423470497131348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 6.7633064463734627e-03</internalNodes>
          <leafValues>
            -5.8446133136749268e-01 6.1994266510009766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -3.1643905676901340e-03</internalNodes>
          <leafValues>
            6.4589601755142212e-01 -5.4404479265213013e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.5398368835449219e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 19 3.9065950550138950e-03</internalNodes>
          <leafValues>
            -6.4986252784729004e-01 5.5456572771072388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 4.7973450273275375e-03</internalNodes>
          <leafValues>
            -6.5794831514358521e-01 4.0549448132514954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -2.0698881708085537e-03</internalNodes>
          <leafValues>
            8.1489634513854980e-01 -3.5027298331260681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -5.5090300738811493e-03</internalNodes>
          <leafValues>
            8.0104845762252808e-01 -3.4810307621955872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 2.9259007424116135e-03</internalNodes>
          <leafValues>
            -3.0136007070541382e-01 7.1945863962173462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 1.6993432072922587e-03</internalNodes>
          <leafValues>
            -2.9573270678520203e-01 8.0896860361099243e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.3766080141067505e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 2.4548530578613281e-02</internalNodes>
          <leafValues>
            -6.0983884334564209e-01 7.1745151281356812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 2.4151222780346870e-02</internalNodes>
          <leafValues>
            -4.7858324646949768e-01 6.4627498388290405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 4.5654554851353168e-03</internalNodes>
          <leafValues>
            -3.6921754479408264e-01 6.7512673139572144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 1.1612107977271080e-02</internalNodes>
          <leafValues>
            -1.8584012985229492e-01 8.6487668752670288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 5.1746442914009094e-03</internalNodes>
          <leafValues>
            -3.6044803261756897e-01 6.1498796939849854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -4.3716789223253727e-03</internalNodes>
          <leafValues>
            6.2731981277465820e-01 -3.9358824491500854e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-9.3983733654022217e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 31 2.1806452423334122e-02</internalNodes>
          <leafValues>
            -6.4457255601882935e-01 4.2284569144248962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 9.4848703593015671e-03</internalNodes>
          <leafValues>
            -5.5061852931976318e-01 4.9308252334594727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.9151287851855159e-03</internalNodes>
          <leafValues>
            3.5131025314331055e-01 -6.7135989665985107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 2.2421511821448803e-03</internalNodes>
          <leafValues>
            -3.8731417059898376e-01 6.7324048280715942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -1.0106759145855904e-02</internalNodes>
          <leafValues>
            2.9135763645172119e-01 -7.4738639593124390e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.1610295772552490e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 36 1.7932761460542679e-02</internalNodes>
          <leafValues>
            -6.9418960809707642e-01 3.9534884691238403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 2.9798150062561035e-02</internalNodes>
          <leafValues>
            -6.1020332574844360e-01 4.8208829760551453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -4.9082678742706776e-04</internalNodes>
          <leafValues>
            5.5320459604263306e-01 -4.2335429787635803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1.7970371991395950e-02</internalNodes>
          <leafValues>
            2.3915654420852661e-01 -8.9609354734420776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 1.6012867912650108e-02</internalNodes>
          <leafValues>
            -3.8295382261276245e-01 7.7695834636688232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 1.1877778917551041e-02</internalNodes>
          <leafValues>
            -2.6604396104812622e-01 8.2067131996154785e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.0132024288177490e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 42 9.3963742256164551e-03</internalNodes>
          <leafValues>
            -5.9340661764144897e-01 4.1964286565780640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 1.3843243941664696e-03</internalNodes>
          <leafValues>
            -6.8085873126983643e-01 3.2275030016899109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 1.8099747598171234e-02</internalNodes>
          <leafValues>
            -6.6634792089462280e-01 4.1015145182609558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.9407119834795594e-03</internalNodes>
          <leafValues>
            7.0061165094375610e-01 -3.9858382940292358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.9175924826413393e-03</internalNodes>
          <leafValues>
            5.8567965030670166e-01 -3.9422598481178284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 4.0969019755721092e-03</internalNodes>
          <leafValues>
            -2.6329404115676880e-01 8.2462954521179199e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.2118380069732666e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 48 9.9255796521902084e-03</internalNodes>
          <leafValues>
            -5.6565654277801514e-01 6.0227274894714355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 2.2485528141260147e-02</internalNodes>
          <leafValues>
            -5.3328579664230347e-01 5.3744757175445557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.1787639930844307e-02</internalNodes>
          <leafValues>
            4.0273505449295044e-01 -5.9073626995086670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -3.5871028900146484e-02</internalNodes>
          <leafValues>
            -9.0745598077774048e-01 2.6821118593215942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -7.1451300755143166e-03</internalNodes>
          <leafValues>
            6.9235557317733765e-01 -3.4549129009246826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 2.5927932001650333e-03</internalNodes>
          <leafValues>
            -2.5636431574821472e-01 6.8820881843566895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -8.3383498713374138e-04</internalNodes>
          <leafValues>
            4.4540095329284668e-01 -4.0778669714927673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 1.3095605187118053e-02</internalNodes>
          <leafValues>
            -2.6036724448204041e-01 7.0087856054306030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 5.4242201149463654e-03</internalNodes>
          <leafValues>
            -3.1812182068824768e-01 6.7271816730499268e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.3591533899307251e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 57 1.1534256860613823e-02</internalNodes>
          <leafValues>
            -5.1215684413909912e-01 7.2830188274383545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -4.8835702240467072e-02</internalNodes>
          <leafValues>
            3.8876390457153320e-01 -4.9506396055221558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -2.7696322649717331e-04</internalNodes>
          <leafValues>
            2.4414955079555511e-01 -7.4451732635498047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 4.0403865277767181e-03</internalNodes>
          <leafValues>
            -7.2567385435104370e-01 3.2497867941856384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -1.5790646895766258e-02</internalNodes>
          <leafValues>
            7.2345143556594849e-01 -3.4301930665969849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 2.4992112070322037e-02</internalNodes>
          <leafValues>
            3.6089196801185608e-01 -8.1568765640258789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 2.2152247838675976e-03</internalNodes>
          <leafValues>
            -5.3640085458755493e-01 3.8704112172126770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.6959246024489403e-03</internalNodes>
          <leafValues>
            -3.3578485250473022e-01 5.4348182678222656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 6.8171531893312931e-04</internalNodes>
          <leafValues>
            2.3056519031524658e-01 -7.2736030817031860e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.3682981729507446e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 65 -1.8538039177656174e-02</internalNodes>
          <leafValues>
            7.8798586130142212e-01 -5.4335719347000122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -1.6720635816454887e-02</internalNodes>
          <leafValues>
            5.6898701190948486e-01 -5.2409738302230835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 8.4772054105997086e-03</internalNodes>
          <leafValues>
            -2.9921066761016846e-01 6.7657387256622314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 7.0066296029835939e-04</internalNodes>
          <leafValues>
            -4.5393350720405579e-01 4.5898756384849548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -3.0504120513796806e-02</internalNodes>
          <leafValues>
            8.4166824817657471e-01 -2.1528638899326324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 1.9573811441659927e-02</internalNodes>
          <leafValues>
            -2.5279194116592407e-01 7.9171043634414673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 2.8033619746565819e-03</internalNodes>
          <leafValues>
            -4.1096416115760803e-01 4.5037004351615906e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.5289887189865112e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 72 1.4266395941376686e-02</internalNodes>
          <leafValues>
            -7.4937343597412109e-01 1.8598382174968719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.7472680658102036e-02</internalNodes>
          <leafValues>
            3.6358973383903503e-01 -5.9000295400619507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -2.8500966727733612e-03</internalNodes>
          <leafValues>
            -8.7264382839202881e-01 2.4591010808944702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 8.0636264756321907e-03</internalNodes>
          <leafValues>
            1.8012167513370514e-01 -8.2164615392684937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 3.4894257783889771e-02</internalNodes>
          <leafValues>
            -3.0088749527931213e-01 7.7041912078857422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 5.6334380060434341e-03</internalNodes>
          <leafValues>
            -3.1475666165351868e-01 7.4798703193664551e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.2709826231002808e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 78 8.3001330494880676e-03</internalNodes>
          <leafValues>
            -5.1030111312866211e-01 6.6187047958374023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 7.4256500229239464e-03</internalNodes>
          <leafValues>
            -3.4325850009918213e-01 8.6197805404663086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.3871888406574726e-03</internalNodes>
          <leafValues>
            -1.9493472576141357e-01 7.6846188306808472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -9.6677169203758240e-03</internalNodes>
          <leafValues>
            5.2485024929046631e-01 -3.8271191716194153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.6088403761386871e-02</internalNodes>
          <leafValues>
            -6.0086053609848022e-01 3.2366856932640076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -9.0002017095685005e-03</internalNodes>
          <leafValues>
            2.5270807743072510e-01 -8.0848503112792969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -4.1831079870462418e-02</internalNodes>
          <leafValues>
            -8.8227063417434692e-01 2.1843688189983368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 1.6375353152398020e-04</internalNodes>
          <leafValues>
            -5.3679335117340088e-01 3.0640089511871338e-01</leafValues></_></weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.6834350824356079e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 86 4.3641865253448486e-02</internalNodes>
          <leafValues>
            -4.9010655283927917e-01 8.1415927410125732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -2.7257986366748810e-02</internalNodes>
          <leafValues>
            2.4475899338722229e-01 -6.9701623916625977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -3.0400590039789677e-03</internalNodes>
          <leafValues>
            4.6492311358451843e-01 -5.1428699493408203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -5.4546329192817211e-04</internalNodes>
          <leafValues>
            3.0251416563987732e-01 -6.5845024585723877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -1.0381739120930433e-03</internalNodes>
          <leafValues>
            -7.8438240289688110e-01 2.3994880914688110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -3.9447676390409470e-03</internalNodes>
          <leafValues>
            8.3109807968139648e-01 -2.6511424779891968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 2.0148432813584805e-03</internalNodes>
          <leafValues>
            -2.7761974930763245e-01 7.5940704345703125e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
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
          7 1 16 6 -1.</_>
        <_>
          7 3 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 6 4 -1.</_>
        <_>
          14 7 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 23 4 -1.</_>
        <_>
          4 18 23 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 9 4 -1.</_>
        <_>
          17 12 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 1 12 -1.</_>
        <_>
          15 7 1 4 3.</_></rects>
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
          16 11 1 3 -1.</_>
        <_>
          16 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 10 11 -1.</_>
        <_>
          14 8 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 20 9 -1.</_>
        <_>
          16 6 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 3 14 -1.</_>
        <_>
          18 1 1 14 3.</_></rects>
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
          15 9 1 6 -1.</_>
        <_>
          15 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 2 6 -1.</_>
        <_>
          14 4 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 29 4 -1.</_>
        <_>
          1 18 29 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 3 9 -1.</_>
        <_>
          21 7 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 3 8 -1.</_>
        <_>
          19 5 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 12 6 -1.</_>
        <_>
          8 14 6 3 2.</_>
        <_>
          14 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 3 3 -1.</_>
        <_>
          15 7 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 3 2 -1.</_>
        <_>
          17 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 18 1 -1.</_>
        <_>
          13 5 6 1 3.</_></rects>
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
          16 10 3 2 -1.</_>
        <_>
          17 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 3 3 -1.</_>
        <_>
          12 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 2 2 -1.</_>
        <_>
          15 11 1 1 2.</_>
        <_>
          16 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 3 6 -1.</_>
        <_>
          13 12 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 5 6 -1.</_>
        <_>
          9 3 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 7 3 -1.</_>
        <_>
          11 15 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 3 12 -1.</_>
        <_>
          20 4 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 6 3 8 -1.</_>
        <_>
          21 6 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 2 6 -1.</_>
        <_>
          13 5 1 3 2.</_>
        <_>
          14 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 13 9 5 -1.</_>
        <_>
          21 13 3 5 3.</_></rects>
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
          10 4 22 1 -1.</_>
        <_>
          21 4 11 1 2.</_></rects>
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
          8 9 15 9 -1.</_>
        <_>
          13 9 5 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 28 4 -1.</_>
        <_>
          2 2 28 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 12 6 -1.</_>
        <_>
          12 11 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 1 2 -1.</_>
        <_>
          17 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 8 18 -1.</_>
        <_>
          16 2 4 18 2.</_></rects>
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
          17 8 3 6 -1.</_>
        <_>
          18 8 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 3 7 -1.</_>
        <_>
          21 8 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 20 4 -1.</_>
        <_>
          6 2 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 7 9 -1.</_>
        <_>
          13 11 7 3 3.</_></rects>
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
          17 15 12 2 -1.</_>
        <_>
          17 15 6 1 2.</_>
        <_>
          23 16 6 1 2.</_></rects>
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
          16 6 2 6 -1.</_>
        <_>
          17 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 4 6 -1.</_>
        <_>
          18 3 4 2 3.</_></rects>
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
          4 17 27 3 -1.</_>
        <_>
          13 17 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 2 4 -1.</_>
        <_>
          15 9 1 2 2.</_>
        <_>
          16 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 3 2 -1.</_>
        <_>
          16 11 1 2 3.</_></rects>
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
          8 6 4 5 -1.</_>
        <_>
          10 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 2 9 -1.</_>
        <_>
          13 5 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 5 3 -1.</_>
        <_>
          12 16 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 21 5 -1.</_>
        <_>
          13 13 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 14 12 6 -1.</_>
        <_>
          20 17 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 5 8 -1.</_>
        <_>
          14 12 5 4 2.</_></rects>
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
          14 2 5 18 -1.</_>
        <_>
          14 11 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 8 4 -1.</_>
        <_>
          16 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 9 4 3 -1.</_>
        <_>
          27 10 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 6 2 -1.</_>
        <_>
          13 8 2 2 3.</_></rects>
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
          15 3 1 6 -1.</_>
        <_>
          15 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 10 1 -1.</_>
        <_>
          5 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 3 11 -1.</_>
        <_>
          19 4 1 11 3.</_></rects>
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
          18 5 10 4 -1.</_>
        <_>
          18 7 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 21 6 -1.</_>
        <_>
          6 16 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 12 6 -1.</_>
        <_>
          15 13 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 4 8 -1.</_>
        <_>
          15 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 7 18 -1.</_>
        <_>
          12 10 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 6 7 -1.</_>
        <_>
          10 5 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 2 8 -1.</_>
        <_>
          12 5 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 3 3 -1.</_>
        <_>
          14 16 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 2 3 -1.</_>
        <_>
          14 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 1 3 -1.</_>
        <_>
          15 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 2 14 -1.</_>
        <_>
          16 5 1 7 2.</_>
        <_>
          17 12 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 15 5 -1.</_>
        <_>
          14 4 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 10 19 -1.</_>
        <_>
          14 1 5 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 14 9 -1.</_>
        <_>
          15 5 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 4 2 -1.</_>
        <_>
          17 7 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 6 5 -1.</_>
        <_>
          21 7 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 6 9 -1.</_>
        <_>
          13 7 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 19 2 -1.</_>
        <_>
          7 18 19 1 2.</_></rects>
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
          0 0 2 20 -1.</_>
        <_>
          1 0 1 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 1 3 -1.</_>
        <_>
          14 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 1 3 -1.</_>
        <_>
          13 14 1 1 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
