<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,160.00" convBoundary="0.00,0.00,2100.00,160.00" origBoundary="0.00,-160.00,2100.00,0.00" projParameter="!"/>

    <edge id=":d0_0" function="internal">
        <lane id=":d0_0_0" index="0" speed="6.92" length="5.03" shape="296.53,148.80 297.82,148.67 298.98,148.27 300.01,147.61 300.91,146.69"/>
    </edge>
    <edge id=":d0_1" function="internal">
        <lane id=":d0_1_0" index="0" speed="33.33" length="5.39" shape="296.53,152.00 301.93,152.00"/>
        <lane id=":d0_1_1" index="1" speed="33.33" length="5.39" shape="296.53,155.20 301.93,155.20"/>
        <lane id=":d0_1_2" index="2" speed="33.33" length="5.39" shape="296.53,158.40 301.93,158.40"/>
    </edge>
    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" speed="6.92" length="5.03" shape="896.53,148.80 897.82,148.67 898.98,148.27 900.01,147.61 900.91,146.69"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" speed="33.33" length="5.39" shape="896.53,152.00 901.93,152.00"/>
        <lane id=":d1_1_1" index="1" speed="33.33" length="5.39" shape="896.53,155.20 901.93,155.20"/>
        <lane id=":d1_1_2" index="2" speed="33.33" length="5.39" shape="896.53,158.40 901.93,158.40"/>
    </edge>
    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" speed="6.92" length="5.03" shape="599.09,146.69 599.99,147.61 601.02,148.27 602.18,148.67 603.47,148.80"/>
    </edge>
    <edge id=":j0_1" function="internal">
        <lane id=":j0_1_0" index="0" speed="33.33" length="5.39" shape="598.07,152.00 603.47,152.00"/>
        <lane id=":j0_1_1" index="1" speed="33.33" length="5.39" shape="598.07,155.20 603.47,155.20"/>
        <lane id=":j0_1_2" index="2" speed="33.33" length="5.39" shape="598.07,158.40 603.47,158.40"/>
    </edge>
    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" speed="6.92" length="5.03" shape="1199.09,146.69 1199.99,147.61 1201.02,148.27 1202.18,148.67 1203.47,148.80"/>
    </edge>
    <edge id=":j1_1" function="internal">
        <lane id=":j1_1_0" index="0" speed="33.33" length="5.39" shape="1198.07,152.00 1203.47,152.00"/>
        <lane id=":j1_1_1" index="1" speed="33.33" length="5.39" shape="1198.07,155.20 1203.47,155.20"/>
        <lane id=":j1_1_2" index="2" speed="33.33" length="5.39" shape="1198.07,158.40 1203.47,158.40"/>
    </edge>
    <edge id=":main0a-AddedOffRampNode_0" function="internal">
        <lane id=":main0a-AddedOffRampNode_0_0" index="0" speed="33.33" length="8.20" shape="96.00,152.00 98.46,151.50 100.00,150.40 101.54,149.30 104.00,148.80"/>
        <lane id=":main0a-AddedOffRampNode_0_1" index="1" speed="33.33" length="8.20" shape="96.00,152.00 104.00,152.00"/>
        <lane id=":main0a-AddedOffRampNode_0_2" index="2" speed="33.33" length="8.20" shape="96.00,155.20 104.00,155.20"/>
        <lane id=":main0a-AddedOffRampNode_0_3" index="3" speed="33.33" length="8.20" shape="96.00,158.40 104.00,158.40"/>
    </edge>
    <edge id=":main1a-AddedOnRampNode_0" function="internal">
        <lane id=":main1a-AddedOnRampNode_0_0" index="0" speed="33.33" length="0.10" shape="800.00,148.80 800.00,148.80"/>
        <lane id=":main1a-AddedOnRampNode_0_1" index="1" speed="33.33" length="0.10" shape="800.00,152.00 800.00,152.00"/>
        <lane id=":main1a-AddedOnRampNode_0_2" index="2" speed="33.33" length="0.10" shape="800.00,155.20 800.00,155.20"/>
        <lane id=":main1a-AddedOnRampNode_0_3" index="3" speed="33.33" length="0.10" shape="800.00,158.40 800.00,158.40"/>
    </edge>
    <edge id=":mainend-AddedOnRampNode_0" function="internal">
        <lane id=":mainend-AddedOnRampNode_0_0" index="0" speed="33.33" length="8.00" shape="1396.00,152.00 1404.00,152.00"/>
        <lane id=":mainend-AddedOnRampNode_0_1" index="1" speed="33.33" length="8.00" shape="1396.00,155.20 1404.00,155.20"/>
        <lane id=":mainend-AddedOnRampNode_0_2" index="2" speed="33.33" length="8.00" shape="1396.00,158.40 1404.00,158.40"/>
    </edge>

    <edge id="main0a" from="m0" to="main0a-AddedOffRampNode" priority="10">
        <lane id="main0a_0" index="0" speed="33.33" length="96.00" shape="0.00,152.00 96.00,152.00"/>
        <lane id="main0a_1" index="1" speed="33.33" length="96.00" shape="0.00,155.20 96.00,155.20"/>
        <lane id="main0a_2" index="2" speed="33.33" length="96.00" shape="0.00,158.40 96.00,158.40"/>
    </edge>
    <edge id="main0a-AddedOffRampEdge" from="main0a-AddedOffRampNode" to="d0" priority="10">
        <lane id="main0a-AddedOffRampEdge_0" index="0" speed="33.33" length="192.53" shape="104.00,148.80 296.53,148.80"/>
        <lane id="main0a-AddedOffRampEdge_1" index="1" speed="33.33" length="192.53" shape="104.00,152.00 296.53,152.00"/>
        <lane id="main0a-AddedOffRampEdge_2" index="2" speed="33.33" length="192.53" shape="104.00,155.20 296.53,155.20"/>
        <lane id="main0a-AddedOffRampEdge_3" index="3" speed="33.33" length="192.53" shape="104.00,158.40 296.53,158.40"/>
    </edge>
    <edge id="main0b" from="d0" to="j0" priority="10">
        <lane id="main0b_0" index="0" speed="33.33" length="296.15" shape="301.93,152.00 598.07,152.00"/>
        <lane id="main0b_1" index="1" speed="33.33" length="296.15" shape="301.93,155.20 598.07,155.20"/>
        <lane id="main0b_2" index="2" speed="33.33" length="296.15" shape="301.93,158.40 598.07,158.40"/>
    </edge>
    <edge id="main1a" from="main1a-AddedOnRampNode" to="d1" priority="10">
        <lane id="main1a_0" index="0" speed="33.33" length="96.53" shape="800.00,148.80 896.53,148.80"/>
        <lane id="main1a_1" index="1" speed="33.33" length="96.53" shape="800.00,152.00 896.53,152.00"/>
        <lane id="main1a_2" index="2" speed="33.33" length="96.53" shape="800.00,155.20 896.53,155.20"/>
        <lane id="main1a_3" index="3" speed="33.33" length="96.53" shape="800.00,158.40 896.53,158.40"/>
    </edge>
    <edge id="main1a-AddedOnRampEdge" from="j0" to="main1a-AddedOnRampNode" priority="10">
        <lane id="main1a-AddedOnRampEdge_0" index="0" speed="33.33" length="196.53" acceleration="1" shape="603.47,148.80 800.00,148.80"/>
        <lane id="main1a-AddedOnRampEdge_1" index="1" speed="33.33" length="196.53" shape="603.47,152.00 800.00,152.00"/>
        <lane id="main1a-AddedOnRampEdge_2" index="2" speed="33.33" length="196.53" shape="603.47,155.20 800.00,155.20"/>
        <lane id="main1a-AddedOnRampEdge_3" index="3" speed="33.33" length="196.53" shape="603.47,158.40 800.00,158.40"/>
    </edge>
    <edge id="main1b" from="d1" to="j1" priority="10">
        <lane id="main1b_0" index="0" speed="33.33" length="296.15" shape="901.93,152.00 1198.07,152.00"/>
        <lane id="main1b_1" index="1" speed="33.33" length="296.15" shape="901.93,155.20 1198.07,155.20"/>
        <lane id="main1b_2" index="2" speed="33.33" length="296.15" shape="901.93,158.40 1198.07,158.40"/>
    </edge>
    <edge id="mainend" from="mainend-AddedOnRampNode" to="mend" priority="10">
        <lane id="mainend_0" index="0" speed="33.33" length="696.00" shape="1404.00,152.00 2100.00,152.00"/>
        <lane id="mainend_1" index="1" speed="33.33" length="696.00" shape="1404.00,155.20 2100.00,155.20"/>
        <lane id="mainend_2" index="2" speed="33.33" length="696.00" shape="1404.00,158.40 2100.00,158.40"/>
    </edge>
    <edge id="mainend-AddedOnRampEdge" from="j1" to="mainend-AddedOnRampNode" priority="10">
        <lane id="mainend-AddedOnRampEdge_0" index="0" speed="33.33" length="192.53" acceleration="1" shape="1203.47,148.80 1396.00,148.80"/>
        <lane id="mainend-AddedOnRampEdge_1" index="1" speed="33.33" length="192.53" shape="1203.47,152.00 1396.00,152.00"/>
        <lane id="mainend-AddedOnRampEdge_2" index="2" speed="33.33" length="192.53" shape="1203.47,155.20 1396.00,155.20"/>
        <lane id="mainend-AddedOnRampEdge_3" index="3" speed="33.33" length="192.53" shape="1203.47,158.40 1396.00,158.40"/>
    </edge>
    <edge id="off0" from="d0" to="do0" priority="5" shape="300.00,150.40 420.00,0.00">
        <lane id="off0_0" index="0" speed="22.22" length="188.94" shape="300.91,146.69 418.75,-1.00"/>
    </edge>
    <edge id="off1" from="d1" to="do1" priority="5" shape="900.00,150.40 1020.00,0.00">
        <lane id="off1_0" index="0" speed="22.22" length="188.94" shape="900.91,146.69 1018.75,-1.00"/>
    </edge>
    <edge id="on0" from="oi0" to="j0" priority="5" shape="480.00,0.00 600.00,150.40">
        <lane id="on0_0" index="0" speed="22.22" length="188.94" shape="481.25,-1.00 599.09,146.69"/>
    </edge>
    <edge id="on1" from="oi1" to="j1" priority="5" shape="1080.00,0.00 1200.00,150.40">
        <lane id="on1_0" index="0" speed="22.22" length="188.94" shape="1081.25,-1.00 1199.09,146.69"/>
    </edge>

    <junction id="d0" type="priority" x="300.00" y="160.00" incLanes="main0a-AddedOffRampEdge_0 main0a-AddedOffRampEdge_1 main0a-AddedOffRampEdge_2 main0a-AddedOffRampEdge_3" intLanes=":d0_0_0 :d0_1_0 :d0_1_1 :d0_1_2" shape="301.93,160.00 301.93,150.40 301.10,150.10 301.02,149.72 301.17,149.20 301.55,148.52 302.16,147.69 299.66,145.69 298.78,146.53 298.28,146.82 297.74,147.03 297.16,147.16 296.53,147.20 296.53,160.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="d1" type="priority" x="900.00" y="160.00" incLanes="main1a_0 main1a_1 main1a_2 main1a_3" intLanes=":d1_0_0 :d1_1_0 :d1_1_1 :d1_1_2" shape="901.93,160.00 901.93,150.40 901.10,150.10 901.02,149.72 901.17,149.20 901.55,148.52 902.16,147.69 899.66,145.69 898.78,146.53 898.28,146.82 897.74,147.03 897.16,147.16 896.53,147.20 896.53,160.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="do0" type="dead_end" x="420.00" y="0.00" incLanes="off0_0" intLanes="" shape="417.50,-2.00 420.00,0.00"/>
    <junction id="do1" type="dead_end" x="1020.00" y="0.00" incLanes="off1_0" intLanes="" shape="1017.50,-2.00 1020.00,0.00"/>
    <junction id="j0" type="priority" x="600.00" y="160.00" incLanes="on0_0 main0b_0 main0b_1 main0b_2" intLanes=":j0_0_0 :j0_1_0 :j0_1_1 :j0_1_2" shape="603.47,160.00 603.47,147.20 602.26,147.03 601.72,146.82 601.22,146.53 600.76,146.15 600.34,145.69 597.84,147.69 598.83,149.20 598.98,149.72 598.90,150.10 598.60,150.32 598.07,150.40 598.07,160.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="j1" type="priority" x="1200.00" y="160.00" incLanes="on1_0 main1b_0 main1b_1 main1b_2" intLanes=":j1_0_0 :j1_1_0 :j1_1_1 :j1_1_2" shape="1203.47,160.00 1203.47,147.20 1202.26,147.03 1201.72,146.82 1201.22,146.53 1200.76,146.15 1200.34,145.69 1197.84,147.69 1198.83,149.20 1198.98,149.72 1198.90,150.10 1198.60,150.32 1198.07,150.40 1198.07,160.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m0" type="dead_end" x="0.00" y="160.00" incLanes="" intLanes="" shape="0.00,160.00 0.00,150.40"/>
    <junction id="main0a-AddedOffRampNode" type="priority" x="100.00" y="160.00" incLanes="main0a_0 main0a_1 main0a_2" intLanes=":main0a-AddedOffRampNode_0_0 :main0a-AddedOffRampNode_0_1 :main0a-AddedOffRampNode_0_2 :main0a-AddedOffRampNode_0_3" shape="104.00,160.00 104.00,147.20 100.97,148.03 99.03,149.57 97.79,150.16 96.00,150.40 96.00,160.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="main1a-AddedOnRampNode" type="priority" x="800.00" y="160.00" incLanes="main1a-AddedOnRampEdge_0 main1a-AddedOnRampEdge_1 main1a-AddedOnRampEdge_2 main1a-AddedOnRampEdge_3" intLanes=":main1a-AddedOnRampNode_0_0 :main1a-AddedOnRampNode_0_1 :main1a-AddedOnRampNode_0_2 :main1a-AddedOnRampNode_0_3" shape="800.00,160.00 800.00,147.20 800.00,160.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="mainend-AddedOnRampNode" type="priority" x="1400.00" y="160.00" incLanes="mainend-AddedOnRampEdge_0 mainend-AddedOnRampEdge_1 mainend-AddedOnRampEdge_2 mainend-AddedOnRampEdge_3" intLanes=":mainend-AddedOnRampNode_0_0 :mainend-AddedOnRampNode_0_1 :mainend-AddedOnRampNode_0_2" shape="1404.00,160.00 1404.00,150.40 1400.97,149.57 1399.03,148.03 1397.79,147.44 1396.00,147.20 1396.00,160.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="mend" type="dead_end" x="2100.00" y="160.00" incLanes="mainend_0 mainend_1 mainend_2" intLanes="" shape="2100.00,150.40 2100.00,160.00"/>
    <junction id="oi0" type="dead_end" x="480.00" y="0.00" incLanes="" intLanes="" shape="480.00,0.00 482.50,-2.00"/>
    <junction id="oi1" type="dead_end" x="1080.00" y="0.00" incLanes="" intLanes="" shape="1080.00,0.00 1082.50,-2.00"/>

    <connection from="main0a" to="main0a-AddedOffRampEdge" fromLane="0" toLane="0" via=":main0a-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="main0a" to="main0a-AddedOffRampEdge" fromLane="0" toLane="1" via=":main0a-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="main0a" to="main0a-AddedOffRampEdge" fromLane="1" toLane="2" via=":main0a-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="main0a" to="main0a-AddedOffRampEdge" fromLane="2" toLane="3" via=":main0a-AddedOffRampNode_0_3" dir="s" state="M"/>
    <connection from="main0a-AddedOffRampEdge" to="off0" fromLane="0" toLane="0" via=":d0_0_0" dir="r" state="M"/>
    <connection from="main0a-AddedOffRampEdge" to="main0b" fromLane="1" toLane="0" via=":d0_1_0" dir="s" state="M"/>
    <connection from="main0a-AddedOffRampEdge" to="main0b" fromLane="2" toLane="1" via=":d0_1_1" dir="s" state="M"/>
    <connection from="main0a-AddedOffRampEdge" to="main0b" fromLane="3" toLane="2" via=":d0_1_2" dir="s" state="M"/>
    <connection from="main0b" to="main1a-AddedOnRampEdge" fromLane="0" toLane="1" via=":j0_1_0" dir="s" state="M"/>
    <connection from="main0b" to="main1a-AddedOnRampEdge" fromLane="1" toLane="2" via=":j0_1_1" dir="s" state="M"/>
    <connection from="main0b" to="main1a-AddedOnRampEdge" fromLane="2" toLane="3" via=":j0_1_2" dir="s" state="M"/>
    <connection from="main1a" to="off1" fromLane="0" toLane="0" via=":d1_0_0" dir="r" state="M"/>
    <connection from="main1a" to="main1b" fromLane="1" toLane="0" via=":d1_1_0" dir="s" state="M"/>
    <connection from="main1a" to="main1b" fromLane="2" toLane="1" via=":d1_1_1" dir="s" state="M"/>
    <connection from="main1a" to="main1b" fromLane="3" toLane="2" via=":d1_1_2" dir="s" state="M"/>
    <connection from="main1a-AddedOnRampEdge" to="main1a" fromLane="0" toLane="0" via=":main1a-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="main1a-AddedOnRampEdge" to="main1a" fromLane="1" toLane="1" via=":main1a-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="main1a-AddedOnRampEdge" to="main1a" fromLane="2" toLane="2" via=":main1a-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="main1a-AddedOnRampEdge" to="main1a" fromLane="3" toLane="3" via=":main1a-AddedOnRampNode_0_3" dir="s" state="M"/>
    <connection from="main1b" to="mainend-AddedOnRampEdge" fromLane="0" toLane="1" via=":j1_1_0" dir="s" state="M"/>
    <connection from="main1b" to="mainend-AddedOnRampEdge" fromLane="1" toLane="2" via=":j1_1_1" dir="s" state="M"/>
    <connection from="main1b" to="mainend-AddedOnRampEdge" fromLane="2" toLane="3" via=":j1_1_2" dir="s" state="M"/>
    <connection from="mainend-AddedOnRampEdge" to="mainend" fromLane="1" toLane="0" via=":mainend-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="mainend-AddedOnRampEdge" to="mainend" fromLane="2" toLane="1" via=":mainend-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="mainend-AddedOnRampEdge" to="mainend" fromLane="3" toLane="2" via=":mainend-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="on0" to="main1a-AddedOnRampEdge" fromLane="0" toLane="0" via=":j0_0_0" dir="r" state="M"/>
    <connection from="on1" to="mainend-AddedOnRampEdge" fromLane="0" toLane="0" via=":j1_0_0" dir="r" state="M"/>

    <connection from=":d0_0" to="off0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":d0_1" to="main0b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d0_1" to="main0b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":d0_1" to="main0b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":d1_0" to="off1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":d1_1" to="main1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_1" to="main1b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":d1_1" to="main1b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":j0_0" to="main1a-AddedOnRampEdge" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_1" to="main1a-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j0_1" to="main1a-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j0_1" to="main1a-AddedOnRampEdge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":j1_0" to="mainend-AddedOnRampEdge" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j1_1" to="mainend-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j1_1" to="mainend-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j1_1" to="mainend-AddedOnRampEdge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":main0a-AddedOffRampNode_0" to="main0a-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":main0a-AddedOffRampNode_0" to="main0a-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":main0a-AddedOffRampNode_0" to="main0a-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":main0a-AddedOffRampNode_0" to="main0a-AddedOffRampEdge" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":main1a-AddedOnRampNode_0" to="main1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":main1a-AddedOnRampNode_0" to="main1a" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":main1a-AddedOnRampNode_0" to="main1a" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":main1a-AddedOnRampNode_0" to="main1a" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":mainend-AddedOnRampNode_0" to="mainend" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mainend-AddedOnRampNode_0" to="mainend" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":mainend-AddedOnRampNode_0" to="mainend" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
