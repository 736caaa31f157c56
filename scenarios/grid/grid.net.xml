<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,650.00,650.00" origBoundary="0.00,0.00,650.00,650.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="95.20,110.40 94.85,107.95 93.80,106.20 93.60,106.08"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="95.20,110.40 95.20,89.60"/>
        <lane id=":A0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="98.40,110.40 98.40,89.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="98.40,110.40 99.11,105.44"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.60,106.08 92.05,105.15 89.60,104.80"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="99.11,105.44 99.15,105.15 101.40,101.40 105.15,99.15 110.40,98.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="110.40,104.80 107.95,105.15 106.20,106.20 106.08,106.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,104.80 89.60,104.80"/>
        <lane id=":A0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,101.60 89.60,101.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="110.40,101.60 105.44,100.89"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.08,106.40 105.15,107.95 104.80,110.40"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="105.44,100.89 105.15,100.85 101.40,98.60 99.15,94.85 98.40,89.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="104.80,89.60 105.15,92.05 106.20,93.80 106.40,93.92"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="104.80,89.60 104.80,110.40"/>
        <lane id=":A0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="101.60,89.60 101.60,110.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="101.60,89.60 100.89,94.56"/>
    </edge>
    <edge id=":A0_20" function="internal">
        <lane id=":A0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.40,93.92 107.95,94.85 110.40,95.20"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="100.89,94.56 100.85,94.85 98.60,98.60 94.85,100.85 89.60,101.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="89.60,95.20 92.05,94.85 93.80,93.80 93.92,93.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,95.20 110.40,95.20"/>
        <lane id=":A0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,98.40 110.40,98.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="89.60,98.40 94.56,99.11"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.92,93.60 94.85,92.05 95.20,89.60"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="94.56,99.11 94.85,99.15 98.60,101.40 100.85,105.15 101.60,110.40"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="106.40,108.40 93.60,108.40" outlineShape="106.50,110.40 93.50,110.40 93.49,109.18 93.16,108.18 92.60,107.40 91.82,106.84 91.49,106.73 93.60,106.40 106.40,106.40 108.51,106.73 108.18,106.84 107.40,107.40 106.84,108.18 106.51,109.18"/>
    </edge>
    <edge id=":A0_c1" function="crossing" crossingEdges="A0B0 B0A0">
        <lane id=":A0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="108.40,93.60 108.40,106.40" outlineShape="110.40,93.50 110.40,106.50 109.18,106.51 108.18,106.84 107.40,107.40 106.84,108.18 106.73,108.51 106.40,106.40 106.40,93.60 106.73,91.49 106.84,91.82 107.40,92.60 108.18,93.16 109.18,93.49"/>
    </edge>
    <edge id=":A0_c2" function="crossing" crossingEdges="A0bottom0 bottom0A0">
        <lane id=":A0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="93.60,91.60 106.40,91.60" outlineShape="93.50,89.60 106.50,89.60 106.51,90.82 106.84,91.82 107.40,92.60 108.18,93.16 108.51,93.27 106.40,93.60 93.60,93.60 91.49,93.27 91.82,93.16 92.60,92.60 93.16,91.82 93.49,90.82"/>
    </edge>
    <edge id=":A0_c3" function="crossing" crossingEdges="A0left0 left0A0">
        <lane id=":A0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="91.60,106.40 91.60,93.60" outlineShape="89.60,106.50 89.60,93.50 90.82,93.49 91.82,93.16 92.60,92.60 93.16,91.82 93.27,91.49 93.60,93.60 93.60,106.40 93.27,108.51 93.16,108.18 92.60,107.40 91.82,106.84 90.82,106.51"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="89.60,106.40 89.60,108.40 91.60,110.40 93.60,110.40 93.49,109.18 93.16,108.18 92.60,107.40 91.82,106.84 90.82,106.51"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="106.40,110.40 108.40,110.40 110.40,108.40 110.40,106.40 109.18,106.51 108.18,106.84 107.40,107.40 106.84,108.18 106.51,109.18"/>
    </edge>
    <edge id=":A0_w2" function="walkingarea">
        <lane id=":A0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="110.40,93.60 110.40,91.60 108.40,89.60 106.40,89.60 106.51,90.82 106.84,91.82 107.40,92.60 108.18,93.16 109.18,93.49"/>
    </edge>
    <edge id=":A0_w3" function="walkingarea">
        <lane id=":A0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="93.60,89.60 91.60,89.60 89.60,91.60 89.60,93.60 90.82,93.49 91.82,93.16 92.60,92.60 93.16,91.82 93.49,90.82"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="95.20,260.40 94.85,257.95 93.80,256.20 93.60,256.08"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="95.20,260.40 95.20,239.60"/>
        <lane id=":A1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="98.40,260.40 98.40,239.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="98.40,260.40 99.11,255.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.60,256.08 92.05,255.15 89.60,254.80"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="99.11,255.44 99.15,255.15 101.40,251.40 105.15,249.15 110.40,248.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="110.40,254.80 107.95,255.15 106.20,256.20 106.08,256.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,254.80 89.60,254.80"/>
        <lane id=":A1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,251.60 89.60,251.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="110.40,251.60 105.44,250.89"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.08,256.40 105.15,257.95 104.80,260.40"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="105.44,250.89 105.15,250.85 101.40,248.60 99.15,244.85 98.40,239.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="104.80,239.60 105.15,242.05 106.20,243.80 106.40,243.92"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="104.80,239.60 104.80,260.40"/>
        <lane id=":A1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="101.60,239.60 101.60,260.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="101.60,239.60 100.89,244.56"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.40,243.92 107.95,244.85 110.40,245.20"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="100.89,244.56 100.85,244.85 98.60,248.60 94.85,250.85 89.60,251.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="89.60,245.20 92.05,244.85 93.80,243.80 93.92,243.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,245.20 110.40,245.20"/>
        <lane id=":A1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,248.40 110.40,248.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="89.60,248.40 94.56,249.11"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.92,243.60 94.85,242.05 95.20,239.60"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="94.56,249.11 94.85,249.15 98.60,251.40 100.85,255.15 101.60,260.40"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="106.40,258.40 93.60,258.40" outlineShape="106.50,260.40 93.50,260.40 93.49,259.18 93.16,258.18 92.60,257.40 91.82,256.84 91.49,256.73 93.60,256.40 106.40,256.40 108.51,256.73 108.18,256.84 107.40,257.40 106.84,258.18 106.51,259.18"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="108.40,243.60 108.40,256.40" outlineShape="110.40,243.50 110.40,256.40 106.40,260.40 108.40,260.40 110.40,258.40 110.40,256.40 106.40,260.40 106.40,239.60 106.51,240.82 106.84,241.82 107.40,242.60 108.18,243.16 109.18,243.49"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="93.60,241.60 106.40,241.60" outlineShape="93.50,239.60 106.50,239.60 106.51,240.82 106.84,241.82 107.40,242.60 108.18,243.16 108.51,243.27 106.40,243.60 93.60,243.60 91.49,243.27 91.82,243.16 92.60,242.60 93.16,241.82 93.49,240.82"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1left1 left1A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="91.60,256.40 91.60,243.60" outlineShape="89.60,256.40 89.60,243.50 93.60,239.60 91.60,239.60 89.60,241.60 89.60,243.60 93.60,239.60 93.60,260.40 93.49,259.18 93.16,258.18 92.60,257.40 91.82,256.84 90.82,256.51"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="89.60,256.40 89.60,258.40 91.60,260.40 93.60,260.40 93.49,259.18 93.16,258.18 92.60,257.40 91.82,256.84 90.82,256.51"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="106.40,260.40 108.40,260.40 110.40,258.40 110.40,256.40 109.18,256.51 108.18,256.84 107.40,257.40 106.84,258.18 106.51,259.18"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="110.40,243.60 110.40,241.60 108.40,239.60 106.40,239.60 106.51,240.82 106.84,241.82 107.40,242.60 108.18,243.16 109.18,243.49"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="93.60,239.60 91.60,239.60 89.60,241.60 89.60,243.60 90.82,243.49 91.82,243.16 92.60,242.60 93.16,241.82 93.49,240.82"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="95.20,410.40 94.85,407.95 93.80,406.20 93.60,406.08"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="95.20,410.40 95.20,389.60"/>
        <lane id=":A2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="98.40,410.40 98.40,389.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="98.40,410.40 99.11,405.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.60,406.08 92.05,405.15 89.60,404.80"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="99.11,405.44 99.15,405.15 101.40,401.40 105.15,399.15 110.40,398.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="110.40,404.80 107.95,405.15 106.20,406.20 106.08,406.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,404.80 89.60,404.80"/>
        <lane id=":A2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,401.60 89.60,401.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="110.40,401.60 105.44,400.89"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.08,406.40 105.15,407.95 104.80,410.40"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="105.44,400.89 105.15,400.85 101.40,398.60 99.15,394.85 98.40,389.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="104.80,389.60 105.15,392.05 106.20,393.80 106.40,393.92"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="104.80,389.60 104.80,410.40"/>
        <lane id=":A2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="101.60,389.60 101.60,410.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="101.60,389.60 100.89,394.56"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.40,393.92 107.95,394.85 110.40,395.20"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="100.89,394.56 100.85,394.85 98.60,398.60 94.85,400.85 89.60,401.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="89.60,395.20 92.05,394.85 93.80,393.80 93.92,393.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,395.20 110.40,395.20"/>
        <lane id=":A2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,398.40 110.40,398.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="89.60,398.40 94.56,399.11"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.92,393.60 94.85,392.05 95.20,389.60"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="94.56,399.11 94.85,399.15 98.60,401.40 100.85,405.15 101.60,410.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="106.40,408.40 93.60,408.40" outlineShape="106.50,410.40 93.50,410.40 93.49,409.18 93.16,408.18 92.60,407.40 91.82,406.84 91.49,406.73 93.60,406.40 106.40,406.40 108.51,406.73 108.18,406.84 107.40,407.40 106.84,408.18 106.51,409.18"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="108.40,393.60 108.40,406.40" outlineShape="110.40,393.60 110.40,406.40 106.40,410.40 108.40,410.40 110.40,408.40 110.40,406.40 106.40,410.40 106.40,389.60 106.51,390.82 106.84,391.82 107.40,392.60 108.18,393.16 109.18,393.49"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="93.60,391.60 106.40,391.60" outlineShape="93.50,389.60 106.50,389.60 106.51,390.82 106.84,391.82 107.40,392.60 108.18,393.16 108.51,393.27 106.40,393.60 93.60,393.60 91.49,393.27 91.82,393.16 92.60,392.60 93.16,391.82 93.49,390.82"/>
    </edge>
    <edge id=":A2_c3" function="crossing" crossingEdges="A2left2 left2A2">
        <lane id=":A2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="91.60,406.40 91.60,393.60" outlineShape="89.60,406.40 89.60,393.60 93.60,389.60 91.60,389.60 89.60,391.60 89.60,393.60 93.60,389.60 93.60,410.40 93.49,409.18 93.16,408.18 92.60,407.40 91.82,406.84 90.82,406.51"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="89.60,406.40 89.60,408.40 91.60,410.40 93.60,410.40 93.49,409.18 93.16,408.18 92.60,407.40 91.82,406.84 90.82,406.51"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="106.40,410.40 108.40,410.40 110.40,408.40 110.40,406.40 109.18,406.51 108.18,406.84 107.40,407.40 106.84,408.18 106.51,409.18"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="110.40,393.60 110.40,391.60 108.40,389.60 106.40,389.60 106.51,390.82 106.84,391.82 107.40,392.60 108.18,393.16 109.18,393.49"/>
    </edge>
    <edge id=":A2_w3" function="walkingarea">
        <lane id=":A2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="93.60,389.60 91.60,389.60 89.60,391.60 89.60,393.60 90.82,393.49 91.82,393.16 92.60,392.60 93.16,391.82 93.49,390.82"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="95.20,560.40 94.85,557.95 93.80,556.20 93.60,556.08"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="95.20,560.40 95.20,539.60"/>
        <lane id=":A3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="98.40,560.40 98.40,539.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="98.40,560.40 99.11,555.44"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.60,556.08 92.05,555.15 89.60,554.80"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="99.11,555.44 99.15,555.15 101.40,551.40 105.15,549.15 110.40,548.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="110.40,554.80 107.95,555.15 106.20,556.20 106.08,556.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,554.80 89.60,554.80"/>
        <lane id=":A3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,551.60 89.60,551.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="110.40,551.60 105.44,550.89"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.08,556.40 105.15,557.95 104.80,560.40"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="105.44,550.89 105.15,550.85 101.40,548.60 99.15,544.85 98.40,539.60"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="104.80,539.60 105.15,542.05 106.20,543.80 106.40,543.92"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="104.80,539.60 104.80,560.40"/>
        <lane id=":A3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="101.60,539.60 101.60,560.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="101.60,539.60 100.89,544.56"/>
    </edge>
    <edge id=":A3_20" function="internal">
        <lane id=":A3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.40,543.92 107.95,544.85 110.40,545.20"/>
    </edge>
    <edge id=":A3_21" function="internal">
        <lane id=":A3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="100.89,544.56 100.85,544.85 98.60,548.60 94.85,550.85 89.60,551.60"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="89.60,545.20 92.05,544.85 93.80,543.80 93.92,543.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,545.20 110.40,545.20"/>
        <lane id=":A3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,548.40 110.40,548.40"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="89.60,548.40 94.56,549.11"/>
    </edge>
    <edge id=":A3_22" function="internal">
        <lane id=":A3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.92,543.60 94.85,542.05 95.20,539.60"/>
    </edge>
    <edge id=":A3_23" function="internal">
        <lane id=":A3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="94.56,549.11 94.85,549.15 98.60,551.40 100.85,555.15 101.60,560.40"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3top0 top0A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="106.40,558.40 93.60,558.40" outlineShape="106.50,560.40 93.50,560.40 93.49,559.18 93.16,558.18 92.60,557.40 91.82,556.84 91.49,556.73 93.60,556.40 106.40,556.40 108.51,556.73 108.18,556.84 107.40,557.40 106.84,558.18 106.51,559.18"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="108.40,543.60 108.40,556.40" outlineShape="110.40,543.60 110.40,556.40 106.40,560.40 108.40,560.40 110.40,558.40 110.40,556.40 106.40,560.40 106.40,539.60 106.51,540.82 106.84,541.82 107.40,542.60 108.18,543.16 109.18,543.49"/>
    </edge>
    <edge id=":A3_c2" function="crossing" crossingEdges="A3A2 A2A3">
        <lane id=":A3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="93.60,541.60 106.40,541.60" outlineShape="93.50,539.60 106.50,539.60 106.51,540.82 106.84,541.82 107.40,542.60 108.18,543.16 108.51,543.27 106.40,543.60 93.60,543.60 91.49,543.27 91.82,543.16 92.60,542.60 93.16,541.82 93.49,540.82"/>
    </edge>
    <edge id=":A3_c3" function="crossing" crossingEdges="A3left3 left3A3">
        <lane id=":A3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="91.60,556.40 91.60,543.60" outlineShape="89.60,556.40 89.60,543.60 93.60,539.60 91.60,539.60 89.60,541.60 89.60,543.60 93.60,539.60 93.60,560.40 93.49,559.18 93.16,558.18 92.60,557.40 91.82,556.84 90.82,556.51"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="89.60,556.40 89.60,558.40 91.60,560.40 93.60,560.40 93.49,559.18 93.16,558.18 92.60,557.40 91.82,556.84 90.82,556.51"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="106.40,560.40 108.40,560.40 110.40,558.40 110.40,556.40 109.18,556.51 108.18,556.84 107.40,557.40 106.84,558.18 106.51,559.18"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="110.40,543.60 110.40,541.60 108.40,539.60 106.40,539.60 106.51,540.82 106.84,541.82 107.40,542.60 108.18,543.16 109.18,543.49"/>
    </edge>
    <edge id=":A3_w3" function="walkingarea">
        <lane id=":A3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="93.60,539.60 91.60,539.60 89.60,541.60 89.60,543.60 90.82,543.49 91.82,543.16 92.60,542.60 93.16,541.82 93.49,540.82"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="245.20,110.40 244.85,107.95 243.80,106.20 243.60,106.08"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="245.20,110.40 245.20,89.60"/>
        <lane id=":B0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="248.40,110.40 248.40,89.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="248.40,110.40 249.11,105.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="243.60,106.08 242.05,105.15 239.60,104.80"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="249.11,105.44 249.15,105.15 251.40,101.40 255.15,99.15 260.40,98.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="260.40,104.80 257.95,105.15 256.20,106.20 256.08,106.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="260.40,104.80 239.60,104.80"/>
        <lane id=":B0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="260.40,101.60 239.60,101.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="260.40,101.60 255.44,100.89"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="256.08,106.40 255.15,107.95 254.80,110.40"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="255.44,100.89 255.15,100.85 251.40,98.60 249.15,94.85 248.40,89.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="254.80,89.60 255.15,92.05 256.20,93.80 256.40,93.92"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="254.80,89.60 254.80,110.40"/>
        <lane id=":B0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="251.60,89.60 251.60,110.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="251.60,89.60 250.89,94.56"/>
    </edge>
    <edge id=":B0_20" function="internal">
        <lane id=":B0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="256.40,93.92 257.95,94.85 260.40,95.20"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="250.89,94.56 250.85,94.85 248.60,98.60 244.85,100.85 239.60,101.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="239.60,95.20 242.05,94.85 243.80,93.80 243.92,93.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="239.60,95.20 260.40,95.20"/>
        <lane id=":B0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="239.60,98.40 260.40,98.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="239.60,98.40 244.56,99.11"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="243.92,93.60 244.85,92.05 245.20,89.60"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="244.56,99.11 244.85,99.15 248.60,101.40 250.85,105.15 251.60,110.40"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="256.40,108.40 243.60,108.40" outlineShape="256.40,110.40 243.50,110.40 239.60,106.40 239.60,108.40 241.60,110.40 243.60,110.40 239.60,106.40 260.40,106.40 259.18,106.51 258.18,106.84 257.40,107.40 256.84,108.18 256.51,109.18"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="258.40,93.60 258.40,106.40" outlineShape="260.40,93.50 260.40,106.50 259.18,106.51 258.18,106.84 257.40,107.40 256.84,108.18 256.73,108.51 256.40,106.40 256.40,93.60 256.73,91.49 256.84,91.82 257.40,92.60 258.18,93.16 259.18,93.49"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0bottom1 bottom1B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="243.60,91.60 256.40,91.60" outlineShape="243.50,89.60 256.40,89.60 260.40,93.60 260.40,91.60 258.40,89.60 256.40,89.60 260.40,93.60 239.60,93.60 240.82,93.49 241.82,93.16 242.60,92.60 243.16,91.82 243.49,90.82"/>
    </edge>
    <edge id=":B0_c3" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="241.60,106.40 241.60,93.60" outlineShape="239.60,106.50 239.60,93.50 240.82,93.49 241.82,93.16 242.60,92.60 243.16,91.82 243.27,91.49 243.60,93.60 243.60,106.40 243.27,108.51 243.16,108.18 242.60,107.40 241.82,106.84 240.82,106.51"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="239.60,106.40 239.60,108.40 241.60,110.40 243.60,110.40 243.49,109.18 243.16,108.18 242.60,107.40 241.82,106.84 240.82,106.51"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="256.40,110.40 258.40,110.40 260.40,108.40 260.40,106.40 259.18,106.51 258.18,106.84 257.40,107.40 256.84,108.18 256.51,109.18"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="260.40,93.60 260.40,91.60 258.40,89.60 256.40,89.60 256.51,90.82 256.84,91.82 257.40,92.60 258.18,93.16 259.18,93.49"/>
    </edge>
    <edge id=":B0_w3" function="walkingarea">
        <lane id=":B0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="243.60,89.60 241.60,89.60 239.60,91.60 239.60,93.60 240.82,93.49 241.82,93.16 242.60,92.60 243.16,91.82 243.49,90.82"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="245.20,260.40 244.85,257.95 243.80,256.20 243.60,256.08"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="245.20,260.40 245.20,239.60"/>
        <lane id=":B1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="248.40,260.40 248.40,239.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="248.40,260.40 249.11,255.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="243.60,256.08 242.05,255.15 239.60,254.80"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="249.11,255.44 249.15,255.15 251.40,251.40 255.15,249.15 260.40,248.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="260.40,254.80 257.95,255.15 256.20,256.20 256.08,256.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="260.40,254.80 239.60,254.80"/>
        <lane id=":B1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="260.40,251.60 239.60,251.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="260.40,251.60 255.44,250.89"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="256.08,256.40 255.15,257.95 254.80,260.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="255.44,250.89 255.15,250.85 251.40,248.60 249.15,244.85 248.40,239.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="254.80,239.60 255.15,242.05 256.20,243.80 256.40,243.92"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="254.80,239.60 254.80,260.40"/>
        <lane id=":B1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="251.60,239.60 251.60,260.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="251.60,239.60 250.89,244.56"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="256.40,243.92 257.95,244.85 260.40,245.20"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="250.89,244.56 250.85,244.85 248.60,248.60 244.85,250.85 239.60,251.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="239.60,245.20 242.05,244.85 243.80,243.80 243.92,243.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="239.60,245.20 260.40,245.20"/>
        <lane id=":B1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="239.60,248.40 260.40,248.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="239.60,248.40 244.56,249.11"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="243.92,243.60 244.85,242.05 245.20,239.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="244.56,249.11 244.85,249.15 248.60,251.40 250.85,255.15 251.60,260.40"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="256.40,258.40 243.60,258.40" outlineShape="256.40,260.40 243.50,260.40 239.60,256.40 239.60,258.40 241.60,260.40 243.60,260.40 239.60,256.40 260.40,256.40 259.18,256.51 258.18,256.84 257.40,257.40 256.84,258.18 256.51,259.18"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="258.40,243.60 258.40,256.40" outlineShape="260.40,243.50 260.40,256.40 256.40,260.40 258.40,260.40 260.40,258.40 260.40,256.40 256.40,260.40 256.40,239.60 256.51,240.82 256.84,241.82 257.40,242.60 258.18,243.16 259.18,243.49"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="243.60,241.60 256.40,241.60" outlineShape="243.50,239.60 256.40,239.60 260.40,243.60 260.40,241.60 258.40,239.60 256.40,239.60 260.40,243.60 239.60,243.60 240.82,243.49 241.82,243.16 242.60,242.60 243.16,241.82 243.49,240.82"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="241.60,256.40 241.60,243.60" outlineShape="239.60,256.40 239.60,243.50 243.60,239.60 241.60,239.60 239.60,241.60 239.60,243.60 243.60,239.60 243.60,260.40 243.49,259.18 243.16,258.18 242.60,257.40 241.82,256.84 240.82,256.51"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="239.60,256.40 239.60,258.40 241.60,260.40 243.60,260.40 243.49,259.18 243.16,258.18 242.60,257.40 241.82,256.84 240.82,256.51"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="256.40,260.40 258.40,260.40 260.40,258.40 260.40,256.40 259.18,256.51 258.18,256.84 257.40,257.40 256.84,258.18 256.51,259.18"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="260.40,243.60 260.40,241.60 258.40,239.60 256.40,239.60 256.51,240.82 256.84,241.82 257.40,242.60 258.18,243.16 259.18,243.49"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="243.60,239.60 241.60,239.60 239.60,241.60 239.60,243.60 240.82,243.49 241.82,243.16 242.60,242.60 243.16,241.82 243.49,240.82"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="245.20,410.40 244.85,407.95 243.80,406.20 243.60,406.08"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="245.20,410.40 245.20,389.60"/>
        <lane id=":B2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="248.40,410.40 248.40,389.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="248.40,410.40 249.11,405.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="243.60,406.08 242.05,405.15 239.60,404.80"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="249.11,405.44 249.15,405.15 251.40,401.40 255.15,399.15 260.40,398.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="260.40,404.80 257.95,405.15 256.20,406.20 256.08,406.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="260.40,404.80 239.60,404.80"/>
        <lane id=":B2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="260.40,401.60 239.60,401.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="260.40,401.60 255.44,400.89"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="256.08,406.40 255.15,407.95 254.80,410.40"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="255.44,400.89 255.15,400.85 251.40,398.60 249.15,394.85 248.40,389.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="254.80,389.60 255.15,392.05 256.20,393.80 256.40,393.92"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="254.80,389.60 254.80,410.40"/>
        <lane id=":B2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="251.60,389.60 251.60,410.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="251.60,389.60 250.89,394.56"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="256.40,393.92 257.95,394.85 260.40,395.20"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="250.89,394.56 250.85,394.85 248.60,398.60 244.85,400.85 239.60,401.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="239.60,395.20 242.05,394.85 243.80,393.80 243.92,393.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="239.60,395.20 260.40,395.20"/>
        <lane id=":B2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="239.60,398.40 260.40,398.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="239.60,398.40 244.56,399.11"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="243.92,393.60 244.85,392.05 245.20,389.60"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="244.56,399.11 244.85,399.15 248.60,401.40 250.85,405.15 251.60,410.40"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="256.40,408.40 243.60,408.40" outlineShape="256.40,410.40 243.50,410.40 239.60,406.40 239.60,408.40 241.60,410.40 243.60,410.40 239.60,406.40 260.40,406.40 259.18,406.51 258.18,406.84 257.40,407.40 256.84,408.18 256.51,409.18"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="258.40,393.60 258.40,406.40" outlineShape="260.40,393.60 260.40,406.40 256.40,410.40 258.40,410.40 260.40,408.40 260.40,406.40 256.40,410.40 256.40,389.60 256.51,390.82 256.84,391.82 257.40,392.60 258.18,393.16 259.18,393.49"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="243.60,391.60 256.40,391.60" outlineShape="243.50,389.60 256.40,389.60 260.40,393.60 260.40,391.60 258.40,389.60 256.40,389.60 260.40,393.60 239.60,393.60 240.82,393.49 241.82,393.16 242.60,392.60 243.16,391.82 243.49,390.82"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="241.60,406.40 241.60,393.60" outlineShape="239.60,406.40 239.60,393.60 243.60,389.60 241.60,389.60 239.60,391.60 239.60,393.60 243.60,389.60 243.60,410.40 243.49,409.18 243.16,408.18 242.60,407.40 241.82,406.84 240.82,406.51"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="239.60,406.40 239.60,408.40 241.60,410.40 243.60,410.40 243.49,409.18 243.16,408.18 242.60,407.40 241.82,406.84 240.82,406.51"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="256.40,410.40 258.40,410.40 260.40,408.40 260.40,406.40 259.18,406.51 258.18,406.84 257.40,407.40 256.84,408.18 256.51,409.18"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="260.40,393.60 260.40,391.60 258.40,389.60 256.40,389.60 256.51,390.82 256.84,391.82 257.40,392.60 258.18,393.16 259.18,393.49"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="243.60,389.60 241.60,389.60 239.60,391.60 239.60,393.60 240.82,393.49 241.82,393.16 242.60,392.60 243.16,391.82 243.49,390.82"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="245.20,560.40 244.85,557.95 243.80,556.20 243.60,556.08"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="245.20,560.40 245.20,539.60"/>
        <lane id=":B3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="248.40,560.40 248.40,539.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="248.40,560.40 249.11,555.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="243.60,556.08 242.05,555.15 239.60,554.80"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="249.11,555.44 249.15,555.15 251.40,551.40 255.15,549.15 260.40,548.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="260.40,554.80 257.95,555.15 256.20,556.20 256.08,556.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="260.40,554.80 239.60,554.80"/>
        <lane id=":B3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="260.40,551.60 239.60,551.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="260.40,551.60 255.44,550.89"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="256.08,556.40 255.15,557.95 254.80,560.40"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="255.44,550.89 255.15,550.85 251.40,548.60 249.15,544.85 248.40,539.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="254.80,539.60 255.15,542.05 256.20,543.80 256.40,543.92"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="254.80,539.60 254.80,560.40"/>
        <lane id=":B3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="251.60,539.60 251.60,560.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="251.60,539.60 250.89,544.56"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="256.40,543.92 257.95,544.85 260.40,545.20"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="250.89,544.56 250.85,544.85 248.60,548.60 244.85,550.85 239.60,551.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="239.60,545.20 242.05,544.85 243.80,543.80 243.92,543.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="239.60,545.20 260.40,545.20"/>
        <lane id=":B3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="239.60,548.40 260.40,548.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="239.60,548.40 244.56,549.11"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="243.92,543.60 244.85,542.05 245.20,539.60"/>
    </edge>
    <edge id=":B3_23" function="internal">
        <lane id=":B3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="244.56,549.11 244.85,549.15 248.60,551.40 250.85,555.15 251.60,560.40"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3top1 top1B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="256.40,558.40 243.60,558.40" outlineShape="256.40,560.40 243.50,560.40 239.60,556.40 239.60,558.40 241.60,560.40 243.60,560.40 239.60,556.40 260.40,556.40 259.18,556.51 258.18,556.84 257.40,557.40 256.84,558.18 256.51,559.18"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="258.40,543.60 258.40,556.40" outlineShape="260.40,543.60 260.40,556.40 256.40,560.40 258.40,560.40 260.40,558.40 260.40,556.40 256.40,560.40 256.40,539.60 256.51,540.82 256.84,541.82 257.40,542.60 258.18,543.16 259.18,543.49"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="243.60,541.60 256.40,541.60" outlineShape="243.50,539.60 256.40,539.60 260.40,543.60 260.40,541.60 258.40,539.60 256.40,539.60 260.40,543.60 239.60,543.60 240.82,543.49 241.82,543.16 242.60,542.60 243.16,541.82 243.49,540.82"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="241.60,556.40 241.60,543.60" outlineShape="239.60,556.40 239.60,543.60 243.60,539.60 241.60,539.60 239.60,541.60 239.60,543.60 243.60,539.60 243.60,560.40 243.49,559.18 243.16,558.18 242.60,557.40 241.82,556.84 240.82,556.51"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="239.60,556.40 239.60,558.40 241.60,560.40 243.60,560.40 243.49,559.18 243.16,558.18 242.60,557.40 241.82,556.84 240.82,556.51"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="256.40,560.40 258.40,560.40 260.40,558.40 260.40,556.40 259.18,556.51 258.18,556.84 257.40,557.40 256.84,558.18 256.51,559.18"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="260.40,543.60 260.40,541.60 258.40,539.60 256.40,539.60 256.51,540.82 256.84,541.82 257.40,542.60 258.18,543.16 259.18,543.49"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="243.60,539.60 241.60,539.60 239.60,541.60 239.60,543.60 240.82,543.49 241.82,543.16 242.60,542.60 243.16,541.82 243.49,540.82"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="395.20,110.40 394.85,107.95 393.80,106.20 393.60,106.08"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="395.20,110.40 395.20,89.60"/>
        <lane id=":C0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="398.40,110.40 398.40,89.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="398.40,110.40 399.11,105.44"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="393.60,106.08 392.05,105.15 389.60,104.80"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="399.11,105.44 399.15,105.15 401.40,101.40 405.15,99.15 410.40,98.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="410.40,104.80 407.95,105.15 406.20,106.20 406.08,106.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="410.40,104.80 389.60,104.80"/>
        <lane id=":C0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="410.40,101.60 389.60,101.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="410.40,101.60 405.44,100.89"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="406.08,106.40 405.15,107.95 404.80,110.40"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="405.44,100.89 405.15,100.85 401.40,98.60 399.15,94.85 398.40,89.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="404.80,89.60 405.15,92.05 406.20,93.80 406.40,93.92"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="404.80,89.60 404.80,110.40"/>
        <lane id=":C0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="401.60,89.60 401.60,110.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="401.60,89.60 400.89,94.56"/>
    </edge>
    <edge id=":C0_20" function="internal">
        <lane id=":C0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="406.40,93.92 407.95,94.85 410.40,95.20"/>
    </edge>
    <edge id=":C0_21" function="internal">
        <lane id=":C0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="400.89,94.56 400.85,94.85 398.60,98.60 394.85,100.85 389.60,101.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="389.60,95.20 392.05,94.85 393.80,93.80 393.92,93.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="389.60,95.20 410.40,95.20"/>
        <lane id=":C0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="389.60,98.40 410.40,98.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="389.60,98.40 394.56,99.11"/>
    </edge>
    <edge id=":C0_22" function="internal">
        <lane id=":C0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="393.92,93.60 394.85,92.05 395.20,89.60"/>
    </edge>
    <edge id=":C0_23" function="internal">
        <lane id=":C0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="394.56,99.11 394.85,99.15 398.60,101.40 400.85,105.15 401.60,110.40"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="406.40,108.40 393.60,108.40" outlineShape="406.40,110.40 393.60,110.40 389.60,106.40 389.60,108.40 391.60,110.40 393.60,110.40 389.60,106.40 410.40,106.40 409.18,106.51 408.18,106.84 407.40,107.40 406.84,108.18 406.51,109.18"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="408.40,93.60 408.40,106.40" outlineShape="410.40,93.50 410.40,106.50 409.18,106.51 408.18,106.84 407.40,107.40 406.84,108.18 406.73,108.51 406.40,106.40 406.40,93.60 406.73,91.49 406.84,91.82 407.40,92.60 408.18,93.16 409.18,93.49"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0bottom2 bottom2C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="393.60,91.60 406.40,91.60" outlineShape="393.60,89.60 406.40,89.60 410.40,93.60 410.40,91.60 408.40,89.60 406.40,89.60 410.40,93.60 389.60,93.60 390.82,93.49 391.82,93.16 392.60,92.60 393.16,91.82 393.49,90.82"/>
    </edge>
    <edge id=":C0_c3" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391.60,106.40 391.60,93.60" outlineShape="389.60,106.50 389.60,93.50 390.82,93.49 391.82,93.16 392.60,92.60 393.16,91.82 393.27,91.49 393.60,93.60 393.60,106.40 393.27,108.51 393.16,108.18 392.60,107.40 391.82,106.84 390.82,106.51"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="389.60,106.40 389.60,108.40 391.60,110.40 393.60,110.40 393.49,109.18 393.16,108.18 392.60,107.40 391.82,106.84 390.82,106.51"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="406.40,110.40 408.40,110.40 410.40,108.40 410.40,106.40 409.18,106.51 408.18,106.84 407.40,107.40 406.84,108.18 406.51,109.18"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="410.40,93.60 410.40,91.60 408.40,89.60 406.40,89.60 406.51,90.82 406.84,91.82 407.40,92.60 408.18,93.16 409.18,93.49"/>
    </edge>
    <edge id=":C0_w3" function="walkingarea">
        <lane id=":C0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="393.60,89.60 391.60,89.60 389.60,91.60 389.60,93.60 390.82,93.49 391.82,93.16 392.60,92.60 393.16,91.82 393.49,90.82"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="395.20,260.40 394.85,257.95 393.80,256.20 393.60,256.08"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="395.20,260.40 395.20,239.60"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="398.40,260.40 398.40,239.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="398.40,260.40 399.11,255.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="393.60,256.08 392.05,255.15 389.60,254.80"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="399.11,255.44 399.15,255.15 401.40,251.40 405.15,249.15 410.40,248.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="410.40,254.80 407.95,255.15 406.20,256.20 406.08,256.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="410.40,254.80 389.60,254.80"/>
        <lane id=":C1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="410.40,251.60 389.60,251.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="410.40,251.60 405.44,250.89"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="406.08,256.40 405.15,257.95 404.80,260.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="405.44,250.89 405.15,250.85 401.40,248.60 399.15,244.85 398.40,239.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="404.80,239.60 405.15,242.05 406.20,243.80 406.40,243.92"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="404.80,239.60 404.80,260.40"/>
        <lane id=":C1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="401.60,239.60 401.60,260.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="401.60,239.60 400.89,244.56"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="406.40,243.92 407.95,244.85 410.40,245.20"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="400.89,244.56 400.85,244.85 398.60,248.60 394.85,250.85 389.60,251.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="389.60,245.20 392.05,244.85 393.80,243.80 393.92,243.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="389.60,245.20 410.40,245.20"/>
        <lane id=":C1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="389.60,248.40 410.40,248.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="389.60,248.40 394.56,249.11"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="393.92,243.60 394.85,242.05 395.20,239.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="394.56,249.11 394.85,249.15 398.60,251.40 400.85,255.15 401.60,260.40"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="406.40,258.40 393.60,258.40" outlineShape="406.40,260.40 393.60,260.40 389.60,256.40 389.60,258.40 391.60,260.40 393.60,260.40 389.60,256.40 410.40,256.40 409.18,256.51 408.18,256.84 407.40,257.40 406.84,258.18 406.51,259.18"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="408.40,243.60 408.40,256.40" outlineShape="410.40,243.50 410.40,256.40 406.40,260.40 408.40,260.40 410.40,258.40 410.40,256.40 406.40,260.40 406.40,239.60 406.51,240.82 406.84,241.82 407.40,242.60 408.18,243.16 409.18,243.49"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="393.60,241.60 406.40,241.60" outlineShape="393.60,239.60 406.40,239.60 410.40,243.60 410.40,241.60 408.40,239.60 406.40,239.60 410.40,243.60 389.60,243.60 390.82,243.49 391.82,243.16 392.60,242.60 393.16,241.82 393.49,240.82"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391.60,256.40 391.60,243.60" outlineShape="389.60,256.40 389.60,243.50 393.60,239.60 391.60,239.60 389.60,241.60 389.60,243.60 393.60,239.60 393.60,260.40 393.49,259.18 393.16,258.18 392.60,257.40 391.82,256.84 390.82,256.51"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="389.60,256.40 389.60,258.40 391.60,260.40 393.60,260.40 393.49,259.18 393.16,258.18 392.60,257.40 391.82,256.84 390.82,256.51"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="406.40,260.40 408.40,260.40 410.40,258.40 410.40,256.40 409.18,256.51 408.18,256.84 407.40,257.40 406.84,258.18 406.51,259.18"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="410.40,243.60 410.40,241.60 408.40,239.60 406.40,239.60 406.51,240.82 406.84,241.82 407.40,242.60 408.18,243.16 409.18,243.49"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="393.60,239.60 391.60,239.60 389.60,241.60 389.60,243.60 390.82,243.49 391.82,243.16 392.60,242.60 393.16,241.82 393.49,240.82"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="395.20,410.40 394.85,407.95 393.80,406.20 393.60,406.08"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="395.20,410.40 395.20,389.60"/>
        <lane id=":C2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="398.40,410.40 398.40,389.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="393.60,406.08 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="410.40,404.80 407.95,405.15 406.20,406.20 406.08,406.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":C2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="410.40,401.60 405.44,400.89"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="406.08,406.40 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="405.44,400.89 405.15,400.85 401.40,398.60 399.15,394.85 398.40,389.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="404.80,389.60 405.15,392.05 406.20,393.80 406.40,393.92"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="404.80,389.60 404.80,410.40"/>
        <lane id=":C2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="401.60,389.60 401.60,410.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="401.60,389.60 400.89,394.56"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="406.40,393.92 407.95,394.85 410.40,395.20"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="400.89,394.56 400.85,394.85 398.60,398.60 394.85,400.85 389.60,401.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="389.60,395.20 392.05,394.85 393.80,393.80 393.92,393.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="389.60,395.20 410.40,395.20"/>
        <lane id=":C2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="389.60,398.40 410.40,398.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="389.60,398.40 394.56,399.11"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="393.92,393.60 394.85,392.05 395.20,389.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="394.56,399.11 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="406.40,408.40 393.60,408.40" outlineShape="406.40,410.40 393.60,410.40 389.60,406.40 389.60,408.40 391.60,410.40 393.60,410.40 389.60,406.40 410.40,406.40 409.18,406.51 408.18,406.84 407.40,407.40 406.84,408.18 406.51,409.18"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="408.40,393.60 408.40,406.40" outlineShape="410.40,393.60 410.40,406.40 406.40,410.40 408.40,410.40 410.40,408.40 410.40,406.40 406.40,410.40 406.40,389.60 406.51,390.82 406.84,391.82 407.40,392.60 408.18,393.16 409.18,393.49"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="393.60,391.60 406.40,391.60" outlineShape="393.60,389.60 406.40,389.60 410.40,393.60 410.40,391.60 408.40,389.60 406.40,389.60 410.40,393.60 389.60,393.60 390.82,393.49 391.82,393.16 392.60,392.60 393.16,391.82 393.49,390.82"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391.60,406.40 391.60,393.60" outlineShape="389.60,406.40 389.60,393.60 393.60,389.60 391.60,389.60 389.60,391.60 389.60,393.60 393.60,389.60 393.60,410.40 393.49,409.18 393.16,408.18 392.60,407.40 391.82,406.84 390.82,406.51"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="389.60,406.40 389.60,408.40 391.60,410.40 393.60,410.40 393.49,409.18 393.16,408.18 392.60,407.40 391.82,406.84 390.82,406.51"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="406.40,410.40 408.40,410.40 410.40,408.40 410.40,406.40 409.18,406.51 408.18,406.84 407.40,407.40 406.84,408.18 406.51,409.18"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="410.40,393.60 410.40,391.60 408.40,389.60 406.40,389.60 406.51,390.82 406.84,391.82 407.40,392.60 408.18,393.16 409.18,393.49"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="393.60,389.60 391.60,389.60 389.60,391.60 389.60,393.60 390.82,393.49 391.82,393.16 392.60,392.60 393.16,391.82 393.49,390.82"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="395.20,560.40 394.85,557.95 393.80,556.20 393.60,556.08"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="395.20,560.40 395.20,539.60"/>
        <lane id=":C3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="398.40,560.40 398.40,539.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="398.40,560.40 399.11,555.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="393.60,556.08 392.05,555.15 389.60,554.80"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="399.11,555.44 399.15,555.15 401.40,551.40 405.15,549.15 410.40,548.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="410.40,554.80 407.95,555.15 406.20,556.20 406.08,556.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="410.40,554.80 389.60,554.80"/>
        <lane id=":C3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="410.40,551.60 389.60,551.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="410.40,551.60 405.44,550.89"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="406.08,556.40 405.15,557.95 404.80,560.40"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="405.44,550.89 405.15,550.85 401.40,548.60 399.15,544.85 398.40,539.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="404.80,539.60 405.15,542.05 406.20,543.80 406.40,543.92"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="404.80,539.60 404.80,560.40"/>
        <lane id=":C3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="401.60,539.60 401.60,560.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="401.60,539.60 400.89,544.56"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="406.40,543.92 407.95,544.85 410.40,545.20"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="400.89,544.56 400.85,544.85 398.60,548.60 394.85,550.85 389.60,551.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="389.60,545.20 392.05,544.85 393.80,543.80 393.92,543.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="389.60,545.20 410.40,545.20"/>
        <lane id=":C3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="389.60,548.40 410.40,548.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="389.60,548.40 394.56,549.11"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="393.92,543.60 394.85,542.05 395.20,539.60"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="394.56,549.11 394.85,549.15 398.60,551.40 400.85,555.15 401.60,560.40"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3top2 top2C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="406.40,558.40 393.60,558.40" outlineShape="406.40,560.40 393.60,560.40 389.60,556.40 389.60,558.40 391.60,560.40 393.60,560.40 389.60,556.40 410.40,556.40 409.18,556.51 408.18,556.84 407.40,557.40 406.84,558.18 406.51,559.18"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="408.40,543.60 408.40,556.40" outlineShape="410.40,543.60 410.40,556.40 406.40,560.40 408.40,560.40 410.40,558.40 410.40,556.40 406.40,560.40 406.40,539.60 406.51,540.82 406.84,541.82 407.40,542.60 408.18,543.16 409.18,543.49"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="393.60,541.60 406.40,541.60" outlineShape="393.60,539.60 406.40,539.60 410.40,543.60 410.40,541.60 408.40,539.60 406.40,539.60 410.40,543.60 389.60,543.60 390.82,543.49 391.82,543.16 392.60,542.60 393.16,541.82 393.49,540.82"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391.60,556.40 391.60,543.60" outlineShape="389.60,556.40 389.60,543.60 393.60,539.60 391.60,539.60 389.60,541.60 389.60,543.60 393.60,539.60 393.60,560.40 393.49,559.18 393.16,558.18 392.60,557.40 391.82,556.84 390.82,556.51"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="389.60,556.40 389.60,558.40 391.60,560.40 393.60,560.40 393.49,559.18 393.16,558.18 392.60,557.40 391.82,556.84 390.82,556.51"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="406.40,560.40 408.40,560.40 410.40,558.40 410.40,556.40 409.18,556.51 408.18,556.84 407.40,557.40 406.84,558.18 406.51,559.18"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="410.40,543.60 410.40,541.60 408.40,539.60 406.40,539.60 406.51,540.82 406.84,541.82 407.40,542.60 408.18,543.16 409.18,543.49"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="393.60,539.60 391.60,539.60 389.60,541.60 389.60,543.60 390.82,543.49 391.82,543.16 392.60,542.60 393.16,541.82 393.49,540.82"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="545.20,110.40 544.85,107.95 543.80,106.20 543.60,106.08"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="545.20,110.40 545.20,89.60"/>
        <lane id=":D0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="548.40,110.40 548.40,89.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="548.40,110.40 549.11,105.44"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="543.60,106.08 542.05,105.15 539.60,104.80"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="549.11,105.44 549.15,105.15 551.40,101.40 555.15,99.15 560.40,98.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="560.40,104.80 557.95,105.15 556.20,106.20 556.08,106.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="560.40,104.80 539.60,104.80"/>
        <lane id=":D0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="560.40,101.60 539.60,101.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="560.40,101.60 555.44,100.89"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="556.08,106.40 555.15,107.95 554.80,110.40"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="555.44,100.89 555.15,100.85 551.40,98.60 549.15,94.85 548.40,89.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="554.80,89.60 555.15,92.05 556.20,93.80 556.40,93.92"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="554.80,89.60 554.80,110.40"/>
        <lane id=":D0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="551.60,89.60 551.60,110.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="551.60,89.60 550.89,94.56"/>
    </edge>
    <edge id=":D0_20" function="internal">
        <lane id=":D0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="556.40,93.92 557.95,94.85 560.40,95.20"/>
    </edge>
    <edge id=":D0_21" function="internal">
        <lane id=":D0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="550.89,94.56 550.85,94.85 548.60,98.60 544.85,100.85 539.60,101.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="539.60,95.20 542.05,94.85 543.80,93.80 543.92,93.60"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="539.60,95.20 560.40,95.20"/>
        <lane id=":D0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="539.60,98.40 560.40,98.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="539.60,98.40 544.56,99.11"/>
    </edge>
    <edge id=":D0_22" function="internal">
        <lane id=":D0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="543.92,93.60 544.85,92.05 545.20,89.60"/>
    </edge>
    <edge id=":D0_23" function="internal">
        <lane id=":D0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="544.56,99.11 544.85,99.15 548.60,101.40 550.85,105.15 551.60,110.40"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="556.40,108.40 543.60,108.40" outlineShape="556.40,110.40 543.60,110.40 539.60,106.40 539.60,108.40 541.60,110.40 543.60,110.40 539.60,106.40 560.40,106.40 559.18,106.51 558.18,106.84 557.40,107.40 556.84,108.18 556.51,109.18"/>
    </edge>
    <edge id=":D0_c1" function="crossing" crossingEdges="D0right0 right0D0">
        <lane id=":D0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="558.40,93.60 558.40,106.40" outlineShape="560.40,93.50 560.40,106.50 559.18,106.51 558.18,106.84 557.40,107.40 556.84,108.18 556.73,108.51 556.40,106.40 556.40,93.60 556.73,91.49 556.84,91.82 557.40,92.60 558.18,93.16 559.18,93.49"/>
    </edge>
    <edge id=":D0_c2" function="crossing" crossingEdges="D0bottom3 bottom3D0">
        <lane id=":D0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="543.60,91.60 556.40,91.60" outlineShape="543.60,89.60 556.40,89.60 560.40,93.60 560.40,91.60 558.40,89.60 556.40,89.60 560.40,93.60 539.60,93.60 540.82,93.49 541.82,93.16 542.60,92.60 543.16,91.82 543.49,90.82"/>
    </edge>
    <edge id=":D0_c3" function="crossing" crossingEdges="D0C0 C0D0">
        <lane id=":D0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="541.60,106.40 541.60,93.60" outlineShape="539.60,106.50 539.60,93.50 540.82,93.49 541.82,93.16 542.60,92.60 543.16,91.82 543.27,91.49 543.60,93.60 543.60,106.40 543.27,108.51 543.16,108.18 542.60,107.40 541.82,106.84 540.82,106.51"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="539.60,106.40 539.60,108.40 541.60,110.40 543.60,110.40 543.49,109.18 543.16,108.18 542.60,107.40 541.82,106.84 540.82,106.51"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="556.40,110.40 558.40,110.40 560.40,108.40 560.40,106.40 559.18,106.51 558.18,106.84 557.40,107.40 556.84,108.18 556.51,109.18"/>
    </edge>
    <edge id=":D0_w2" function="walkingarea">
        <lane id=":D0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="560.40,93.60 560.40,91.60 558.40,89.60 556.40,89.60 556.51,90.82 556.84,91.82 557.40,92.60 558.18,93.16 559.18,93.49"/>
    </edge>
    <edge id=":D0_w3" function="walkingarea">
        <lane id=":D0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="543.60,89.60 541.60,89.60 539.60,91.60 539.60,93.60 540.82,93.49 541.82,93.16 542.60,92.60 543.16,91.82 543.49,90.82"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="545.20,260.40 544.85,257.95 543.80,256.20 543.60,256.08"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="545.20,260.40 545.20,239.60"/>
        <lane id=":D1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="548.40,260.40 548.40,239.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="548.40,260.40 549.11,255.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="543.60,256.08 542.05,255.15 539.60,254.80"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="549.11,255.44 549.15,255.15 551.40,251.40 555.15,249.15 560.40,248.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="560.40,254.80 557.95,255.15 556.20,256.20 556.08,256.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="560.40,254.80 539.60,254.80"/>
        <lane id=":D1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="560.40,251.60 539.60,251.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="560.40,251.60 555.44,250.89"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="556.08,256.40 555.15,257.95 554.80,260.40"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="555.44,250.89 555.15,250.85 551.40,248.60 549.15,244.85 548.40,239.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="554.80,239.60 555.15,242.05 556.20,243.80 556.40,243.92"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="554.80,239.60 554.80,260.40"/>
        <lane id=":D1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="551.60,239.60 551.60,260.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="551.60,239.60 550.89,244.56"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="556.40,243.92 557.95,244.85 560.40,245.20"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="550.89,244.56 550.85,244.85 548.60,248.60 544.85,250.85 539.60,251.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="539.60,245.20 542.05,244.85 543.80,243.80 543.92,243.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="539.60,245.20 560.40,245.20"/>
        <lane id=":D1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="539.60,248.40 560.40,248.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="539.60,248.40 544.56,249.11"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="543.92,243.60 544.85,242.05 545.20,239.60"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="544.56,249.11 544.85,249.15 548.60,251.40 550.85,255.15 551.60,260.40"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="556.40,258.40 543.60,258.40" outlineShape="556.40,260.40 543.60,260.40 539.60,256.40 539.60,258.40 541.60,260.40 543.60,260.40 539.60,256.40 560.40,256.40 559.18,256.51 558.18,256.84 557.40,257.40 556.84,258.18 556.51,259.18"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1right1 right1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="558.40,243.60 558.40,256.40" outlineShape="560.40,243.50 560.40,256.40 556.40,260.40 558.40,260.40 560.40,258.40 560.40,256.40 556.40,260.40 556.40,239.60 556.51,240.82 556.84,241.82 557.40,242.60 558.18,243.16 559.18,243.49"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="543.60,241.60 556.40,241.60" outlineShape="543.60,239.60 556.40,239.60 560.40,243.60 560.40,241.60 558.40,239.60 556.40,239.60 560.40,243.60 539.60,243.60 540.82,243.49 541.82,243.16 542.60,242.60 543.16,241.82 543.49,240.82"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="541.60,256.40 541.60,243.60" outlineShape="539.60,256.40 539.60,243.50 543.60,239.60 541.60,239.60 539.60,241.60 539.60,243.60 543.60,239.60 543.60,260.40 543.49,259.18 543.16,258.18 542.60,257.40 541.82,256.84 540.82,256.51"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="539.60,256.40 539.60,258.40 541.60,260.40 543.60,260.40 543.49,259.18 543.16,258.18 542.60,257.40 541.82,256.84 540.82,256.51"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="556.40,260.40 558.40,260.40 560.40,258.40 560.40,256.40 559.18,256.51 558.18,256.84 557.40,257.40 556.84,258.18 556.51,259.18"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="560.40,243.60 560.40,241.60 558.40,239.60 556.40,239.60 556.51,240.82 556.84,241.82 557.40,242.60 558.18,243.16 559.18,243.49"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="543.60,239.60 541.60,239.60 539.60,241.60 539.60,243.60 540.82,243.49 541.82,243.16 542.60,242.60 543.16,241.82 543.49,240.82"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="545.20,410.40 544.85,407.95 543.80,406.20 543.60,406.08"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="545.20,410.40 545.20,389.60"/>
        <lane id=":D2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="548.40,410.40 548.40,389.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="548.40,410.40 549.11,405.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="543.60,406.08 542.05,405.15 539.60,404.80"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="549.11,405.44 549.15,405.15 551.40,401.40 555.15,399.15 560.40,398.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="560.40,404.80 557.95,405.15 556.20,406.20 556.08,406.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="560.40,404.80 539.60,404.80"/>
        <lane id=":D2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="560.40,401.60 539.60,401.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="560.40,401.60 555.44,400.89"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="556.08,406.40 555.15,407.95 554.80,410.40"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="555.44,400.89 555.15,400.85 551.40,398.60 549.15,394.85 548.40,389.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="554.80,389.60 555.15,392.05 556.20,393.80 556.40,393.92"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="554.80,389.60 554.80,410.40"/>
        <lane id=":D2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="551.60,389.60 551.60,410.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="551.60,389.60 550.89,394.56"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="556.40,393.92 557.95,394.85 560.40,395.20"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="550.89,394.56 550.85,394.85 548.60,398.60 544.85,400.85 539.60,401.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="539.60,395.20 542.05,394.85 543.80,393.80 543.92,393.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="539.60,395.20 560.40,395.20"/>
        <lane id=":D2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="539.60,398.40 560.40,398.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="539.60,398.40 544.56,399.11"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="543.92,393.60 544.85,392.05 545.20,389.60"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="544.56,399.11 544.85,399.15 548.60,401.40 550.85,405.15 551.60,410.40"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="556.40,408.40 543.60,408.40" outlineShape="556.40,410.40 543.60,410.40 539.60,406.40 539.60,408.40 541.60,410.40 543.60,410.40 539.60,406.40 560.40,406.40 559.18,406.51 558.18,406.84 557.40,407.40 556.84,408.18 556.51,409.18"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2right2 right2D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="558.40,393.60 558.40,406.40" outlineShape="560.40,393.60 560.40,406.40 556.40,410.40 558.40,410.40 560.40,408.40 560.40,406.40 556.40,410.40 556.40,389.60 556.51,390.82 556.84,391.82 557.40,392.60 558.18,393.16 559.18,393.49"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="543.60,391.60 556.40,391.60" outlineShape="543.60,389.60 556.40,389.60 560.40,393.60 560.40,391.60 558.40,389.60 556.40,389.60 560.40,393.60 539.60,393.60 540.82,393.49 541.82,393.16 542.60,392.60 543.16,391.82 543.49,390.82"/>
    </edge>
    <edge id=":D2_c3" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="541.60,406.40 541.60,393.60" outlineShape="539.60,406.40 539.60,393.60 543.60,389.60 541.60,389.60 539.60,391.60 539.60,393.60 543.60,389.60 543.60,410.40 543.49,409.18 543.16,408.18 542.60,407.40 541.82,406.84 540.82,406.51"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="539.60,406.40 539.60,408.40 541.60,410.40 543.60,410.40 543.49,409.18 543.16,408.18 542.60,407.40 541.82,406.84 540.82,406.51"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="556.40,410.40 558.40,410.40 560.40,408.40 560.40,406.40 559.18,406.51 558.18,406.84 557.40,407.40 556.84,408.18 556.51,409.18"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="560.40,393.60 560.40,391.60 558.40,389.60 556.40,389.60 556.51,390.82 556.84,391.82 557.40,392.60 558.18,393.16 559.18,393.49"/>
    </edge>
    <edge id=":D2_w3" function="walkingarea">
        <lane id=":D2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="543.60,389.60 541.60,389.60 539.60,391.60 539.60,393.60 540.82,393.49 541.82,393.16 542.60,392.60 543.16,391.82 543.49,390.82"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="545.20,560.40 544.85,557.95 543.80,556.20 543.60,556.08"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="545.20,560.40 545.20,539.60"/>
        <lane id=":D3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="548.40,560.40 548.40,539.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="548.40,560.40 549.11,555.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="543.60,556.08 542.05,555.15 539.60,554.80"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="549.11,555.44 549.15,555.15 551.40,551.40 555.15,549.15 560.40,548.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="560.40,554.80 557.95,555.15 556.20,556.20 556.08,556.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="560.40,554.80 539.60,554.80"/>
        <lane id=":D3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="560.40,551.60 539.60,551.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="560.40,551.60 555.44,550.89"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="556.08,556.40 555.15,557.95 554.80,560.40"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="555.44,550.89 555.15,550.85 551.40,548.60 549.15,544.85 548.40,539.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="554.80,539.60 555.15,542.05 556.20,543.80 556.40,543.92"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="554.80,539.60 554.80,560.40"/>
        <lane id=":D3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="551.60,539.60 551.60,560.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="551.60,539.60 550.89,544.56"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="556.40,543.92 557.95,544.85 560.40,545.20"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="550.89,544.56 550.85,544.85 548.60,548.60 544.85,550.85 539.60,551.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="539.60,545.20 542.05,544.85 543.80,543.80 543.92,543.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="539.60,545.20 560.40,545.20"/>
        <lane id=":D3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="539.60,548.40 560.40,548.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="539.60,548.40 544.56,549.11"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="543.92,543.60 544.85,542.05 545.20,539.60"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="544.56,549.11 544.85,549.15 548.60,551.40 550.85,555.15 551.60,560.40"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3top3 top3D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="556.40,558.40 543.60,558.40" outlineShape="556.40,560.40 543.60,560.40 539.60,556.40 539.60,558.40 541.60,560.40 543.60,560.40 539.60,556.40 560.40,556.40 559.18,556.51 558.18,556.84 557.40,557.40 556.84,558.18 556.51,559.18"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3right3 right3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="558.40,543.60 558.40,556.40" outlineShape="560.40,543.60 560.40,556.40 556.40,560.40 558.40,560.40 560.40,558.40 560.40,556.40 556.40,560.40 556.40,539.60 556.51,540.82 556.84,541.82 557.40,542.60 558.18,543.16 559.18,543.49"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="543.60,541.60 556.40,541.60" outlineShape="543.60,539.60 556.40,539.60 560.40,543.60 560.40,541.60 558.40,539.60 556.40,539.60 560.40,543.60 539.60,543.60 540.82,543.49 541.82,543.16 542.60,542.60 543.16,541.82 543.49,540.82"/>
    </edge>
    <edge id=":D3_c3" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="541.60,556.40 541.60,543.60" outlineShape="539.60,556.40 539.60,543.60 543.60,539.60 541.60,539.60 539.60,541.60 539.60,543.60 543.60,539.60 543.60,560.40 543.49,559.18 543.16,558.18 542.60,557.40 541.82,556.84 540.82,556.51"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="539.60,556.40 539.60,558.40 541.60,560.40 543.60,560.40 543.49,559.18 543.16,558.18 542.60,557.40 541.82,556.84 540.82,556.51"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="556.40,560.40 558.40,560.40 560.40,558.40 560.40,556.40 559.18,556.51 558.18,556.84 557.40,557.40 556.84,558.18 556.51,559.18"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="560.40,543.60 560.40,541.60 558.40,539.60 556.40,539.60 556.51,540.82 556.84,541.82 557.40,542.60 558.18,543.16 559.18,543.49"/>
    </edge>
    <edge id=":D3_w3" function="walkingarea">
        <lane id=":D3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="543.60,539.60 541.60,539.60 539.60,541.60 539.60,543.60 540.82,543.49 541.82,543.16 542.60,542.60 543.16,541.82 543.49,540.82"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="107.40,110.40 107.40,239.60"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="104.80,110.40 104.80,239.60"/>
        <lane id="A0A1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="101.60,110.40 101.60,239.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="110.40,92.60 239.60,92.60"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="110.40,95.20 239.60,95.20"/>
        <lane id="A0B0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="110.40,98.40 239.60,98.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="92.60,89.60 92.60,0.00"/>
        <lane id="A0bottom0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="95.20,89.60 95.20,0.00"/>
        <lane id="A0bottom0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="98.40,89.60 98.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="89.60,107.40 0.00,107.40"/>
        <lane id="A0left0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,104.80 0.00,104.80"/>
        <lane id="A0left0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,101.60 0.00,101.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="92.60,239.60 92.60,110.40"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="95.20,239.60 95.20,110.40"/>
        <lane id="A1A0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="98.40,239.60 98.40,110.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="107.40,260.40 107.40,389.60"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="104.80,260.40 104.80,389.60"/>
        <lane id="A1A2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="101.60,260.40 101.60,389.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="110.40,242.60 239.60,242.60"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="110.40,245.20 239.60,245.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="110.40,248.40 239.60,248.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="89.60,257.40 0.00,257.40"/>
        <lane id="A1left1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,254.80 0.00,254.80"/>
        <lane id="A1left1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,251.60 0.00,251.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="92.60,389.60 92.60,260.40"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="95.20,389.60 95.20,260.40"/>
        <lane id="A2A1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="98.40,389.60 98.40,260.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="107.40,410.40 107.40,539.60"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="104.80,410.40 104.80,539.60"/>
        <lane id="A2A3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="101.60,410.40 101.60,539.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="110.40,392.60 239.60,392.60"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="110.40,395.20 239.60,395.20"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="110.40,398.40 239.60,398.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="89.60,407.40 0.00,407.40"/>
        <lane id="A2left2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,404.80 0.00,404.80"/>
        <lane id="A2left2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,401.60 0.00,401.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="92.60,539.60 92.60,410.40"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="95.20,539.60 95.20,410.40"/>
        <lane id="A3A2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="98.40,539.60 98.40,410.40"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="110.40,542.60 239.60,542.60"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="110.40,545.20 239.60,545.20"/>
        <lane id="A3B3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="110.40,548.40 239.60,548.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="89.60,557.40 0.00,557.40"/>
        <lane id="A3left3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,554.80 0.00,554.80"/>
        <lane id="A3left3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,551.60 0.00,551.60"/>
    </edge>
    <edge id="A3top0" from="A3" to="top0" priority="-1">
        <lane id="A3top0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="107.40,560.40 107.40,650.00"/>
        <lane id="A3top0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="104.80,560.40 104.80,650.00"/>
        <lane id="A3top0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="101.60,560.40 101.60,650.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="239.60,107.40 110.40,107.40"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="239.60,104.80 110.40,104.80"/>
        <lane id="B0A0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="239.60,101.60 110.40,101.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="257.40,110.40 257.40,239.60"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="254.80,110.40 254.80,239.60"/>
        <lane id="B0B1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="251.60,110.40 251.60,239.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="260.40,92.60 389.60,92.60"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="260.40,95.20 389.60,95.20"/>
        <lane id="B0C0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="260.40,98.40 389.60,98.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="242.60,89.60 242.60,0.00"/>
        <lane id="B0bottom1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="245.20,89.60 245.20,0.00"/>
        <lane id="B0bottom1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="248.40,89.60 248.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="239.60,257.40 110.40,257.40"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="239.60,254.80 110.40,254.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="239.60,251.60 110.40,251.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="242.60,239.60 242.60,110.40"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="245.20,239.60 245.20,110.40"/>
        <lane id="B1B0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="248.40,239.60 248.40,110.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="257.40,260.40 257.40,389.60"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="254.80,260.40 254.80,389.60"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="251.60,260.40 251.60,389.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="260.40,242.60 389.60,242.60"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="260.40,245.20 389.60,245.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="260.40,248.40 389.60,248.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="239.60,407.40 110.40,407.40"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="239.60,404.80 110.40,404.80"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="239.60,401.60 110.40,401.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="242.60,389.60 242.60,260.40"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="245.20,389.60 245.20,260.40"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="248.40,389.60 248.40,260.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="257.40,410.40 257.40,539.60"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="254.80,410.40 254.80,539.60"/>
        <lane id="B2B3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="251.60,410.40 251.60,539.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="260.40,392.60 389.60,392.60"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="260.40,395.20 389.60,395.20"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="260.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="239.60,557.40 110.40,557.40"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="239.60,554.80 110.40,554.80"/>
        <lane id="B3A3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="239.60,551.60 110.40,551.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="242.60,539.60 242.60,410.40"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="245.20,539.60 245.20,410.40"/>
        <lane id="B3B2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="248.40,539.60 248.40,410.40"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="260.40,542.60 389.60,542.60"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="260.40,545.20 389.60,545.20"/>
        <lane id="B3C3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="260.40,548.40 389.60,548.40"/>
    </edge>
    <edge id="B3top1" from="B3" to="top1" priority="-1">
        <lane id="B3top1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="257.40,560.40 257.40,650.00"/>
        <lane id="B3top1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="254.80,560.40 254.80,650.00"/>
        <lane id="B3top1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="251.60,560.40 251.60,650.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="389.60,107.40 260.40,107.40"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="389.60,104.80 260.40,104.80"/>
        <lane id="C0B0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="389.60,101.60 260.40,101.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="407.40,110.40 407.40,239.60"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="404.80,110.40 404.80,239.60"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="401.60,110.40 401.60,239.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="410.40,92.60 539.60,92.60"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="410.40,95.20 539.60,95.20"/>
        <lane id="C0D0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="410.40,98.40 539.60,98.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="392.60,89.60 392.60,0.00"/>
        <lane id="C0bottom2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="395.20,89.60 395.20,0.00"/>
        <lane id="C0bottom2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="398.40,89.60 398.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="389.60,257.40 260.40,257.40"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="389.60,254.80 260.40,254.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="389.60,251.60 260.40,251.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="392.60,239.60 392.60,110.40"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="395.20,239.60 395.20,110.40"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="398.40,239.60 398.40,110.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="407.40,260.40 407.40,389.60"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="404.80,260.40 404.80,389.60"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="401.60,260.40 401.60,389.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="410.40,242.60 539.60,242.60"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="410.40,245.20 539.60,245.20"/>
        <lane id="C1D1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="410.40,248.40 539.60,248.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="389.60,407.40 260.40,407.40"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="389.60,404.80 260.40,404.80"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="389.60,401.60 260.40,401.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="392.60,389.60 392.60,260.40"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="395.20,389.60 395.20,260.40"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="398.40,389.60 398.40,260.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="407.40,410.40 407.40,539.60"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="404.80,410.40 404.80,539.60"/>
        <lane id="C2C3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="401.60,410.40 401.60,539.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="410.40,392.60 539.60,392.60"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="410.40,395.20 539.60,395.20"/>
        <lane id="C2D2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="410.40,398.40 539.60,398.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="389.60,557.40 260.40,557.40"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="389.60,554.80 260.40,554.80"/>
        <lane id="C3B3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="389.60,551.60 260.40,551.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="392.60,539.60 392.60,410.40"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="395.20,539.60 395.20,410.40"/>
        <lane id="C3C2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="398.40,539.60 398.40,410.40"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="410.40,542.60 539.60,542.60"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="410.40,545.20 539.60,545.20"/>
        <lane id="C3D3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="410.40,548.40 539.60,548.40"/>
    </edge>
    <edge id="C3top2" from="C3" to="top2" priority="-1">
        <lane id="C3top2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="407.40,560.40 407.40,650.00"/>
        <lane id="C3top2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="404.80,560.40 404.80,650.00"/>
        <lane id="C3top2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="401.60,560.40 401.60,650.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="539.60,107.40 410.40,107.40"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="539.60,104.80 410.40,104.80"/>
        <lane id="D0C0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="539.60,101.60 410.40,101.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="557.40,110.40 557.40,239.60"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="554.80,110.40 554.80,239.60"/>
        <lane id="D0D1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="551.60,110.40 551.60,239.60"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="542.60,89.60 542.60,0.00"/>
        <lane id="D0bottom3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="545.20,89.60 545.20,0.00"/>
        <lane id="D0bottom3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="548.40,89.60 548.40,0.00"/>
    </edge>
    <edge id="D0right0" from="D0" to="right0" priority="-1">
        <lane id="D0right0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="560.40,92.60 650.00,92.60"/>
        <lane id="D0right0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="560.40,95.20 650.00,95.20"/>
        <lane id="D0right0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="560.40,98.40 650.00,98.40"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="539.60,257.40 410.40,257.40"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="539.60,254.80 410.40,254.80"/>
        <lane id="D1C1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="539.60,251.60 410.40,251.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="542.60,239.60 542.60,110.40"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="545.20,239.60 545.20,110.40"/>
        <lane id="D1D0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="548.40,239.60 548.40,110.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="557.40,260.40 557.40,389.60"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="554.80,260.40 554.80,389.60"/>
        <lane id="D1D2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="551.60,260.40 551.60,389.60"/>
    </edge>
    <edge id="D1right1" from="D1" to="right1" priority="-1">
        <lane id="D1right1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="560.40,242.60 650.00,242.60"/>
        <lane id="D1right1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="560.40,245.20 650.00,245.20"/>
        <lane id="D1right1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="560.40,248.40 650.00,248.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="539.60,407.40 410.40,407.40"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="539.60,404.80 410.40,404.80"/>
        <lane id="D2C2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="539.60,401.60 410.40,401.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="542.60,389.60 542.60,260.40"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="545.20,389.60 545.20,260.40"/>
        <lane id="D2D1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="548.40,389.60 548.40,260.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="557.40,410.40 557.40,539.60"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="554.80,410.40 554.80,539.60"/>
        <lane id="D2D3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="551.60,410.40 551.60,539.60"/>
    </edge>
    <edge id="D2right2" from="D2" to="right2" priority="-1">
        <lane id="D2right2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="560.40,392.60 650.00,392.60"/>
        <lane id="D2right2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="560.40,395.20 650.00,395.20"/>
        <lane id="D2right2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="560.40,398.40 650.00,398.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="539.60,557.40 410.40,557.40"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="539.60,554.80 410.40,554.80"/>
        <lane id="D3C3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="539.60,551.60 410.40,551.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="542.60,539.60 542.60,410.40"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="545.20,539.60 545.20,410.40"/>
        <lane id="D3D2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="548.40,539.60 548.40,410.40"/>
    </edge>
    <edge id="D3right3" from="D3" to="right3" priority="-1">
        <lane id="D3right3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="560.40,542.60 650.00,542.60"/>
        <lane id="D3right3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="560.40,545.20 650.00,545.20"/>
        <lane id="D3right3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="560.40,548.40 650.00,548.40"/>
    </edge>
    <edge id="D3top3" from="D3" to="top3" priority="-1">
        <lane id="D3top3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="557.40,560.40 557.40,650.00"/>
        <lane id="D3top3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="554.80,560.40 554.80,650.00"/>
        <lane id="D3top3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="551.60,560.40 551.60,650.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="107.40,0.00 107.40,89.60"/>
        <lane id="bottom0A0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="104.80,0.00 104.80,89.60"/>
        <lane id="bottom0A0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="101.60,0.00 101.60,89.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="257.40,0.00 257.40,89.60"/>
        <lane id="bottom1B0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="254.80,0.00 254.80,89.60"/>
        <lane id="bottom1B0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="251.60,0.00 251.60,89.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="407.40,0.00 407.40,89.60"/>
        <lane id="bottom2C0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="404.80,0.00 404.80,89.60"/>
        <lane id="bottom2C0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="401.60,0.00 401.60,89.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="557.40,0.00 557.40,89.60"/>
        <lane id="bottom3D0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="554.80,0.00 554.80,89.60"/>
        <lane id="bottom3D0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="551.60,0.00 551.60,89.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="0.00,92.60 89.60,92.60"/>
        <lane id="left0A0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,95.20 89.60,95.20"/>
        <lane id="left0A0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,98.40 89.60,98.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="0.00,242.60 89.60,242.60"/>
        <lane id="left1A1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,245.20 89.60,245.20"/>
        <lane id="left1A1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,248.40 89.60,248.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="0.00,392.60 89.60,392.60"/>
        <lane id="left2A2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,395.20 89.60,395.20"/>
        <lane id="left2A2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,398.40 89.60,398.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="0.00,542.60 89.60,542.60"/>
        <lane id="left3A3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,545.20 89.60,545.20"/>
        <lane id="left3A3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,548.40 89.60,548.40"/>
    </edge>
    <edge id="right0D0" from="right0" to="D0" priority="-1">
        <lane id="right0D0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="650.00,107.40 560.40,107.40"/>
        <lane id="right0D0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="650.00,104.80 560.40,104.80"/>
        <lane id="right0D0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="650.00,101.60 560.40,101.60"/>
    </edge>
    <edge id="right1D1" from="right1" to="D1" priority="-1">
        <lane id="right1D1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="650.00,257.40 560.40,257.40"/>
        <lane id="right1D1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="650.00,254.80 560.40,254.80"/>
        <lane id="right1D1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="650.00,251.60 560.40,251.60"/>
    </edge>
    <edge id="right2D2" from="right2" to="D2" priority="-1">
        <lane id="right2D2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="650.00,407.40 560.40,407.40"/>
        <lane id="right2D2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="650.00,404.80 560.40,404.80"/>
        <lane id="right2D2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="650.00,401.60 560.40,401.60"/>
    </edge>
    <edge id="right3D3" from="right3" to="D3" priority="-1">
        <lane id="right3D3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="650.00,557.40 560.40,557.40"/>
        <lane id="right3D3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="650.00,554.80 560.40,554.80"/>
        <lane id="right3D3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="650.00,551.60 560.40,551.60"/>
    </edge>
    <edge id="top0A3" from="top0" to="A3" priority="-1">
        <lane id="top0A3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="92.60,650.00 92.60,560.40"/>
        <lane id="top0A3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="95.20,650.00 95.20,560.40"/>
        <lane id="top0A3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="98.40,650.00 98.40,560.40"/>
    </edge>
    <edge id="top1B3" from="top1" to="B3" priority="-1">
        <lane id="top1B3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="242.60,650.00 242.60,560.40"/>
        <lane id="top1B3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="245.20,650.00 245.20,560.40"/>
        <lane id="top1B3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="248.40,650.00 248.40,560.40"/>
    </edge>
    <edge id="top2C3" from="top2" to="C3" priority="-1">
        <lane id="top2C3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="392.60,650.00 392.60,560.40"/>
        <lane id="top2C3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="395.20,650.00 395.20,560.40"/>
        <lane id="top2C3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="398.40,650.00 398.40,560.40"/>
    </edge>
    <edge id="top3D3" from="top3" to="D3" priority="-1">
        <lane id="top3D3_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="542.60,650.00 542.60,560.40"/>
        <lane id="top3D3_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="545.20,650.00 545.20,560.40"/>
        <lane id="top3D3_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="548.40,650.00 548.40,560.40"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="100.00" y="100.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2 bottom0A0_0 bottom0A0_1 bottom0A0_2 left0A0_0 left0A0_1 left0A0_2 :A0_w1_0 :A0_w2_0 :A0_w3_0 :A0_w0_0" intLanes=":A0_16_0 :A0_1_0 :A0_1_1 :A0_17_0 :A0_18_0 :A0_5_0 :A0_5_1 :A0_19_0 :A0_20_0 :A0_9_0 :A0_9_1 :A0_21_0 :A0_22_0 :A0_13_0 :A0_13_1 :A0_23_0 :A0_c0_0 :A0_c1_0 :A0_c2_0 :A0_c3_0" shape="91.60,110.40 108.40,110.40 108.62,109.29 108.90,108.90 109.29,108.62 109.79,108.46 110.40,108.40 110.40,91.60 109.29,91.38 108.90,91.10 108.62,90.71 108.46,90.21 108.40,89.60 91.60,89.60 91.38,90.71 91.10,91.10 90.71,91.38 90.21,91.54 89.60,91.60 89.60,108.40 90.71,108.62 91.10,108.90 91.38,109.29 91.54,109.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="100.00" y="250.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2 left1A1_0 left1A1_1 left1A1_2 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_16_0 :A1_1_0 :A1_1_1 :A1_17_0 :A1_18_0 :A1_5_0 :A1_5_1 :A1_19_0 :A1_20_0 :A1_9_0 :A1_9_1 :A1_21_0 :A1_22_0 :A1_13_0 :A1_13_1 :A1_23_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="91.60,260.40 108.40,260.40 108.62,259.29 108.90,258.90 109.29,258.62 109.79,258.46 110.40,258.40 110.40,241.60 109.29,241.38 108.90,241.10 108.62,240.71 108.46,240.21 108.40,239.60 91.60,239.60 91.38,240.71 91.10,241.10 90.71,241.38 90.21,241.54 89.60,241.60 89.60,258.40 90.71,258.62 91.10,258.90 91.38,259.29 91.54,259.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="100.00" y="400.00" incLanes="A3A2_0 A3A2_1 A3A2_2 B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2 left2A2_0 left2A2_1 left2A2_2 :A2_w1_0 :A2_w2_0 :A2_w3_0 :A2_w0_0" intLanes=":A2_16_0 :A2_1_0 :A2_1_1 :A2_17_0 :A2_18_0 :A2_5_0 :A2_5_1 :A2_19_0 :A2_20_0 :A2_9_0 :A2_9_1 :A2_21_0 :A2_22_0 :A2_13_0 :A2_13_1 :A2_23_0 :A2_c0_0 :A2_c1_0 :A2_c2_0 :A2_c3_0" shape="91.60,410.40 108.40,410.40 108.62,409.29 108.90,408.90 109.29,408.62 109.79,408.46 110.40,408.40 110.40,391.60 109.29,391.38 108.90,391.10 108.62,390.71 108.46,390.21 108.40,389.60 91.60,389.60 91.38,390.71 91.10,391.10 90.71,391.38 90.21,391.54 89.60,391.60 89.60,408.40 90.71,408.62 91.10,408.90 91.38,409.29 91.54,409.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="100.00" y="550.00" incLanes="top0A3_0 top0A3_1 top0A3_2 B3A3_0 B3A3_1 B3A3_2 A2A3_0 A2A3_1 A2A3_2 left3A3_0 left3A3_1 left3A3_2 :A3_w1_0 :A3_w2_0 :A3_w3_0 :A3_w0_0" intLanes=":A3_16_0 :A3_1_0 :A3_1_1 :A3_17_0 :A3_18_0 :A3_5_0 :A3_5_1 :A3_19_0 :A3_20_0 :A3_9_0 :A3_9_1 :A3_21_0 :A3_22_0 :A3_13_0 :A3_13_1 :A3_23_0 :A3_c0_0 :A3_c1_0 :A3_c2_0 :A3_c3_0" shape="91.60,560.40 108.40,560.40 108.62,559.29 108.90,558.90 109.29,558.62 109.79,558.46 110.40,558.40 110.40,541.60 109.29,541.38 108.90,541.10 108.62,540.71 108.46,540.21 108.40,539.60 91.60,539.60 91.38,540.71 91.10,541.10 90.71,541.38 90.21,541.54 89.60,541.60 89.60,558.40 90.71,558.62 91.10,558.90 91.38,559.29 91.54,559.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="250.00" y="100.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 bottom1B0_0 bottom1B0_1 bottom1B0_2 A0B0_0 A0B0_1 A0B0_2 :B0_w1_0 :B0_w2_0 :B0_w3_0 :B0_w0_0" intLanes=":B0_16_0 :B0_1_0 :B0_1_1 :B0_17_0 :B0_18_0 :B0_5_0 :B0_5_1 :B0_19_0 :B0_20_0 :B0_9_0 :B0_9_1 :B0_21_0 :B0_22_0 :B0_13_0 :B0_13_1 :B0_23_0 :B0_c0_0 :B0_c1_0 :B0_c2_0 :B0_c3_0" shape="241.60,110.40 258.40,110.40 258.62,109.29 258.90,108.90 259.29,108.62 259.79,108.46 260.40,108.40 260.40,91.60 259.29,91.38 258.90,91.10 258.62,90.71 258.46,90.21 258.40,89.60 241.60,89.60 241.38,90.71 241.10,91.10 240.71,91.38 240.21,91.54 239.60,91.60 239.60,108.40 240.71,108.62 241.10,108.90 241.38,109.29 241.54,109.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="250.00" y="250.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_16_0 :B1_1_0 :B1_1_1 :B1_17_0 :B1_18_0 :B1_5_0 :B1_5_1 :B1_19_0 :B1_20_0 :B1_9_0 :B1_9_1 :B1_21_0 :B1_22_0 :B1_13_0 :B1_13_1 :B1_23_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="241.60,260.40 258.40,260.40 258.62,259.29 258.90,258.90 259.29,258.62 259.79,258.46 260.40,258.40 260.40,241.60 259.29,241.38 258.90,241.10 258.62,240.71 258.46,240.21 258.40,239.60 241.60,239.60 241.38,240.71 241.10,241.10 240.71,241.38 240.21,241.54 239.60,241.60 239.60,258.40 240.71,258.62 241.10,258.90 241.38,259.29 241.54,259.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="250.00" y="400.00" incLanes="B3B2_0 B3B2_1 B3B2_2 C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_16_0 :B2_1_0 :B2_1_1 :B2_17_0 :B2_18_0 :B2_5_0 :B2_5_1 :B2_19_0 :B2_20_0 :B2_9_0 :B2_9_1 :B2_21_0 :B2_22_0 :B2_13_0 :B2_13_1 :B2_23_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="241.60,410.40 258.40,410.40 258.62,409.29 258.90,408.90 259.29,408.62 259.79,408.46 260.40,408.40 260.40,391.60 259.29,391.38 258.90,391.10 258.62,390.71 258.46,390.21 258.40,389.60 241.60,389.60 241.38,390.71 241.10,391.10 240.71,391.38 240.21,391.54 239.60,391.60 239.60,408.40 240.71,408.62 241.10,408.90 241.38,409.29 241.54,409.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="250.00" y="550.00" incLanes="top1B3_0 top1B3_1 top1B3_2 C3B3_0 C3B3_1 C3B3_2 B2B3_0 B2B3_1 B2B3_2 A3B3_0 A3B3_1 A3B3_2 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_16_0 :B3_1_0 :B3_1_1 :B3_17_0 :B3_18_0 :B3_5_0 :B3_5_1 :B3_19_0 :B3_20_0 :B3_9_0 :B3_9_1 :B3_21_0 :B3_22_0 :B3_13_0 :B3_13_1 :B3_23_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="241.60,560.40 258.40,560.40 258.62,559.29 258.90,558.90 259.29,558.62 259.79,558.46 260.40,558.40 260.40,541.60 259.29,541.38 258.90,541.10 258.62,540.71 258.46,540.21 258.40,539.60 241.60,539.60 241.38,540.71 241.10,541.10 240.71,541.38 240.21,541.54 239.60,541.60 239.60,558.40 240.71,558.62 241.10,558.90 241.38,559.29 241.54,559.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="400.00" y="100.00" incLanes="C1C0_0 C1C0_1 C1C0_2 D0C0_0 D0C0_1 D0C0_2 bottom2C0_0 bottom2C0_1 bottom2C0_2 B0C0_0 B0C0_1 B0C0_2 :C0_w1_0 :C0_w2_0 :C0_w3_0 :C0_w0_0" intLanes=":C0_16_0 :C0_1_0 :C0_1_1 :C0_17_0 :C0_18_0 :C0_5_0 :C0_5_1 :C0_19_0 :C0_20_0 :C0_9_0 :C0_9_1 :C0_21_0 :C0_22_0 :C0_13_0 :C0_13_1 :C0_23_0 :C0_c0_0 :C0_c1_0 :C0_c2_0 :C0_c3_0" shape="391.60,110.40 408.40,110.40 408.62,109.29 408.90,108.90 409.29,108.62 409.79,108.46 410.40,108.40 410.40,91.60 409.29,91.38 408.90,91.10 408.62,90.71 408.46,90.21 408.40,89.60 391.60,89.60 391.38,90.71 391.10,91.10 390.71,91.38 390.21,91.54 389.60,91.60 389.60,108.40 390.71,108.62 391.10,108.90 391.38,109.29 391.54,109.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="400.00" y="250.00" incLanes="C2C1_0 C2C1_1 C2C1_2 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_16_0 :C1_1_0 :C1_1_1 :C1_17_0 :C1_18_0 :C1_5_0 :C1_5_1 :C1_19_0 :C1_20_0 :C1_9_0 :C1_9_1 :C1_21_0 :C1_22_0 :C1_13_0 :C1_13_1 :C1_23_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="391.60,260.40 408.40,260.40 408.62,259.29 408.90,258.90 409.29,258.62 409.79,258.46 410.40,258.40 410.40,241.60 409.29,241.38 408.90,241.10 408.62,240.71 408.46,240.21 408.40,239.60 391.60,239.60 391.38,240.71 391.10,241.10 390.71,241.38 390.21,241.54 389.60,241.60 389.60,258.40 390.71,258.62 391.10,258.90 391.38,259.29 391.54,259.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="400.00" y="400.00" incLanes="C3C2_0 C3C2_1 C3C2_2 D2C2_0 D2C2_1 D2C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_16_0 :C2_1_0 :C2_1_1 :C2_17_0 :C2_18_0 :C2_5_0 :C2_5_1 :C2_19_0 :C2_20_0 :C2_9_0 :C2_9_1 :C2_21_0 :C2_22_0 :C2_13_0 :C2_13_1 :C2_23_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="391.60,410.40 408.40,410.40 408.62,409.29 408.90,408.90 409.29,408.62 409.79,408.46 410.40,408.40 410.40,391.60 409.29,391.38 408.90,391.10 408.62,390.71 408.46,390.21 408.40,389.60 391.60,389.60 391.38,390.71 391.10,391.10 390.71,391.38 390.21,391.54 389.60,391.60 389.60,408.40 390.71,408.62 391.10,408.90 391.38,409.29 391.54,409.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="400.00" y="550.00" incLanes="top2C3_0 top2C3_1 top2C3_2 D3C3_0 D3C3_1 D3C3_2 C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_16_0 :C3_1_0 :C3_1_1 :C3_17_0 :C3_18_0 :C3_5_0 :C3_5_1 :C3_19_0 :C3_20_0 :C3_9_0 :C3_9_1 :C3_21_0 :C3_22_0 :C3_13_0 :C3_13_1 :C3_23_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="391.60,560.40 408.40,560.40 408.62,559.29 408.90,558.90 409.29,558.62 409.79,558.46 410.40,558.40 410.40,541.60 409.29,541.38 408.90,541.10 408.62,540.71 408.46,540.21 408.40,539.60 391.60,539.60 391.38,540.71 391.10,541.10 390.71,541.38 390.21,541.54 389.60,541.60 389.60,558.40 390.71,558.62 391.10,558.90 391.38,559.29 391.54,559.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="550.00" y="100.00" incLanes="D1D0_0 D1D0_1 D1D0_2 right0D0_0 right0D0_1 right0D0_2 bottom3D0_0 bottom3D0_1 bottom3D0_2 C0D0_0 C0D0_1 C0D0_2 :D0_w1_0 :D0_w2_0 :D0_w3_0 :D0_w0_0" intLanes=":D0_16_0 :D0_1_0 :D0_1_1 :D0_17_0 :D0_18_0 :D0_5_0 :D0_5_1 :D0_19_0 :D0_20_0 :D0_9_0 :D0_9_1 :D0_21_0 :D0_22_0 :D0_13_0 :D0_13_1 :D0_23_0 :D0_c0_0 :D0_c1_0 :D0_c2_0 :D0_c3_0" shape="541.60,110.40 558.40,110.40 558.62,109.29 558.90,108.90 559.29,108.62 559.79,108.46 560.40,108.40 560.40,91.60 559.29,91.38 558.90,91.10 558.62,90.71 558.46,90.21 558.40,89.60 541.60,89.60 541.38,90.71 541.10,91.10 540.71,91.38 540.21,91.54 539.60,91.60 539.60,108.40 540.71,108.62 541.10,108.90 541.38,109.29 541.54,109.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="550.00" y="250.00" incLanes="D2D1_0 D2D1_1 D2D1_2 right1D1_0 right1D1_1 right1D1_2 D0D1_0 D0D1_1 D0D1_2 C1D1_0 C1D1_1 C1D1_2 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_16_0 :D1_1_0 :D1_1_1 :D1_17_0 :D1_18_0 :D1_5_0 :D1_5_1 :D1_19_0 :D1_20_0 :D1_9_0 :D1_9_1 :D1_21_0 :D1_22_0 :D1_13_0 :D1_13_1 :D1_23_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="541.60,260.40 558.40,260.40 558.62,259.29 558.90,258.90 559.29,258.62 559.79,258.46 560.40,258.40 560.40,241.60 559.29,241.38 558.90,241.10 558.62,240.71 558.46,240.21 558.40,239.60 541.60,239.60 541.38,240.71 541.10,241.10 540.71,241.38 540.21,241.54 539.60,241.60 539.60,258.40 540.71,258.62 541.10,258.90 541.38,259.29 541.54,259.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="550.00" y="400.00" incLanes="D3D2_0 D3D2_1 D3D2_2 right2D2_0 right2D2_1 right2D2_2 D1D2_0 D1D2_1 D1D2_2 C2D2_0 C2D2_1 C2D2_2 :D2_w1_0 :D2_w2_0 :D2_w3_0 :D2_w0_0" intLanes=":D2_16_0 :D2_1_0 :D2_1_1 :D2_17_0 :D2_18_0 :D2_5_0 :D2_5_1 :D2_19_0 :D2_20_0 :D2_9_0 :D2_9_1 :D2_21_0 :D2_22_0 :D2_13_0 :D2_13_1 :D2_23_0 :D2_c0_0 :D2_c1_0 :D2_c2_0 :D2_c3_0" shape="541.60,410.40 558.40,410.40 558.62,409.29 558.90,408.90 559.29,408.62 559.79,408.46 560.40,408.40 560.40,391.60 559.29,391.38 558.90,391.10 558.62,390.71 558.46,390.21 558.40,389.60 541.60,389.60 541.38,390.71 541.10,391.10 540.71,391.38 540.21,391.54 539.60,391.60 539.60,408.40 540.71,408.62 541.10,408.90 541.38,409.29 541.54,409.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="550.00" y="550.00" incLanes="top3D3_0 top3D3_1 top3D3_2 right3D3_0 right3D3_1 right3D3_2 D2D3_0 D2D3_1 D2D3_2 C3D3_0 C3D3_1 C3D3_2 :D3_w1_0 :D3_w2_0 :D3_w3_0 :D3_w0_0" intLanes=":D3_16_0 :D3_1_0 :D3_1_1 :D3_17_0 :D3_18_0 :D3_5_0 :D3_5_1 :D3_19_0 :D3_20_0 :D3_9_0 :D3_9_1 :D3_21_0 :D3_22_0 :D3_13_0 :D3_13_1 :D3_23_0 :D3_c0_0 :D3_c1_0 :D3_c2_0 :D3_c3_0" shape="541.60,560.40 558.40,560.40 558.62,559.29 558.90,558.90 559.29,558.62 559.79,558.46 560.40,558.40 560.40,541.60 559.29,541.38 558.90,541.10 558.62,540.71 558.46,540.21 558.40,539.60 541.60,539.60 541.38,540.71 541.10,541.10 540.71,541.38 540.21,541.54 539.60,541.60 539.60,558.40 540.71,558.62 541.10,558.90 541.38,559.29 541.54,559.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="100.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1 A0bottom0_2" intLanes="" shape="100.00,0.00 91.60,0.00 100.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="250.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1 B0bottom1_2" intLanes="" shape="250.00,0.00 241.60,0.00 250.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="400.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1 C0bottom2_2" intLanes="" shape="400.00,0.00 391.60,0.00 400.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="550.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1 D0bottom3_2" intLanes="" shape="550.00,0.00 541.60,0.00 550.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="100.00" incLanes="A0left0_0 A0left0_1 A0left0_2" intLanes="" shape="0.00,100.00 0.00,108.40 0.00,100.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="250.00" incLanes="A1left1_0 A1left1_1 A1left1_2" intLanes="" shape="0.00,250.00 0.00,258.40 0.00,250.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="400.00" incLanes="A2left2_0 A2left2_1 A2left2_2" intLanes="" shape="0.00,400.00 0.00,408.40 0.00,400.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="550.00" incLanes="A3left3_0 A3left3_1 A3left3_2" intLanes="" shape="0.00,550.00 0.00,558.40 0.00,550.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="650.00" y="100.00" incLanes="D0right0_0 D0right0_1 D0right0_2" intLanes="" shape="650.00,100.00 650.00,91.60 650.00,100.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="650.00" y="250.00" incLanes="D1right1_0 D1right1_1 D1right1_2" intLanes="" shape="650.00,250.00 650.00,241.60 650.00,250.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="650.00" y="400.00" incLanes="D2right2_0 D2right2_1 D2right2_2" intLanes="" shape="650.00,400.00 650.00,391.60 650.00,400.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="650.00" y="550.00" incLanes="D3right3_0 D3right3_1 D3right3_2" intLanes="" shape="650.00,550.00 650.00,541.60 650.00,550.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="100.00" y="650.00" incLanes="A3top0_0 A3top0_1 A3top0_2" intLanes="" shape="100.00,650.00 108.40,650.00 100.00,650.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="250.00" y="650.00" incLanes="B3top1_0 B3top1_1 B3top1_2" intLanes="" shape="250.00,650.00 258.40,650.00 250.00,650.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="400.00" y="650.00" incLanes="C3top2_0 C3top2_1 C3top2_2" intLanes="" shape="400.00,650.00 408.40,650.00 400.00,650.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="550.00" y="650.00" incLanes="D3top3_0 D3top3_1 D3top3_2" intLanes="" shape="550.00,650.00 558.40,650.00 550.00,650.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="93.60" y="106.08" incLanes=":A0_0_0" intLanes=":A0_5_0 :A0_5_1 :A0_11_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A0_17_0" type="internal" x="99.11" y="105.44" incLanes=":A0_3_0 bottom0A0_1 bottom0A0_2" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_18_0" type="internal" x="106.08" y="106.40" incLanes=":A0_4_0" intLanes=":A0_9_0 :A0_9_1 :A0_15_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_19_0" type="internal" x="105.44" y="100.89" incLanes=":A0_7_0 left0A0_1 left0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_9_0 :A0_9_1 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_20_0" type="internal" x="106.40" y="93.92" incLanes=":A0_8_0" intLanes=":A0_3_0 :A0_13_0 :A0_13_1 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_21_0" type="internal" x="100.89" y="94.56" incLanes=":A0_11_0 A1A0_1 A1A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_22_0" type="internal" x="93.92" y="93.60" incLanes=":A0_12_0" intLanes=":A0_1_0 :A0_1_1 :A0_7_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_23_0" type="internal" x="94.56" y="99.11" incLanes=":A0_15_0 B0A0_1 B0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_9_0 :A0_9_1 :A0_11_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A1_16_0" type="internal" x="93.60" y="256.08" incLanes=":A1_0_0" intLanes=":A1_5_0 :A1_5_1 :A1_11_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_17_0" type="internal" x="99.11" y="255.44" incLanes=":A1_3_0 A0A1_1 A0A1_2" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_18_0" type="internal" x="106.08" y="256.40" incLanes=":A1_4_0" intLanes=":A1_9_0 :A1_9_1 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_19_0" type="internal" x="105.44" y="250.89" incLanes=":A1_7_0 left1A1_1 left1A1_2" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_20_0" type="internal" x="106.40" y="243.92" incLanes=":A1_8_0" intLanes=":A1_3_0 :A1_13_0 :A1_13_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_21_0" type="internal" x="100.89" y="244.56" incLanes=":A1_11_0 A2A1_1 A2A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_22_0" type="internal" x="93.92" y="243.60" incLanes=":A1_12_0" intLanes=":A1_1_0 :A1_1_1 :A1_7_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_23_0" type="internal" x="94.56" y="249.11" incLanes=":A1_15_0 B1A1_1 B1A1_2" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A2_16_0" type="internal" x="93.60" y="406.08" incLanes=":A2_0_0" intLanes=":A2_5_0 :A2_5_1 :A2_11_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_17_0" type="internal" x="99.11" y="405.44" incLanes=":A2_3_0 A1A2_1 A1A2_2" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_18_0" type="internal" x="106.08" y="406.40" incLanes=":A2_4_0" intLanes=":A2_9_0 :A2_9_1 :A2_15_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_19_0" type="internal" x="105.44" y="400.89" incLanes=":A2_7_0 left2A2_1 left2A2_2" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_9_0 :A2_9_1 :A2_11_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_20_0" type="internal" x="106.40" y="393.92" incLanes=":A2_8_0" intLanes=":A2_3_0 :A2_13_0 :A2_13_1 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_21_0" type="internal" x="100.89" y="394.56" incLanes=":A2_11_0 A3A2_1 A3A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_22_0" type="internal" x="93.92" y="393.60" incLanes=":A2_12_0" intLanes=":A2_1_0 :A2_1_1 :A2_7_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_23_0" type="internal" x="94.56" y="399.11" incLanes=":A2_15_0 B2A2_1 B2A2_2" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_9_0 :A2_9_1 :A2_11_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A3_16_0" type="internal" x="93.60" y="556.08" incLanes=":A3_0_0" intLanes=":A3_5_0 :A3_5_1 :A3_11_0 :A3_c0_0 :A3_c3_0"/>
    <junction id=":A3_17_0" type="internal" x="99.11" y="555.44" incLanes=":A3_3_0 A2A3_1 A2A3_2" intLanes=":A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_13_0 :A3_13_1 :A3_15_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_18_0" type="internal" x="106.08" y="556.40" incLanes=":A3_4_0" intLanes=":A3_9_0 :A3_9_1 :A3_15_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_19_0" type="internal" x="105.44" y="550.89" incLanes=":A3_7_0 left3A3_1 left3A3_2" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_9_0 :A3_9_1 :A3_11_0 :A3_12_0 :A3_13_0 :A3_13_1 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_20_0" type="internal" x="106.40" y="543.92" incLanes=":A3_8_0" intLanes=":A3_3_0 :A3_13_0 :A3_13_1 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_21_0" type="internal" x="100.89" y="544.56" incLanes=":A3_11_0 top0A3_1 top0A3_2" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_5_0 :A3_5_1 :A3_7_0 :A3_13_0 :A3_13_1 :A3_15_0 :A3_c2_0 :A3_c3_0"/>
    <junction id=":A3_22_0" type="internal" x="93.92" y="543.60" incLanes=":A3_12_0" intLanes=":A3_1_0 :A3_1_1 :A3_7_0 :A3_c2_0 :A3_c3_0"/>
    <junction id=":A3_23_0" type="internal" x="94.56" y="549.11" incLanes=":A3_15_0 B3A3_1 B3A3_2" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_9_0 :A3_9_1 :A3_11_0 :A3_c0_0 :A3_c3_0"/>
    <junction id=":B0_16_0" type="internal" x="243.60" y="106.08" incLanes=":B0_0_0" intLanes=":B0_5_0 :B0_5_1 :B0_11_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B0_17_0" type="internal" x="249.11" y="105.44" incLanes=":B0_3_0 bottom1B0_1 bottom1B0_2" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_18_0" type="internal" x="256.08" y="106.40" incLanes=":B0_4_0" intLanes=":B0_9_0 :B0_9_1 :B0_15_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_19_0" type="internal" x="255.44" y="100.89" incLanes=":B0_7_0 A0B0_1 A0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_9_0 :B0_9_1 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_20_0" type="internal" x="256.40" y="93.92" incLanes=":B0_8_0" intLanes=":B0_3_0 :B0_13_0 :B0_13_1 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_21_0" type="internal" x="250.89" y="94.56" incLanes=":B0_11_0 B1B0_1 B1B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_22_0" type="internal" x="243.92" y="93.60" incLanes=":B0_12_0" intLanes=":B0_1_0 :B0_1_1 :B0_7_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_23_0" type="internal" x="244.56" y="99.11" incLanes=":B0_15_0 C0B0_1 C0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_9_0 :B0_9_1 :B0_11_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B1_16_0" type="internal" x="243.60" y="256.08" incLanes=":B1_0_0" intLanes=":B1_5_0 :B1_5_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_17_0" type="internal" x="249.11" y="255.44" incLanes=":B1_3_0 B0B1_1 B0B1_2" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_18_0" type="internal" x="256.08" y="256.40" incLanes=":B1_4_0" intLanes=":B1_9_0 :B1_9_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_19_0" type="internal" x="255.44" y="250.89" incLanes=":B1_7_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_20_0" type="internal" x="256.40" y="243.92" incLanes=":B1_8_0" intLanes=":B1_3_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_21_0" type="internal" x="250.89" y="244.56" incLanes=":B1_11_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_22_0" type="internal" x="243.92" y="243.60" incLanes=":B1_12_0" intLanes=":B1_1_0 :B1_1_1 :B1_7_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_23_0" type="internal" x="244.56" y="249.11" incLanes=":B1_15_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_16_0" type="internal" x="243.60" y="406.08" incLanes=":B2_0_0" intLanes=":B2_5_0 :B2_5_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_17_0" type="internal" x="249.11" y="405.44" incLanes=":B2_3_0 B1B2_1 B1B2_2" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_18_0" type="internal" x="256.08" y="406.40" incLanes=":B2_4_0" intLanes=":B2_9_0 :B2_9_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_19_0" type="internal" x="255.44" y="400.89" incLanes=":B2_7_0 A2B2_1 A2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_20_0" type="internal" x="256.40" y="393.92" incLanes=":B2_8_0" intLanes=":B2_3_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_21_0" type="internal" x="250.89" y="394.56" incLanes=":B2_11_0 B3B2_1 B3B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_22_0" type="internal" x="243.92" y="393.60" incLanes=":B2_12_0" intLanes=":B2_1_0 :B2_1_1 :B2_7_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_23_0" type="internal" x="244.56" y="399.11" incLanes=":B2_15_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_16_0" type="internal" x="243.60" y="556.08" incLanes=":B3_0_0" intLanes=":B3_5_0 :B3_5_1 :B3_11_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B3_17_0" type="internal" x="249.11" y="555.44" incLanes=":B3_3_0 B2B3_1 B2B3_2" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_18_0" type="internal" x="256.08" y="556.40" incLanes=":B3_4_0" intLanes=":B3_9_0 :B3_9_1 :B3_15_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_19_0" type="internal" x="255.44" y="550.89" incLanes=":B3_7_0 A3B3_1 A3B3_2" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_20_0" type="internal" x="256.40" y="543.92" incLanes=":B3_8_0" intLanes=":B3_3_0 :B3_13_0 :B3_13_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_21_0" type="internal" x="250.89" y="544.56" incLanes=":B3_11_0 top1B3_1 top1B3_2" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_22_0" type="internal" x="243.92" y="543.60" incLanes=":B3_12_0" intLanes=":B3_1_0 :B3_1_1 :B3_7_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_23_0" type="internal" x="244.56" y="549.11" incLanes=":B3_15_0 C3B3_1 C3B3_2" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":C0_16_0" type="internal" x="393.60" y="106.08" incLanes=":C0_0_0" intLanes=":C0_5_0 :C0_5_1 :C0_11_0 :C0_c0_0 :C0_c3_0"/>
    <junction id=":C0_17_0" type="internal" x="399.11" y="105.44" incLanes=":C0_3_0 bottom2C0_1 bottom2C0_2" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_18_0" type="internal" x="406.08" y="106.40" incLanes=":C0_4_0" intLanes=":C0_9_0 :C0_9_1 :C0_15_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_19_0" type="internal" x="405.44" y="100.89" incLanes=":C0_7_0 B0C0_1 B0C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_9_0 :C0_9_1 :C0_11_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_c1_0 :C0_c2_0"/>
    <junction id=":C0_20_0" type="internal" x="406.40" y="93.92" incLanes=":C0_8_0" intLanes=":C0_3_0 :C0_13_0 :C0_13_1 :C0_c1_0 :C0_c2_0"/>
    <junction id=":C0_21_0" type="internal" x="400.89" y="94.56" incLanes=":C0_11_0 C1C0_1 C1C0_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0 :C0_c2_0 :C0_c3_0"/>
    <junction id=":C0_22_0" type="internal" x="393.92" y="93.60" incLanes=":C0_12_0" intLanes=":C0_1_0 :C0_1_1 :C0_7_0 :C0_c2_0 :C0_c3_0"/>
    <junction id=":C0_23_0" type="internal" x="394.56" y="99.11" incLanes=":C0_15_0 D0C0_1 D0C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_9_0 :C0_9_1 :C0_11_0 :C0_c0_0 :C0_c3_0"/>
    <junction id=":C1_16_0" type="internal" x="393.60" y="256.08" incLanes=":C1_0_0" intLanes=":C1_5_0 :C1_5_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_17_0" type="internal" x="399.11" y="255.44" incLanes=":C1_3_0 C0C1_1 C0C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_18_0" type="internal" x="406.08" y="256.40" incLanes=":C1_4_0" intLanes=":C1_9_0 :C1_9_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_19_0" type="internal" x="405.44" y="250.89" incLanes=":C1_7_0 B1C1_1 B1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_20_0" type="internal" x="406.40" y="243.92" incLanes=":C1_8_0" intLanes=":C1_3_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_21_0" type="internal" x="400.89" y="244.56" incLanes=":C1_11_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_22_0" type="internal" x="393.92" y="243.60" incLanes=":C1_12_0" intLanes=":C1_1_0 :C1_1_1 :C1_7_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_23_0" type="internal" x="394.56" y="249.11" incLanes=":C1_15_0 D1C1_1 D1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_16_0" type="internal" x="393.60" y="406.08" incLanes=":C2_0_0" intLanes=":C2_5_0 :C2_5_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_17_0" type="internal" x="399.11" y="405.44" incLanes=":C2_3_0 C1C2_1 C1C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_18_0" type="internal" x="406.08" y="406.40" incLanes=":C2_4_0" intLanes=":C2_9_0 :C2_9_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_19_0" type="internal" x="405.44" y="400.89" incLanes=":C2_7_0 B2C2_1 B2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_20_0" type="internal" x="406.40" y="393.92" incLanes=":C2_8_0" intLanes=":C2_3_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_21_0" type="internal" x="400.89" y="394.56" incLanes=":C2_11_0 C3C2_1 C3C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_22_0" type="internal" x="393.92" y="393.60" incLanes=":C2_12_0" intLanes=":C2_1_0 :C2_1_1 :C2_7_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_23_0" type="internal" x="394.56" y="399.11" incLanes=":C2_15_0 D2C2_1 D2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_16_0" type="internal" x="393.60" y="556.08" incLanes=":C3_0_0" intLanes=":C3_5_0 :C3_5_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C3_17_0" type="internal" x="399.11" y="555.44" incLanes=":C3_3_0 C2C3_1 C2C3_2" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_18_0" type="internal" x="406.08" y="556.40" incLanes=":C3_4_0" intLanes=":C3_9_0 :C3_9_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_19_0" type="internal" x="405.44" y="550.89" incLanes=":C3_7_0 B3C3_1 B3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_20_0" type="internal" x="406.40" y="543.92" incLanes=":C3_8_0" intLanes=":C3_3_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_21_0" type="internal" x="400.89" y="544.56" incLanes=":C3_11_0 top2C3_1 top2C3_2" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_22_0" type="internal" x="393.92" y="543.60" incLanes=":C3_12_0" intLanes=":C3_1_0 :C3_1_1 :C3_7_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_23_0" type="internal" x="394.56" y="549.11" incLanes=":C3_15_0 D3C3_1 D3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":D0_16_0" type="internal" x="543.60" y="106.08" incLanes=":D0_0_0" intLanes=":D0_5_0 :D0_5_1 :D0_11_0 :D0_c0_0 :D0_c3_0"/>
    <junction id=":D0_17_0" type="internal" x="549.11" y="105.44" incLanes=":D0_3_0 bottom3D0_1 bottom3D0_2" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_18_0" type="internal" x="556.08" y="106.40" incLanes=":D0_4_0" intLanes=":D0_9_0 :D0_9_1 :D0_15_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_19_0" type="internal" x="555.44" y="100.89" incLanes=":D0_7_0 C0D0_1 C0D0_2" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_9_0 :D0_9_1 :D0_11_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_c1_0 :D0_c2_0"/>
    <junction id=":D0_20_0" type="internal" x="556.40" y="93.92" incLanes=":D0_8_0" intLanes=":D0_3_0 :D0_13_0 :D0_13_1 :D0_c1_0 :D0_c2_0"/>
    <junction id=":D0_21_0" type="internal" x="550.89" y="94.56" incLanes=":D0_11_0 D1D0_1 D1D0_2" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0 :D0_c2_0 :D0_c3_0"/>
    <junction id=":D0_22_0" type="internal" x="543.92" y="93.60" incLanes=":D0_12_0" intLanes=":D0_1_0 :D0_1_1 :D0_7_0 :D0_c2_0 :D0_c3_0"/>
    <junction id=":D0_23_0" type="internal" x="544.56" y="99.11" incLanes=":D0_15_0 right0D0_1 right0D0_2" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_9_0 :D0_9_1 :D0_11_0 :D0_c0_0 :D0_c3_0"/>
    <junction id=":D1_16_0" type="internal" x="543.60" y="256.08" incLanes=":D1_0_0" intLanes=":D1_5_0 :D1_5_1 :D1_11_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_17_0" type="internal" x="549.11" y="255.44" incLanes=":D1_3_0 D0D1_1 D0D1_2" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_18_0" type="internal" x="556.08" y="256.40" incLanes=":D1_4_0" intLanes=":D1_9_0 :D1_9_1 :D1_15_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_19_0" type="internal" x="555.44" y="250.89" incLanes=":D1_7_0 C1D1_1 C1D1_2" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_20_0" type="internal" x="556.40" y="243.92" incLanes=":D1_8_0" intLanes=":D1_3_0 :D1_13_0 :D1_13_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_21_0" type="internal" x="550.89" y="244.56" incLanes=":D1_11_0 D2D1_1 D2D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_22_0" type="internal" x="543.92" y="243.60" incLanes=":D1_12_0" intLanes=":D1_1_0 :D1_1_1 :D1_7_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_23_0" type="internal" x="544.56" y="249.11" incLanes=":D1_15_0 right1D1_1 right1D1_2" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D2_16_0" type="internal" x="543.60" y="406.08" incLanes=":D2_0_0" intLanes=":D2_5_0 :D2_5_1 :D2_11_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D2_17_0" type="internal" x="549.11" y="405.44" incLanes=":D2_3_0 D1D2_1 D1D2_2" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_18_0" type="internal" x="556.08" y="406.40" incLanes=":D2_4_0" intLanes=":D2_9_0 :D2_9_1 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_19_0" type="internal" x="555.44" y="400.89" incLanes=":D2_7_0 C2D2_1 C2D2_2" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_20_0" type="internal" x="556.40" y="393.92" incLanes=":D2_8_0" intLanes=":D2_3_0 :D2_13_0 :D2_13_1 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_21_0" type="internal" x="550.89" y="394.56" incLanes=":D2_11_0 D3D2_1 D3D2_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_22_0" type="internal" x="543.92" y="393.60" incLanes=":D2_12_0" intLanes=":D2_1_0 :D2_1_1 :D2_7_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_23_0" type="internal" x="544.56" y="399.11" incLanes=":D2_15_0 right2D2_1 right2D2_2" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D3_16_0" type="internal" x="543.60" y="556.08" incLanes=":D3_0_0" intLanes=":D3_5_0 :D3_5_1 :D3_11_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D3_17_0" type="internal" x="549.11" y="555.44" incLanes=":D3_3_0 D2D3_1 D2D3_2" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_18_0" type="internal" x="556.08" y="556.40" incLanes=":D3_4_0" intLanes=":D3_9_0 :D3_9_1 :D3_15_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_19_0" type="internal" x="555.44" y="550.89" incLanes=":D3_7_0 C3D3_1 C3D3_2" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_20_0" type="internal" x="556.40" y="543.92" incLanes=":D3_8_0" intLanes=":D3_3_0 :D3_13_0 :D3_13_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_21_0" type="internal" x="550.89" y="544.56" incLanes=":D3_11_0 top3D3_1 top3D3_2" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_22_0" type="internal" x="543.92" y="543.60" incLanes=":D3_12_0" intLanes=":D3_1_0 :D3_1_1 :D3_7_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_23_0" type="internal" x="544.56" y="549.11" incLanes=":D3_15_0 right3D3_1 right3D3_2" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0 :D3_c0_0 :D3_c3_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="2" toLane="2" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="A0A1" to="A1left1" fromLane="2" toLane="2" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_13_1" tl="B0" linkIndex="14" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_15_0" tl="B0" linkIndex="15" dir="l" state="o"/>
    <connection from="A1A0" to="A0left0" fromLane="1" toLane="1" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="o"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="o"/>
    <connection from="A1A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="2" toLane="2" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="o"/>
    <connection from="A1A2" to="A2left2" fromLane="2" toLane="2" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_8_0" tl="A3" linkIndex="8" dir="r" state="o"/>
    <connection from="A2A3" to="A3top0" fromLane="1" toLane="1" via=":A3_9_0" tl="A3" linkIndex="9" dir="s" state="o"/>
    <connection from="A2A3" to="A3top0" fromLane="2" toLane="2" via=":A3_9_1" tl="A3" linkIndex="10" dir="s" state="o"/>
    <connection from="A2A3" to="A3left3" fromLane="2" toLane="2" via=":A3_11_0" tl="A3" linkIndex="11" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="2" toLane="2" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="2" toLane="2" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="2" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="2" toLane="2" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="A3B3" to="B3top1" fromLane="2" toLane="2" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_5_1" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_7_0" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_12_0" tl="C0" linkIndex="12" dir="r" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_13_0" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="2" toLane="2" via=":C0_13_1" tl="C0" linkIndex="14" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_15_0" tl="C0" linkIndex="15" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="2" toLane="2" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="o"/>
    <connection from="B1B0" to="B0bottom1" fromLane="2" toLane="2" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="2" toLane="2" via=":A2_5_1" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="o"/>
    <connection from="B2B3" to="B3top1" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="o"/>
    <connection from="B2B3" to="B3top1" fromLane="2" toLane="2" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="2" toLane="2" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="2" toLane="2" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3top0" fromLane="1" toLane="1" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="2" toLane="2" via=":A3_5_1" tl="A3" linkIndex="6" dir="s" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="2" via=":A3_7_0" tl="A3" linkIndex="7" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="2" toLane="2" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="2" toLane="2" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3top2" fromLane="2" toLane="2" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="2" toLane="2" via=":B0_7_0" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_12_0" tl="D0" linkIndex="12" dir="r" state="o"/>
    <connection from="C0D0" to="D0right0" fromLane="1" toLane="1" via=":D0_13_0" tl="D0" linkIndex="13" dir="s" state="o"/>
    <connection from="C0D0" to="D0right0" fromLane="2" toLane="2" via=":D0_13_1" tl="D0" linkIndex="14" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="2" toLane="2" via=":D0_15_0" tl="D0" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="o"/>
    <connection from="C1C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="2" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="2" toLane="2" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1right1" fromLane="1" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1right1" fromLane="2" toLane="2" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="2" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="o"/>
    <connection from="C2C3" to="C3top2" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="o"/>
    <connection from="C2C3" to="C3top2" fromLane="2" toLane="2" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2" to="D2right2" fromLane="1" toLane="1" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2right2" fromLane="2" toLane="2" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="2" toLane="2" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3top1" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="2" toLane="2" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="2" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_12_0" tl="D3" linkIndex="12" dir="r" state="o"/>
    <connection from="C3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_13_0" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3D3" to="D3right3" fromLane="2" toLane="2" via=":D3_13_1" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3D3" to="D3top3" fromLane="2" toLane="2" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="2" toLane="2" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_7_0" tl="C0" linkIndex="7" dir="l" state="o"/>
    <connection from="D0D1" to="D1right1" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="2" toLane="2" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="2" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="o"/>
    <connection from="D1D0" to="D0bottom3" fromLane="2" toLane="2" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="o"/>
    <connection from="D1D0" to="D0right0" fromLane="2" toLane="2" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D2right2" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="2" toLane="2" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="2" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="2" toLane="2" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="o"/>
    <connection from="D2D1" to="D1right1" fromLane="2" toLane="2" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D3" to="D3right3" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="r" state="o"/>
    <connection from="D2D3" to="D3top3" fromLane="1" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="s" state="o"/>
    <connection from="D2D3" to="D3top3" fromLane="2" toLane="2" via=":D3_9_1" tl="D3" linkIndex="10" dir="s" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="2" toLane="2" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D3C3" to="C3top2" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="2" toLane="2" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="2" toLane="2" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="o"/>
    <connection from="D3D2" to="D2right2" fromLane="2" toLane="2" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_9_1" tl="A0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom1B0" to="B0B1" fromLane="2" toLane="2" via=":B0_9_1" tl="B0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom1B0" to="B0A0" fromLane="2" toLane="2" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0D0" fromLane="1" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_0" tl="C0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom2C0" to="C0C1" fromLane="2" toLane="2" via=":C0_9_1" tl="C0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom2C0" to="C0B0" fromLane="2" toLane="2" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0right0" fromLane="1" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_9_0" tl="D0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom3D0" to="D0D1" fromLane="2" toLane="2" via=":D0_9_1" tl="D0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom3D0" to="D0C0" fromLane="2" toLane="2" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="2" toLane="2" via=":A0_13_1" tl="A0" linkIndex="14" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_15_0" tl="A0" linkIndex="15" dir="l" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="2" toLane="2" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="2" toLane="2" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_12_0" tl="A2" linkIndex="12" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_13_0" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="2" toLane="2" via=":A2_13_1" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="2" toLane="2" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_12_0" tl="A3" linkIndex="12" dir="r" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_13_0" tl="A3" linkIndex="13" dir="s" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="2" toLane="2" via=":A3_13_1" tl="A3" linkIndex="14" dir="s" state="o"/>
    <connection from="left3A3" to="A3top0" fromLane="2" toLane="2" via=":A3_15_0" tl="A3" linkIndex="15" dir="l" state="o"/>
    <connection from="right0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_0" tl="D0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0D0" to="D0C0" fromLane="2" toLane="2" via=":D0_5_1" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0D0" to="D0bottom3" fromLane="2" toLane="2" via=":D0_7_0" tl="D0" linkIndex="7" dir="l" state="o"/>
    <connection from="right1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="right1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="right1D1" to="D1C1" fromLane="2" toLane="2" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1D1" to="D1D0" fromLane="2" toLane="2" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="right2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="right2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="right2D2" to="D2C2" fromLane="2" toLane="2" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="right2D2" to="D2D1" fromLane="2" toLane="2" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="right3D3" to="D3top3" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="right3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="right3D3" to="D3C3" fromLane="2" toLane="2" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="right3D3" to="D3D2" fromLane="2" toLane="2" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A3" to="A3left3" fromLane="1" toLane="1" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="o"/>
    <connection from="top0A3" to="A3A2" fromLane="1" toLane="1" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="o"/>
    <connection from="top0A3" to="A3A2" fromLane="2" toLane="2" via=":A3_1_1" tl="A3" linkIndex="2" dir="s" state="o"/>
    <connection from="top0A3" to="A3B3" fromLane="2" toLane="2" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="top1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="top1B3" to="B3B2" fromLane="2" toLane="2" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="o"/>
    <connection from="top1B3" to="B3C3" fromLane="2" toLane="2" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="top2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="o"/>
    <connection from="top2C3" to="C3C2" fromLane="2" toLane="2" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="o"/>
    <connection from="top2C3" to="C3D3" fromLane="2" toLane="2" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="top3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="top3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="o"/>
    <connection from="top3D3" to="D3D2" fromLane="2" toLane="2" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="o"/>
    <connection from="top3D3" to="D3right3" fromLane="2" toLane="2" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="1" via=":A0_16_0" dir="r" state="m"/>
    <connection from=":A0_16" to="A0left0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="2" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="1" via=":A0_18_0" dir="r" state="m"/>
    <connection from=":A0_18" to="A0A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="2" via=":A0_19_0" dir="l" state="m"/>
    <connection from=":A0_19" to="A0bottom0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="1" via=":A0_20_0" dir="r" state="m"/>
    <connection from=":A0_20" to="A0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="2" via=":A0_21_0" dir="l" state="m"/>
    <connection from=":A0_21" to="A0left0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="1" via=":A0_22_0" dir="r" state="m"/>
    <connection from=":A0_22" to="A0bottom0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="2" via=":A0_23_0" dir="l" state="m"/>
    <connection from=":A0_23" to="A0A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="1" via=":A1_16_0" dir="r" state="m"/>
    <connection from=":A1_16" to="A1left1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="2" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="1" via=":A1_18_0" dir="r" state="m"/>
    <connection from=":A1_18" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="2" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" via=":A1_20_0" dir="r" state="m"/>
    <connection from=":A1_20" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="2" via=":A1_21_0" dir="l" state="m"/>
    <connection from=":A1_21" to="A1left1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="1" via=":A1_22_0" dir="r" state="m"/>
    <connection from=":A1_22" to="A1A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="2" via=":A1_23_0" dir="l" state="m"/>
    <connection from=":A1_23" to="A1A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="1" via=":A2_16_0" dir="r" state="m"/>
    <connection from=":A2_16" to="A2left2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="2" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="1" via=":A2_18_0" dir="r" state="m"/>
    <connection from=":A2_18" to="A2A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="2" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="1" via=":A2_20_0" dir="r" state="m"/>
    <connection from=":A2_20" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="2" via=":A2_21_0" dir="l" state="m"/>
    <connection from=":A2_21" to="A2left2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="1" via=":A2_22_0" dir="r" state="m"/>
    <connection from=":A2_22" to="A2A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="2" via=":A2_23_0" dir="l" state="m"/>
    <connection from=":A2_23" to="A2A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="1" via=":A3_16_0" dir="r" state="m"/>
    <connection from=":A3_16" to="A3left3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="2" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_4" to="A3top0" fromLane="0" toLane="1" via=":A3_18_0" dir="r" state="m"/>
    <connection from=":A3_18" to="A3top0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_5" to="A3left3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A2" fromLane="0" toLane="2" via=":A3_19_0" dir="l" state="m"/>
    <connection from=":A3_19" to="A3A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="1" via=":A3_20_0" dir="r" state="m"/>
    <connection from=":A3_20" to="A3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_9" to="A3top0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_11" to="A3left3" fromLane="0" toLane="2" via=":A3_21_0" dir="l" state="m"/>
    <connection from=":A3_21" to="A3left3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_12" to="A3A2" fromLane="0" toLane="1" via=":A3_22_0" dir="r" state="m"/>
    <connection from=":A3_22" to="A3A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_13" to="A3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_15" to="A3top0" fromLane="0" toLane="2" via=":A3_23_0" dir="l" state="m"/>
    <connection from=":A3_23" to="A3top0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_16_0" dir="r" state="m"/>
    <connection from=":B0_16" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="2" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="1" via=":B0_18_0" dir="r" state="m"/>
    <connection from=":B0_18" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="2" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0bottom1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="1" via=":B0_20_0" dir="r" state="m"/>
    <connection from=":B0_20" to="B0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="2" via=":B0_21_0" dir="l" state="m"/>
    <connection from=":B0_21" to="B0A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="1" via=":B0_22_0" dir="r" state="m"/>
    <connection from=":B0_22" to="B0bottom1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="2" via=":B0_23_0" dir="l" state="m"/>
    <connection from=":B0_23" to="B0B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="2" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="r" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="2" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="1" via=":B1_22_0" dir="r" state="m"/>
    <connection from=":B1_22" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="2" via=":B1_23_0" dir="l" state="m"/>
    <connection from=":B1_23" to="B1B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="2" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="r" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="2" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="r" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="2" via=":B2_23_0" dir="l" state="m"/>
    <connection from=":B2_23" to="B2B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" via=":B3_16_0" dir="r" state="m"/>
    <connection from=":B3_16" to="B3A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="2" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_4" to="B3top1" fromLane="0" toLane="1" via=":B3_18_0" dir="r" state="m"/>
    <connection from=":B3_18" to="B3top1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="2" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="1" via=":B3_20_0" dir="r" state="m"/>
    <connection from=":B3_20" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_9" to="B3top1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="2" via=":B3_21_0" dir="l" state="m"/>
    <connection from=":B3_21" to="B3A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="1" via=":B3_22_0" dir="r" state="m"/>
    <connection from=":B3_22" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_15" to="B3top1" fromLane="0" toLane="2" via=":B3_23_0" dir="l" state="m"/>
    <connection from=":B3_23" to="B3top1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" via=":C0_16_0" dir="r" state="m"/>
    <connection from=":C0_16" to="C0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="2" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0D0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="1" via=":C0_18_0" dir="r" state="m"/>
    <connection from=":C0_18" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="2" via=":C0_19_0" dir="l" state="m"/>
    <connection from=":C0_19" to="C0bottom2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="1" via=":C0_20_0" dir="r" state="m"/>
    <connection from=":C0_20" to="C0D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="2" via=":C0_21_0" dir="l" state="m"/>
    <connection from=":C0_21" to="C0B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="1" via=":C0_22_0" dir="r" state="m"/>
    <connection from=":C0_22" to="C0bottom2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="2" via=":C0_23_0" dir="l" state="m"/>
    <connection from=":C0_23" to="C0C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_16_0" dir="r" state="m"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="2" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_18_0" dir="r" state="m"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="2" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="1" via=":C1_20_0" dir="r" state="m"/>
    <connection from=":C1_20" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="2" via=":C1_21_0" dir="l" state="m"/>
    <connection from=":C1_21" to="C1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="1" via=":C1_22_0" dir="r" state="m"/>
    <connection from=":C1_22" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="2" via=":C1_23_0" dir="l" state="m"/>
    <connection from=":C1_23" to="C1C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_16_0" dir="r" state="m"/>
    <connection from=":C2_16" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="2" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="2" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="1" via=":C2_20_0" dir="r" state="m"/>
    <connection from=":C2_20" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="2" via=":C2_21_0" dir="l" state="m"/>
    <connection from=":C2_21" to="C2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="1" via=":C2_22_0" dir="r" state="m"/>
    <connection from=":C2_22" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="2" via=":C2_23_0" dir="l" state="m"/>
    <connection from=":C2_23" to="C2C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" via=":C3_16_0" dir="r" state="m"/>
    <connection from=":C3_16" to="C3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="2" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_4" to="C3top2" fromLane="0" toLane="1" via=":C3_18_0" dir="r" state="m"/>
    <connection from=":C3_18" to="C3top2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="2" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="1" via=":C3_20_0" dir="r" state="m"/>
    <connection from=":C3_20" to="C3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_9" to="C3top2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="2" via=":C3_21_0" dir="l" state="m"/>
    <connection from=":C3_21" to="C3B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="1" via=":C3_22_0" dir="r" state="m"/>
    <connection from=":C3_22" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_15" to="C3top2" fromLane="0" toLane="2" via=":C3_23_0" dir="l" state="m"/>
    <connection from=":C3_23" to="C3top2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" via=":D0_16_0" dir="r" state="m"/>
    <connection from=":D0_16" to="D0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_3" to="D0right0" fromLane="0" toLane="2" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0right0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="1" via=":D0_18_0" dir="r" state="m"/>
    <connection from=":D0_18" to="D0D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="2" via=":D0_19_0" dir="l" state="m"/>
    <connection from=":D0_19" to="D0bottom3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_8" to="D0right0" fromLane="0" toLane="1" via=":D0_20_0" dir="r" state="m"/>
    <connection from=":D0_20" to="D0right0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="2" via=":D0_21_0" dir="l" state="m"/>
    <connection from=":D0_21" to="D0C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="1" via=":D0_22_0" dir="r" state="m"/>
    <connection from=":D0_22" to="D0bottom3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_13" to="D0right0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_13" to="D0right0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="2" via=":D0_23_0" dir="l" state="m"/>
    <connection from=":D0_23" to="D0D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_3" to="D1right1" fromLane="0" toLane="2" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1right1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="1" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="2" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_8" to="D1right1" fromLane="0" toLane="1" via=":D1_20_0" dir="r" state="m"/>
    <connection from=":D1_20" to="D1right1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="2" via=":D1_21_0" dir="l" state="m"/>
    <connection from=":D1_21" to="D1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="1" via=":D1_22_0" dir="r" state="m"/>
    <connection from=":D1_22" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_13" to="D1right1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1right1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="2" via=":D1_23_0" dir="l" state="m"/>
    <connection from=":D1_23" to="D1D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" via=":D2_16_0" dir="r" state="m"/>
    <connection from=":D2_16" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_3" to="D2right2" fromLane="0" toLane="2" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2right2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="1" via=":D2_18_0" dir="r" state="m"/>
    <connection from=":D2_18" to="D2D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="2" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_8" to="D2right2" fromLane="0" toLane="1" via=":D2_20_0" dir="r" state="m"/>
    <connection from=":D2_20" to="D2right2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="2" via=":D2_21_0" dir="l" state="m"/>
    <connection from=":D2_21" to="D2C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="r" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_13" to="D2right2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_13" to="D2right2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="2" via=":D2_23_0" dir="l" state="m"/>
    <connection from=":D2_23" to="D2D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" via=":D3_16_0" dir="r" state="m"/>
    <connection from=":D3_16" to="D3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_3" to="D3right3" fromLane="0" toLane="2" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3right3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_4" to="D3top3" fromLane="0" toLane="1" via=":D3_18_0" dir="r" state="m"/>
    <connection from=":D3_18" to="D3top3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="2" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_8" to="D3right3" fromLane="0" toLane="1" via=":D3_20_0" dir="r" state="m"/>
    <connection from=":D3_20" to="D3right3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_9" to="D3top3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="2" via=":D3_21_0" dir="l" state="m"/>
    <connection from=":D3_21" to="D3C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="1" via=":D3_22_0" dir="r" state="m"/>
    <connection from=":D3_22" to="D3D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_13" to="D3right3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3right3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_15" to="D3top3" fromLane="0" toLane="2" via=":D3_23_0" dir="l" state="m"/>
    <connection from=":D3_23" to="D3top3" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c1" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c2" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c3" to=":A0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to=":A0_c3" fromLane="0" toLane="0" tl="A0" linkIndex="19" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" tl="A0" linkIndex="16" dir="s" state="M"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w2" to=":A0_c1" fromLane="0" toLane="0" tl="A0" linkIndex="17" dir="s" state="M"/>
    <connection from=":A0_w2" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom0A0" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w3" to=":A0_c2" fromLane="0" toLane="0" tl="A0" linkIndex="18" dir="s" state="M"/>
    <connection from=":A0_w3" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left0A0" to=":A0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c3" fromLane="0" toLane="0" tl="A1" linkIndex="19" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="16" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="17" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="18" dir="s" state="M"/>
    <connection from=":A1_w3" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left1A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c3" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c3" fromLane="0" toLane="0" tl="A2" linkIndex="19" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="16" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="17" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w3" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="18" dir="s" state="M"/>
    <connection from=":A2_w3" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left2A2" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c2" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c3" to=":A3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to=":A3_c3" fromLane="0" toLane="0" tl="A3" linkIndex="19" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top0A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" tl="A3" linkIndex="16" dir="s" state="M"/>
    <connection from=":A3_w1" to="A3top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c1" fromLane="0" toLane="0" tl="A3" linkIndex="17" dir="s" state="M"/>
    <connection from=":A3_w2" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w3" to=":A3_c2" fromLane="0" toLane="0" tl="A3" linkIndex="18" dir="s" state="M"/>
    <connection from=":A3_w3" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left3A3" to=":A3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c3" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c3" fromLane="0" toLane="0" tl="B0" linkIndex="19" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="16" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="17" dir="s" state="M"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom1B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w3" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="18" dir="s" state="M"/>
    <connection from=":B0_w3" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="19" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="16" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="17" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="18" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" tl="B2" linkIndex="19" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="16" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="17" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="18" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" tl="B3" linkIndex="19" dir="s" state="M"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top1B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" tl="B3" linkIndex="16" dir="s" state="M"/>
    <connection from=":B3_w1" to="B3top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" tl="B3" linkIndex="17" dir="s" state="M"/>
    <connection from=":B3_w2" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" tl="B3" linkIndex="18" dir="s" state="M"/>
    <connection from=":B3_w3" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c3" to=":C0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c3" fromLane="0" toLane="0" tl="C0" linkIndex="19" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" tl="C0" linkIndex="16" dir="s" state="M"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" tl="C0" linkIndex="17" dir="s" state="M"/>
    <connection from=":C0_w2" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom2C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w3" to=":C0_c2" fromLane="0" toLane="0" tl="C0" linkIndex="18" dir="s" state="M"/>
    <connection from=":C0_w3" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" tl="C1" linkIndex="19" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="16" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="17" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="18" dir="s" state="M"/>
    <connection from=":C1_w3" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="19" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="16" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="17" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="18" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c3" fromLane="0" toLane="0" tl="C3" linkIndex="19" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top2C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" tl="C3" linkIndex="16" dir="s" state="M"/>
    <connection from=":C3_w1" to="C3top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" tl="C3" linkIndex="17" dir="s" state="M"/>
    <connection from=":C3_w2" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w3" to=":C3_c2" fromLane="0" toLane="0" tl="C3" linkIndex="18" dir="s" state="M"/>
    <connection from=":C3_w3" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c1" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c2" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c3" to=":D0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to=":D0_c3" fromLane="0" toLane="0" tl="D0" linkIndex="19" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" tl="D0" linkIndex="16" dir="s" state="M"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w2" to=":D0_c1" fromLane="0" toLane="0" tl="D0" linkIndex="17" dir="s" state="M"/>
    <connection from=":D0_w2" to="D0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom3D0" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w3" to=":D0_c2" fromLane="0" toLane="0" tl="D0" linkIndex="18" dir="s" state="M"/>
    <connection from=":D0_w3" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" tl="D1" linkIndex="19" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="16" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="17" dir="s" state="M"/>
    <connection from=":D1_w2" to="D1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="18" dir="s" state="M"/>
    <connection from=":D1_w3" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c3" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c3" fromLane="0" toLane="0" tl="D2" linkIndex="19" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" tl="D2" linkIndex="16" dir="s" state="M"/>
    <connection from=":D2_w1" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right2D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" tl="D2" linkIndex="17" dir="s" state="M"/>
    <connection from=":D2_w2" to="D2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w3" to=":D2_c2" fromLane="0" toLane="0" tl="D2" linkIndex="18" dir="s" state="M"/>
    <connection from=":D2_w3" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c3" fromLane="0" toLane="0" tl="D3" linkIndex="19" dir="s" state="M"/>
    <connection from=":D3_w0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top3D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" tl="D3" linkIndex="16" dir="s" state="M"/>
    <connection from=":D3_w1" to="D3top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" tl="D3" linkIndex="17" dir="s" state="M"/>
    <connection from=":D3_w2" to="D3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w3" to=":D3_c2" fromLane="0" toLane="0" tl="D3" linkIndex="18" dir="s" state="M"/>
    <connection from=":D3_w3" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
