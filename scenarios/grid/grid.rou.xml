<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <person id="ped0_0" depart="0.00">
        <walk edges="top2C3 C3C2 C2C1 C1B1"/>
    </person>
    <vType id="car" length="4.50" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" width="1.80" accel="2.6" decel="4.5" sigma="0.5" sigmaStep="1" tau="1.0"/>
    <vehicle id="p0_1" type="car" depart="1.67" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vType id="car_idm" length="4.80" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" width="1.80" carFollowModel="IDM" accel="2.0" decel="3.5" tau="1.2"/>
    <vehicle id="p0_2" type="car_idm" depart="1.67" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_4" type="car_idm" depart="3.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="p0_8" type="car" depart="4.67" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vType id="truck" length="12.00" maxSpeed="25.00" speedFactor="normc(1.00,0.05,0.20,2.00)" vClass="truck" width="2.50" accel="1.0" decel="3.5" sigma="0.3" sigmaStep="1"/>
    <vehicle id="p0_9" type="truck" depart="6.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_10" type="car" depart="6.67" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <person id="ped0_1" depart="6.67">
        <walk edges="D2D1 D2D3"/>
    </person>
    <vehicle id="p0_11" type="car" depart="8.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="p0_15" type="car" depart="9.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_16" type="car_idm" depart="9.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="p0_17" type="car" depart="10.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="p0_19" type="car_idm" depart="11.33" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="p0_21" type="car_idm" depart="11.67" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_22" type="car" depart="13.33" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="p0_23" type="car" depart="13.33" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2"/>
    </vehicle>
    <person id="ped0_2" depart="13.33">
        <walk edges="B0B1 A1B1"/>
    </person>
    <vehicle id="p0_24" type="car" depart="14.33" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="p0_25" type="car" depart="14.33" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_27" type="car_idm" depart="15.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="p0_28" type="car_idm" depart="15.33" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_29" type="car" depart="16.33" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="p0_30" type="car" depart="19.67" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_31" type="car_idm" depart="19.67" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <person id="ped0_3" depart="20.00">
        <walk edges="D0C0 C0C1 C1C2 C2B2 B2A2 A2A3"/>
    </person>
    <vehicle id="p0_33" type="car" depart="20.67" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="p0_37" type="car" depart="24.33" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <person id="ped0_4" depart="26.67">
        <walk edges="B3C3 A3B3 left3A3"/>
    </person>
    <vehicle id="p0_40" type="car" depart="28.67" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="p0_41" type="car" depart="29.67" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="p0_44" type="car" depart="31.67" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="p0_46" type="car" depart="32.33" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <person id="ped0_5" depart="33.33">
        <walk edges="left1A1 A2A1 A2A3"/>
    </person>
    <vehicle id="p0_52" type="car_idm" depart="37.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="p0_53" type="car" depart="37.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_54" type="car_idm" depart="37.33" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="p0_55" type="car_idm" depart="39.33" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="p0_56" type="car" depart="40.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0right0"/>
    </vehicle>
    <person id="ped0_6" depart="40.00">
        <walk edges="A1B1 B0B1"/>
    </person>
    <vehicle id="p0_59" type="car" depart="43.67" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <person id="ped0_7" depart="46.67">
        <walk edges="bottom2C0 B0C0 A0B0"/>
    </person>
    <vehicle id="p0_62" type="car" depart="47.33" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="p0_63" type="car" depart="47.67" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="p0_64" type="car" depart="48.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="p0_65" type="car_idm" depart="48.67" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="p0_68" type="car" depart="50.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_69" type="car" depart="50.67" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="p0_70" type="car_idm" depart="52.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1"/>
    </vehicle>
    <person id="ped0_8" depart="53.33">
        <walk edges="B0C0 B1B0 B1A1 A2A1"/>
    </person>
    <vehicle id="p0_73" type="car" depart="54.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="p0_75" type="truck" depart="54.67" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_77" type="car" depart="56.67" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="p0_78" type="car" depart="57.33" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="p0_79" type="car" depart="57.67" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="p0_82" type="car" depart="60.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <person id="ped0_9" depart="60.00">
        <walk edges="A2B2 B2C2 C2C1"/>
    </person>
    <vehicle id="p0_84" type="car" depart="61.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="p0_85" type="car_idm" depart="62.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="p0_86" type="car" depart="62.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="p0_87" type="car_idm" depart="62.67" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_88" type="car" depart="63.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="p0_90" type="car" depart="64.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="p0_91" type="car_idm" depart="64.33" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="p0_93" type="truck" depart="65.67" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <person id="ped0_10" depart="66.67">
        <walk edges="A3left3 A3B3 B2B3 B1B2 B0B1 C0B0"/>
    </person>
    <vehicle id="p0_96" type="car_idm" depart="67.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_97" type="car" depart="68.67" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="p0_98" type="car" depart="68.67" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="p0_100" type="car" depart="69.67" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="p0_99" type="car" depart="69.67" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="p0_103" type="car" depart="70.67" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="p0_105" type="car_idm" depart="71.33" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="p0_106" type="car" depart="71.67" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_107" type="car_idm" depart="72.33" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_109" type="car_idm" depart="73.33" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <person id="ped0_11" depart="73.33">
        <walk edges="D2D3 D2D1"/>
    </person>
    <vehicle id="p0_113" type="car" depart="76.67" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="p0_114" type="car" depart="77.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="p0_115" type="car_idm" depart="77.33" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_117" type="car" depart="78.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="p0_119" type="car" depart="79.67" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <person id="ped0_12" depart="80.00">
        <walk edges="C0C1 C1C2 D2C2 D2D3 D3right3"/>
    </person>
    <vehicle id="p0_122" type="car" depart="83.33" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="p0_123" type="car" depart="83.67" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <person id="ped0_13" depart="86.67">
        <walk edges="C3C2 C1C2 C0C1 bottom2C0"/>
    </person>
    <vehicle id="p0_128" type="car_idm" depart="89.67" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="p0_130" type="car_idm" depart="91.67" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <person id="ped0_14" depart="93.33">
        <walk edges="B0bottom1 B1B0 B2B1 B3B2"/>
    </person>
    <vehicle id="p0_133" type="car" depart="95.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2"/>
    </vehicle>
    <vehicle id="p0_135" type="car" depart="96.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="p0_138" type="car" depart="97.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="p0_139" type="car" depart="97.33" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="p0_140" type="car_idm" depart="98.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="p0_141" type="car" depart="99.67" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <person id="ped0_15" depart="100.00">
        <walk edges="C3D3 right3D3"/>
    </person>
    <vehicle id="p0_142" type="car_idm" depart="100.33" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_144" type="car" depart="103.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_145" type="car" depart="103.67" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="p0_146" type="car_idm" depart="104.33" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <person id="ped0_16" depart="106.67">
        <walk edges="D0D1 D0C0 C1C0"/>
    </person>
    <vehicle id="p0_150" type="car" depart="108.33" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="p0_151" type="car" depart="108.67" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="p0_154" type="car_idm" depart="112.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="p0_155" type="car" depart="112.33" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="p0_156" type="car_idm" depart="113.33" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <person id="ped0_17" depart="113.33">
        <walk edges="B1A1 B1B2"/>
    </person>
    <vehicle id="p0_157" type="car" depart="114.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="p0_158" type="car_idm" depart="114.33" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="p0_159" type="car" depart="114.33" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="p0_162" type="car" depart="117.67" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_163" type="car" depart="117.67" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_164" type="car" depart="118.67" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="p0_165" type="car_idm" depart="119.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="p0_166" type="car" depart="119.33" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <person id="ped0_18" depart="120.00">
        <walk edges="B0B1 B1B2 B2B3 C3B3 top2C3"/>
    </person>
    <vehicle id="p0_170" type="car" depart="123.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="p0_171" type="car" depart="123.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="p0_172" type="car" depart="123.33" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="p0_173" type="car" depart="124.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="p0_176" type="truck" depart="126.67" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <person id="ped0_19" depart="126.67">
        <walk edges="left2A2 A3A2 left3A3"/>
    </person>
    <vehicle id="p0_177" type="car" depart="127.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="p0_178" type="car" depart="127.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="p0_180" type="car" depart="130.33" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="p0_181" type="car" depart="131.67" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="p0_183" type="car" depart="132.67" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <person id="ped0_20" depart="133.33">
        <walk edges="C2C3 D2C2"/>
    </person>
    <vehicle id="p0_187" type="car_idm" depart="135.67" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="p0_188" type="car" depart="136.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="p0_189" type="car" depart="137.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="p0_190" type="car" depart="137.67" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_192" type="car" depart="138.67" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <person id="ped0_21" depart="140.00">
        <walk edges="B1C1 C1C2"/>
    </person>
    <vehicle id="p0_196" type="car" depart="142.33" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <person id="ped0_22" depart="146.67">
        <walk edges="A2left2 A2B2 B2C2 C1C2 C0C1"/>
    </person>
    <vehicle id="p0_199" type="car_idm" depart="147.33" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="p0_203" type="car" depart="148.67" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="p0_204" type="car" depart="149.33" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_205" type="car" depart="150.33" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="p0_208" type="car" depart="153.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <person id="ped0_23" depart="153.33">
        <walk edges="B1A1 A1left1"/>
    </person>
    <vehicle id="p0_209" type="car_idm" depart="154.33" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="p0_211" type="car" depart="156.33" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="p0_212" type="car" depart="157.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_213" type="car" depart="157.67" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="p0_215" type="car" depart="158.33" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="p0_216" type="truck" depart="159.33" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_218" type="car" depart="159.67" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <person id="ped0_24" depart="160.00">
        <walk edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </person>
    <vehicle id="p0_219" type="car" depart="160.33" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="p0_221" type="car" depart="162.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="p0_222" type="car_idm" depart="162.33" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="p0_224" type="car_idm" depart="163.67" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="p0_225" type="car" depart="163.67" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="p0_226" type="car_idm" depart="163.67" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="p0_227" type="car_idm" depart="164.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="p0_228" type="truck" depart="164.67" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="p0_229" type="car_idm" depart="166.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="p0_230" type="car_idm" depart="166.67" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <person id="ped0_25" depart="166.67">
        <walk edges="bottom1B0 C0B0 D0C0 D0D1 D1right1"/>
    </person>
    <vehicle id="p0_231" type="car" depart="167.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="p0_232" type="car" depart="167.67" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_233" type="car" depart="167.67" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_234" type="car" depart="167.67" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="p0_236" type="car" depart="169.33" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="p0_237" type="car" depart="169.33" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="p0_238" type="car" depart="169.67" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="p0_240" type="car_idm" depart="169.67" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="p0_243" type="car" depart="170.33" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="p0_245" type="car_idm" depart="171.67" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="p0_246" type="car_idm" depart="173.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <person id="ped0_26" depart="173.33">
        <walk edges="A1left1 B1A1 C1B1 C1C2"/>
    </person>
    <vehicle id="p0_250" type="car" depart="174.33" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="p0_253" type="car" depart="175.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_254" type="car_idm" depart="175.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="p0_255" type="car" depart="175.33" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="p0_258" type="car_idm" depart="176.67" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="p0_259" type="car" depart="177.67" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="p0_263" type="truck" depart="180.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <person id="ped0_27" depart="180.00">
        <walk edges="top3D3 D3C3 top2C3"/>
    </person>
    <vehicle id="p0_265" type="car_idm" depart="181.67" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="p0_267" type="car" depart="182.33" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="p0_270" type="car_idm" depart="184.33" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="p0_271" type="car" depart="184.67" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="p0_273" type="car" depart="186.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <person id="ped0_28" depart="186.67">
        <walk edges="C3C2 C3D3 D3D2"/>
    </person>
    <vehicle id="p0_277" type="car" depart="187.33" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_279" type="car_idm" depart="188.33" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="p0_280" type="car" depart="189.33" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="p0_282" type="car" depart="189.67" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="p0_283" type="car" depart="190.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="p0_285" type="car" depart="190.67" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="p0_286" type="car" depart="192.67" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="p0_287" type="car" depart="192.67" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <person id="ped0_29" depart="193.33">
        <walk edges="D2C2 C1C2 B1C1"/>
    </person>
    <vehicle id="p0_289" type="car" depart="195.33" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="p0_290" type="car_idm" depart="195.33" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="p0_291" type="truck" depart="195.67" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="p0_293" type="car" depart="197.33" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="p0_294" type="car" depart="197.33" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="p0_296" type="car_idm" depart="198.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="p0_297" type="car" depart="198.67" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="p0_298" type="car_idm" depart="199.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="p0_299" type="car_idm" depart="199.33" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <person id="ped0_30" depart="200.00">
        <walk edges="C2D2 C2C3 C3top2"/>
    </person>
    <person id="ped1_0" depart="200.00">
        <walk edges="top0A3 A3A2 A2A1 left1A1"/>
    </person>
    <vehicle id="p1_3" type="car" depart="218.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <person id="ped1_1" depart="220.00">
        <walk edges="D2D3 D2D1 D1D0 C0D0 B0C0"/>
    </person>
    <vehicle id="p1_5" type="car" depart="223.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="p1_6" type="car" depart="232.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="p1_10" type="car" depart="237.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="p1_9" type="car" depart="237.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <person id="ped1_2" depart="240.00">
        <walk edges="B2B3 C2B2 C2D2 D2D1"/>
    </person>
    <vehicle id="p1_13" type="car" depart="243.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="p1_14" type="car" depart="246.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="p1_15" type="car" depart="247.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="p1_20" type="car_idm" depart="253.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="p1_21" type="car" depart="256.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <person id="ped1_3" depart="260.00">
        <walk edges="bottom0A0 A0B0"/>
    </person>
    <vehicle id="p1_26" type="truck" depart="268.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="p1_29" type="car_idm" depart="280.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <person id="ped1_4" depart="280.00">
        <walk edges="A3B3 left3A3"/>
    </person>
    <vehicle id="p1_32" type="car_idm" depart="293.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="p1_34" type="car" depart="296.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="p1_35" type="car" depart="298.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1right1"/>
    </vehicle>
    <person id="ped1_5" depart="300.00">
        <walk edges="A2A3 B2A2 C2B2 C1C2 D1C1"/>
    </person>
    <vehicle id="p1_39" type="car_idm" depart="309.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="p1_40" type="car" depart="309.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="p1_41" type="car_idm" depart="310.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="p1_43" type="car" depart="312.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="p1_44" type="car" depart="313.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="p1_45" type="car" depart="313.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="p1_47" type="car_idm" depart="320.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <person id="ped1_6" depart="320.00">
        <walk edges="B2B3 C2B2 D2C2 D1D2 D0D1 D0right0"/>
    </person>
    <vehicle id="p1_48" type="car" depart="322.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="p1_49" type="car_idm" depart="325.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="p1_52" type="car_idm" depart="330.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="p1_54" type="car" depart="333.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="p1_56" type="car" depart="335.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="p1_58" type="truck" depart="337.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="p1_59" type="car" depart="338.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="p1_60" type="car_idm" depart="339.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <person id="ped1_7" depart="340.00">
        <walk edges="B3top1 B3B2 B2B1"/>
    </person>
    <vehicle id="p1_66" type="car" depart="350.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="p1_67" type="car" depart="350.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="p1_68" type="car" depart="353.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="p1_71" type="car_idm" depart="355.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="p1_72" type="car" depart="356.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="p1_73" type="car" depart="357.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="p1_74" type="car" depart="357.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="p1_75" type="car_idm" depart="358.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="p1_77" type="car" depart="359.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="p1_79" type="car" depart="360.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <person id="ped1_8" depart="360.00">
        <walk edges="D0D1 D0bottom3"/>
    </person>
    <vehicle id="p1_80" type="car" depart="361.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="p1_83" type="car_idm" depart="363.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="p1_85" type="car" depart="371.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="p1_89" type="car" depart="376.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <person id="ped1_9" depart="380.00">
        <walk edges="C0B0 C1C0"/>
    </person>
    <vehicle id="p1_91" type="car" depart="382.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="p1_96" type="car" depart="390.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="p1_97" type="car_idm" depart="391.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="p1_98" type="car_idm" depart="391.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <person id="ped2_0" depart="400.00">
        <walk edges="left2A2 A2B2 B2C2"/>
    </person>
    <vehicle id="p2_0" type="car" depart="402.17" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="p2_2" type="car_idm" depart="402.83" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="p2_3" type="car" depart="403.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="p2_4" type="car_idm" depart="405.67" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="p2_5" type="car_idm" depart="405.83" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <person id="ped2_1" depart="406.67">
        <walk edges="D3top3 D3C3 C3B3 B3A3 top0A3"/>
    </person>
    <vehicle id="p2_10" type="car_idm" depart="412.33" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <person id="ped2_2" depart="413.33">
        <walk edges="B2A2 C2B2 D2C2 D3D2"/>
    </person>
    <person id="ped2_3" depart="420.00">
        <walk edges="B2B3 A3B3"/>
    </person>
    <vehicle id="p2_15" type="car" depart="421.83" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="p2_16" type="car" depart="424.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="p2_17" type="car" depart="424.33" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <person id="ped2_4" depart="426.67">
        <walk edges="B2C2 C3C2 D3C3"/>
    </person>
    <vehicle id="p2_20" type="car" depart="427.17" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="p2_21" type="car" depart="427.50" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="p2_24" type="car" depart="430.33" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="p2_27" type="car" depart="432.50" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <person id="ped2_5" depart="433.33">
        <walk edges="A2left2 A2B2 B2C2 C1C2 D1C1"/>
    </person>
    <vehicle id="p2_28" type="car_idm" depart="434.83" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="p2_29" type="car_idm" depart="435.17" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="p2_32" type="car" depart="439.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <person id="ped2_6" depart="440.00">
        <walk edges="B3A3 A3B3"/>
    </person>
    <vehicle id="p2_34" type="car" depart="441.83" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="p2_35" type="car" depart="441.83" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="p2_36" type="car_idm" depart="443.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_37" type="car_idm" depart="445.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="p2_38" type="car" depart="445.17" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="p2_39" type="car_idm" depart="446.50" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="p2_40" type="car" depart="446.67" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <person id="ped2_7" depart="446.67">
        <walk edges="C0D0 C1C0 C2C1 C3C2 B3C3"/>
    </person>
    <vehicle id="p2_43" type="car" depart="450.17" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <person id="ped2_8" depart="453.33">
        <walk edges="C1B1 B1A1 A2A1 left2A2"/>
    </person>
    <vehicle id="p2_46" type="car" depart="455.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="p2_47" type="car" depart="455.33" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="p2_49" type="car_idm" depart="456.67" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_50" type="car" depart="457.83" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="p2_54" type="car" depart="460.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <person id="ped2_9" depart="460.00">
        <walk edges="right1D1 D0D1 C0D0 B0C0"/>
    </person>
    <vehicle id="p2_55" type="car" depart="460.83" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="p2_57" type="truck" depart="461.83" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="p2_59" type="car" depart="464.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="p2_60" type="car" depart="464.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_61" type="car_idm" depart="464.17" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <person id="ped2_10" depart="466.67">
        <walk edges="top3D3 D3D2 D2D1 D1D0 D0C0"/>
    </person>
    <vehicle id="p2_67" type="car" depart="471.50" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="p2_70" type="car_idm" depart="472.50" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <person id="ped2_11" depart="473.33">
        <walk edges="C2C3 B2C2 B2B1 B1A1"/>
    </person>
    <vehicle id="p2_71" type="car" depart="473.83" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="p2_73" type="car" depart="474.50" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="p2_74" type="car" depart="475.17" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="p2_75" type="car" depart="475.67" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="p2_79" type="car" depart="479.50" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <person id="ped2_12" depart="480.00">
        <walk edges="right2D2 D2D3 top3D3"/>
    </person>
    <vehicle id="p2_81" type="car_idm" depart="481.67" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="p2_82" type="truck" depart="482.67" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="p2_83" type="car_idm" depart="483.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_85" type="truck" depart="483.83" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="p2_86" type="car_idm" depart="484.67" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="p2_87" type="car_idm" depart="485.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_88" type="car" depart="485.33" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <person id="ped2_13" depart="486.67">
        <walk edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2A3"/>
    </person>
    <vehicle id="p2_93" type="car" depart="489.33" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="p2_94" type="car" depart="490.67" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_95" type="car" depart="491.17" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <person id="ped2_14" depart="493.33">
        <walk edges="left2A2 A3A2 B3A3 C3B3 top2C3"/>
    </person>
    <vehicle id="p2_102" type="car" depart="498.17" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="p2_103" type="car_idm" depart="498.83" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <person id="ped2_15" depart="500.00">
        <walk edges="top2C3 D3C3 D2D3"/>
    </person>
    <vehicle id="p2_105" type="car_idm" depart="502.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="p2_108" type="car_idm" depart="505.33" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="p2_109" type="car" depart="506.67" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <person id="ped2_16" depart="506.67">
        <walk edges="B3top1 C3B3 C2C3"/>
    </person>
    <vehicle id="p2_110" type="car_idm" depart="507.33" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="p2_114" type="car" depart="513.17" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <person id="ped2_17" depart="513.33">
        <walk edges="C2B2 C3C2 D3C3"/>
    </person>
    <vehicle id="p2_115" type="car" depart="513.50" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="p2_116" type="car" depart="514.83" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="p2_117" type="car" depart="515.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="p2_118" type="car" depart="515.33" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="p2_119" type="car" depart="516.50" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="p2_121" type="car_idm" depart="517.33" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="p2_122" type="car" depart="517.83" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <person id="ped2_18" depart="520.00">
        <walk edges="D0bottom3 C0D0 bottom2C0"/>
    </person>
    <vehicle id="p2_124" type="car" depart="522.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="p2_125" type="car" depart="523.17" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="p2_128" type="car" depart="524.67" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <person id="ped2_19" depart="526.67">
        <walk edges="C2C1 C2C3 C3top2"/>
    </person>
    <vehicle id="p2_131" type="car" depart="531.33" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="p2_132" type="car_idm" depart="531.50" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <person id="ped2_20" depart="533.33">
        <walk edges="top1B3 C3B3 D3C3 D3top3"/>
    </person>
    <vehicle id="p2_135" type="car" depart="534.83" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_136" type="car" depart="535.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="p2_137" type="truck" depart="535.50" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="p2_138" type="car" depart="537.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="p2_139" type="car" depart="537.50" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="p2_140" type="car" depart="538.67" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="p2_141" type="car" depart="539.17" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <person id="ped2_21" depart="540.00">
        <walk edges="right2D2 D1D2 D1right1"/>
    </person>
    <vehicle id="p2_148" type="car_idm" depart="546.17" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0"/>
    </vehicle>
    <person id="ped2_22" depart="546.67">
        <walk edges="A2A3 B2A2 C2B2 C1C2 C0C1"/>
    </person>
    <vehicle id="p2_149" type="car" depart="548.17" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="p2_150" type="car" depart="548.83" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="p2_152" type="car" depart="551.67" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="p2_153" type="car_idm" depart="552.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="p2_154" type="car" depart="552.50" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1A1"/>
    </vehicle>
    <person id="ped2_23" depart="553.33">
        <walk edges="B1C1 B1B0"/>
    </person>
    <vehicle id="p2_156" type="car_idm" depart="554.17" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="p2_157" type="car_idm" depart="554.33" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="p2_158" type="car_idm" depart="554.83" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="p2_160" type="car_idm" depart="555.17" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="p2_163" type="car" depart="557.17" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="p2_164" type="car_idm" depart="557.17" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="p2_165" type="car" depart="557.83" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="p2_168" type="car_idm" depart="559.33" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <person id="ped2_24" depart="560.00">
        <walk edges="A2B2 A2A1"/>
    </person>
    <vehicle id="p2_171" type="car" depart="561.50" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="p2_172" type="car" depart="562.67" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_174" type="car_idm" depart="563.33" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="p2_175" type="car" depart="565.83" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="p2_178" type="car" depart="566.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <person id="ped2_25" depart="566.67">
        <walk edges="C1C2 D2C2 D2D3 D3right3"/>
    </person>
    <vehicle id="p2_179" type="car" depart="567.67" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="p2_180" type="car" depart="567.83" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="p2_185" type="car" depart="570.17" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="p2_186" type="car" depart="571.67" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="p2_187" type="car" depart="572.17" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="p2_188" type="car_idm" depart="573.33" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C1"/>
    </vehicle>
    <person id="ped2_26" depart="573.33">
        <walk edges="left1A1 A2A1 A3A2 B3A3 top1B3"/>
    </person>
    <vehicle id="p2_192" type="car_idm" depart="574.67" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="p2_193" type="car" depart="575.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="p2_198" type="car" depart="577.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="p2_200" type="truck" depart="577.83" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="p2_201" type="car" depart="578.17" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="p2_202" type="car" depart="579.33" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="p2_203" type="car_idm" depart="579.50" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="p2_204" type="car_idm" depart="580.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <person id="ped2_27" depart="580.00">
        <walk edges="C3D3 C2C3 C1C2 C0C1 B0C0 A0B0"/>
    </person>
    <vehicle id="p2_205" type="car_idm" depart="580.17" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="p2_206" type="car_idm" depart="581.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="p2_208" type="car" depart="582.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="p2_209" type="car" depart="583.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="p2_211" type="car" depart="584.67" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="p2_212" type="car" depart="584.67" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="p2_213" type="car" depart="585.17" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="p2_217" type="car_idm" depart="586.17" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <person id="ped2_28" depart="586.67">
        <walk edges="A3top0 A3A2 A2A1 A1A0"/>
    </person>
    <vehicle id="p2_220" type="car" depart="587.67" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="p2_222" type="car_idm" depart="588.33" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_223" type="car" depart="590.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <person id="ped2_29" depart="593.33">
        <walk edges="left1A1 B1A1 B2B1"/>
    </person>
    <vehicle id="p2_230" type="car" depart="595.17" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="p2_231" type="car" depart="596.50" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="p2_232" type="car" depart="597.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="p2_233" type="car" depart="597.17" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="p2_235" type="car_idm" depart="597.33" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="p2_236" type="car" depart="598.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <person id="ped2_30" depart="600.00">
        <walk edges="D2D1 D1C1 C1B1"/>
    </person>
</routes>
