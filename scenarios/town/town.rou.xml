<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="4.50" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" width="1.80" accel="2.6" decel="4.5" sigma="0.5" sigmaStep="1" tau="1.0"/>
    <vehicle id="p0_0" type="car" depart="0.85" departLane="best" departSpeed="max">
        <route edges="-434 -226 -107 -81 -46 44"/>
    </vehicle>
    <vType id="car_idm" length="4.80" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" width="1.80" carFollowModel="IDM" accel="2.0" decel="3.5" tau="1.2"/>
    <vehicle id="p0_2" type="car_idm" depart="2.22" departLane="best" departSpeed="max">
        <route edges="-408 92 228 249 291 464 -589"/>
    </vehicle>
    <vehicle id="p0_3" type="car" depart="3.22" departLane="best" departSpeed="max">
        <route edges="785 -782 -429 -218 -107 -81 -46 -26 52 304 -421"/>
    </vehicle>
    <vehicle id="p0_4" type="car_idm" depart="3.78" departLane="best" departSpeed="max">
        <route edges="429 782 -785 -432 -220 -107 -94 240 266 419 -289 277 589 603 800"/>
    </vehicle>
    <vehicle id="p0_5" type="car" depart="3.85" departLane="best" departSpeed="max">
        <route edges="-434 -226 -107 -81 -46 -26 52 87 228 249 291 440 593 795"/>
    </vehicle>
    <vehicle id="p0_6" type="car" depart="3.96" departLane="best" departSpeed="max">
        <route edges="-579 -418 -264 266 419 -289 277 589 603"/>
    </vehicle>
    <vehicle id="p0_8" type="car" depart="6.44" departLane="best" departSpeed="max">
        <route edges="785 -782 -429 -218 -107 -81 -46 -26 52 87 228 249 291 442"/>
    </vehicle>
    <vType id="truck" length="12.00" maxSpeed="25.00" speedFactor="normc(1.00,0.05,0.20,2.00)" vClass="truck" width="2.50" accel="1.0" decel="3.5" sigma="0.3" sigmaStep="1"/>
    <vehicle id="p0_9" type="truck" depart="6.96" departLane="best" departSpeed="max">
        <route edges="-579 -418 -264 266 419 -289 273"/>
    </vehicle>
    <vehicle id="p0_11" type="car" depart="8.89" departLane="best" departSpeed="max">
        <route edges="-410 -264 266 420 -234 228 249 295 801"/>
    </vehicle>
    <vehicle id="p0_12" type="car_idm" depart="8.96" departLane="best" departSpeed="max">
        <route edges="429 782 -785 -432 -220 -107 -81 -46 -26 -17 3 -408 -15"/>
    </vehicle>
    <vehicle id="p0_13" type="car" depart="9.11" departLane="best" departSpeed="max">
        <route edges="785 -782 -429 -218 -107 -94 240 266 419 -289 277 589 603 798"/>
    </vehicle>
    <vehicle id="p0_14" type="car_idm" depart="9.56" departLane="best" departSpeed="max">
        <route edges="-434 -226 -107 -81 -46 -26 52 87 -92"/>
    </vehicle>
    <vehicle id="p0_16" type="car_idm" depart="11.59" departLane="best" departSpeed="max">
        <route edges="-264 -240 -44 -35 34 764 -801"/>
    </vehicle>
    <vehicle id="p0_18" type="car_idm" depart="11.67" departLane="best" departSpeed="max">
        <route edges="782 -785 -432 -220 -107 -81 -46 -26 -17 3 -408 -15"/>
    </vehicle>
    <vehicle id="p0_19" type="car_idm" depart="11.70" departLane="best" departSpeed="max">
        <route edges="-416 -264 -240 -44 -35"/>
    </vehicle>
    <vehicle id="p0_21" type="car_idm" depart="13.93" departLane="best" departSpeed="max">
        <route edges="266 420 -234 228 249 291 442"/>
    </vehicle>
    <vehicle id="p0_22" type="car" depart="14.30" departLane="best" departSpeed="max">
        <route edges="-420 419 -289 277 589 603 800"/>
    </vehicle>
    <vehicle id="p0_23" type="car" depart="14.70" departLane="best" departSpeed="max">
        <route edges="730 920 -738 764 -801 -295 291 440 593 793"/>
    </vehicle>
    <vehicle id="p0_26" type="car" depart="15.78" departLane="best" departSpeed="max">
        <route edges="429 782 -785 -432 -220 -107 -81 -46"/>
    </vehicle>
    <vehicle id="p0_27" type="car_idm" depart="16.48" departLane="best" departSpeed="max">
        <route edges="738 -920 -730 764 -801 -295 291 440 593 795"/>
    </vehicle>
    <vehicle id="p0_29" type="car" depart="19.41" departLane="best" departSpeed="max">
        <route edges="-35 -11 17 52 304 -421 419 791"/>
    </vehicle>
    <vehicle id="p0_31" type="car_idm" depart="21.85" departLane="best" departSpeed="max">
        <route edges="44 240 266 420 -234 -92 408"/>
    </vehicle>
    <vehicle id="p0_32" type="car" depart="23.33" departLane="best" departSpeed="max">
        <route edges="-432 -220 -107 -94 240 266 419 -289 277 589 603 798"/>
    </vehicle>
    <vehicle id="p0_33" type="car" depart="24.59" departLane="best" departSpeed="max">
        <route edges="-579 -418 -264 -240 -44 -35 34 764 -801"/>
    </vehicle>
    <vehicle id="p0_34" type="car" depart="24.70" departLane="best" departSpeed="max">
        <route edges="-920 -730 -34 35 46"/>
    </vehicle>
    <vehicle id="p0_35" type="car" depart="27.63" departLane="best" departSpeed="max">
        <route edges="-218 -107 -81 -46 -26 -17 15 408"/>
    </vehicle>
    <vehicle id="p0_36" type="truck" depart="28.26" departLane="best" departSpeed="max">
        <route edges="-978 -432 -220 -107 -81 -46 -35 34 764"/>
    </vehicle>
    <vehicle id="p0_37" type="car" depart="28.74" departLane="best" departSpeed="max">
        <route edges="-738 764 -801 -295 -249 247 273"/>
    </vehicle>
    <vehicle id="p0_41" type="car" depart="31.63" departLane="best" departSpeed="max">
        <route edges="-429 -218 -107 -81 -46 -26 52 87 228 249 291 440 593 795"/>
    </vehicle>
    <vehicle id="p0_42" type="car" depart="32.59" departLane="best" departSpeed="max">
        <route edges="-420 -266 -240 -44 -35 34 730 928"/>
    </vehicle>
    <vehicle id="p0_45" type="car" depart="35.63" departLane="best" departSpeed="max">
        <route edges="782 -785 -432 -220 226 434 577 -579 -418"/>
    </vehicle>
    <vehicle id="p0_46" type="car" depart="35.70" departLane="best" departSpeed="max">
        <route edges="418 579 -577 -410 -264 266 419 -289 -247 -228"/>
    </vehicle>
    <vehicle id="p0_47" type="car" depart="37.11" departLane="best" departSpeed="max">
        <route edges="-418 -264 -240 -44 -35 34 764 -801"/>
    </vehicle>
    <vehicle id="p0_49" type="car" depart="37.89" departLane="best" departSpeed="max">
        <route edges="228 249 291 440 593"/>
    </vehicle>
    <vehicle id="p0_50" type="car" depart="39.93" departLane="best" departSpeed="max">
        <route edges="-81 -46 -26 -17 15"/>
    </vehicle>
    <vehicle id="p0_53" type="car" depart="42.78" departLane="best" departSpeed="max">
        <route edges="-764 -34 -11 15 92 228 249 291 440 593 793"/>
    </vehicle>
    <vehicle id="p0_55" type="car_idm" depart="44.78" departLane="best" departSpeed="max">
        <route edges="-416 -264 -240 -44 -35 34 730 946"/>
    </vehicle>
    <vehicle id="p0_56" type="car" depart="45.78" departLane="best" departSpeed="max">
        <route edges="782 -785 -432 -220 -107 -81 -46 -26 52 87 228 249 291 464 -589 -277"/>
    </vehicle>
    <vehicle id="p0_57" type="car" depart="47.63" departLane="best" departSpeed="max">
        <route edges="218 429 782 -785 -432 -220 -107 -81 -46 -26 52 87 234 -420"/>
    </vehicle>
    <vehicle id="p0_59" type="car" depart="48.22" departLane="best" departSpeed="max">
        <route edges="420 -234 228"/>
    </vehicle>
    <vehicle id="p0_60" type="car_idm" depart="48.63" departLane="best" departSpeed="max">
        <route edges="-575 -410 -264 266 419 -289 277"/>
    </vehicle>
    <vehicle id="p0_62" type="car" depart="49.93" departLane="best" departSpeed="max">
        <route edges="-264 266 420 -234 228 249 291 440 593 793"/>
    </vehicle>
    <vehicle id="p0_63" type="car" depart="50.44" departLane="best" departSpeed="max">
        <route edges="-782 -429 -218 -107 -81 -46 -26 52"/>
    </vehicle>
    <vehicle id="p0_64" type="car" depart="52.00" departLane="best" departSpeed="max">
        <route edges="-593 -440 -291 -249 -228 -92 -15 11 34 764 -801"/>
    </vehicle>
    <vehicle id="p0_65" type="car_idm" depart="52.93" departLane="best" departSpeed="max">
        <route edges="234 -420 419 -289 -247 249 291 440 -798 -603"/>
    </vehicle>
    <vehicle id="p0_66" type="car_idm" depart="53.70" departLane="best" departSpeed="max">
        <route edges="220 432 785 -782 -429 -218 -107 -94 240 266 419 -289 277 589 603"/>
    </vehicle>
    <vehicle id="p0_67" type="car" depart="54.07" departLane="best" departSpeed="max">
        <route edges="-234 -87 -52 26 44 94 -81 -46"/>
    </vehicle>
    <vehicle id="p0_68" type="car" depart="54.22" departLane="best" departSpeed="max">
        <route edges="-266 -240 94 107 218"/>
    </vehicle>
    <vehicle id="p0_69" type="car" depart="54.74" departLane="best" departSpeed="max">
        <route edges="-410 -264 266 420 -234 228"/>
    </vehicle>
    <vehicle id="p0_70" type="car_idm" depart="55.41" departLane="best" departSpeed="max">
        <route edges="-575 -410 -264 266 420 -234 228 249 291 440 593"/>
    </vehicle>
    <vehicle id="p0_71" type="car" depart="56.07" departLane="best" departSpeed="max">
        <route edges="577 -579 -418 -264 -240 -44 -35 34 730 928"/>
    </vehicle>
    <vehicle id="p0_72" type="car" depart="57.52" departLane="best" departSpeed="max">
        <route edges="-954 -738 764 -801 -295 291 464 603 798"/>
    </vehicle>
    <vehicle id="p0_75" type="truck" depart="60.11" departLane="best" departSpeed="max">
        <route edges="-410 -264 266 420 -234 228 249 291 440 593"/>
    </vehicle>
    <vehicle id="p0_76" type="car" depart="61.11" departLane="best" departSpeed="max">
        <route edges="418 579 -577 -410 -264 -240 -44 -26 -17 3"/>
    </vehicle>
    <vehicle id="p0_77" type="car" depart="61.89" departLane="best" departSpeed="max">
        <route edges="589 -464 -291 -249 -228 234 -420 -266 264 410 577"/>
    </vehicle>
    <vehicle id="p0_78" type="car" depart="62.78" departLane="best" departSpeed="max">
        <route edges="-418 -264 -240 -44 -35 34 730 932"/>
    </vehicle>
    <vehicle id="p0_79" type="car" depart="62.89" departLane="best" departSpeed="max">
        <route edges="432 785 -782 -429 -218 -107 -81 -46 -35 34 764 -801 -295 -249"/>
    </vehicle>
    <vehicle id="p0_80" type="car" depart="63.44" departLane="best" departSpeed="max">
        <route edges="-218 -107 -94 240 266 419 -289 277 589 603 798 -440"/>
    </vehicle>
    <vehicle id="p0_81" type="car_idm" depart="64.15" departLane="best" departSpeed="max">
        <route edges="87 228 249 291 464 603 798"/>
    </vehicle>
    <vehicle id="p0_83" type="car_idm" depart="65.30" departLane="best" departSpeed="max">
        <route edges="-240 -44 -26 52 87 228 249 291 440 -798"/>
    </vehicle>
    <vehicle id="p0_84" type="car" depart="65.56" departLane="best" departSpeed="max">
        <route edges="-815 -295 291 440 -798"/>
    </vehicle>
    <vehicle id="p0_85" type="car_idm" depart="65.85" departLane="best" departSpeed="max">
        <route edges="579 -577 -410 -264 -240 -44 -26 -17 3"/>
    </vehicle>
    <vehicle id="p0_86" type="car" depart="67.67" departLane="best" departSpeed="max">
        <route edges="577 -579 -418 -264 266 420 -234 228 249 291 440 593 795"/>
    </vehicle>
    <vehicle id="p0_88" type="car" depart="69.19" departLane="best" departSpeed="max">
        <route edges="-801 -295 -249 -228 234"/>
    </vehicle>
    <vehicle id="p0_89" type="car_idm" depart="69.63" departLane="best" departSpeed="max">
        <route edges="-946 -730 764 -801 -295 291 440"/>
    </vehicle>
    <vehicle id="p0_90" type="car" depart="70.30" departLane="best" departSpeed="max">
        <route edges="626 -791 -289 -247 249 291 440"/>
    </vehicle>
    <vehicle id="p0_91" type="car_idm" depart="70.93" departLane="best" departSpeed="max">
        <route edges="-94 -44 -35 34 738 -920 -730 -34"/>
    </vehicle>
    <vehicle id="p0_92" type="car" depart="70.96" departLane="best" departSpeed="max">
        <route edges="-264 -240 -44 -35 34 738 -920"/>
    </vehicle>
    <vehicle id="p0_93" type="truck" depart="71.15" departLane="best" departSpeed="max">
        <route edges="920 -738 764 -801 -295 291 464"/>
    </vehicle>
    <vehicle id="p0_94" type="car_idm" depart="71.85" departLane="best" departSpeed="max">
        <route edges="-226 -107 -81 -46 -26 52 87 228 249 295 801"/>
    </vehicle>
    <vehicle id="p0_95" type="car" depart="71.89" departLane="best" departSpeed="max">
        <route edges="432 785 -782 -429 -218 -107 -81 -46 -26 52 87 228 249 295"/>
    </vehicle>
    <vehicle id="p0_96" type="car_idm" depart="72.81" departLane="best" departSpeed="max">
        <route edges="-107 -94 240 266 420 626 -791"/>
    </vehicle>
    <vehicle id="p0_98" type="car" depart="73.93" departLane="best" departSpeed="max">
        <route edges="-289 -247 -228 -92 -15 11 35"/>
    </vehicle>
    <vehicle id="p0_99" type="car" depart="76.07" departLane="best" departSpeed="max">
        <route edges="266 420 626 -791 -419 -266 264 410"/>
    </vehicle>
    <vehicle id="p0_100" type="car" depart="76.15" departLane="best" departSpeed="max">
        <route edges="-978 -432 -220 -107 -81 -46 -26 52 87 228 249"/>
    </vehicle>
    <vehicle id="p0_101" type="car" depart="76.70" departLane="best" departSpeed="max">
        <route edges="-266 -240 -44 -26 52 87 228 249 291 440 593 793"/>
    </vehicle>
    <vehicle id="p0_102" type="car" depart="77.26" departLane="best" departSpeed="max">
        <route edges="738 -920 -730 764 -801 -295 291 440 593 795"/>
    </vehicle>
    <vehicle id="p0_104" type="car" depart="79.07" departLane="best" departSpeed="max">
        <route edges="-575 -410 -264 -240 -44 -35 34 764 -801 -295 -249"/>
    </vehicle>
    <vehicle id="p0_106" type="car" depart="80.96" departLane="best" departSpeed="max">
        <route edges="92 228 249 291"/>
    </vehicle>
    <vehicle id="p0_108" type="car" depart="83.04" departLane="best" departSpeed="max">
        <route edges="-277 289 -419 -266"/>
    </vehicle>
    <vehicle id="p0_109" type="car_idm" depart="83.19" departLane="best" departSpeed="max">
        <route edges="782 -785 -432 -220 -107 -81 -46 -35 34 730 932"/>
    </vehicle>
    <vehicle id="p0_110" type="car_idm" depart="85.85" departLane="best" departSpeed="max">
        <route edges="429 782 -785 -432 -220 -107 -81 -46 -26 52 304"/>
    </vehicle>
    <vehicle id="p0_111" type="car_idm" depart="86.52" departLane="best" departSpeed="max">
        <route edges="-785 -432 -220 -107 -81 -46 -26 52 87 228 249 291 440 593 795"/>
    </vehicle>
    <vehicle id="p0_112" type="car_idm" depart="88.70" departLane="best" departSpeed="max">
        <route edges="-575 -410 -264 -240 -44 -35 34 764 -801 -295 -249"/>
    </vehicle>
    <vehicle id="p0_113" type="car" depart="88.74" departLane="best" departSpeed="max">
        <route edges="577 -579 -418 -264 -240 -44 -26"/>
    </vehicle>
    <vehicle id="p0_114" type="car" depart="89.41" departLane="best" departSpeed="max">
        <route edges="429 782 -785 -432 -220 -107 -94 240 266 419"/>
    </vehicle>
    <vehicle id="p0_117" type="car" depart="94.33" departLane="best" departSpeed="max">
        <route edges="-920 -730 -34 -11 15 92 228 249 295"/>
    </vehicle>
    <vehicle id="p0_119" type="car" depart="95.11" departLane="best" departSpeed="max">
        <route edges="-35 34"/>
    </vehicle>
    <vehicle id="p0_120" type="car" depart="96.59" departLane="best" departSpeed="max">
        <route edges="-817 -791 -289 -247 249 291 440 593"/>
    </vehicle>
    <vehicle id="p0_121" type="car" depart="96.70" departLane="best" departSpeed="max">
        <route edges="410 -434 -226 -107 -81 -46 -26 52 87 228 247"/>
    </vehicle>
    <vehicle id="p0_124" type="car" depart="99.52" departLane="best" departSpeed="max">
        <route edges="-974 -429 -218 -107 -81 -46 -26 52 87 228 249"/>
    </vehicle>
    <vehicle id="p0_125" type="car" depart="100.26" departLane="best" departSpeed="max">
        <route edges="220 432 785 -782 -429 -218 -107 -81 -46 -26 -17 15 408 -3"/>
    </vehicle>
    <vehicle id="p0_126" type="car_idm" depart="101.85" departLane="best" departSpeed="max">
        <route edges="-946 -730 764 -801 -295 -249 247 289 791 -626"/>
    </vehicle>
    <vehicle id="p0_127" type="car_idm" depart="103.56" departLane="best" departSpeed="max">
        <route edges="-52 26 44 94 -81"/>
    </vehicle>
    <vehicle id="p0_128" type="car_idm" depart="103.63" departLane="best" departSpeed="max">
        <route edges="-81 -46 44 240 266 419 -289 277 589 -464"/>
    </vehicle>
    <vehicle id="p0_129" type="car_idm" depart="104.15" departLane="best" departSpeed="max">
        <route edges="418 579 -577 -410 -264 -240 -44 -35 34 764 -801 815"/>
    </vehicle>
    <vehicle id="p0_132" type="car" depart="107.74" departLane="best" departSpeed="max">
        <route edges="26 -35 34 764 -801 -295 291 442"/>
    </vehicle>
    <vehicle id="p0_136" type="car" depart="112.33" departLane="best" departSpeed="max">
        <route edges="46 81 -94 240 266 420 -234"/>
    </vehicle>
    <vehicle id="p0_141" type="car" depart="115.93" departLane="best" departSpeed="max">
        <route edges="-107 -94 240 266 419 791 -626"/>
    </vehicle>
    <vehicle id="p0_142" type="car_idm" depart="116.30" departLane="best" departSpeed="max">
        <route edges="410 -434 -226 -107 -81 -46 -26 52 87 234"/>
    </vehicle>
    <vehicle id="p0_143" type="car_idm" depart="117.74" departLane="best" departSpeed="max">
        <route edges="577 -579 -418 -264 266 420 -234 228 249 291 440"/>
    </vehicle>
    <vehicle id="p0_144" type="car" depart="117.96" departLane="best" departSpeed="max">
        <route edges="-226 -107 -81 -46 -35 34 764 -801 -295"/>
    </vehicle>
    <vehicle id="p0_145" type="car" depart="118.74" departLane="best" departSpeed="max">
        <route edges="-575 -410 -264 -240 -44 -26 -17 3 -408"/>
    </vehicle>
    <vehicle id="p0_146" type="car_idm" depart="119.04" departLane="best" departSpeed="max">
        <route edges="220 432 785 -782 -429 -218 -107 -81 -46 -26 52"/>
    </vehicle>
    <vehicle id="p0_148" type="car" depart="120.19" departLane="best" departSpeed="max">
        <route edges="-434 -226 -107 -81 -46 -26 -17"/>
    </vehicle>
    <vehicle id="p0_149" type="car_idm" depart="121.11" departLane="best" departSpeed="max">
        <route edges="-442 440 -798 -603"/>
    </vehicle>
    <vehicle id="p0_150" type="car" depart="122.93" departLane="best" departSpeed="max">
        <route edges="418 579 -577 -410 -264 -240 -44 -35 34 730 932"/>
    </vehicle>
    <vehicle id="p0_152" type="car_idm" depart="123.70" departLane="best" departSpeed="max">
        <route edges="-954 -738 -34 35"/>
    </vehicle>
    <vehicle id="p0_153" type="car" depart="123.78" departLane="best" departSpeed="max">
        <route edges="-35 34 730 920"/>
    </vehicle>
    <vehicle id="p0_154" type="car_idm" depart="124.11" departLane="best" departSpeed="max">
        <route edges="-800 798 -440 -291 -249 -228 -87 -52 26"/>
    </vehicle>
    <vehicle id="p0_155" type="car" depart="124.30" departLane="best" departSpeed="max">
        <route edges="782 -785 -432 -220 -107 -81 -46 -26 52 304"/>
    </vehicle>
    <vehicle id="p0_156" type="car_idm" depart="124.48" departLane="best" departSpeed="max">
        <route edges="-61 -46 -35 34 730 920"/>
    </vehicle>
    <vehicle id="p0_157" type="car" depart="126.96" departLane="best" departSpeed="max">
        <route edges="-416 -264 -240 -44 -35 34 730 928"/>
    </vehicle>
    <vehicle id="p0_160" type="car" depart="127.78" departLane="best" departSpeed="max">
        <route edges="107 220 432 785"/>
    </vehicle>
    <vehicle id="p0_161" type="car" depart="130.70" departLane="best" departSpeed="max">
        <route edges="-974 -429 -218 -107 -81 -46 -26 52 87"/>
    </vehicle>
    <vehicle id="p0_163" type="car" depart="132.56" departLane="best" departSpeed="max">
        <route edges="81 -94 240 266 420 -234 228 249 291"/>
    </vehicle>
    <vehicle id="p0_164" type="car" depart="132.85" departLane="best" departSpeed="max">
        <route edges="-277 289 791 -626 -420"/>
    </vehicle>
    <vehicle id="p0_165" type="car_idm" depart="134.63" departLane="best" departSpeed="max">
        <route edges="577 -579 -418 -264 -240 -44 -35 -11 17 26"/>
    </vehicle>
    <vehicle id="p0_167" type="car" depart="135.41" departLane="best" departSpeed="max">
        <route edges="220 432 785 -782 -429 -218 -107 -81 -46 -35 34 764 -801"/>
    </vehicle>
    <vehicle id="p0_168" type="car_idm" depart="136.78" departLane="best" departSpeed="max">
        <route edges="44 94 -81 -46 -35 34 730 946"/>
    </vehicle>
    <vehicle id="p0_169" type="car" depart="137.30" departLane="best" departSpeed="max">
        <route edges="-577 -434 -226 218"/>
    </vehicle>
    <vehicle id="p0_170" type="car" depart="137.89" departLane="best" departSpeed="max">
        <route edges="-273 -247"/>
    </vehicle>
    <vehicle id="p0_171" type="car" depart="138.11" departLane="best" departSpeed="max">
        <route edges="-226 -107 -81 -46 -26 52 87 228 249 291 440 -798"/>
    </vehicle>
    <vehicle id="p0_173" type="car" depart="140.37" departLane="best" departSpeed="max">
        <route edges="434 -410 -264 -240 -44 -35 34 730 932"/>
    </vehicle>
    <vehicle id="p0_174" type="car" depart="141.07" departLane="best" departSpeed="max">
        <route edges="-434 -226 -107 -81 -46 -26 52 87 228 249 291 440 593 795"/>
    </vehicle>
    <vehicle id="p0_175" type="car" depart="142.00" departLane="best" departSpeed="max">
        <route edges="-579 -418 -264 266 420 -234 228 249 291 440 -798"/>
    </vehicle>
    <vehicle id="p0_176" type="truck" depart="142.70" departLane="best" departSpeed="max">
        <route edges="220 432 785 -782 974"/>
    </vehicle>
    <vehicle id="p0_177" type="car" depart="144.52" departLane="best" departSpeed="max">
        <route edges="-954 -738 -34 35 -26"/>
    </vehicle>
    <vehicle id="p0_178" type="car" depart="147.44" departLane="best" departSpeed="max">
        <route edges="-738 -34 35 44 240 266"/>
    </vehicle>
    <vehicle id="p0_179" type="car_idm" depart="148.15" departLane="best" departSpeed="max">
        <route edges="418 579 -577 -410 -264 266 419 791 -626 -420"/>
    </vehicle>
    <vehicle id="p0_180" type="car" depart="148.30" departLane="best" departSpeed="max">
        <route edges="-575 -410 -264 -240 -44"/>
    </vehicle>
    <vehicle id="p0_182" type="car_idm" depart="149.26" departLane="best" departSpeed="max">
        <route edges="-579 -418 -264 -240 -44 -35 -11 15"/>
    </vehicle>
    <vehicle id="p0_183" type="car" depart="150.93" departLane="best" departSpeed="max">
        <route edges="434 -410 -264 -240 -44 -26 -17 3"/>
    </vehicle>
    <vehicle id="p0_186" type="car" depart="153.11" departLane="best" departSpeed="max">
        <route edges="-234 228 247 277 589 -464 -291"/>
    </vehicle>
    <vehicle id="p0_188" type="car" depart="156.15" departLane="best" departSpeed="max">
        <route edges="-419 -266 -240 -44 -35 -11"/>
    </vehicle>
    <vehicle id="p0_190" type="car" depart="157.63" departLane="best" departSpeed="max">
        <route edges="295 801 -764 730 932"/>
    </vehicle>
    <vehicle id="p0_191" type="car" depart="157.63" departLane="best" departSpeed="max">
        <route edges="-434 -226 -107 -81 -46 -26 52 87 228 247 289"/>
    </vehicle>
    <vehicle id="p0_193" type="car" depart="158.37" departLane="best" departSpeed="max">
        <route edges="81 -94 240 266 420 -234"/>
    </vehicle>
    <vehicle id="p0_194" type="truck" depart="159.07" departLane="best" departSpeed="max">
        <route edges="-978 -432 -220 -107 -81 -46 -26 52 87 228 249 291 440 593 793"/>
    </vehicle>
    <vehicle id="p0_196" type="car" depart="159.70" departLane="best" departSpeed="max">
        <route edges="-974 -429 -218 -107 -81 -46 -26 52 87 228 249 291 442"/>
    </vehicle>
    <vehicle id="p0_197" type="car" depart="160.37" departLane="best" departSpeed="max">
        <route edges="-220 -107 -94 240 266 419 -289 277 589 -464"/>
    </vehicle>
    <vehicle id="p0_198" type="car_idm" depart="160.70" departLane="best" departSpeed="max">
        <route edges="266 420 -234 -92 408 -3"/>
    </vehicle>
    <vehicle id="p0_199" type="car_idm" depart="162.11" departLane="best" departSpeed="max">
        <route edges="107 226 434 -410 -264 -240 -44 -35 34 764 956"/>
    </vehicle>
    <vehicle id="p0_200" type="car" depart="162.81" departLane="best" departSpeed="max">
        <route edges="603 798 -440 -291 -249 -228 -87 -52 26 46 65"/>
    </vehicle>
    <vehicle id="p0_201" type="car" depart="163.30" departLane="best" departSpeed="max">
        <route edges="-81 -46 -26 52 87 228 249 291 464 -589"/>
    </vehicle>
    <vehicle id="p0_202" type="car" depart="163.63" departLane="best" departSpeed="max">
        <route edges="-978 -432 -220 -107 -81 -46 -26 52 87 228 249 295"/>
    </vehicle>
    <vehicle id="p0_203" type="car" depart="163.96" departLane="best" departSpeed="max">
        <route edges="-35 34 738 -920"/>
    </vehicle>
    <vehicle id="p0_204" type="car" depart="164.74" departLane="best" departSpeed="max">
        <route edges="-738 764 -801 -295 291 464 603 798"/>
    </vehicle>
    <vehicle id="p0_205" type="car" depart="164.89" departLane="best" departSpeed="max">
        <route edges="-575 -410 -264 266 420 -234 228 249 291 440 593 793"/>
    </vehicle>
    <vehicle id="p0_206" type="car" depart="166.63" departLane="best" departSpeed="max">
        <route edges="34 764 -801 -295 -249 247 289 791 817"/>
    </vehicle>
    <vehicle id="p0_207" type="car_idm" depart="166.78" departLane="best" departSpeed="max">
        <route edges="-52 -17 15 92 228 249 291 440 -798 -603"/>
    </vehicle>
    <vehicle id="p0_208" type="car" depart="167.19" departLane="best" departSpeed="max">
        <route edges="-978 -432 -220 -107 -81 -46 -26 52 87 228 249 291 440 -798 -603"/>
    </vehicle>
    <vehicle id="p0_209" type="car_idm" depart="167.33" departLane="best" departSpeed="max">
        <route edges="264 410 -434 -226 -107 -81 -46 -35 34 730 920"/>
    </vehicle>
    <vehicle id="p0_211" type="car" depart="167.41" departLane="best" departSpeed="max">
        <route edges="-220 -107 -81 -46 -26 -17 11 35"/>
    </vehicle>
    <vehicle id="p0_213" type="car" depart="169.70" departLane="best" departSpeed="max">
        <route edges="-218 -107 -81 -46 -26 52 87 228 249 291 464 -589"/>
    </vehicle>
    <vehicle id="p0_215" type="car" depart="169.81" departLane="best" departSpeed="max">
        <route edges="-429 -218 -107 -81 -46 -35 34 764"/>
    </vehicle>
    <vehicle id="p0_218" type="car" depart="170.37" departLane="best" departSpeed="max">
        <route edges="295 801 -764 -34 -11 17"/>
    </vehicle>
    <vehicle id="p0_222" type="car_idm" depart="173.89" departLane="best" departSpeed="max">
        <route edges="410 -434 -226 220 432 785 -782 -429"/>
    </vehicle>
    <vehicle id="p0_225" type="car" depart="174.30" departLane="best" departSpeed="max">
        <route edges="-730 -34"/>
    </vehicle>
    <vehicle id="p0_226" type="car_idm" depart="174.74" departLane="best" departSpeed="max">
        <route edges="785 -782 -429 -218 -107 -94 240 266 421 -304 -52"/>
    </vehicle>
    <vehicle id="p0_227" type="car_idm" depart="175.00" departLane="best" departSpeed="max">
        <route edges="429 782 -785 -432 -220 -107 -81 -46 -35 34 764 -801"/>
    </vehicle>
    <vehicle id="p0_228" type="truck" depart="175.59" departLane="best" departSpeed="max">
        <route edges="-107 -94 240 266 420 626 817"/>
    </vehicle>
    <vehicle id="p0_231" type="car" depart="176.30" departLane="best" departSpeed="max">
        <route edges="-65 -46 -26 52 87 228 249 291 440 -798"/>
    </vehicle>
    <vehicle id="p0_232" type="car" depart="176.30" departLane="best" departSpeed="max">
        <route edges="266 420 -234 -92"/>
    </vehicle>
    <vehicle id="p0_233" type="car" depart="177.63" departLane="best" departSpeed="max">
        <route edges="589 -464 -291 295 801 -764 738 -920"/>
    </vehicle>
    <vehicle id="p0_234" type="car" depart="178.59" departLane="best" departSpeed="max">
        <route edges="419 791 -626 -234 -92"/>
    </vehicle>
    <vehicle id="p0_235" type="car" depart="179.11" departLane="best" departSpeed="max">
        <route edges="434 -410 -264 266 419 -289 277 589 -464 -291"/>
    </vehicle>
    <vehicle id="p0_236" type="car" depart="179.70" departLane="best" departSpeed="max">
        <route edges="-416 -264 266 420 -234 228 249 291 442"/>
    </vehicle>
    <vehicle id="p0_238" type="car" depart="181.00" departLane="best" departSpeed="max">
        <route edges="-220 -107 -81 -46 -26 -17 3"/>
    </vehicle>
    <vehicle id="p0_239" type="truck" depart="181.96" departLane="best" departSpeed="max">
        <route edges="-264 266 420 -234 228 249 291 440 -798"/>
    </vehicle>
    <vehicle id="p0_240" type="car_idm" depart="182.07" departLane="best" departSpeed="max">
        <route edges="577 -579 -418 -264 -240 -44 -35 34 764"/>
    </vehicle>
    <vehicle id="p0_241" type="car" depart="182.52" departLane="best" departSpeed="max">
        <route edges="579 -577 -410 -264 -240 -44 -35 34 764 -801 -295"/>
    </vehicle>
    <vehicle id="p0_242" type="car_idm" depart="182.56" departLane="best" departSpeed="max">
        <route edges="432 785 -782 -429 -218 -107 -94 240 266 419 -289 -247 -228"/>
    </vehicle>
    <vehicle id="p0_244" type="car_idm" depart="185.33" departLane="best" departSpeed="max">
        <route edges="46 81 -94 240 266 420 -234 228 249 291 440 593 795"/>
    </vehicle>
    <vehicle id="p0_245" type="car_idm" depart="186.00" departLane="best" departSpeed="max">
        <route edges="579 -577 -410 -264 266 419 -289 277 589 603"/>
    </vehicle>
    <vehicle id="p0_246" type="car_idm" depart="186.15" departLane="best" departSpeed="max">
        <route edges="87 234 -420 -266 264 418 579 -577 -410 -264"/>
    </vehicle>
    <vehicle id="p0_247" type="car_idm" depart="186.33" departLane="best" departSpeed="max">
        <route edges="-240 -44 -26 52 87 228 249 291 464"/>
    </vehicle>
    <vehicle id="p0_248" type="car" depart="186.96" departLane="best" departSpeed="max">
        <route edges="-273 -247 -228 -92 -15 11 34 764"/>
    </vehicle>
    <vehicle id="p0_249" type="car" depart="187.30" departLane="best" departSpeed="max">
        <route edges="-81 -46 -26 52 87 228 249 291 440 593"/>
    </vehicle>
    <vehicle id="p0_250" type="car" depart="187.81" departLane="best" departSpeed="max">
        <route edges="-264 266 420 -234 228 249"/>
    </vehicle>
    <vehicle id="p0_251" type="truck" depart="188.70" departLane="best" departSpeed="max">
        <route edges="429 782 -785 -432 -220 -107 -81 -46 -26 52 87 228 249 291 440 593"/>
    </vehicle>
    <vehicle id="p0_253" type="car" depart="189.30" departLane="best" departSpeed="max">
        <route edges="626 -791 -419 -266 -240 -44 -35 34 730"/>
    </vehicle>
    <vehicle id="p0_254" type="car_idm" depart="189.96" departLane="best" departSpeed="max">
        <route edges="107 226 434 -410 -264 -240 -44 -26 -17"/>
    </vehicle>
    <vehicle id="p0_255" type="car" depart="190.48" departLane="best" departSpeed="max">
        <route edges="429 782 -785 -432 -220 -107 -81 -46 -26 52 87 228 249 291 440 593"/>
    </vehicle>
    <vehicle id="p0_256" type="truck" depart="190.67" departLane="best" departSpeed="max">
        <route edges="35 44 94"/>
    </vehicle>
    <vehicle id="p0_257" type="car_idm" depart="190.85" departLane="best" departSpeed="max">
        <route edges="3 -408 92 228 249 291 440 593 793"/>
    </vehicle>
    <vehicle id="p0_258" type="car_idm" depart="192.19" departLane="best" departSpeed="max">
        <route edges="-434 -226 -107 -81 -46 -35 34 738 -920 -730"/>
    </vehicle>
    <vehicle id="p0_260" type="car" depart="193.81" departLane="best" departSpeed="max">
        <route edges="-264 -240 -44 -35 34"/>
    </vehicle>
    <vehicle id="p0_261" type="car" depart="195.07" departLane="best" departSpeed="max">
        <route edges="418 579 -577 -410 -264 266 420 -234 228 249 295"/>
    </vehicle>
    <vehicle id="p0_264" type="car" depart="196.52" departLane="best" departSpeed="max">
        <route edges="-249 247 277 589 -464 440 593"/>
    </vehicle>
    <vehicle id="p0_265" type="car_idm" depart="197.15" departLane="best" departSpeed="max">
        <route edges="-11 15 92 228 249 291 440 -798"/>
    </vehicle>
    <vehicle id="p0_266" type="car_idm" depart="197.19" departLane="best" departSpeed="max">
        <route edges="226 434 -410 -264 266 420 -234 228 249 291 440"/>
    </vehicle>
    <vehicle id="p0_267" type="car" depart="197.70" departLane="best" departSpeed="max">
        <route edges="-44 -35 -11 15 408"/>
    </vehicle>
    <vehicle id="p0_268" type="car" depart="198.07" departLane="best" departSpeed="max">
        <route edges="408 -3 15 92 228 249 291 440 593 793"/>
    </vehicle>
    <vehicle id="p0_269" type="car_idm" depart="198.67" departLane="best" departSpeed="max">
        <route edges="-974 -429 -218 -107 -81 -46 -35 34 764 -801 815"/>
    </vehicle>
    <vehicle id="p0_270" type="car_idm" depart="199.67" departLane="best" departSpeed="max">
        <route edges="-94 240 266 420 -234 228 249 295 801"/>
    </vehicle>
    <vehicle id="p1_3" type="car" depart="221.33" departLane="best" departSpeed="max">
        <route edges="-291 295 801 -764 -34 35 -26"/>
    </vehicle>
    <vehicle id="p1_4" type="car_idm" depart="223.00" departLane="best" departSpeed="max">
        <route edges="-277 -247 249 295 801 -764 -34"/>
    </vehicle>
    <vehicle id="p1_5" type="car" depart="223.33" departLane="best" departSpeed="max">
        <route edges="-291 -249 -228 -87 -52 26 46"/>
    </vehicle>
    <vehicle id="p1_7" type="car_idm" depart="235.67" departLane="best" departSpeed="max">
        <route edges="464 -589 -277 289 -419 -266 -240 -44 46"/>
    </vehicle>
    <vehicle id="p1_8" type="car_idm" depart="236.44" departLane="best" departSpeed="max">
        <route edges="3 -408 -15 11 34 730 946"/>
    </vehicle>
    <vehicle id="p1_9" type="car" depart="237.22" departLane="best" departSpeed="max">
        <route edges="-289 -247 -228 234 -420 -266 264 410 577"/>
    </vehicle>
    <vehicle id="p1_10" type="car_idm" depart="237.89" departLane="best" departSpeed="max">
        <route edges="-791 -419 -266 -240 -44 46 65"/>
    </vehicle>
    <vehicle id="p1_11" type="car" depart="238.67" departLane="best" departSpeed="max">
        <route edges="-26 -17 11 34 738"/>
    </vehicle>
    <vehicle id="p1_13" type="truck" depart="242.11" departLane="best" departSpeed="max">
        <route edges="-434 -226 218 429 974"/>
    </vehicle>
    <vehicle id="p1_14" type="car" depart="243.78" departLane="best" departSpeed="max">
        <route edges="791 -626 -420 -266 -240 94 107 220 432 785 -782 -429"/>
    </vehicle>
    <vehicle id="p1_15" type="car" depart="248.33" departLane="best" departSpeed="max">
        <route edges="-416 -264 -240 -44 -35 34 764 -801 -295"/>
    </vehicle>
    <vehicle id="p1_16" type="car" depart="248.67" departLane="best" departSpeed="max">
        <route edges="247 289 -419 421 -304 -52"/>
    </vehicle>
    <vehicle id="p1_17" type="car" depart="249.33" departLane="best" departSpeed="max">
        <route edges="-920 -730 -34 35 44 240 266"/>
    </vehicle>
    <vehicle id="p1_18" type="car" depart="252.44" departLane="best" departSpeed="max">
        <route edges="-273 -247 -228 -87 -52 26 46"/>
    </vehicle>
    <vehicle id="p1_20" type="truck" depart="253.67" departLane="best" departSpeed="max">
        <route edges="-434 -226 -107 -81 -46 -35 34 730 932"/>
    </vehicle>
    <vehicle id="p1_21" type="car_idm" depart="254.22" departLane="best" departSpeed="max">
        <route edges="464 -589 -277 289 -419 -266 -240 -44 46"/>
    </vehicle>
    <vehicle id="p1_22" type="car" depart="256.78" departLane="best" departSpeed="max">
        <route edges="-277 -247 249 291 440 593 795"/>
    </vehicle>
    <vehicle id="p1_23" type="car" depart="256.89" departLane="best" departSpeed="max">
        <route edges="291 464 -589 -277 -247 249 295 801 -764 730 946"/>
    </vehicle>
    <vehicle id="p1_27" type="car_idm" depart="262.89" departLane="best" departSpeed="max">
        <route edges="52 87 -92 -15 11 34 730"/>
    </vehicle>
    <vehicle id="p1_28" type="car_idm" depart="263.11" departLane="best" departSpeed="max">
        <route edges="-440 -291 295 801 -764 730 920 -738"/>
    </vehicle>
    <vehicle id="p1_31" type="car" depart="278.44" departLane="best" departSpeed="max">
        <route edges="-234 -87 -52 26 46 81 107 220 432"/>
    </vehicle>
    <vehicle id="p1_32" type="car" depart="280.67" departLane="best" departSpeed="max">
        <route edges="-593 -440 -291 -249 -228 -87 -52 26 46 81 107 218"/>
    </vehicle>
    <vehicle id="p1_33" type="car" depart="281.56" departLane="best" departSpeed="max">
        <route edges="419 791 -626 -234 -92 -15 3"/>
    </vehicle>
    <vehicle id="p1_35" type="car" depart="298.56" departLane="best" departSpeed="max">
        <route edges="-418 -264 -240 -44 -35 34 738 954"/>
    </vehicle>
    <vehicle id="p1_36" type="car" depart="298.89" departLane="best" departSpeed="max">
        <route edges="-226 -107 -81 -46 -35 34 738 -920 -730 -34"/>
    </vehicle>
    <vehicle id="p1_38" type="car_idm" depart="301.00" departLane="best" departSpeed="max">
        <route edges="419 791 -626 -234 -92 -15"/>
    </vehicle>
    <vehicle id="p1_39" type="car" depart="301.11" departLane="best" departSpeed="max">
        <route edges="798 -440 -291 -249 -228 -87 -52 26 46 81 107 218 429 974"/>
    </vehicle>
    <vehicle id="p1_40" type="car" depart="306.00" departLane="best" departSpeed="max">
        <route edges="-416 -264 -240 -44 46 61"/>
    </vehicle>
    <vehicle id="p1_41" type="car" depart="306.22" departLane="best" departSpeed="max">
        <route edges="289 -419 -266 -240 -44 -35 34 738 -920 -730"/>
    </vehicle>
    <vehicle id="p1_44" type="car" depart="310.56" departLane="best" departSpeed="max">
        <route edges="-273 -247 -228 -87 -52"/>
    </vehicle>
    <vehicle id="p1_45" type="car" depart="312.44" departLane="best" departSpeed="max">
        <route edges="289 -419 420 -234 228 249 295 801 -764 -34"/>
    </vehicle>
    <vehicle id="p1_46" type="car" depart="313.33" departLane="best" departSpeed="max">
        <route edges="247 277 589 603 798"/>
    </vehicle>
    <vehicle id="p1_47" type="car_idm" depart="313.89" departLane="best" departSpeed="max">
        <route edges="589 -464 -291 -249 -228 -87 -52 26 46 81 107 220 432 785 -782"/>
    </vehicle>
    <vehicle id="p1_48" type="car_idm" depart="314.00" departLane="best" departSpeed="max">
        <route edges="-264 -240 -44 46 61"/>
    </vehicle>
    <vehicle id="p1_51" type="car" depart="322.67" departLane="best" departSpeed="max">
        <route edges="791 -626 -420 -266 264 410 -434 -226 -107"/>
    </vehicle>
    <vehicle id="p1_52" type="truck" depart="330.11" departLane="best" departSpeed="max">
        <route edges="-416 -264 266 420 -234 228 249 295 801"/>
    </vehicle>
    <vehicle id="p1_56" type="truck" depart="335.22" departLane="best" departSpeed="max">
        <route edges="-94 -44 -26 -17 11"/>
    </vehicle>
    <vehicle id="p1_57" type="car_idm" depart="335.33" departLane="best" departSpeed="max">
        <route edges="577 -579 -418 -264 -240 -44 -26 -17"/>
    </vehicle>
    <vehicle id="p1_58" type="car_idm" depart="336.33" departLane="best" departSpeed="max">
        <route edges="791 -626 -420 -266 -240 94 107"/>
    </vehicle>
    <vehicle id="p1_60" type="car" depart="344.33" departLane="best" departSpeed="max">
        <route edges="-795 -593 -440 -291 -249 -228 -87 -52 26 46 81 107 218 429 782"/>
    </vehicle>
    <vehicle id="p1_62" type="car_idm" depart="350.11" departLane="best" departSpeed="max">
        <route edges="-798 -603 -464 -291 -249 -228 -87 -52 26 46 65"/>
    </vehicle>
    <vehicle id="p1_63" type="car_idm" depart="350.78" departLane="best" departSpeed="max">
        <route edges="107 226 434 -410 -264 266 419 791 -626"/>
    </vehicle>
    <vehicle id="p1_64" type="car" depart="354.89" departLane="best" departSpeed="max">
        <route edges="410 577 -579 -418 -264 266 421 -304"/>
    </vehicle>
    <vehicle id="p1_65" type="car" depart="355.11" departLane="best" departSpeed="max">
        <route edges="-15 11 34 730 920"/>
    </vehicle>
    <vehicle id="p1_66" type="car_idm" depart="355.67" departLane="best" departSpeed="max">
        <route edges="-954 -738 -34 -11 15 408"/>
    </vehicle>
    <vehicle id="p1_67" type="car" depart="357.67" departLane="best" departSpeed="max">
        <route edges="-234 228 249 291 464 603 798 -440"/>
    </vehicle>
    <vehicle id="p1_69" type="car_idm" depart="358.89" departLane="best" departSpeed="max">
        <route edges="-738 -34 35 46 81 107 218"/>
    </vehicle>
    <vehicle id="p1_71" type="car_idm" depart="359.78" departLane="best" departSpeed="max">
        <route edges="-264 -240 94 107 218"/>
    </vehicle>
    <vehicle id="p1_72" type="car_idm" depart="361.11" departLane="best" departSpeed="max">
        <route edges="798 -440 -291 295 801 -764 730 946"/>
    </vehicle>
    <vehicle id="p1_73" type="car" depart="361.56" departLane="best" departSpeed="max">
        <route edges="-228 -87 -52 26 46 81 107 218 429 974"/>
    </vehicle>
    <vehicle id="p1_75" type="car" depart="364.44" departLane="best" departSpeed="max">
        <route edges="44 94 107 220 432 978"/>
    </vehicle>
    <vehicle id="p1_76" type="car" depart="369.33" departLane="best" departSpeed="max">
        <route edges="798 -440 -291 295 801 -764 730 920 -738"/>
    </vehicle>
    <vehicle id="p1_77" type="car_idm" depart="371.22" departLane="best" departSpeed="max">
        <route edges="295 801 -764 -34 -11 15 408 -3"/>
    </vehicle>
    <vehicle id="p1_79" type="car_idm" depart="374.11" departLane="best" departSpeed="max">
        <route edges="-410 -264 -240 -44 -35 34 764"/>
    </vehicle>
    <vehicle id="p1_80" type="car" depart="374.78" departLane="best" departSpeed="max">
        <route edges="-289 -247 249 295 801 -764 738 954"/>
    </vehicle>
    <vehicle id="p1_81" type="car" depart="375.22" departLane="best" departSpeed="max">
        <route edges="-730 -34 -11 15 92 234 -420 421"/>
    </vehicle>
    <vehicle id="p1_82" type="car_idm" depart="376.89" departLane="best" departSpeed="max">
        <route edges="-35 34 730 928"/>
    </vehicle>
    <vehicle id="p1_83" type="car_idm" depart="382.00" departLane="best" departSpeed="max">
        <route edges="-795 -593 -440 -291 295 801 -764 738 -920"/>
    </vehicle>
    <vehicle id="p1_84" type="car" depart="382.44" departLane="best" departSpeed="max">
        <route edges="791 -626 -420 -266 -240 94 107 220 432 785 -782"/>
    </vehicle>
    <vehicle id="p1_85" type="car" depart="386.56" departLane="best" departSpeed="max">
        <route edges="234 -420 -266 -240 -44 46 81"/>
    </vehicle>
    <vehicle id="p1_86" type="car" depart="388.78" departLane="best" departSpeed="max">
        <route edges="46 81 -94 -44 -35 34 730 946"/>
    </vehicle>
    <vehicle id="p1_87" type="car" depart="390.11" departLane="best" departSpeed="max">
        <route edges="-626 -420 -266 -240 94 107 220 432 785 -782 -429 -218"/>
    </vehicle>
    <vehicle id="p1_88" type="truck" depart="396.56" departLane="best" departSpeed="max">
        <route edges="-277 -247 249 295 801 -764 730 946"/>
    </vehicle>
    <vehicle id="p1_89" type="car" depart="399.00" departLane="best" departSpeed="max">
        <route edges="94 -81 -46 -35 34 730 920"/>
    </vehicle>
    <vehicle id="p2_0" type="car_idm" depart="402.07" departLane="best" departSpeed="max">
        <route edges="-800 -603 -589 -277 289 -419 -266 -240 94 107 218 429"/>
    </vehicle>
    <vehicle id="p2_1" type="car" depart="402.15" departLane="best" departSpeed="max">
        <route edges="-440 -291 -249 -228 -87 -52 26 46 81 107 220 432 978"/>
    </vehicle>
    <vehicle id="p2_4" type="car" depart="405.85" departLane="best" departSpeed="max">
        <route edges="-408 92 234 -420 -266 -240"/>
    </vehicle>
    <vehicle id="p2_5" type="car_idm" depart="406.56" departLane="best" departSpeed="max">
        <route edges="589 -464 -291 -249 -228 -87 -52 26 46 81 107 220 432"/>
    </vehicle>
    <vehicle id="p2_6" type="car" depart="408.11" departLane="best" departSpeed="max">
        <route edges="-798 -603 -464 -291 -249 -228 -87 -52 26 46 65"/>
    </vehicle>
    <vehicle id="p2_7" type="car" depart="410.26" departLane="best" departSpeed="max">
        <route edges="-295 -249 -228 234 -420 421"/>
    </vehicle>
    <vehicle id="p2_8" type="car" depart="411.22" departLane="best" departSpeed="max">
        <route edges="-81 -46 44 240 266 419 -289 277"/>
    </vehicle>
    <vehicle id="p2_10" type="car" depart="413.93" departLane="best" departSpeed="max">
        <route edges="-798 -603 -464 -291 -249 -228 -87 304"/>
    </vehicle>
    <vehicle id="p2_11" type="car_idm" depart="416.04" departLane="best" departSpeed="max">
        <route edges="277 589 -464 -291 -249 -228 -87 -52 26 46 81 -94"/>
    </vehicle>
    <vehicle id="p2_12" type="car" depart="417.85" departLane="best" departSpeed="max">
        <route edges="420 626 -791 -289"/>
    </vehicle>
    <vehicle id="p2_13" type="car" depart="421.48" departLane="best" departSpeed="max">
        <route edges="-956 -764 -34 35 44 240 264 410 577 -579 -418"/>
    </vehicle>
    <vehicle id="p2_14" type="car" depart="421.93" departLane="best" departSpeed="max">
        <route edges="-87 -52 26 46 81 107 218 429 782 -785 -432"/>
    </vehicle>
    <vehicle id="p2_15" type="car_idm" depart="424.78" departLane="best" departSpeed="max">
        <route edges="464 -589 -277 289 -419 -266 264 418 579 -577"/>
    </vehicle>
    <vehicle id="p2_17" type="car" depart="426.33" departLane="best" departSpeed="max">
        <route edges="266 420 626 -791 -419 -266 264 410 577"/>
    </vehicle>
    <vehicle id="p2_19" type="car" depart="427.41" departLane="best" departSpeed="max">
        <route edges="-17 11 35 44 240 264 410 575"/>
    </vehicle>
    <vehicle id="p2_21" type="car" depart="428.74" departLane="best" departSpeed="max">
        <route edges="-247 -228 -87 -52 26 46 81 107 220 432"/>
    </vehicle>
    <vehicle id="p2_22" type="car" depart="430.11" departLane="best" departSpeed="max">
        <route edges="291 464 -589 -277 -247 -228 -92 -15 17 52"/>
    </vehicle>
    <vehicle id="p2_23" type="car_idm" depart="430.48" departLane="best" departSpeed="max">
        <route edges="440 -798 -603 -464 -291 -249 -228 -92 -15"/>
    </vehicle>
    <vehicle id="p2_24" type="car" depart="432.00" departLane="best" departSpeed="max">
        <route edges="-793 -593 -440 -291 -249 -228 -87 -52 -17 15"/>
    </vehicle>
    <vehicle id="p2_25" type="car" depart="434.70" departLane="best" departSpeed="max">
        <route edges="-603 -589 -277 289 -419 420 626"/>
    </vehicle>
    <vehicle id="p2_28" type="car_idm" depart="437.93" departLane="best" departSpeed="max">
        <route edges="291 464 -589 -277 289 -419 -266 -240 -44 -26"/>
    </vehicle>
    <vehicle id="p2_30" type="car" depart="440.52" departLane="best" departSpeed="max">
        <route edges="-928 -730 -34 35 46 81 -94"/>
    </vehicle>
    <vehicle id="p2_32" type="car" depart="441.59" departLane="best" departSpeed="max">
        <route edges="-793 -593 -440 -291 -249 -228 234 -420 419 -289"/>
    </vehicle>
    <vehicle id="p2_33" type="car" depart="443.89" departLane="best" departSpeed="max">
        <route edges="421 -304 -52 -17 3 -408"/>
    </vehicle>
    <vehicle id="p2_38" type="car_idm" depart="450.07" departLane="best" departSpeed="max">
        <route edges="-247 -228 -87 -52 26 46 81 107 218 429 782"/>
    </vehicle>
    <vehicle id="p2_39" type="car" depart="454.04" departLane="best" departSpeed="max">
        <route edges="440 -798 -603 -589 -277 289 -419 -266 264 410 577 -579"/>
    </vehicle>
    <vehicle id="p2_40" type="car" depart="455.48" departLane="best" departSpeed="max">
        <route edges="277 589 -464 -291 295 801"/>
    </vehicle>
    <vehicle id="p2_42" type="car_idm" depart="456.07" departLane="best" departSpeed="max">
        <route edges="-793 -593 -440 -291 -249 -228 234 -420 -266 264"/>
    </vehicle>
    <vehicle id="p2_43" type="car" depart="456.33" departLane="best" departSpeed="max">
        <route edges="295 801 -764 -34 35 46 81"/>
    </vehicle>
    <vehicle id="p2_44" type="car_idm" depart="457.37" departLane="best" departSpeed="max">
        <route edges="-798 -603 -589 -277 289 -419 -266 -240 94 107 218 429 782"/>
    </vehicle>
    <vehicle id="p2_46" type="car" depart="459.22" departLane="best" departSpeed="max">
        <route edges="-295 -249 -228 234 -420 -266 264 418"/>
    </vehicle>
    <vehicle id="p2_48" type="car" depart="461.00" departLane="best" departSpeed="max">
        <route edges="798 -440 -291 -249 -228 234 -420 419"/>
    </vehicle>
    <vehicle id="p2_50" type="car_idm" depart="461.70" departLane="best" departSpeed="max">
        <route edges="-798 -603 -464 -291 295 801 -764 730 928"/>
    </vehicle>
    <vehicle id="p2_51" type="car" depart="463.74" departLane="best" departSpeed="max">
        <route edges="801 -764 -34 35 44 240 264 410 577"/>
    </vehicle>
    <vehicle id="p2_52" type="truck" depart="464.15" departLane="best" departSpeed="max">
        <route edges="34 764 -801 -295 -249 247 289 -419 420"/>
    </vehicle>
    <vehicle id="p2_54" type="car_idm" depart="464.52" departLane="best" departSpeed="max">
        <route edges="-440 -291 -249 -228 -87 -52 26 46 81 107 218 429 782 -785 -432 -220"/>
    </vehicle>
    <vehicle id="p2_55" type="car" depart="464.89" departLane="best" departSpeed="max">
        <route edges="291 464 -589 -277 289 -419 -266 -240 94 107 218 429 782 -785"/>
    </vehicle>
    <vehicle id="p2_57" type="car" depart="468.48" departLane="best" departSpeed="max">
        <route edges="798 -440 -291 -249 -228 -87 -52 26 46 81 107 218 429 782 -785 -432 -220"/>
    </vehicle>
    <vehicle id="p2_60" type="car" depart="471.19" departLane="best" departSpeed="max">
        <route edges="-228 -87 -52 26 46 81 107 218"/>
    </vehicle>
    <vehicle id="p2_61" type="car" depart="472.00" departLane="best" departSpeed="max">
        <route edges="277 589 -464 -291 295 801 -764"/>
    </vehicle>
    <vehicle id="p2_63" type="car_idm" depart="473.00" departLane="best" departSpeed="max">
        <route edges="-304 87 228 249 295 801 -764"/>
    </vehicle>
    <vehicle id="p2_64" type="car" depart="473.70" departLane="best" departSpeed="max">
        <route edges="-793 -593 -440 -291 -249 -228 234 -420 -266 264 418 579 -577"/>
    </vehicle>
    <vehicle id="p2_65" type="car_idm" depart="474.33" departLane="best" departSpeed="max">
        <route edges="-247 -228 -87 -52 26 46 81 107 218"/>
    </vehicle>
    <vehicle id="p2_66" type="car" depart="475.00" departLane="best" departSpeed="max">
        <route edges="-464 -291 295 801 -764 738 954"/>
    </vehicle>
    <vehicle id="p2_67" type="car" depart="475.07" departLane="best" departSpeed="max">
        <route edges="92 -87 -52 26 46 81 -94"/>
    </vehicle>
    <vehicle id="p2_68" type="car_idm" depart="475.96" departLane="best" departSpeed="max">
        <route edges="-420 -266 264 410"/>
    </vehicle>
    <vehicle id="p2_70" type="car" depart="476.74" departLane="best" departSpeed="max">
        <route edges="247 289 -419 -266 264 418 579"/>
    </vehicle>
    <vehicle id="p2_72" type="car" depart="479.89" departLane="best" departSpeed="max">
        <route edges="-817 -626 -420 -266 -240 -44 46 65"/>
    </vehicle>
    <vehicle id="p2_74" type="car" depart="481.74" departLane="best" departSpeed="max">
        <route edges="730 920 -738 -34 -11 15 92 -87"/>
    </vehicle>
    <vehicle id="p2_75" type="car" depart="482.30" departLane="best" departSpeed="max">
        <route edges="-46 44 240 266 419 -289 277 589"/>
    </vehicle>
    <vehicle id="p2_76" type="car_idm" depart="483.19" departLane="best" departSpeed="max">
        <route edges="603 798 -440 -291 -249 -228 -87 -52 26 46 81 107 220 432"/>
    </vehicle>
    <vehicle id="p2_77" type="car_idm" depart="483.81" departLane="best" departSpeed="max">
        <route edges="-801 -295 291 440 -798"/>
    </vehicle>
    <vehicle id="p2_79" type="car_idm" depart="484.74" departLane="best" departSpeed="max">
        <route edges="92 -87 -52 26 46 81 107 218 429"/>
    </vehicle>
    <vehicle id="p2_80" type="car" depart="485.15" departLane="best" departSpeed="max">
        <route edges="-420 -266 -240 -44 -35"/>
    </vehicle>
    <vehicle id="p2_81" type="car" depart="485.48" departLane="best" departSpeed="max">
        <route edges="-795 -593 -440 -291 -249 -228 234 -420 -266 264 410 575"/>
    </vehicle>
    <vehicle id="p2_83" type="car" depart="486.63" departLane="best" departSpeed="max">
        <route edges="798 -440 -291 -249 -228 -87 -52 26 46 81 107 220 432 785 -782 -429"/>
    </vehicle>
    <vehicle id="p2_84" type="car" depart="488.85" departLane="best" departSpeed="max">
        <route edges="240 266 420 -234 -92 -15 11 34 738 -920 -730"/>
    </vehicle>
    <vehicle id="p2_86" type="car" depart="489.78" departLane="best" departSpeed="max">
        <route edges="-273 289 -419 421 -304"/>
    </vehicle>
    <vehicle id="p2_87" type="car" depart="490.30" departLane="best" departSpeed="max">
        <route edges="798 -440 -291 295 801 -764 738 -920 -730"/>
    </vehicle>
    <vehicle id="p2_88" type="car_idm" depart="491.85" departLane="best" departSpeed="max">
        <route edges="17 26 46 81 107 220 432 785"/>
    </vehicle>
    <vehicle id="p2_90" type="car" depart="496.15" departLane="best" departSpeed="max">
        <route edges="408 -3 17 26 46 81 107 220 432 785 -782 -429"/>
    </vehicle>
    <vehicle id="p2_91" type="car_idm" depart="497.41" departLane="best" departSpeed="max">
        <route edges="-304 87 234 -420 -266 264 418 579"/>
    </vehicle>
    <vehicle id="p2_94" type="car" depart="498.48" departLane="best" departSpeed="max">
        <route edges="-228 234 -420 419 -289 -247 249 291 440"/>
    </vehicle>
    <vehicle id="p2_95" type="car" depart="500.19" departLane="best" departSpeed="max">
        <route edges="-793 -593 -440 -291 -249 -228 -87 -52 26 44"/>
    </vehicle>
    <vehicle id="p2_97" type="truck" depart="505.37" departLane="best" departSpeed="max">
        <route edges="-946 -730 764 -801 -295"/>
    </vehicle>
    <vehicle id="p2_99" type="car" depart="506.07" departLane="best" departSpeed="max">
        <route edges="764 -801 -295 -249 -228 234 -420 -266 264 418 579 -577 -410"/>
    </vehicle>
    <vehicle id="p2_100" type="car" depart="507.67" departLane="best" departSpeed="max">
        <route edges="-603 -589 -277 289 -419 -266 264 410"/>
    </vehicle>
    <vehicle id="p2_101" type="car_idm" depart="507.70" departLane="best" departSpeed="max">
        <route edges="419 791 -626 -420 -266 -240 94 107 220 432"/>
    </vehicle>
    <vehicle id="p2_102" type="car" depart="509.89" departLane="best" departSpeed="max">
        <route edges="-418 410 -434 -226 218 429 782"/>
    </vehicle>
    <vehicle id="p2_104" type="car" depart="513.63" departLane="best" departSpeed="max">
        <route edges="-815 801 -764 -34 35 44 240 264 410 575"/>
    </vehicle>
    <vehicle id="p2_106" type="car" depart="515.15" departLane="best" departSpeed="max">
        <route edges="-408 92 234"/>
    </vehicle>
    <vehicle id="p2_107" type="car" depart="516.67" departLane="best" departSpeed="max">
        <route edges="-785 -432 -220 -107 -94 240 266 420 626 -791"/>
    </vehicle>
    <vehicle id="p2_108" type="car" depart="517.07" departLane="best" departSpeed="max">
        <route edges="-87 -52 26 46"/>
    </vehicle>
    <vehicle id="p2_109" type="car" depart="517.37" departLane="best" departSpeed="max">
        <route edges="579 -577 -410 -264 266 420 -234 228 249"/>
    </vehicle>
    <vehicle id="p2_110" type="car_idm" depart="517.81" departLane="best" departSpeed="max">
        <route edges="420 -234 -87 -52 26 46 81 107"/>
    </vehicle>
    <vehicle id="p2_112" type="car" depart="522.78" departLane="best" departSpeed="max">
        <route edges="-295 -249 -228 -87 -52 26 46 81 107"/>
    </vehicle>
    <vehicle id="p2_113" type="car" depart="523.07" departLane="best" departSpeed="max">
        <route edges="-603 -589 -277 289 -419 -266 264 418 579 -577 -410"/>
    </vehicle>
    <vehicle id="p2_114" type="car" depart="523.78" departLane="best" departSpeed="max">
        <route edges="-247 -228 234 -420 -266 264"/>
    </vehicle>
    <vehicle id="p2_115" type="car" depart="524.07" departLane="best" departSpeed="max">
        <route edges="289 -419 -266 -240 94 107 218 429 782 -785 -432 -220"/>
    </vehicle>
    <vehicle id="p2_116" type="car_idm" depart="525.15" departLane="best" departSpeed="max">
        <route edges="-782 -429 -218 -107 -94 240 264 410"/>
    </vehicle>
    <vehicle id="p2_117" type="car" depart="530.41" departLane="best" departSpeed="max">
        <route edges="-795 -593 -440 -291 -249 -228 234 -420 -266 264 418 579 -577 -410 -264"/>
    </vehicle>
    <vehicle id="p2_118" type="car" depart="531.04" departLane="best" departSpeed="max">
        <route edges="-52 -17 11 34 730"/>
    </vehicle>
    <vehicle id="p2_119" type="car" depart="531.56" departLane="best" departSpeed="max">
        <route edges="34 764 -801 -295 -249 247 289 791 817"/>
    </vehicle>
    <vehicle id="p2_120" type="car" depart="533.78" departLane="best" departSpeed="max">
        <route edges="247 289 -419 -266 -240 94 107 226"/>
    </vehicle>
    <vehicle id="p2_121" type="car_idm" depart="534.30" departLane="best" departSpeed="max">
        <route edges="-920 -730 -34 35 46 81 107 220 432"/>
    </vehicle>
    <vehicle id="p2_127" type="car_idm" depart="538.30" departLane="best" departSpeed="max">
        <route edges="589 -464 -291 -249 -228 234 -420 -266 264 418"/>
    </vehicle>
    <vehicle id="p2_128" type="car" depart="539.85" departLane="best" departSpeed="max">
        <route edges="-798 -603 -464 -291 -249 -228 -87 -52 26 46 81 -94"/>
    </vehicle>
    <vehicle id="p2_130" type="car" depart="541.22" departLane="best" departSpeed="max">
        <route edges="291 464 -589 -277 289 -419 420 626 -791"/>
    </vehicle>
    <vehicle id="p2_131" type="car_idm" depart="541.63" departLane="best" departSpeed="max">
        <route edges="-603 -589 -277 289 -419 -266 -240 94 107 220 432 785 -782 -429 -218"/>
    </vehicle>
    <vehicle id="p2_135" type="car" depart="546.07" departLane="best" departSpeed="max">
        <route edges="-440 -291 -249 -228 234 -420 419 -289"/>
    </vehicle>
    <vehicle id="p2_136" type="car_idm" depart="548.30" departLane="best" departSpeed="max">
        <route edges="-442 -291 -249 -228 -87 -52 26 46 81 107 226"/>
    </vehicle>
    <vehicle id="p2_138" type="car" depart="551.63" departLane="best" departSpeed="max">
        <route edges="-408 92 234 -420 -266 264 410 -434 -226"/>
    </vehicle>
    <vehicle id="p2_139" type="car" depart="552.67" departLane="best" departSpeed="max">
        <route edges="-228 -87 -52 26 46 81 107 226 434"/>
    </vehicle>
    <vehicle id="p2_143" type="car_idm" depart="554.41" departLane="best" departSpeed="max">
        <route edges="266 421 -304 -52 26 46 81 107 220 432 785"/>
    </vehicle>
    <vehicle id="p2_144" type="car_idm" depart="555.52" departLane="best" departSpeed="max">
        <route edges="46 81"/>
    </vehicle>
    <vehicle id="p2_145" type="car_idm" depart="555.85" departLane="best" departSpeed="max">
        <route edges="-442 -291 -249 -228 234 -420 421"/>
    </vehicle>
    <vehicle id="p2_147" type="car" depart="557.19" departLane="best" departSpeed="max">
        <route edges="440 -798 -603 -589 -277 289 -419 -266 -240 94 107 220 432"/>
    </vehicle>
    <vehicle id="p2_148" type="car_idm" depart="557.26" departLane="best" departSpeed="max">
        <route edges="464 -589 -277 289 -419 -266 -240 94 107 218 429 782"/>
    </vehicle>
    <vehicle id="p2_150" type="car_idm" depart="557.41" departLane="best" departSpeed="max">
        <route edges="295 801 -764 -34 35 46 81 -94 -44"/>
    </vehicle>
    <vehicle id="p2_151" type="car" depart="559.11" departLane="best" departSpeed="max">
        <route edges="-15 17 26 46 61"/>
    </vehicle>
    <vehicle id="p2_152" type="car_idm" depart="560.52" departLane="best" departSpeed="max">
        <route edges="289 -419 -266 -240 94 107 220"/>
    </vehicle>
    <vehicle id="p2_153" type="car" depart="560.93" departLane="best" departSpeed="max">
        <route edges="-81 -46 -35 -11"/>
    </vehicle>
    <vehicle id="p2_154" type="car" depart="561.22" departLane="best" departSpeed="max">
        <route edges="-277 289 -419 -266 -240 94 107 218 429"/>
    </vehicle>
    <vehicle id="p2_156" type="car" depart="563.93" departLane="best" departSpeed="max">
        <route edges="-107 -94 240 264 418 579 -577 -410 -264"/>
    </vehicle>
    <vehicle id="p2_157" type="car" depart="565.70" departLane="best" departSpeed="max">
        <route edges="-954 -738 -34 35 46 81 107 220 432 785 -782 -429 -218"/>
    </vehicle>
    <vehicle id="p2_159" type="car" depart="566.11" departLane="best" departSpeed="max">
        <route edges="-793 -593 -440 -291 -249 -228 -87 -52 26 46 81 107 218 429 782 -785"/>
    </vehicle>
    <vehicle id="p2_160" type="car" depart="566.44" departLane="best" departSpeed="max">
        <route edges="-920 -730 -34 35 44 240 264 410 -434 -226"/>
    </vehicle>
    <vehicle id="p2_162" type="car" depart="568.56" departLane="best" departSpeed="max">
        <route edges="-247 -228 234 -420 -266 264 410 577 -579"/>
    </vehicle>
    <vehicle id="p2_166" type="car" depart="570.07" departLane="best" departSpeed="max">
        <route edges="-440 -291 295 801 -764 730 932"/>
    </vehicle>
    <vehicle id="p2_168" type="car" depart="572.85" departLane="best" departSpeed="max">
        <route edges="-974 -429 -218 226 434 577"/>
    </vehicle>
    <vehicle id="p2_169" type="car_idm" depart="573.15" departLane="best" departSpeed="max">
        <route edges="440 -798 -603 -589 -277 289 -419 -266 264 410"/>
    </vehicle>
    <vehicle id="p2_172" type="car_idm" depart="574.19" departLane="best" departSpeed="max">
        <route edges="291 464 -589 -277 289 -419 -266 -240 -44"/>
    </vehicle>
    <vehicle id="p2_175" type="car" depart="575.52" departLane="best" departSpeed="max">
        <route edges="603 798 -440 -291 -249 -228 -87 -52 26 44 94 -81"/>
    </vehicle>
    <vehicle id="p2_176" type="car" depart="576.00" departLane="best" departSpeed="max">
        <route edges="234 -420 419"/>
    </vehicle>
    <vehicle id="p2_177" type="truck" depart="576.96" departLane="best" departSpeed="max">
        <route edges="798 -440 -291 -249 -228 -87 -52 26 46 81 107 220"/>
    </vehicle>
    <vehicle id="p2_178" type="car" depart="577.00" departLane="best" departSpeed="max">
        <route edges="-800 -603 -589 -277 289 -419 -266 -240 94 107"/>
    </vehicle>
    <vehicle id="p2_179" type="car" depart="577.67" departLane="best" departSpeed="max">
        <route edges="-626 -234 -87 -52"/>
    </vehicle>
    <vehicle id="p2_180" type="car" depart="577.70" departLane="best" departSpeed="max">
        <route edges="247 289 -419 -266 264 410 577 -579"/>
    </vehicle>
    <vehicle id="p2_182" type="car" depart="578.30" departLane="best" departSpeed="max">
        <route edges="-464 -291 -249 -228 -87 -52 26 46 81 107 226"/>
    </vehicle>
    <vehicle id="p2_183" type="car" depart="579.67" departLane="best" departSpeed="max">
        <route edges="-304 87 228 247 273"/>
    </vehicle>
    <vehicle id="p2_184" type="car" depart="579.70" departLane="best" departSpeed="max">
        <route edges="440 -798 -603 -464 -291 -249 -228 -92 -15 11 34"/>
    </vehicle>
    <vehicle id="p2_185" type="car" depart="580.07" departLane="best" departSpeed="max">
        <route edges="801 -764 -34 35 46 81 107 218 429 782 -785 -432"/>
    </vehicle>
    <vehicle id="p2_186" type="car" depart="581.11" departLane="best" departSpeed="max">
        <route edges="-795 -593 -440 -291 -249 -228 234 -420 -266 264 418"/>
    </vehicle>
    <vehicle id="p2_188" type="car_idm" depart="582.78" departLane="best" departSpeed="max">
        <route edges="920 -738 -34 35 46 81 107 220 432 785 -782 -429 -218"/>
    </vehicle>
    <vehicle id="p2_190" type="car" depart="584.19" departLane="best" departSpeed="max">
        <route edges="-3 17 26 44 240 264 410 -434 -226"/>
    </vehicle>
    <vehicle id="p2_191" type="car_idm" depart="584.63" departLane="best" departSpeed="max">
        <route edges="-234 -92 -15 11 34 764 -801 -295"/>
    </vehicle>
    <vehicle id="p2_192" type="car" depart="585.30" departLane="best" departSpeed="max">
        <route edges="234 -420 -266 264 410 577 -579"/>
    </vehicle>
    <vehicle id="p2_193" type="car_idm" depart="585.63" departLane="best" departSpeed="max">
        <route edges="-603 -464 -291 295 801"/>
    </vehicle>
    <vehicle id="p2_194" type="car" depart="586.19" departLane="best" departSpeed="max">
        <route edges="-442 -291 -249 -228 234 -420 -266 264 410 575"/>
    </vehicle>
    <vehicle id="p2_196" type="car_idm" depart="587.00" departLane="best" departSpeed="max">
        <route edges="-440 -291 -249 -228 -87 -52 26 44 240 266"/>
    </vehicle>
    <vehicle id="p2_197" type="car_idm" depart="587.41" departLane="best" departSpeed="max">
        <route edges="-228 -87 -52 26 46 81 107 218"/>
    </vehicle>
    <vehicle id="p2_201" type="car_idm" depart="590.67" departLane="best" departSpeed="max">
        <route edges="-593 -440 -291 295 801 -764"/>
    </vehicle>
    <vehicle id="p2_203" type="car" depart="593.37" departLane="best" departSpeed="max">
        <route edges="35 44 240 264 410 577 -579"/>
    </vehicle>
    <vehicle id="p2_205" type="car" depart="595.78" departLane="best" departSpeed="max">
        <route edges="-419 -266 264 418"/>
    </vehicle>
    <vehicle id="p2_206" type="car" depart="595.96" departLane="best" departSpeed="max">
        <route edges="-589 -277 289 -419 -266 264 410 577 -579 -418"/>
    </vehicle>
    <vehicle id="p2_207" type="car" depart="596.67" departLane="best" departSpeed="max">
        <route edges="-793 -593 -440 -291 -249 -228 234 -420 419"/>
    </vehicle>
    <vehicle id="p2_208" type="car_idm" depart="597.52" departLane="best" departSpeed="max">
        <route edges="-420 -266 264 418"/>
    </vehicle>
    <vehicle id="p2_209" type="car" depart="597.59" departLane="best" departSpeed="max">
        <route edges="420 -234 -87 -52 26 46 81 107 220 432 978"/>
    </vehicle>
    <vehicle id="p2_210" type="car" depart="597.67" departLane="best" departSpeed="max">
        <route edges="464 -589 -277 289 -419 -266 -240 94 107 220"/>
    </vehicle>
    <vehicle id="p2_213" type="car" depart="598.19" departLane="best" departSpeed="max">
        <route edges="-946 -730 -34 35 44 240 264 410 -434 -226 -107"/>
    </vehicle>
</routes>
