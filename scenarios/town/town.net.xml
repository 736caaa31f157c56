<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="715.85,659.21" convBoundary="0.00,0.00,1542.52,1127.45" origBoundary="-715.85,-659.21,826.68,468.23" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="13.89" length="14.89" shape="726.11,660.63 722.34,660.82 718.63,661.41 715.14,662.59 712.03,664.55"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="11.04" length="19.63" shape="726.11,660.63 720.90,660.09 716.56,658.29 713.10,655.21 710.51,650.87"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="7.38" length="7.95" shape="726.11,660.63 720.75,660.05 718.68,658.55"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="7.38" length="9.63" shape="718.68,658.55 718.00,658.06 717.87,654.67 720.36,649.88"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="5.57" length="9.37" shape="722.99,651.70 721.66,654.25 721.73,656.06 723.20,657.12 726.06,657.43"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="13.89" length="16.92" shape="722.99,651.70 720.61,654.99 717.87,658.45 714.95,661.76 712.03,664.55"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="7.45" length="5.50" shape="722.99,651.70 719.41,655.70 719.28,655.74"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="7.45" length="11.87" shape="719.28,655.74 716.14,656.89 713.17,655.28 710.51,650.87"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="5.72" length="9.60" shape="713.45,649.60 714.90,651.99 716.54,652.83 718.36,652.13 720.36,649.88"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="9.95" length="15.83" shape="713.45,649.60 715.53,653.09 718.32,655.55 721.83,657.00 726.06,657.43"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="9.60" length="3.17" shape="713.45,649.60 714.43,652.62"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" speed="9.60" length="12.97" shape="714.43,652.62 714.99,654.31 715.26,658.37 714.28,661.78 712.03,664.55"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="8.36" length="12.05" shape="709.96,662.11 711.48,660.15 712.07,657.62 711.75,654.53 710.51,650.87"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" speed="13.89" length="16.09" shape="709.96,662.11 712.79,659.41 715.52,656.32 718.07,653.07 720.36,649.88"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="13.89" length="3.34" shape="709.96,662.11 712.81,660.38"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" speed="13.89" length="13.68" shape="712.81,660.38 713.38,660.03 717.56,658.59 721.97,657.74 726.06,657.43"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" speed="13.89" length="15.99" shape="653.43,723.25 650.26,720.97 647.12,718.34 644.19,715.49 641.64,712.53"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" speed="7.59" length="4.76" shape="653.43,723.25 650.13,720.32 650.00,720.00"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" speed="7.59" length="10.64" shape="650.00,720.00 648.90,717.27 649.75,714.09 652.67,710.79"/>
    </edge>
    <edge id=":10_2" function="internal">
        <lane id=":10_2_0" index="0" speed="5.98" length="9.08" shape="654.74,713.23 653.02,715.18 652.52,717.05 653.24,718.85 655.19,720.58"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" speed="8.11" length="15.10" shape="654.74,713.23 651.09,715.60 647.68,716.27 644.54,715.25 641.64,712.53"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" speed="6.64" length="9.78" shape="644.17,710.57 646.01,712.27 648.04,712.87 650.26,712.38 652.67,710.79"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" speed="13.89" length="14.94" shape="644.17,710.57 646.60,713.42 649.27,716.02 652.14,718.41 655.19,720.58"/>
    </edge>
    <edge id=":106_0" function="internal">
        <lane id=":106_0_0" index="0" speed="5.73" length="9.19" shape="204.42,647.17 203.17,644.75 201.62,643.70 199.79,644.03 197.66,645.73"/>
    </edge>
    <edge id=":106_1" function="internal">
        <lane id=":106_1_0" index="0" speed="13.89" length="15.34" shape="204.42,647.17 202.99,643.64 201.19,640.20 199.02,637.00 196.48,634.19"/>
    </edge>
    <edge id=":106_2" function="internal">
        <lane id=":106_2_0" index="0" speed="9.54" length="4.35" shape="204.42,647.17 203.38,642.95"/>
    </edge>
    <edge id=":106_12" function="internal">
        <lane id=":106_12_0" index="0" speed="9.54" length="11.54" shape="203.38,642.95 203.29,642.60 203.38,638.66 204.70,635.35 207.23,632.68"/>
    </edge>
    <edge id=":106_3" function="internal">
        <lane id=":106_3_0" index="0" speed="8.29" length="11.80" shape="209.15,635.24 207.39,637.16 206.52,639.61 206.53,642.58 207.44,646.09"/>
    </edge>
    <edge id=":106_4" function="internal">
        <lane id=":106_4_0" index="0" speed="13.89" length="15.58" shape="209.15,635.24 206.15,637.64 203.20,640.25 200.34,642.99 197.66,645.73"/>
    </edge>
    <edge id=":106_5" function="internal">
        <lane id=":106_5_0" index="0" speed="8.50" length="3.64" shape="209.15,635.24 205.95,636.98"/>
    </edge>
    <edge id=":106_13" function="internal">
        <lane id=":106_13_0" index="0" speed="8.50" length="10.36" shape="205.95,636.98 202.77,637.39 199.61,636.46 196.48,634.19"/>
    </edge>
    <edge id=":106_6" function="internal">
        <lane id=":106_6_0" index="0" speed="7.09" length="9.47" shape="198.67,631.86 200.81,633.42 202.95,634.08 205.09,633.83 207.23,632.68"/>
    </edge>
    <edge id=":106_7" function="internal">
        <lane id=":106_7_0" index="0" speed="13.89" length="16.84" shape="198.67,631.86 201.34,634.87 203.79,638.49 205.87,642.36 207.44,646.09"/>
    </edge>
    <edge id=":106_8" function="internal">
        <lane id=":106_8_0" index="0" speed="8.40" length="4.38" shape="198.67,631.86 201.02,634.99 201.10,635.45"/>
    </edge>
    <edge id=":106_14" function="internal">
        <lane id=":106_14_0" index="0" speed="8.40" length="11.46" shape="201.10,635.45 201.64,638.35 200.51,641.93 197.66,645.73"/>
    </edge>
    <edge id=":106_9" function="internal">
        <lane id=":106_9_0" index="0" speed="7.00" length="10.67" shape="195.34,643.52 197.37,640.88 198.24,638.45 197.94,636.22 196.48,634.19"/>
    </edge>
    <edge id=":106_10" function="internal">
        <lane id=":106_10_0" index="0" speed="13.89" length="16.11" shape="195.34,643.52 198.09,640.72 201.08,637.87 204.17,635.13 207.23,632.68"/>
    </edge>
    <edge id=":106_11" function="internal">
        <lane id=":106_11_0" index="0" speed="7.43" length="4.87" shape="195.34,643.52 199.15,640.48"/>
    </edge>
    <edge id=":106_15" function="internal">
        <lane id=":106_15_0" index="0" speed="7.43" length="11.55" shape="199.15,640.48 202.43,639.90 205.20,641.77 207.44,646.09"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" speed="5.58" length="9.35" shape="801.03,549.05 799.71,546.51 798.19,545.53 796.47,546.10 794.56,548.23"/>
    </edge>
    <edge id=":14_1" function="internal">
        <lane id=":14_1_0" index="0" speed="13.89" length="15.83" shape="801.03,549.05 795.39,534.26"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" speed="13.89" length="15.93" shape="798.36,533.06 804.04,547.95"/>
    </edge>
    <edge id=":14_3" function="internal">
        <lane id=":14_3_0" index="0" speed="11.28" length="3.65" shape="798.36,533.06 799.05,536.30 799.01,536.64"/>
    </edge>
    <edge id=":14_6" function="internal">
        <lane id=":14_6_0" index="0" speed="11.28" length="12.60" shape="799.01,536.64 798.64,539.91 797.15,543.89 794.56,548.23"/>
    </edge>
    <edge id=":14_4" function="internal">
        <lane id=":14_4_0" index="0" speed="10.17" length="13.10" shape="791.93,546.41 794.13,542.79 795.44,539.55 795.86,536.71 795.39,534.26"/>
    </edge>
    <edge id=":14_5" function="internal">
        <lane id=":14_5_0" index="0" speed="7.38" length="17.49" shape="791.93,546.41 795.51,542.43 798.72,541.35 801.56,543.19 804.04,547.95"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" speed="7.08" length="9.75" shape="673.47,564.95 672.16,562.89 670.36,561.66 668.07,561.25 665.30,561.66"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" speed="13.89" length="14.44" shape="673.47,564.95 667.81,551.67"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" speed="13.89" length="14.42" shape="670.75,550.42 676.41,563.69"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" speed="7.79" length="4.11" shape="670.75,550.42 671.79,554.40"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" speed="7.79" length="10.60" shape="671.79,554.40 671.23,557.60 669.07,560.02 665.30,561.66"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" speed="6.24" length="9.05" shape="664.45,558.58 666.77,557.57 668.10,556.08 668.44,554.11 667.81,551.67"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" speed="8.49" length="14.41" shape="664.45,558.58 668.47,558.00 671.80,558.66 674.44,560.55 676.41,563.69"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="6.11" length="9.84" shape="842.49,652.19 843.09,654.97 842.56,656.97 840.88,658.20 838.07,658.65"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="3.92" length="3.28" shape="838.02,655.45 838.95,655.30 839.51,654.89 839.69,654.22 839.49,653.30"/>
    </edge>
    <edge id=":217_0" function="internal">
        <lane id=":217_0_0" index="0" speed="10.35" length="1.70" shape="230.84,720.29 230.52,719.90 230.32,719.62 230.18,719.30 230.00,718.83"/>
    </edge>
    <edge id=":217_1" function="internal">
        <lane id=":217_1_0" index="0" speed="13.89" length="0.57" shape="233.02,717.75 233.07,717.91 233.12,718.02 233.19,718.11 233.29,718.24"/>
    </edge>
    <edge id=":219_0" function="internal">
        <lane id=":219_0_0" index="0" speed="4.30" length="1.16" shape="99.28,749.00 99.06,749.25 98.93,749.45 98.87,749.69 98.84,750.03"/>
    </edge>
    <edge id=":219_1" function="internal">
        <lane id=":219_1_0" index="0" speed="6.83" length="3.49" shape="95.65,749.89 95.72,748.86 95.90,748.16 96.28,747.55 96.97,746.79"/>
    </edge>
    <edge id=":225_0" function="internal">
        <lane id=":225_0_0" index="0" speed="7.04" length="3.13" shape="134.93,576.43 134.28,575.78 133.89,575.26 133.67,574.66 133.49,573.76"/>
    </edge>
    <edge id=":225_1" function="internal">
        <lane id=":225_1_0" index="0" speed="4.41" length="1.04" shape="136.64,573.20 136.70,573.50 136.78,573.70 136.90,573.88 137.12,574.09"/>
    </edge>
    <edge id=":227_0" function="internal">
        <lane id=":227_0_0" index="0" speed="6.52" length="8.60" shape="914.25,328.89 912.45,327.40 910.58,326.80 908.64,327.10 906.63,328.28"/>
    </edge>
    <edge id=":227_1" function="internal">
        <lane id=":227_1_0" index="0" speed="13.89" length="13.50" shape="914.25,328.89 911.94,326.24 909.96,323.69 908.15,321.01 906.37,317.98"/>
    </edge>
    <edge id=":227_2" function="internal">
        <lane id=":227_2_0" index="0" speed="13.89" length="12.76" shape="909.16,316.42 910.88,319.36 912.54,321.83 914.37,324.18 916.62,326.73"/>
    </edge>
    <edge id=":227_3" function="internal">
        <lane id=":227_3_0" index="0" speed="8.29" length="3.67" shape="909.16,316.42 910.43,319.72 910.43,319.86"/>
    </edge>
    <edge id=":227_6" function="internal">
        <lane id=":227_6_0" index="0" speed="8.29" length="9.71" shape="910.43,319.86 910.43,322.80 909.16,325.65 906.63,328.28"/>
    </edge>
    <edge id=":227_4" function="internal">
        <lane id=":227_4_0" index="0" speed="6.84" length="8.81" shape="904.64,325.78 906.32,324.04 907.17,322.16 907.19,320.14 906.37,317.98"/>
    </edge>
    <edge id=":227_5" function="internal">
        <lane id=":227_5_0" index="0" speed="8.02" length="13.51" shape="904.64,325.78 907.80,323.92 910.85,323.46 913.79,324.39 916.62,326.73"/>
    </edge>
    <edge id=":233_0" function="internal">
        <lane id=":233_0_0" index="0" speed="13.89" length="14.41" shape="616.43,331.40 604.84,322.84"/>
    </edge>
    <edge id=":233_1" function="internal">
        <lane id=":233_1_0" index="0" speed="7.56" length="4.13" shape="616.43,331.40 613.58,328.41"/>
    </edge>
    <edge id=":233_6" function="internal">
        <lane id=":233_6_0" index="0" speed="7.56" length="11.40" shape="613.58,328.41 613.35,328.17 612.40,325.01 613.59,321.93 616.91,318.94"/>
    </edge>
    <edge id=":233_2" function="internal">
        <lane id=":233_2_0" index="0" speed="5.94" length="9.09" shape="618.70,321.60 616.75,323.35 616.05,325.15 616.61,327.00 618.42,328.89"/>
    </edge>
    <edge id=":233_3" function="internal">
        <lane id=":233_3_0" index="0" speed="9.62" length="14.81" shape="618.70,321.60 614.88,323.66 611.30,324.55 607.96,324.28 604.84,322.84"/>
    </edge>
    <edge id=":233_4" function="internal">
        <lane id=":233_4_0" index="0" speed="8.36" length="11.00" shape="606.63,320.18 608.85,321.17 611.31,321.29 613.99,320.55 616.91,318.94"/>
    </edge>
    <edge id=":233_5" function="internal">
        <lane id=":233_5_0" index="0" speed="13.89" length="14.65" shape="606.63,320.18 618.42,328.89"/>
    </edge>
    <edge id=":239_0" function="internal">
        <lane id=":239_0_0" index="0" speed="13.89" length="15.67" shape="394.10,384.75 380.31,377.32"/>
    </edge>
    <edge id=":239_1" function="internal">
        <lane id=":239_1_0" index="0" speed="7.38" length="5.11" shape="394.10,384.75 389.97,381.74"/>
    </edge>
    <edge id=":239_6" function="internal">
        <lane id=":239_6_0" index="0" speed="7.38" length="12.26" shape="389.97,381.74 389.82,381.63 388.42,378.55 389.90,375.52 394.28,372.52"/>
    </edge>
    <edge id=":239_2" function="internal">
        <lane id=":239_2_0" index="0" speed="5.60" length="9.33" shape="395.73,375.37 393.38,376.98 392.58,378.61 393.34,380.27 395.64,381.94"/>
    </edge>
    <edge id=":239_3" function="internal">
        <lane id=":239_3_0" index="0" speed="11.51" length="16.11" shape="395.73,375.37 391.14,377.35 387.04,378.33 383.43,378.32 380.31,377.32"/>
    </edge>
    <edge id=":239_4" function="internal">
        <lane id=":239_4_0" index="0" speed="10.41" length="13.07" shape="381.79,374.49 384.17,375.20 387.05,375.11 390.42,374.22 394.28,372.52"/>
    </edge>
    <edge id=":239_5" function="internal">
        <lane id=":239_5_0" index="0" speed="13.89" length="15.73" shape="381.79,374.49 395.64,381.94"/>
    </edge>
    <edge id=":246_0" function="internal">
        <lane id=":246_0_0" index="0" speed="9.21" length="13.00" shape="813.96,151.79 811.70,148.39 809.31,146.02 806.77,144.70 804.10,144.42"/>
    </edge>
    <edge id=":246_1" function="internal">
        <lane id=":246_1_0" index="0" speed="13.89" length="17.75" shape="813.96,151.79 812.20,147.98 810.77,143.48 809.92,138.87 809.92,134.73"/>
    </edge>
    <edge id=":246_2" function="internal">
        <lane id=":246_2_0" index="0" speed="7.38" length="6.02" shape="813.96,151.79 811.99,146.88 812.09,146.16"/>
    </edge>
    <edge id=":246_12" function="internal">
        <lane id=":246_12_0" index="0" speed="7.38" length="11.33" shape="812.09,146.16 812.45,143.53 815.32,141.75 820.61,141.53"/>
    </edge>
    <edge id=":246_3" function="internal">
        <lane id=":246_3_0" index="0" speed="5.60" length="9.33" shape="820.33,144.72 817.49,144.84 815.94,145.79 815.70,147.59 816.75,150.24"/>
    </edge>
    <edge id=":246_4" function="internal">
        <lane id=":246_4_0" index="0" speed="13.89" length="16.25" shape="820.33,144.72 816.40,144.43 812.22,144.24 808.04,144.22 804.10,144.42"/>
    </edge>
    <edge id=":246_5" function="internal">
        <lane id=":246_5_0" index="0" speed="8.45" length="5.13" shape="820.33,144.72 815.30,143.71"/>
    </edge>
    <edge id=":246_13" function="internal">
        <lane id=":246_13_0" index="0" speed="8.45" length="11.44" shape="815.30,143.71 811.89,141.71 810.10,138.72 809.92,134.73"/>
    </edge>
    <edge id=":246_6" function="internal">
        <lane id=":246_6_0" index="0" speed="7.06" length="11.24" shape="813.09,135.17 813.26,137.68 814.57,139.58 817.02,140.86 820.61,141.53"/>
    </edge>
    <edge id=":246_7" function="internal">
        <lane id=":246_7_0" index="0" speed="13.89" length="15.74" shape="813.09,135.17 813.03,139.00 813.75,142.92 815.06,146.74 816.75,150.24"/>
    </edge>
    <edge id=":246_8" function="internal">
        <lane id=":246_8_0" index="0" speed="8.71" length="2.72" shape="813.09,135.17 812.39,137.80"/>
    </edge>
    <edge id=":246_14" function="internal">
        <lane id=":246_14_0" index="0" speed="8.71" length="11.35" shape="812.39,137.80 812.08,138.96 810.24,141.76 807.58,143.58 804.10,144.42"/>
    </edge>
    <edge id=":246_9" function="internal">
        <lane id=":246_9_0" index="0" speed="7.34" length="9.72" shape="803.82,141.23 806.17,140.65 807.97,139.37 809.22,137.40 809.92,134.73"/>
    </edge>
    <edge id=":246_10" function="internal">
        <lane id=":246_10_0" index="0" speed="13.89" length="16.81" shape="803.82,141.23 807.84,141.03 812.22,141.05 816.59,141.24 820.61,141.53"/>
    </edge>
    <edge id=":246_11" function="internal">
        <lane id=":246_11_0" index="0" speed="10.37" length="3.98" shape="803.82,141.23 807.46,141.54 807.75,141.68"/>
    </edge>
    <edge id=":246_15" function="internal">
        <lane id=":246_15_0" index="0" speed="10.37" length="12.70" shape="807.75,141.68 810.83,143.15 813.93,146.05 816.75,150.24"/>
    </edge>
    <edge id=":248_0" function="internal">
        <lane id=":248_0_0" index="0" speed="8.77" length="9.46" shape="984.98,400.85 982.78,400.82 980.65,401.40 978.60,402.59 976.62,404.40"/>
    </edge>
    <edge id=":248_1" function="internal">
        <lane id=":248_1_0" index="0" speed="13.08" length="12.65" shape="984.98,400.85 981.69,400.09 979.04,398.86 976.68,397.08 974.28,394.67"/>
    </edge>
    <edge id=":248_2" function="internal">
        <lane id=":248_2_0" index="0" speed="11.98" length="10.56" shape="976.64,392.51 978.75,394.77 980.46,396.20 982.47,397.08 985.46,397.69"/>
    </edge>
    <edge id=":248_3" function="internal">
        <lane id=":248_3_0" index="0" speed="8.02" length="3.61" shape="976.64,392.51 978.68,395.49"/>
    </edge>
    <edge id=":248_6" function="internal">
        <lane id=":248_6_0" index="0" speed="8.02" length="9.71" shape="978.68,395.49 979.36,398.46 978.67,401.43 976.62,404.40"/>
    </edge>
    <edge id=":248_4" function="internal">
        <lane id=":248_4_0" index="0" speed="6.52" length="8.47" shape="974.27,402.23 975.57,400.34 976.01,398.45 975.58,396.56 974.28,394.67"/>
    </edge>
    <edge id=":248_5" function="internal">
        <lane id=":248_5_0" index="0" speed="10.05" length="12.59" shape="974.27,402.23 976.86,399.89 979.59,398.35 982.45,397.62 985.46,397.69"/>
    </edge>
    <edge id=":25_0" function="internal">
        <lane id=":25_0_0" index="0" speed="7.63" length="11.20" shape="554.15,599.69 551.84,597.30 549.46,595.99 546.99,595.76 544.46,596.61"/>
    </edge>
    <edge id=":25_1" function="internal">
        <lane id=":25_1_0" index="0" speed="13.89" length="16.21" shape="554.15,599.69 551.80,596.53 549.42,593.11 547.16,589.61 545.18,586.20"/>
    </edge>
    <edge id=":25_2" function="internal">
        <lane id=":25_2_0" index="0" speed="7.49" length="4.77" shape="554.15,599.69 551.83,595.64 551.83,595.54"/>
    </edge>
    <edge id=":25_12" function="internal">
        <lane id=":25_12_0" index="0" speed="7.49" length="11.19" shape="551.83,595.54 551.71,592.33 553.80,589.74 558.08,587.90"/>
    </edge>
    <edge id=":25_3" function="internal">
        <lane id=":25_3_0" index="0" speed="5.83" length="9.13" shape="558.93,590.98 556.48,592.04 555.29,593.52 555.36,595.41 556.68,597.73"/>
    </edge>
    <edge id=":25_4" function="internal">
        <lane id=":25_4_0" index="0" speed="13.89" length="15.56" shape="558.93,590.98 555.25,592.09 551.53,593.40 547.90,594.91 544.46,596.61"/>
    </edge>
    <edge id=":25_5" function="internal">
        <lane id=":25_5_0" index="0" speed="9.23" length="4.55" shape="558.93,590.98 554.44,591.68"/>
    </edge>
    <edge id=":25_13" function="internal">
        <lane id=":25_13_0" index="0" speed="9.23" length="11.32" shape="554.44,591.68 550.65,591.12 547.56,589.30 545.18,586.20"/>
    </edge>
    <edge id=":25_6" function="internal">
        <lane id=":25_6_0" index="0" speed="7.95" length="11.53" shape="547.99,584.67 549.69,586.83 551.94,588.09 554.73,588.44 558.08,587.90"/>
    </edge>
    <edge id=":25_7" function="internal">
        <lane id=":25_7_0" index="0" speed="13.89" length="15.70" shape="547.99,584.67 549.93,588.01 552.09,591.36 554.37,594.64 556.68,597.73"/>
    </edge>
    <edge id=":25_8" function="internal">
        <lane id=":25_8_0" index="0" speed="8.00" length="3.89" shape="547.99,584.67 549.35,588.32"/>
    </edge>
    <edge id=":25_14" function="internal">
        <lane id=":25_14_0" index="0" speed="8.00" length="10.31" shape="549.35,588.32 549.22,591.53 547.59,594.29 544.46,596.61"/>
    </edge>
    <edge id=":25_9" function="internal">
        <lane id=":25_9_0" index="0" speed="6.50" length="9.03" shape="542.94,593.79 544.92,592.32 545.96,590.56 546.05,588.52 545.18,586.20"/>
    </edge>
    <edge id=":25_10" function="internal">
        <lane id=":25_10_0" index="0" speed="13.89" length="16.28" shape="542.94,593.79 546.48,592.05 550.35,590.45 554.30,589.04 558.08,587.90"/>
    </edge>
    <edge id=":25_11" function="internal">
        <lane id=":25_11_0" index="0" speed="8.95" length="4.22" shape="542.94,593.79 546.62,592.51 546.93,592.53"/>
    </edge>
    <edge id=":25_15" function="internal">
        <lane id=":25_15_0" index="0" speed="8.95" length="11.54" shape="546.93,592.53 550.14,592.74 553.49,594.48 556.68,597.73"/>
    </edge>
    <edge id=":263_0" function="internal">
        <lane id=":263_0_0" index="0" speed="7.96" length="10.58" shape="248.61,308.56 245.69,307.38 243.07,307.05 240.76,307.56 238.75,308.93"/>
    </edge>
    <edge id=":263_1" function="internal">
        <lane id=":263_1_0" index="0" speed="13.89" length="17.55" shape="248.61,308.56 245.23,306.20 241.97,302.91 239.19,299.19 237.24,295.52"/>
    </edge>
    <edge id=":263_2" function="internal">
        <lane id=":263_2_0" index="0" speed="7.82" length="5.32" shape="248.61,308.56 245.14,305.98 244.72,305.08"/>
    </edge>
    <edge id=":263_12" function="internal">
        <lane id=":263_12_0" index="0" speed="7.82" length="10.71" shape="244.72,305.08 243.73,302.94 244.36,299.44 247.04,295.47"/>
    </edge>
    <edge id=":263_3" function="internal">
        <lane id=":263_3_0" index="0" speed="6.28" length="9.90" shape="249.44,297.59 247.72,300.10 247.25,302.29 248.04,304.17 250.09,305.72"/>
    </edge>
    <edge id=":263_4" function="internal">
        <lane id=":263_4_0" index="0" speed="13.89" length="15.58" shape="249.44,297.59 238.75,308.93"/>
    </edge>
    <edge id=":263_5" function="internal">
        <lane id=":263_5_0" index="0" speed="7.44" length="5.03" shape="249.44,297.59 245.77,300.76 245.59,300.80"/>
    </edge>
    <edge id=":263_13" function="internal">
        <lane id=":263_13_0" index="0" speed="7.44" length="11.35" shape="245.59,300.80 242.51,301.47 239.67,299.73 237.24,295.52"/>
    </edge>
    <edge id=":263_6" function="internal">
        <lane id=":263_6_0" index="0" speed="5.74" length="9.18" shape="240.20,294.31 241.56,296.67 243.16,297.65 244.98,297.25 247.04,295.47"/>
    </edge>
    <edge id=":263_7" function="internal">
        <lane id=":263_7_0" index="0" speed="13.89" length="15.37" shape="240.20,294.31 241.92,297.72 244.19,300.89 246.94,303.62 250.09,305.72"/>
    </edge>
    <edge id=":263_8" function="internal">
        <lane id=":263_8_0" index="0" speed="9.85" length="3.64" shape="240.20,294.31 241.26,297.80"/>
    </edge>
    <edge id=":263_14" function="internal">
        <lane id=":263_14_0" index="0" speed="9.85" length="11.99" shape="241.26,297.80 241.56,298.78 241.77,302.71 240.84,306.09 238.75,308.93"/>
    </edge>
    <edge id=":263_9" function="internal">
        <lane id=":263_9_0" index="0" speed="8.62" length="11.81" shape="236.53,306.62 237.98,304.57 238.59,302.04 238.34,299.02 237.24,295.52"/>
    </edge>
    <edge id=":263_10" function="internal">
        <lane id=":263_10_0" index="0" speed="13.89" length="15.32" shape="236.53,306.62 247.04,295.47"/>
    </edge>
    <edge id=":263_11" function="internal">
        <lane id=":263_11_0" index="0" speed="9.26" length="3.49" shape="236.53,306.62 239.39,304.63"/>
    </edge>
    <edge id=":263_15" function="internal">
        <lane id=":263_15_0" index="0" speed="9.26" length="11.11" shape="239.39,304.63 242.60,303.81 246.17,304.18 250.09,305.72"/>
    </edge>
    <edge id=":265_0" function="internal">
        <lane id=":265_0_0" index="0" speed="6.26" length="10.66" shape="558.53,300.95 557.83,297.47 556.52,295.39 554.60,294.73 552.08,295.47"/>
    </edge>
    <edge id=":265_1" function="internal">
        <lane id=":265_1_0" index="0" speed="12.93" length="18.93" shape="558.53,300.95 558.45,295.54 559.29,290.82 561.07,286.78 563.76,283.41"/>
    </edge>
    <edge id=":265_2" function="internal">
        <lane id=":265_2_0" index="0" speed="7.38" length="18.18" shape="558.53,300.95 558.68,295.28 560.46,292.36 563.88,292.19 568.93,294.77"/>
    </edge>
    <edge id=":265_3" function="internal">
        <lane id=":265_3_0" index="0" speed="5.53" length="9.49" shape="567.14,297.42 564.51,296.08 562.72,296.17 561.79,297.69 561.71,300.65"/>
    </edge>
    <edge id=":265_4" function="internal">
        <lane id=":265_4_0" index="0" speed="10.66" length="15.96" shape="567.14,297.42 563.15,295.24 559.30,294.19 555.61,294.27 552.08,295.47"/>
    </edge>
    <edge id=":265_5" function="internal">
        <lane id=":265_5_0" index="0" speed="8.17" length="17.26" shape="567.14,297.42 562.97,293.88 561.01,290.36 561.28,286.87 563.76,283.41"/>
    </edge>
    <edge id=":265_6" function="internal">
        <lane id=":265_6_0" index="0" speed="6.72" length="11.29" shape="565.98,285.72 564.54,287.84 564.55,290.06 566.02,292.36 568.93,294.77"/>
    </edge>
    <edge id=":265_7" function="internal">
        <lane id=":265_7_0" index="0" speed="11.93" length="16.05" shape="565.98,285.72 563.76,288.52 562.31,291.94 561.63,295.98 561.71,300.65"/>
    </edge>
    <edge id=":265_8" function="internal">
        <lane id=":265_8_0" index="0" speed="13.89" length="17.02" shape="565.98,285.72 562.91,288.39 559.34,291.04 555.62,293.47 552.08,295.47"/>
    </edge>
    <edge id=":265_9" function="internal">
        <lane id=":265_9_0" index="0" speed="13.89" length="16.09" shape="550.62,292.62 554.04,290.71 557.51,288.46 560.81,285.99 563.76,283.41"/>
    </edge>
    <edge id=":265_10" function="internal">
        <lane id=":265_10_0" index="0" speed="11.71" length="19.38" shape="550.62,292.62 554.99,291.11 559.50,290.96 564.15,292.18 568.93,294.77"/>
    </edge>
    <edge id=":265_11" function="internal">
        <lane id=":265_11_0" index="0" speed="7.82" length="17.41" shape="550.62,292.62 555.01,291.23 558.32,292.11 560.56,295.25 561.71,300.65"/>
    </edge>
    <edge id=":276_0" function="internal">
        <lane id=":276_0_0" index="0" speed="13.89" length="0.88" shape="979.54,158.94 979.33,158.79 979.17,158.71 978.99,158.66 978.73,158.64"/>
    </edge>
    <edge id=":276_1" function="internal">
        <lane id=":276_1_0" index="0" speed="7.48" length="2.63" shape="979.01,155.45 979.78,155.53 980.31,155.66 980.79,155.91 981.42,156.35"/>
    </edge>
    <edge id=":288_0" function="internal">
        <lane id=":288_0_0" index="0" speed="6.43" length="10.12" shape="707.38,160.33 705.40,157.89 703.37,156.74 701.29,156.87 699.16,158.28"/>
    </edge>
    <edge id=":288_1" function="internal">
        <lane id=":288_1_0" index="0" speed="7.43" length="16.49" shape="707.38,160.33 705.33,155.88 705.56,152.55 708.07,150.34 712.85,149.25"/>
    </edge>
    <edge id=":288_2" function="internal">
        <lane id=":288_2_0" index="0" speed="5.72" length="9.20" shape="713.13,152.44 710.47,153.05 709.07,154.28 708.94,156.14 710.08,158.62"/>
    </edge>
    <edge id=":288_3" function="internal">
        <lane id=":288_3_0" index="0" speed="13.89" length="15.40" shape="713.13,152.44 709.36,153.05 705.64,154.23 702.17,155.97 699.16,158.28"/>
    </edge>
    <edge id=":288_4" function="internal">
        <lane id=":288_4_0" index="0" speed="13.89" length="17.49" shape="696.95,155.97 700.26,153.52 704.39,151.48 708.77,150.00 712.85,149.25"/>
    </edge>
    <edge id=":288_5" function="internal">
        <lane id=":288_5_0" index="0" speed="7.94" length="5.11" shape="696.95,155.97 700.44,153.58 701.32,153.49"/>
    </edge>
    <edge id=":288_6" function="internal">
        <lane id=":288_6_0" index="0" speed="7.94" length="10.94" shape="701.32,153.49 703.80,153.22 707.01,154.90 710.08,158.62"/>
    </edge>
    <edge id=":290_0" function="internal">
        <lane id=":290_0_0" index="0" speed="7.65" length="11.28" shape="1133.30,429.55 1132.82,426.82 1131.44,424.72 1129.17,423.24 1126.00,422.37"/>
    </edge>
    <edge id=":290_1" function="internal">
        <lane id=":290_1_0" index="0" speed="13.89" length="15.71" shape="1133.30,429.55 1133.13,425.69 1132.72,421.72 1132.12,417.77 1131.37,413.98"/>
    </edge>
    <edge id=":290_2" function="internal">
        <lane id=":290_2_0" index="0" speed="7.88" length="3.88" shape="1133.30,429.55 1133.81,425.70"/>
    </edge>
    <edge id=":290_12" function="internal">
        <lane id=":290_12_0" index="0" speed="7.88" length="10.58" shape="1133.81,425.70 1133.82,425.58 1135.50,422.82 1138.33,421.27 1142.31,420.92"/>
    </edge>
    <edge id=":290_3" function="internal">
        <lane id=":290_3_0" index="0" speed="6.36" length="9.04" shape="1142.14,424.11 1139.64,424.33 1137.87,425.30 1136.83,427.03 1136.50,429.51"/>
    </edge>
    <edge id=":290_4" function="internal">
        <lane id=":290_4_0" index="0" speed="13.89" length="16.24" shape="1142.14,424.11 1138.20,423.83 1134.05,423.42 1129.90,422.92 1126.00,422.37"/>
    </edge>
    <edge id=":290_5" function="internal">
        <lane id=":290_5_0" index="0" speed="9.46" length="4.25" shape="1142.14,424.11 1138.23,423.30 1138.01,423.16"/>
    </edge>
    <edge id=":290_13" function="internal">
        <lane id=":290_13_0" index="0" speed="9.46" length="11.76" shape="1138.01,423.16 1135.13,421.34 1132.85,418.23 1131.37,413.98"/>
    </edge>
    <edge id=":290_6" function="internal">
        <lane id=":290_6_0" index="0" speed="8.20" length="11.82" shape="1134.50,413.29 1135.59,416.50 1137.26,418.84 1139.50,420.31 1142.31,420.92"/>
    </edge>
    <edge id=":290_7" function="internal">
        <lane id=":290_7_0" index="0" speed="13.89" length="16.36" shape="1134.50,413.29 1135.26,417.18 1135.88,421.35 1136.31,425.55 1136.50,429.51"/>
    </edge>
    <edge id=":290_8" function="internal">
        <lane id=":290_8_0" index="0" speed="7.50" length="4.78" shape="1134.50,413.29 1134.86,417.89 1134.79,418.05"/>
    </edge>
    <edge id=":290_14" function="internal">
        <lane id=":290_14_0" index="0" speed="7.50" length="11.06" shape="1134.79,418.05 1133.56,420.93 1130.61,422.43 1126.00,422.37"/>
    </edge>
    <edge id=":290_9" function="internal">
        <lane id=":290_9_0" index="0" speed="5.86" length="9.12" shape="1126.48,419.21 1129.14,419.24 1130.84,418.38 1131.58,416.63 1131.37,413.98"/>
    </edge>
    <edge id=":290_10" function="internal">
        <lane id=":290_10_0" index="0" speed="13.89" length="15.93" shape="1126.48,419.21 1130.34,419.76 1134.38,420.24 1138.43,420.64 1142.31,420.92"/>
    </edge>
    <edge id=":290_11" function="internal">
        <lane id=":290_11_0" index="0" speed="8.97" length="4.64" shape="1126.48,419.21 1130.82,420.42 1130.93,420.49"/>
    </edge>
    <edge id=":290_15" function="internal">
        <lane id=":290_15_0" index="0" speed="8.97" length="11.20" shape="1130.93,420.49 1133.94,422.54 1135.83,425.57 1136.50,429.51"/>
    </edge>
    <edge id=":294_0" function="internal">
        <lane id=":294_0_0" index="0" speed="12.89" length="18.39" shape="839.53,560.36 839.29,555.51 840.04,551.05 841.78,546.97 844.50,543.29"/>
    </edge>
    <edge id=":294_1" function="internal">
        <lane id=":294_1_0" index="0" speed="7.41" length="6.34" shape="839.53,560.36 839.48,555.37 840.12,554.18"/>
    </edge>
    <edge id=":294_6" function="internal">
        <lane id=":294_6_0" index="0" speed="7.41" length="10.33" shape="840.12,554.18 841.06,552.42 844.28,551.51 849.14,552.63"/>
    </edge>
    <edge id=":294_2" function="internal">
        <lane id=":294_2_0" index="0" speed="5.69" length="9.22" shape="848.01,555.62 845.32,555.00 843.54,555.51 842.67,557.14 842.69,559.90"/>
    </edge>
    <edge id=":294_3" function="internal">
        <lane id=":294_3_0" index="0" speed="7.60" length="16.42" shape="848.01,555.62 843.65,553.29 841.62,550.46 841.90,547.12 844.50,543.29"/>
    </edge>
    <edge id=":294_4" function="internal">
        <lane id=":294_4_0" index="0" speed="5.97" length="9.63" shape="846.85,545.45 845.38,547.66 845.27,549.59 846.52,551.25 849.14,552.63"/>
    </edge>
    <edge id=":294_5" function="internal">
        <lane id=":294_5_0" index="0" speed="11.88" length="15.55" shape="846.85,545.45 844.57,548.56 843.11,552.00 842.49,555.78 842.69,559.90"/>
    </edge>
    <edge id=":303_0" function="internal">
        <lane id=":303_0_0" index="0" speed="6.07" length="8.68" shape="582.74,498.40 580.32,498.67 578.52,498.06 577.33,496.58 576.75,494.21"/>
    </edge>
    <edge id=":303_1" function="internal">
        <lane id=":303_1_0" index="0" speed="3.90" length="2.89" shape="579.94,493.91 580.13,494.70 580.53,495.19 581.13,495.40 581.94,495.31"/>
    </edge>
    <edge id=":33_0" function="internal">
        <lane id=":33_0_0" index="0" speed="5.63" length="9.28" shape="742.80,787.32 741.10,785.08 739.43,784.34 737.77,785.11 736.13,787.39"/>
    </edge>
    <edge id=":33_1" function="internal">
        <lane id=":33_1_0" index="0" speed="13.89" length="15.65" shape="742.80,787.32 740.77,784.03 738.39,780.83 735.69,777.92 732.70,775.53"/>
    </edge>
    <edge id=":33_2" function="internal">
        <lane id=":33_2_0" index="0" speed="9.66" length="4.60" shape="742.80,787.32 740.92,783.13"/>
    </edge>
    <edge id=":33_12" function="internal">
        <lane id=":33_12_0" index="0" speed="9.66" length="11.82" shape="740.92,783.13 740.77,782.79 740.09,778.73 740.77,775.16 742.80,772.07"/>
    </edge>
    <edge id=":33_3" function="internal">
        <lane id=":33_3_0" index="0" speed="8.44" length="12.31" shape="745.12,774.28 743.73,776.49 743.34,779.13 743.96,782.22 745.58,785.75"/>
    </edge>
    <edge id=":33_4" function="internal">
        <lane id=":33_4_0" index="0" speed="13.89" length="15.95" shape="745.12,774.28 742.60,777.24 740.22,780.54 738.05,784.00 736.13,787.39"/>
    </edge>
    <edge id=":33_5" function="internal">
        <lane id=":33_5_0" index="0" speed="8.44" length="3.53" shape="745.12,774.28 742.35,776.47"/>
    </edge>
    <edge id=":33_13" function="internal">
        <lane id=":33_13_0" index="0" speed="8.44" length="10.22" shape="742.35,776.47 742.27,776.53 739.25,777.49 736.06,777.16 732.70,775.53"/>
    </edge>
    <edge id=":33_6" function="internal">
        <lane id=":33_6_0" index="0" speed="7.02" length="9.23" shape="734.46,772.86 736.73,773.97 738.88,774.20 740.90,773.57 742.80,772.07"/>
    </edge>
    <edge id=":33_7" function="internal">
        <lane id=":33_7_0" index="0" speed="13.89" length="17.14" shape="734.46,772.86 737.61,775.42 740.66,778.70 743.39,782.28 745.58,785.75"/>
    </edge>
    <edge id=":33_8" function="internal">
        <lane id=":33_8_0" index="0" speed="8.82" length="4.26" shape="734.46,772.86 737.19,775.50 737.35,775.94"/>
    </edge>
    <edge id=":33_14" function="internal">
        <lane id=":33_14_0" index="0" speed="8.82" length="12.03" shape="737.35,775.94 738.38,778.80 738.02,782.77 736.13,787.39"/>
    </edge>
    <edge id=":33_9" function="internal">
        <lane id=":33_9_0" index="0" speed="7.50" length="11.48" shape="733.31,785.88 734.75,782.48 735.13,779.62 734.45,777.31 732.70,775.53"/>
    </edge>
    <edge id=":33_10" function="internal">
        <lane id=":33_10_0" index="0" speed="13.89" length="16.80" shape="733.31,785.88 735.31,782.37 737.65,778.68 740.20,775.14 742.80,772.07"/>
    </edge>
    <edge id=":33_11" function="internal">
        <lane id=":33_11_0" index="0" speed="7.39" length="5.31" shape="733.31,785.88 736.33,781.68 736.46,781.62"/>
    </edge>
    <edge id=":33_15" function="internal">
        <lane id=":33_15_0" index="0" speed="7.39" length="11.77" shape="736.46,781.62 739.38,780.26 742.47,781.61 745.58,785.75"/>
    </edge>
    <edge id=":409_0" function="internal">
        <lane id=":409_0_0" index="0" speed="6.00" length="9.08" shape="109.80,439.22 108.99,436.76 107.63,435.37 105.71,435.07 103.23,435.85"/>
    </edge>
    <edge id=":409_1" function="internal">
        <lane id=":409_1_0" index="0" speed="13.89" length="15.15" shape="109.80,439.22 108.96,435.54 107.75,431.94 106.19,428.48 104.27,425.23"/>
    </edge>
    <edge id=":409_2" function="internal">
        <lane id=":409_2_0" index="0" speed="11.31" length="4.19" shape="109.80,439.22 109.76,435.43 109.84,435.04"/>
    </edge>
    <edge id=":409_12" function="internal">
        <lane id=":409_12_0" index="0" speed="11.31" length="11.90" shape="109.84,435.04 110.67,431.20 112.32,427.24 114.48,424.27"/>
    </edge>
    <edge id=":409_3" function="internal">
        <lane id=":409_3_0" index="0" speed="10.29" length="13.21" shape="116.70,426.57 114.58,429.14 113.25,432.01 112.71,435.19 112.95,438.67"/>
    </edge>
    <edge id=":409_4" function="internal">
        <lane id=":409_4_0" index="0" speed="13.89" length="16.41" shape="116.70,426.57 113.71,429.18 110.30,431.70 106.73,433.98 103.23,435.85"/>
    </edge>
    <edge id=":409_5" function="internal">
        <lane id=":409_5_0" index="0" speed="7.72" length="4.67" shape="116.70,426.57 113.29,429.02 112.83,429.11"/>
    </edge>
    <edge id=":409_13" function="internal">
        <lane id=":409_13_0" index="0" speed="7.72" length="10.25" shape="112.83,429.11 110.08,429.61 107.08,428.35 104.27,425.23"/>
    </edge>
    <edge id=":409_6" function="internal">
        <lane id=":409_6_0" index="0" speed="6.16" length="9.05" shape="106.93,423.45 108.64,425.35 110.46,426.11 112.41,425.75 114.48,424.27"/>
    </edge>
    <edge id=":409_7" function="internal">
        <lane id=":409_7_0" index="0" speed="13.89" length="16.46" shape="106.93,423.45 108.92,426.89 110.66,430.77 112.04,434.80 112.95,438.67"/>
    </edge>
    <edge id=":409_8" function="internal">
        <lane id=":409_8_0" index="0" speed="7.62" length="4.73" shape="106.93,423.45 107.91,426.64 107.73,428.02"/>
    </edge>
    <edge id=":409_14" function="internal">
        <lane id=":409_14_0" index="0" speed="7.62" length="9.40" shape="107.73,428.02 107.44,430.30 105.79,433.63 103.23,435.85"/>
    </edge>
    <edge id=":409_9" function="internal">
        <lane id=":409_9_0" index="0" speed="6.38" length="9.57" shape="101.85,432.97 104.15,431.45 105.33,429.65 105.37,427.58 104.27,425.23"/>
    </edge>
    <edge id=":409_10" function="internal">
        <lane id=":409_10_0" index="0" speed="13.89" length="15.39" shape="101.85,432.97 105.22,431.18 108.50,429.11 111.62,426.78 114.48,424.27"/>
    </edge>
    <edge id=":409_11" function="internal">
        <lane id=":409_11_0" index="0" speed="7.60" length="3.84" shape="101.85,432.97 105.51,431.81"/>
    </edge>
    <edge id=":409_15" function="internal">
        <lane id=":409_15_0" index="0" speed="7.60" length="11.51" shape="105.51,431.81 106.03,431.65 109.28,432.16 111.59,434.50 112.95,438.67"/>
    </edge>
    <edge id=":417_0" function="internal">
        <lane id=":417_0_0" index="0" speed="3.93" length="2.18" shape="214.60,239.96 214.31,239.46 213.92,239.13 213.44,238.97 212.86,238.99"/>
    </edge>
    <edge id=":417_1" function="internal">
        <lane id=":417_1_0" index="0" speed="6.13" length="6.53" shape="212.35,235.83 214.09,235.78 215.54,236.25 216.70,237.25 217.56,238.75"/>
    </edge>
    <edge id=":428_0" function="internal">
        <lane id=":428_0_0" index="0" speed="13.89" length="18.07" shape="296.97,794.50 299.34,798.02 301.42,802.39 302.82,806.98 303.19,811.15"/>
    </edge>
    <edge id=":428_1" function="internal">
        <lane id=":428_1_0" index="0" speed="7.38" length="6.38" shape="296.97,794.50 299.82,798.97 299.88,800.05"/>
    </edge>
    <edge id=":428_6" function="internal">
        <lane id=":428_6_0" index="0" speed="7.38" length="10.99" shape="299.88,800.05 300.00,802.35 297.50,804.63 292.33,805.81"/>
    </edge>
    <edge id=":428_2" function="internal">
        <lane id=":428_2_0" index="0" speed="5.60" length="9.33" shape="292.02,802.63 294.80,801.99 296.14,800.77 296.04,798.95 294.51,796.55"/>
    </edge>
    <edge id=":428_3" function="internal">
        <lane id=":428_3_0" index="0" speed="8.14" length="16.66" shape="292.02,802.63 297.18,802.72 300.76,804.17 302.76,806.98 303.19,811.15"/>
    </edge>
    <edge id=":428_4" function="internal">
        <lane id=":428_4_0" index="0" speed="6.68" length="10.84" shape="300.00,810.91 299.68,808.38 298.30,806.69 295.85,805.83 292.33,805.81"/>
    </edge>
    <edge id=":428_5" function="internal">
        <lane id=":428_5_0" index="0" speed="13.19" length="15.70" shape="300.00,810.91 299.75,807.10 298.60,803.30 296.77,799.71 294.51,796.55"/>
    </edge>
    <edge id=":43_0" function="internal">
        <lane id=":43_0_0" index="0" speed="6.03" length="9.18" shape="456.56,423.71 455.00,421.64 453.24,420.78 451.30,421.13 449.15,422.69"/>
    </edge>
    <edge id=":43_1" function="internal">
        <lane id=":43_1_0" index="0" speed="13.89" length="15.16" shape="456.56,423.71 454.50,420.55 452.00,417.68 449.12,415.19 445.95,413.14"/>
    </edge>
    <edge id=":43_2" function="internal">
        <lane id=":43_2_0" index="0" speed="13.89" length="16.95" shape="447.48,410.33 450.85,412.58 454.17,415.51 457.11,418.81 459.36,422.18"/>
    </edge>
    <edge id=":43_3" function="internal">
        <lane id=":43_3_0" index="0" speed="7.57" length="5.28" shape="447.48,410.33 451.04,413.00 451.42,413.74"/>
    </edge>
    <edge id=":43_6" function="internal">
        <lane id=":43_6_0" index="0" speed="7.57" length="10.20" shape="451.42,413.74 452.51,415.95 451.88,419.18 449.15,422.69"/>
    </edge>
    <edge id=":43_4" function="internal">
        <lane id=":43_4_0" index="0" speed="5.96" length="9.09" shape="446.93,420.39 448.53,418.33 448.90,416.43 448.04,414.70 445.95,413.14"/>
    </edge>
    <edge id=":43_5" function="internal">
        <lane id=":43_5_0" index="0" speed="7.63" length="15.44" shape="446.93,420.39 450.52,417.78 453.79,417.21 456.74,418.67 459.36,422.18"/>
    </edge>
    <edge id=":431_0" function="internal">
        <lane id=":431_0_0" index="0" speed="13.89" length="15.08" shape="100.52,880.18 97.22,881.99 93.93,883.85 90.69,885.79 87.54,887.83"/>
    </edge>
    <edge id=":431_1" function="internal">
        <lane id=":431_1_0" index="0" speed="7.40" length="4.92" shape="100.52,880.18 95.92,881.93"/>
    </edge>
    <edge id=":431_6" function="internal">
        <lane id=":431_6_0" index="0" speed="7.40" length="12.00" shape="95.92,881.93 95.75,882.00 92.43,881.51 90.55,878.73 90.10,873.65"/>
    </edge>
    <edge id=":431_2" function="internal">
        <lane id=":431_2_0" index="0" speed="5.65" length="9.26" shape="93.30,873.79 93.54,876.57 94.57,878.10 96.39,878.36 99.00,877.37"/>
    </edge>
    <edge id=":431_3" function="internal">
        <lane id=":431_3_0" index="0" speed="11.57" length="15.70" shape="93.30,873.79 92.76,878.59 91.63,882.52 89.88,885.61 87.54,887.83"/>
    </edge>
    <edge id=":431_4" function="internal">
        <lane id=":431_4_0" index="0" speed="10.46" length="12.74" shape="85.74,885.19 87.50,883.45 88.81,880.95 89.68,877.69 90.10,873.65"/>
    </edge>
    <edge id=":431_5" function="internal">
        <lane id=":431_5_0" index="0" speed="13.89" length="15.40" shape="85.74,885.19 88.93,883.11 92.27,881.11 95.65,879.20 99.00,877.37"/>
    </edge>
    <edge id=":439_0" function="internal">
        <lane id=":439_0_0" index="0" speed="13.89" length="15.11" shape="1318.24,433.00 1314.48,433.23 1310.69,433.33 1306.90,433.29 1303.14,433.14"/>
    </edge>
    <edge id=":439_1" function="internal">
        <lane id=":439_1_0" index="0" speed="8.31" length="4.05" shape="1318.24,433.00 1314.44,432.72 1314.23,432.61"/>
    </edge>
    <edge id=":439_6" function="internal">
        <lane id=":439_6_0" index="0" speed="8.31" length="10.65" shape="1314.23,432.61 1311.54,431.20 1309.53,428.42 1308.43,424.38"/>
    </edge>
    <edge id=":439_2" function="internal">
        <lane id=":439_2_0" index="0" speed="6.87" length="9.75" shape="1311.60,423.94 1312.33,426.68 1313.64,428.57 1315.52,429.61 1317.98,429.81"/>
    </edge>
    <edge id=":439_3" function="internal">
        <lane id=":439_3_0" index="0" speed="7.69" length="14.99" shape="1311.60,423.94 1311.58,428.17 1310.17,431.11 1307.35,432.77 1303.14,433.14"/>
    </edge>
    <edge id=":439_4" function="internal">
        <lane id=":439_4_0" index="0" speed="6.13" length="9.06" shape="1303.32,429.94 1305.86,429.72 1307.56,428.72 1308.42,426.94 1308.43,424.38"/>
    </edge>
    <edge id=":439_5" function="internal">
        <lane id=":439_5_0" index="0" speed="13.89" length="14.67" shape="1303.32,429.94 1307.01,430.10 1310.65,430.13 1314.29,430.04 1317.98,429.81"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" speed="6.76" length="11.00" shape="422.19,671.40 418.83,670.13 416.17,670.03 414.23,671.09 412.99,673.31"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" speed="13.89" length="16.71" shape="422.19,671.40 418.62,669.54 414.85,667.38 411.22,665.02 408.05,662.57"/>
    </edge>
    <edge id=":45_2" function="internal">
        <lane id=":45_2_0" index="0" speed="7.38" length="5.37" shape="422.19,671.40 417.72,668.42"/>
    </edge>
    <edge id=":45_12" function="internal">
        <lane id=":45_12_0" index="0" speed="7.38" length="12.14" shape="417.72,668.42 416.20,665.40 417.62,662.32 421.98,659.19"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" speed="5.58" length="9.36" shape="423.50,662.01 421.17,663.68 420.41,665.32 421.23,666.94 423.61,668.53"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" speed="13.22" length="15.76" shape="423.50,662.01 420.21,664.11 417.16,666.76 414.65,669.86 412.99,673.31"/>
    </edge>
    <edge id=":45_5" function="internal">
        <lane id=":45_5_0" index="0" speed="9.99" length="3.83" shape="423.50,662.01 419.99,663.54"/>
    </edge>
    <edge id=":45_13" function="internal">
        <lane id=":45_13_0" index="0" speed="9.99" length="12.63" shape="419.99,663.54 418.81,664.06 414.68,664.83 411.09,664.34 408.05,662.57"/>
    </edge>
    <edge id=":45_6" function="internal">
        <lane id=":45_6_0" index="0" speed="8.79" length="12.58" shape="410.15,660.15 412.33,661.35 415.03,661.59 418.25,660.87 421.98,659.19"/>
    </edge>
    <edge id=":45_7" function="internal">
        <lane id=":45_7_0" index="0" speed="13.89" length="15.89" shape="410.15,660.15 413.22,662.53 416.62,664.74 420.15,666.75 423.61,668.53"/>
    </edge>
    <edge id=":45_8" function="internal">
        <lane id=":45_8_0" index="0" speed="9.59" length="3.43" shape="410.15,660.15 412.38,662.76"/>
    </edge>
    <edge id=":45_14" function="internal">
        <lane id=":45_14_0" index="0" speed="9.59" length="10.87" shape="412.38,662.76 413.60,665.83 413.80,669.34 412.99,673.31"/>
    </edge>
    <edge id=":45_9" function="internal">
        <lane id=":45_9_0" index="0" speed="8.32" length="10.58" shape="409.94,672.35 410.58,669.34 410.47,666.71 409.63,664.45 408.05,662.57"/>
    </edge>
    <edge id=":45_10" function="internal">
        <lane id=":45_10_0" index="0" speed="13.89" length="18.12" shape="409.94,672.35 411.84,668.61 414.87,664.87 418.45,661.58 421.98,659.19"/>
    </edge>
    <edge id=":45_11" function="internal">
        <lane id=":45_11_0" index="0" speed="8.20" length="5.11" shape="409.94,672.35 411.88,668.67 412.68,668.16"/>
    </edge>
    <edge id=":45_15" function="internal">
        <lane id=":45_15_0" index="0" speed="8.20" length="11.64" shape="412.68,668.16 414.80,666.81 418.71,666.76 423.61,668.53"/>
    </edge>
    <edge id=":463_0" function="internal">
        <lane id=":463_0_0" index="0" speed="11.85" length="11.42" shape="1094.81,248.78 1094.10,245.61 1093.28,243.19 1091.91,241.14 1089.54,239.07"/>
    </edge>
    <edge id=":463_1" function="internal">
        <lane id=":463_1_0" index="0" speed="7.74" length="14.85" shape="1094.81,248.78 1094.50,244.62 1095.65,241.57 1098.28,239.64 1102.37,238.82"/>
    </edge>
    <edge id=":463_2" function="internal">
        <lane id=":463_2_0" index="0" speed="6.18" length="9.05" shape="1102.54,242.02 1100.05,242.52 1098.45,243.69 1097.74,245.55 1097.93,248.08"/>
    </edge>
    <edge id=":463_3" function="internal">
        <lane id=":463_3_0" index="0" speed="13.50" length="13.62" shape="1102.54,242.02 1098.97,242.09 1095.68,241.75 1092.57,240.81 1089.54,239.07"/>
    </edge>
    <edge id=":463_4" function="internal">
        <lane id=":463_4_0" index="0" speed="12.44" length="11.52" shape="1091.42,236.48 1094.13,238.13 1096.54,238.86 1099.12,238.99 1102.37,238.82"/>
    </edge>
    <edge id=":463_5" function="internal">
        <lane id=":463_5_0" index="0" speed="12.92" length="13.63" shape="1091.42,236.48 1093.99,238.85 1095.79,241.55 1097.03,244.63 1097.93,248.08"/>
    </edge>
    <edge id=":51_0" function="internal">
        <lane id=":51_0_0" index="0" speed="7.06" length="9.62" shape="641.54,489.37 640.18,486.99 638.46,485.49 636.39,484.86 633.96,485.10"/>
    </edge>
    <edge id=":51_1" function="internal">
        <lane id=":51_1_0" index="0" speed="7.86" length="14.52" shape="641.54,489.37 640.52,485.47 641.05,482.28 643.12,479.79 646.73,478.01"/>
    </edge>
    <edge id=":51_2" function="internal">
        <lane id=":51_2_0" index="0" speed="6.33" length="9.04" shape="647.72,481.06 645.47,482.16 644.18,483.71 643.86,485.70 644.49,488.12"/>
    </edge>
    <edge id=":51_3" function="internal">
        <lane id=":51_3_0" index="0" speed="13.89" length="14.34" shape="647.72,481.06 633.96,485.10"/>
    </edge>
    <edge id=":51_4" function="internal">
        <lane id=":51_4_0" index="0" speed="13.89" length="14.15" shape="633.16,482.00 646.73,478.01"/>
    </edge>
    <edge id=":51_5" function="internal">
        <lane id=":51_5_0" index="0" speed="8.47" length="3.69" shape="633.16,482.00 636.82,481.62"/>
    </edge>
    <edge id=":51_6" function="internal">
        <lane id=":51_6_0" index="0" speed="8.47" length="10.57" shape="636.82,481.62 639.94,482.51 642.49,484.68 644.49,488.12"/>
    </edge>
    <edge id=":576_0" function="internal">
        <lane id=":576_0_0" index="0" speed="6.14" length="10.54" shape="4.86,276.33 3.51,273.54 3.60,271.37 5.12,269.84 8.09,268.92"/>
    </edge>
    <edge id=":576_1" function="internal">
        <lane id=":576_1_0" index="0" speed="3.94" length="3.51" shape="8.60,272.08 7.61,272.39 7.10,272.90 7.07,273.62 7.52,274.55"/>
    </edge>
    <edge id=":592_0" function="internal">
        <lane id=":592_0_0" index="0" speed="13.89" length="13.74" shape="1494.85,412.03 1493.74,415.40 1492.89,418.61 1492.23,421.86 1491.65,425.37"/>
    </edge>
    <edge id=":592_1" function="internal">
        <lane id=":592_1_0" index="0" speed="9.75" length="3.37" shape="1494.85,412.03 1493.23,414.99"/>
    </edge>
    <edge id=":592_6" function="internal">
        <lane id=":592_6_0" index="0" speed="9.75" length="11.08" shape="1493.23,414.99 1490.78,417.20 1487.50,418.68 1483.39,419.42"/>
    </edge>
    <edge id=":592_2" function="internal">
        <lane id=":592_2_0" index="0" speed="8.49" length="10.80" shape="1483.13,416.23 1486.30,415.69 1488.81,414.62 1490.66,413.04 1491.85,410.94"/>
    </edge>
    <edge id=":592_3" function="internal">
        <lane id=":592_3_0" index="0" speed="7.65" length="15.16" shape="1483.13,416.23 1487.42,416.50 1490.28,418.11 1491.68,421.06 1491.65,425.37"/>
    </edge>
    <edge id=":592_4" function="internal">
        <lane id=":592_4_0" index="0" speed="6.06" length="9.07" shape="1488.48,424.89 1488.51,422.31 1487.66,420.54 1485.96,419.58 1483.39,419.42"/>
    </edge>
    <edge id=":592_5" function="internal">
        <lane id=":592_5_0" index="0" speed="13.89" length="14.37" shape="1488.48,424.89 1489.09,421.28 1489.81,417.82 1490.71,414.40 1491.85,410.94"/>
    </edge>
    <edge id=":602_0" function="internal">
        <lane id=":602_0_0" index="0" speed="6.98" length="9.86" shape="1282.44,238.81 1281.70,236.02 1280.40,234.07 1278.52,232.96 1276.08,232.69"/>
    </edge>
    <edge id=":602_1" function="internal">
        <lane id=":602_1_0" index="0" speed="7.68" length="15.04" shape="1282.44,238.81 1282.45,234.55 1283.88,231.61 1286.71,229.98 1290.95,229.66"/>
    </edge>
    <edge id=":602_2" function="internal">
        <lane id=":602_2_0" index="0" speed="6.11" length="9.06" shape="1290.73,232.85 1288.18,233.05 1286.47,234.03 1285.62,235.80 1285.61,238.36"/>
    </edge>
    <edge id=":602_3" function="internal">
        <lane id=":602_3_0" index="0" speed="13.89" length="14.67" shape="1290.73,232.85 1287.04,232.65 1283.41,232.54 1279.77,232.55 1276.08,232.69"/>
    </edge>
    <edge id=":602_4" function="internal">
        <lane id=":602_4_0" index="0" speed="13.89" length="15.05" shape="1275.91,229.49 1279.66,229.36 1283.43,229.35 1287.20,229.45 1290.95,229.66"/>
    </edge>
    <edge id=":602_5" function="internal">
        <lane id=":602_5_0" index="0" speed="8.40" length="3.99" shape="1275.91,229.49 1279.66,229.88 1279.85,229.99"/>
    </edge>
    <edge id=":602_6" function="internal">
        <lane id=":602_6_0" index="0" speed="8.40" length="10.71" shape="1279.85,229.99 1282.53,231.49 1284.51,234.31 1285.61,238.36"/>
    </edge>
    <edge id=":625_0" function="internal">
        <lane id=":625_0_0" index="0" speed="5.80" length="9.15" shape="753.08,238.38 752.24,235.83 750.87,234.53 748.99,234.46 746.57,235.64"/>
    </edge>
    <edge id=":625_1" function="internal">
        <lane id=":625_1_0" index="0" speed="13.89" length="15.19" shape="753.08,238.38 752.27,234.69 751.16,231.03 749.71,227.50 747.90,224.20"/>
    </edge>
    <edge id=":625_2" function="internal">
        <lane id=":625_2_0" index="0" speed="13.89" length="16.41" shape="750.60,222.48 752.48,225.97 754.08,229.89 755.34,233.94 756.22,237.81"/>
    </edge>
    <edge id=":625_3" function="internal">
        <lane id=":625_3_0" index="0" speed="8.43" length="4.26" shape="750.60,222.48 752.09,226.05 752.07,226.44"/>
    </edge>
    <edge id=":625_6" function="internal">
        <lane id=":625_6_0" index="0" speed="8.43" length="11.30" shape="752.07,226.44 751.92,229.43 750.08,232.63 746.57,235.64"/>
    </edge>
    <edge id=":625_4" function="internal">
        <lane id=":625_4_0" index="0" speed="7.03" length="10.51" shape="744.79,232.98 747.26,230.90 748.61,228.74 748.82,226.51 747.90,224.20"/>
    </edge>
    <edge id=":625_5" function="internal">
        <lane id=":625_5_0" index="0" speed="7.47" length="16.09" shape="744.79,232.98 749.03,230.91 752.35,231.03 754.75,233.33 756.22,237.81"/>
    </edge>
    <edge id=":729_0" function="internal">
        <lane id=":729_0_0" index="0" speed="6.17" length="9.31" shape="823.66,918.99 821.04,918.31 819.01,918.67 817.59,920.06 816.77,922.49"/>
    </edge>
    <edge id=":729_1" function="internal">
        <lane id=":729_1_0" index="0" speed="13.89" length="18.01" shape="823.66,918.99 819.67,917.62 815.05,916.39 810.36,915.41 806.18,914.78"/>
    </edge>
    <edge id=":729_2" function="internal">
        <lane id=":729_2_0" index="0" speed="13.89" length="3.57" shape="823.66,918.99 820.58,917.18"/>
    </edge>
    <edge id=":729_3" function="internal">
        <lane id=":729_3_0" index="0" speed="7.65" length="3.49" shape="823.66,918.99 820.66,917.21"/>
    </edge>
    <edge id=":729_20" function="internal">
        <lane id=":729_20_0" index="0" speed="13.89" length="15.27" shape="820.58,917.18 819.94,916.81 816.08,913.52 812.63,909.77 810.13,906.20"/>
    </edge>
    <edge id=":729_21" function="internal">
        <lane id=":729_21_0" index="0" speed="7.65" length="12.25" shape="820.66,917.21 819.86,916.73 818.12,913.91 818.43,910.53 820.81,906.58"/>
    </edge>
    <edge id=":729_4" function="internal">
        <lane id=":729_4_0" index="0" speed="6.06" length="9.40" shape="823.30,908.59 821.85,910.97 821.63,913.01 822.64,914.69 824.87,916.03"/>
    </edge>
    <edge id=":729_5" function="internal">
        <lane id=":729_5_0" index="0" speed="13.89" length="15.50" shape="823.30,908.59 821.08,911.71 819.19,915.15 817.72,918.79 816.77,922.49"/>
    </edge>
    <edge id=":729_6" function="internal">
        <lane id=":729_6_0" index="0" speed="12.03" length="3.57" shape="823.30,908.59 820.72,911.06"/>
    </edge>
    <edge id=":729_7" function="internal">
        <lane id=":729_7_0" index="0" speed="7.75" length="3.12" shape="823.30,908.59 820.98,910.68"/>
    </edge>
    <edge id=":729_22" function="internal">
        <lane id=":729_22_0" index="0" speed="12.03" length="15.46" shape="820.72,911.06 819.97,911.78 816.01,913.87 811.41,914.87 806.18,914.78"/>
    </edge>
    <edge id=":729_23" function="internal">
        <lane id=":729_23_0" index="0" speed="7.75" length="13.93" shape="820.98,910.68 819.87,911.67 816.54,912.30 813.29,910.48 810.13,906.20"/>
    </edge>
    <edge id=":729_8" function="internal">
        <lane id=":729_8_0" index="0" speed="6.16" length="10.30" shape="812.91,904.63 814.87,907.34 816.84,908.57 818.82,908.32 820.81,906.58"/>
    </edge>
    <edge id=":729_9" function="internal">
        <lane id=":729_9_0" index="0" speed="13.89" length="16.76" shape="812.91,904.63 815.17,907.98 818.08,911.25 821.40,914.06 824.87,916.03"/>
    </edge>
    <edge id=":729_10" function="internal">
        <lane id=":729_10_0" index="0" speed="13.89" length="18.51" shape="812.91,904.63 814.68,908.56 816.09,913.34 816.88,918.23 816.77,922.49"/>
    </edge>
    <edge id=":729_11" function="internal">
        <lane id=":729_11_0" index="0" speed="7.38" length="17.64" shape="812.91,904.63 814.97,909.65 814.54,913.01 811.61,914.72 806.18,914.78"/>
    </edge>
    <edge id=":729_12" function="internal">
        <lane id=":729_12_0" index="0" speed="5.57" length="9.38" shape="806.55,911.60 809.43,911.57 810.99,910.66 811.22,908.87 810.13,906.20"/>
    </edge>
    <edge id=":729_13" function="internal">
        <lane id=":729_13_0" index="0" speed="11.00" length="15.80" shape="806.55,911.60 810.94,911.69 814.79,910.89 818.07,909.18 820.81,906.58"/>
    </edge>
    <edge id=":729_14" function="internal">
        <lane id=":729_14_0" index="0" speed="13.89" length="18.89" shape="806.55,911.60 810.86,912.27 815.84,913.32 820.75,914.62 824.87,916.03"/>
    </edge>
    <edge id=":729_15" function="internal">
        <lane id=":729_15_0" index="0" speed="8.57" length="6.00" shape="806.55,911.60 811.65,912.80 812.29,913.21"/>
    </edge>
    <edge id=":729_24" function="internal">
        <lane id=":729_24_0" index="0" speed="8.57" length="11.21" shape="812.29,913.21 815.06,915.01 816.76,918.24 816.77,922.49"/>
    </edge>
    <edge id=":729_16" function="internal">
        <lane id=":729_16_0" index="0" speed="7.20" length="11.83" shape="813.62,921.93 813.56,919.17 812.31,917.06 809.85,915.60 806.18,914.78"/>
    </edge>
    <edge id=":729_17" function="internal">
        <lane id=":729_17_0" index="0" speed="13.89" length="16.37" shape="813.62,921.93 813.79,918.01 813.12,913.85 811.83,909.80 810.13,906.20"/>
    </edge>
    <edge id=":729_18" function="internal">
        <lane id=":729_18_0" index="0" speed="13.89" length="17.08" shape="813.62,921.93 814.67,918.00 816.37,913.87 818.48,909.93 820.81,906.58"/>
    </edge>
    <edge id=":729_19" function="internal">
        <lane id=":729_19_0" index="0" speed="7.73" length="5.00" shape="813.62,921.93 814.98,917.89 815.49,917.37"/>
    </edge>
    <edge id=":729_25" function="internal">
        <lane id=":729_25_0" index="0" speed="7.73" length="10.32" shape="815.49,917.37 817.30,915.56 820.60,914.94 824.87,916.03"/>
    </edge>
    <edge id=":737_0" function="internal">
        <lane id=":737_0_0" index="0" speed="9.46" length="11.68" shape="683.26,900.63 679.67,900.47 676.67,900.91 674.26,901.95 672.45,903.57"/>
    </edge>
    <edge id=":737_1" function="internal">
        <lane id=":737_1_0" index="0" speed="7.50" length="15.90" shape="683.26,900.63 678.77,899.46 676.32,897.24 675.89,893.95 677.50,889.60"/>
    </edge>
    <edge id=":737_2" function="internal">
        <lane id=":737_2_0" index="0" speed="5.84" length="9.13" shape="680.32,891.12 679.40,893.62 679.64,895.50 681.05,896.78 683.62,897.45"/>
    </edge>
    <edge id=":737_3" function="internal">
        <lane id=":737_3_0" index="0" speed="13.89" length="14.75" shape="680.32,891.12 678.53,894.37 676.66,897.52 674.65,900.59 672.45,903.57"/>
    </edge>
    <edge id=":737_4" function="internal">
        <lane id=":737_4_0" index="0" speed="13.89" length="14.19" shape="669.94,901.58 672.10,898.68 673.99,895.77 675.76,892.78 677.50,889.60"/>
    </edge>
    <edge id=":737_5" function="internal">
        <lane id=":737_5_0" index="0" speed="10.64" length="3.40" shape="669.94,901.58 672.35,899.36 672.46,899.31"/>
    </edge>
    <edge id=":737_6" function="internal">
        <lane id=":737_6_0" index="0" speed="10.64" length="11.53" shape="672.46,899.31 675.43,897.93 679.19,897.29 683.62,897.45"/>
    </edge>
    <edge id=":763_0" function="internal">
        <lane id=":763_0_0" index="0" speed="5.87" length="9.12" shape="857.36,664.93 855.89,662.73 854.22,661.81 852.34,662.17 850.27,663.82"/>
    </edge>
    <edge id=":763_1" function="internal">
        <lane id=":763_1_0" index="0" speed="13.89" length="14.57" shape="857.36,664.93 855.81,661.58 854.48,658.23 853.41,654.79 852.68,651.19"/>
    </edge>
    <edge id=":763_2" function="internal">
        <lane id=":763_2_0" index="0" speed="13.89" length="13.61" shape="855.85,650.73 856.53,654.19 857.50,657.31 858.74,660.34 860.24,663.55"/>
    </edge>
    <edge id=":763_3" function="internal">
        <lane id=":763_3_0" index="0" speed="11.41" length="3.17" shape="855.85,650.73 855.84,653.90"/>
    </edge>
    <edge id=":763_6" function="internal">
        <lane id=":763_6_0" index="0" speed="11.41" length="11.53" shape="855.84,653.90 854.91,657.14 853.05,660.44 850.27,663.82"/>
    </edge>
    <edge id=":763_4" function="internal">
        <lane id=":763_4_0" index="0" speed="10.27" length="11.81" shape="847.95,661.61 850.28,658.82 851.84,656.16 852.64,653.62 852.68,651.19"/>
    </edge>
    <edge id=":763_5" function="internal">
        <lane id=":763_5_0" index="0" speed="7.51" length="15.80" shape="847.95,661.61 851.55,658.76 854.80,658.13 857.70,659.73 860.24,663.55"/>
    </edge>
    <edge id=":781_0" function="internal">
        <lane id=":781_0_0" index="0" speed="13.89" length="0.64" shape="226.60,812.26 226.41,812.28 226.28,812.31 226.16,812.36 225.99,812.44"/>
    </edge>
    <edge id=":781_1" function="internal">
        <lane id=":781_1_0" index="0" speed="9.07" length="1.92" shape="224.47,809.63 224.98,809.36 225.34,809.22 225.72,809.14 226.28,809.07"/>
    </edge>
    <edge id=":80_0" function="internal">
        <lane id=":80_0_0" index="0" speed="7.31" length="9.79" shape="303.81,571.89 301.50,570.31 299.24,569.63 297.04,569.86 294.90,571.00"/>
    </edge>
    <edge id=":80_1" function="internal">
        <lane id=":80_1_0" index="0" speed="7.86" length="14.53" shape="303.81,571.89 301.18,568.84 300.24,565.74 301.01,562.60 303.47,559.41"/>
    </edge>
    <edge id=":80_2" function="internal">
        <lane id=":80_2_0" index="0" speed="6.33" length="9.04" shape="305.70,561.71 304.17,563.69 303.69,565.65 304.27,567.58 305.91,569.48"/>
    </edge>
    <edge id=":80_3" function="internal">
        <lane id=":80_3_0" index="0" speed="13.89" length="14.25" shape="305.70,561.71 303.06,564.21 300.45,566.54 297.77,568.77 294.90,571.00"/>
    </edge>
    <edge id=":80_4" function="internal">
        <lane id=":80_4_0" index="0" speed="13.89" length="13.85" shape="292.98,568.44 295.80,566.25 298.38,564.11 300.88,561.87 303.47,559.41"/>
    </edge>
    <edge id=":80_5" function="internal">
        <lane id=":80_5_0" index="0" speed="8.69" length="3.71" shape="292.98,568.44 296.15,566.73 296.26,566.72"/>
    </edge>
    <edge id=":80_6" function="internal">
        <lane id=":80_6_0" index="0" speed="8.69" length="10.47" shape="296.26,566.72 299.36,566.34 302.62,567.25 305.91,569.48"/>
    </edge>
    <edge id=":86_0" function="internal">
        <lane id=":86_0_0" index="0" speed="7.47" length="11.58" shape="761.29,449.87 759.89,447.80 757.73,446.70 754.82,446.57 751.16,447.40"/>
    </edge>
    <edge id=":86_1" function="internal">
        <lane id=":86_1_0" index="0" speed="13.89" length="15.75" shape="761.29,449.87 759.50,446.47 757.08,443.29 754.28,440.39 751.33,437.86"/>
    </edge>
    <edge id=":86_2" function="internal">
        <lane id=":86_2_0" index="0" speed="8.87" length="3.02" shape="761.29,449.87 760.52,446.95"/>
    </edge>
    <edge id=":86_12" function="internal">
        <lane id=":86_12_0" index="0" speed="8.87" length="10.78" shape="760.52,446.95 760.33,446.25 760.51,442.97 761.82,440.05 764.28,437.47"/>
    </edge>
    <edge id=":86_3" function="internal">
        <lane id=":86_3_0" index="0" speed="7.51" length="9.65" shape="766.27,439.97 764.58,441.76 763.68,443.81 763.57,446.11 764.26,448.67"/>
    </edge>
    <edge id=":86_4" function="internal">
        <lane id=":86_4_0" index="0" speed="13.89" length="16.90" shape="766.27,439.97 762.93,442.23 759.03,444.27 754.98,446.02 751.16,447.40"/>
    </edge>
    <edge id=":86_5" function="internal">
        <lane id=":86_5_0" index="0" speed="9.37" length="4.03" shape="766.27,439.97 763.05,441.66 762.66,441.69"/>
    </edge>
    <edge id=":86_13" function="internal">
        <lane id=":86_13_0" index="0" speed="9.37" length="12.34" shape="762.66,441.69 759.48,441.87 755.58,440.61 751.33,437.86"/>
    </edge>
    <edge id=":86_6" function="internal">
        <lane id=":86_6_0" index="0" speed="8.12" length="12.06" shape="753.32,435.35 756.57,437.51 759.48,438.58 762.05,438.57 764.28,437.47"/>
    </edge>
    <edge id=":86_7" function="internal">
        <lane id=":86_7_0" index="0" speed="13.89" length="17.38" shape="753.32,435.35 756.42,438.09 759.56,441.43 762.31,445.07 764.26,448.67"/>
    </edge>
    <edge id=":86_8" function="internal">
        <lane id=":86_8_0" index="0" speed="7.38" length="5.73" shape="753.32,435.35 757.00,439.12 757.12,439.56"/>
    </edge>
    <edge id=":86_14" function="internal">
        <lane id=":86_14_0" index="0" speed="7.38" length="11.56" shape="757.12,439.56 757.87,442.38 755.92,445.14 751.16,447.40"/>
    </edge>
    <edge id=":86_9" function="internal">
        <lane id=":86_9_0" index="0" speed="5.60" length="9.32" shape="750.17,444.36 752.74,443.14 753.79,441.65 753.32,439.89 751.33,437.86"/>
    </edge>
    <edge id=":86_10" function="internal">
        <lane id=":86_10_0" index="0" speed="13.89" length="15.77" shape="750.17,444.36 753.83,443.07 757.54,441.50 761.09,439.64 764.28,437.47"/>
    </edge>
    <edge id=":86_11" function="internal">
        <lane id=":86_11_0" index="0" speed="8.80" length="4.87" shape="750.17,444.36 754.93,443.34"/>
    </edge>
    <edge id=":86_15" function="internal">
        <lane id=":86_15_0" index="0" speed="8.80" length="11.59" shape="754.93,443.34 755.15,443.29 759.15,443.66 762.19,445.45 764.26,448.67"/>
    </edge>

    <edge id="-107" from="106" to="80" priority="-1">
        <lane id="-107_0" index="0" speed="13.89" length="107.14" shape="207.23,632.68 292.98,568.44"/>
    </edge>
    <edge id="-11" from="10" to="1" priority="-1">
        <lane id="-11_0" index="0" speed="13.89" length="75.18" shape="652.67,710.79 709.96,662.11"/>
    </edge>
    <edge id="-15" from="14" to="1" priority="-1">
        <lane id="-15_0" index="0" speed="13.89" length="125.81" shape="794.56,548.23 722.99,651.70"/>
    </edge>
    <edge id="-17" from="16" to="1" priority="-1">
        <lane id="-17_0" index="0" speed="13.89" length="93.56" shape="676.41,563.69 713.45,649.60"/>
    </edge>
    <edge id="-218" from="217" to="106" priority="-1">
        <lane id="-218_0" index="0" speed="13.89" length="76.09" shape="230.00,718.83 204.42,647.17"/>
    </edge>
    <edge id="-220" from="219" to="106" priority="-1">
        <lane id="-220_0" index="0" speed="13.89" length="142.62" shape="96.97,746.79 195.34,643.52"/>
    </edge>
    <edge id="-226" from="225" to="106" priority="-1">
        <lane id="-226_0" index="0" speed="13.89" length="84.41" shape="137.12,574.09 198.67,631.86"/>
    </edge>
    <edge id="-228" from="227" to="86" priority="-1">
        <lane id="-228_0" index="0" speed="13.89" length="179.38" shape="906.63,328.28 766.27,439.97"/>
    </edge>
    <edge id="-234" from="233" to="86" priority="-1">
        <lane id="-234_0" index="0" speed="13.89" length="171.85" shape="618.42,328.89 753.32,435.35"/>
    </edge>
    <edge id="-240" from="239" to="43" priority="-1">
        <lane id="-240_0" index="0" speed="13.89" length="59.11" shape="395.64,381.94 447.48,410.33"/>
    </edge>
    <edge id="-247" from="246" to="227" priority="-1">
        <lane id="-247_0" index="0" speed="13.89" length="190.15" shape="816.75,150.24 909.16,316.42"/>
    </edge>
    <edge id="-249" from="248" to="227" priority="-1">
        <lane id="-249_0" index="0" speed="13.89" length="89.05" shape="974.28,394.67 914.25,328.89"/>
    </edge>
    <edge id="-26" from="25" to="16" priority="-1">
        <lane id="-26_0" index="0" speed="13.89" length="110.34" shape="558.08,587.90 664.45,558.58"/>
    </edge>
    <edge id="-264" from="263" to="239" priority="-1">
        <lane id="-264_0" index="0" speed="13.89" length="148.57" shape="250.09,305.72 381.79,374.49"/>
    </edge>
    <edge id="-266" from="265" to="239" priority="-1">
        <lane id="-266_0" index="0" speed="13.89" length="175.58" shape="552.08,295.47 395.73,375.37"/>
    </edge>
    <edge id="-273" from="272" to="246" priority="-1">
        <lane id="-273_0" index="0" speed="13.89" length="136.27" shape="832.01,0.22 813.09,135.17"/>
    </edge>
    <edge id="-277" from="276" to="246" priority="-1">
        <lane id="-277_0" index="0" speed="13.89" length="159.01" shape="978.73,158.64 820.33,144.72"/>
    </edge>
    <edge id="-289" from="288" to="246" priority="-1">
        <lane id="-289_0" index="0" speed="13.89" length="91.32" shape="712.85,149.25 803.82,141.23"/>
    </edge>
    <edge id="-291" from="290" to="248" priority="-1">
        <lane id="-291_0" index="0" speed="13.89" length="142.65" shape="1126.00,422.37 984.98,400.85"/>
    </edge>
    <edge id="-295" from="294" to="248" priority="-1">
        <lane id="-295_0" index="0" speed="13.89" length="191.67" shape="844.50,543.29 974.27,402.23"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="13.89" length="111.98" shape="838.07,658.65 726.11,660.63"/>
    </edge>
    <edge id="-304" from="303" to="51" priority="-1">
        <lane id="-304_0" index="0" speed="13.89" length="52.92" shape="581.94,495.31 633.16,482.00"/>
    </edge>
    <edge id="-34" from="33" to="10" priority="-1">
        <lane id="-34_0" index="0" speed="13.89" length="94.96" shape="732.70,775.53 653.43,723.25"/>
    </edge>
    <edge id="-35" from="25" to="10" priority="-1">
        <lane id="-35_0" index="0" speed="13.89" length="142.79" shape="556.68,597.73 644.17,710.57"/>
    </edge>
    <edge id="-408" from="2" to="14" priority="-1">
        <lane id="-408_0" index="0" speed="13.89" length="111.11" shape="839.49,653.30 801.03,549.05"/>
    </edge>
    <edge id="-410" from="409" to="263" priority="-1">
        <lane id="-410_0" index="0" speed="13.89" length="169.52" shape="114.48,424.27 236.53,306.62"/>
    </edge>
    <edge id="-416" from="415" to="263" priority="-1">
        <lane id="-416_0" index="0" speed="13.89" length="180.74" shape="369.04,162.08 249.44,297.59"/>
    </edge>
    <edge id="-418" from="417" to="263" priority="-1">
        <lane id="-418_0" index="0" speed="13.89" length="59.99" shape="217.56,238.75 240.20,294.31"/>
    </edge>
    <edge id="-419" from="288" to="265" priority="-1">
        <lane id="-419_0" index="0" speed="13.89" length="184.34" shape="699.16,158.28 565.98,285.72"/>
    </edge>
    <edge id="-420" from="233" to="265" priority="-1">
        <lane id="-420_0" index="0" speed="13.89" length="45.47" shape="604.84,322.84 567.14,297.42"/>
    </edge>
    <edge id="-421" from="303" to="265" priority="-1">
        <lane id="-421_0" index="0" speed="13.89" length="194.12" shape="576.75,494.21 558.53,300.95"/>
    </edge>
    <edge id="-429" from="428" to="217" priority="-1">
        <lane id="-429_0" index="0" speed="13.89" length="99.34" shape="294.51,796.55 230.84,720.29"/>
    </edge>
    <edge id="-432" from="431" to="219" priority="-1">
        <lane id="-432_0" index="0" speed="13.89" length="123.89" shape="90.10,873.65 95.65,749.89"/>
    </edge>
    <edge id="-434" from="409" to="225" priority="-1">
        <lane id="-434_0" index="0" speed="13.89" length="136.60" shape="112.95,438.67 136.64,573.20"/>
    </edge>
    <edge id="-44" from="43" to="25" priority="-1">
        <lane id="-44_0" index="0" speed="13.89" length="185.09" shape="459.36,422.18 547.99,584.67"/>
    </edge>
    <edge id="-440" from="439" to="290" priority="-1">
        <lane id="-440_0" index="0" speed="13.89" length="161.26" shape="1303.14,433.14 1142.14,424.11"/>
    </edge>
    <edge id="-442" from="441" to="290" priority="-1">
        <lane id="-442_0" index="0" speed="13.89" length="133.44" shape="1134.95,562.98 1133.30,429.55"/>
    </edge>
    <edge id="-46" from="45" to="25" priority="-1">
        <lane id="-46_0" index="0" speed="13.89" length="137.51" shape="421.98,659.19 542.94,593.79"/>
    </edge>
    <edge id="-464" from="463" to="290" priority="-1">
        <lane id="-464_0" index="0" speed="13.89" length="169.20" shape="1097.93,248.08 1134.50,413.29"/>
    </edge>
    <edge id="-52" from="51" to="16" priority="-1">
        <lane id="-52_0" index="0" speed="13.89" length="67.61" shape="644.49,488.12 670.75,550.42"/>
    </edge>
    <edge id="-575" from="574" to="409" priority="-1">
        <lane id="-575_0" index="0" speed="13.89" length="96.16" shape="15.16,474.59 101.85,432.97"/>
    </edge>
    <edge id="-577" from="576" to="409" priority="-1">
        <lane id="-577_0" index="0" speed="13.89" length="179.03" shape="7.52,274.55 106.93,423.45"/>
    </edge>
    <edge id="-579" from="576" to="417" priority="-1">
        <lane id="-579_0" index="0" speed="13.89" length="206.93" shape="8.09,268.92 212.35,235.83"/>
    </edge>
    <edge id="-589" from="463" to="276" priority="-1">
        <lane id="-589_0" index="0" speed="13.89" length="136.09" shape="1089.54,239.07 979.54,158.94"/>
    </edge>
    <edge id="-593" from="592" to="439" priority="-1">
        <lane id="-593_0" index="0" speed="13.89" length="165.70" shape="1483.39,419.42 1318.24,433.00"/>
    </edge>
    <edge id="-603" from="602" to="463" priority="-1">
        <lane id="-603_0" index="0" speed="13.89" length="173.79" shape="1276.08,232.69 1102.54,242.02"/>
    </edge>
    <edge id="-61" from="60" to="45" priority="-1">
        <lane id="-61_0" index="0" speed="13.89" length="171.96" shape="358.35,836.39 409.94,672.35"/>
    </edge>
    <edge id="-626" from="625" to="233" priority="-1">
        <lane id="-626_0" index="0" speed="13.89" length="154.08" shape="746.57,235.64 618.70,321.60"/>
    </edge>
    <edge id="-65" from="64" to="45" priority="-1">
        <lane id="-65_0" index="0" speed="13.89" length="66.34" shape="481.61,700.90 422.19,671.40"/>
    </edge>
    <edge id="-730" from="729" to="33" priority="-1">
        <lane id="-730_0" index="0" speed="13.89" length="136.62" shape="810.13,906.20 742.80,787.32"/>
    </edge>
    <edge id="-738" from="737" to="33" priority="-1">
        <lane id="-738_0" index="0" speed="13.89" length="117.79" shape="677.50,889.60 733.31,785.88"/>
    </edge>
    <edge id="-764" from="763" to="33" priority="-1">
        <lane id="-764_0" index="0" speed="13.89" length="152.50" shape="850.27,663.82 745.12,774.28"/>
    </edge>
    <edge id="-782" from="781" to="428" priority="-1">
        <lane id="-782_0" index="0" speed="13.89" length="66.05" shape="226.28,809.07 292.02,802.63"/>
    </edge>
    <edge id="-785" from="781" to="431" priority="-1">
        <lane id="-785_0" index="0" speed="13.89" length="142.59" shape="225.99,812.44 100.52,880.18"/>
    </edge>
    <edge id="-791" from="625" to="288" priority="-1">
        <lane id="-791_0" index="0" speed="13.89" length="75.63" shape="747.90,224.20 707.38,160.33"/>
    </edge>
    <edge id="-793" from="792" to="592" priority="-1">
        <lane id="-793_0" index="0" speed="13.89" length="91.67" shape="1474.64,515.51 1488.48,424.89"/>
    </edge>
    <edge id="-795" from="794" to="592" priority="-1">
        <lane id="-795_0" index="0" speed="13.89" length="143.63" shape="1544.02,277.08 1494.85,412.03"/>
    </edge>
    <edge id="-798" from="439" to="602" priority="-1">
        <lane id="-798_0" index="0" speed="13.89" length="187.39" shape="1308.43,424.38 1282.44,238.81"/>
    </edge>
    <edge id="-800" from="799" to="602" priority="-1">
        <lane id="-800_0" index="0" speed="13.89" length="188.99" shape="1479.29,245.64 1290.73,232.85"/>
    </edge>
    <edge id="-801" from="763" to="294" priority="-1">
        <lane id="-801_0" index="0" speed="13.89" length="91.78" shape="852.68,651.19 839.53,560.36"/>
    </edge>
    <edge id="-81" from="80" to="45" priority="-1">
        <lane id="-81_0" index="0" speed="13.89" length="138.16" shape="305.91,569.48 410.15,660.15"/>
    </edge>
    <edge id="-815" from="814" to="294" priority="-1">
        <lane id="-815_0" index="0" speed="13.89" length="167.89" shape="1005.08,614.92 848.01,555.62"/>
    </edge>
    <edge id="-817" from="816" to="625" priority="-1">
        <lane id="-817_0" index="0" speed="13.89" length="77.21" shape="766.88,314.35 753.08,238.38"/>
    </edge>
    <edge id="-87" from="86" to="51" priority="-1">
        <lane id="-87_0" index="0" speed="13.89" length="108.78" shape="751.16,447.40 647.72,481.06"/>
    </edge>
    <edge id="-92" from="86" to="14" priority="-1">
        <lane id="-92_0" index="0" speed="13.89" length="91.02" shape="764.26,448.67 798.36,533.06"/>
    </edge>
    <edge id="-920" from="737" to="729" priority="-1">
        <lane id="-920_0" index="0" speed="13.89" length="123.74" shape="683.62,897.45 806.55,911.60"/>
    </edge>
    <edge id="-928" from="927" to="729" priority="-1">
        <lane id="-928_0" index="0" speed="13.89" length="208.48" shape="777.02,1127.17 813.62,921.93"/>
    </edge>
    <edge id="-932" from="931" to="729" priority="-1">
        <lane id="-932_0" index="0" speed="13.89" length="93.09" shape="881.69,836.08 823.30,908.59"/>
    </edge>
    <edge id="-94" from="80" to="43" priority="-1">
        <lane id="-94_0" index="0" speed="13.89" length="199.76" shape="303.47,559.41 446.93,420.39"/>
    </edge>
    <edge id="-946" from="945" to="729" priority="-1">
        <lane id="-946_0" index="0" speed="13.89" length="163.28" shape="974.76,980.85 823.66,918.99"/>
    </edge>
    <edge id="-954" from="953" to="737" priority="-1">
        <lane id="-954_0" index="0" speed="13.89" length="89.46" shape="614.46,971.77 669.94,901.58"/>
    </edge>
    <edge id="-956" from="955" to="763" priority="-1">
        <lane id="-956_0" index="0" speed="13.89" length="192.65" shape="940.85,838.55 857.36,664.93"/>
    </edge>
    <edge id="-974" from="973" to="428" priority="-1">
        <lane id="-974_0" index="0" speed="13.89" length="160.19" shape="287.93,970.64 300.00,810.91"/>
    </edge>
    <edge id="-978" from="977" to="431" priority="-1">
        <lane id="-978_0" index="0" speed="13.89" length="104.76" shape="-0.90,944.08 85.74,885.19"/>
    </edge>
    <edge id="107" from="80" to="106" priority="-1">
        <lane id="107_0" index="0" speed="13.89" length="107.14" shape="294.90,571.00 209.15,635.24"/>
    </edge>
    <edge id="11" from="1" to="10" priority="-1">
        <lane id="11_0" index="0" speed="13.89" length="75.18" shape="712.03,664.55 654.74,713.23"/>
    </edge>
    <edge id="15" from="1" to="14" priority="-1">
        <lane id="15_0" index="0" speed="13.89" length="125.81" shape="720.36,649.88 791.93,546.41"/>
    </edge>
    <edge id="17" from="1" to="16" priority="-1">
        <lane id="17_0" index="0" speed="13.89" length="93.56" shape="710.51,650.87 673.47,564.95"/>
    </edge>
    <edge id="218" from="106" to="217" priority="-1">
        <lane id="218_0" index="0" speed="13.89" length="76.09" shape="207.44,646.09 233.02,717.75"/>
    </edge>
    <edge id="220" from="106" to="219" priority="-1">
        <lane id="220_0" index="0" speed="13.89" length="142.62" shape="197.66,645.73 99.28,749.00"/>
    </edge>
    <edge id="226" from="106" to="225" priority="-1">
        <lane id="226_0" index="0" speed="13.89" length="84.41" shape="196.48,634.19 134.93,576.43"/>
    </edge>
    <edge id="228" from="86" to="227" priority="-1">
        <lane id="228_0" index="0" speed="13.89" length="179.38" shape="764.28,437.47 904.64,325.78"/>
    </edge>
    <edge id="234" from="86" to="233" priority="-1">
        <lane id="234_0" index="0" speed="13.89" length="171.85" shape="751.33,437.86 616.43,331.40"/>
    </edge>
    <edge id="240" from="43" to="239" priority="-1">
        <lane id="240_0" index="0" speed="13.89" length="59.11" shape="445.95,413.14 394.10,384.75"/>
    </edge>
    <edge id="247" from="227" to="246" priority="-1">
        <lane id="247_0" index="0" speed="13.89" length="190.15" shape="906.37,317.98 813.96,151.79"/>
    </edge>
    <edge id="249" from="227" to="248" priority="-1">
        <lane id="249_0" index="0" speed="13.89" length="89.05" shape="916.62,326.73 976.64,392.51"/>
    </edge>
    <edge id="26" from="16" to="25" priority="-1">
        <lane id="26_0" index="0" speed="13.89" length="110.34" shape="665.30,561.66 558.93,590.98"/>
    </edge>
    <edge id="264" from="239" to="263" priority="-1">
        <lane id="264_0" index="0" speed="13.89" length="148.57" shape="380.31,377.32 248.61,308.56"/>
    </edge>
    <edge id="266" from="239" to="265" priority="-1">
        <lane id="266_0" index="0" speed="13.89" length="175.58" shape="394.28,372.52 550.62,292.62"/>
    </edge>
    <edge id="273" from="246" to="272" priority="-1">
        <lane id="273_0" index="0" speed="13.89" length="136.27" shape="809.92,134.73 828.85,-0.22"/>
    </edge>
    <edge id="277" from="246" to="276" priority="-1">
        <lane id="277_0" index="0" speed="13.89" length="159.01" shape="820.61,141.53 979.01,155.45"/>
    </edge>
    <edge id="289" from="246" to="288" priority="-1">
        <lane id="289_0" index="0" speed="13.89" length="91.32" shape="804.10,144.42 713.13,152.44"/>
    </edge>
    <edge id="291" from="248" to="290" priority="-1">
        <lane id="291_0" index="0" speed="13.89" length="142.65" shape="985.46,397.69 1126.48,419.21"/>
    </edge>
    <edge id="295" from="248" to="294" priority="-1">
        <lane id="295_0" index="0" speed="13.89" length="191.67" shape="976.62,404.40 846.85,545.45"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="13.89" length="111.98" shape="726.06,657.43 838.02,655.45"/>
    </edge>
    <edge id="304" from="51" to="303" priority="-1">
        <lane id="304_0" index="0" speed="13.89" length="52.92" shape="633.96,485.10 582.74,498.40"/>
    </edge>
    <edge id="34" from="10" to="33" priority="-1">
        <lane id="34_0" index="0" speed="13.89" length="94.96" shape="655.19,720.58 734.46,772.86"/>
    </edge>
    <edge id="35" from="10" to="25" priority="-1">
        <lane id="35_0" index="0" speed="13.89" length="142.79" shape="641.64,712.53 554.15,599.69"/>
    </edge>
    <edge id="408" from="14" to="2" priority="-1">
        <lane id="408_0" index="0" speed="13.89" length="111.11" shape="804.04,547.95 842.49,652.19"/>
    </edge>
    <edge id="410" from="263" to="409" priority="-1">
        <lane id="410_0" index="0" speed="13.89" length="169.52" shape="238.75,308.93 116.70,426.57"/>
    </edge>
    <edge id="416" from="263" to="415" priority="-1">
        <lane id="416_0" index="0" speed="13.89" length="180.74" shape="247.04,295.47 366.64,159.96"/>
    </edge>
    <edge id="418" from="263" to="417" priority="-1">
        <lane id="418_0" index="0" speed="13.89" length="59.99" shape="237.24,295.52 214.60,239.96"/>
    </edge>
    <edge id="419" from="265" to="288" priority="-1">
        <lane id="419_0" index="0" speed="13.89" length="184.34" shape="563.76,283.41 696.95,155.97"/>
    </edge>
    <edge id="420" from="265" to="233" priority="-1">
        <lane id="420_0" index="0" speed="13.89" length="45.47" shape="568.93,294.77 606.63,320.18"/>
    </edge>
    <edge id="421" from="265" to="303" priority="-1">
        <lane id="421_0" index="0" speed="13.89" length="194.12" shape="561.71,300.65 579.94,493.91"/>
    </edge>
    <edge id="429" from="217" to="428" priority="-1">
        <lane id="429_0" index="0" speed="13.89" length="99.34" shape="233.29,718.24 296.97,794.50"/>
    </edge>
    <edge id="432" from="219" to="431" priority="-1">
        <lane id="432_0" index="0" speed="13.89" length="123.89" shape="98.84,750.03 93.30,873.79"/>
    </edge>
    <edge id="434" from="225" to="409" priority="-1">
        <lane id="434_0" index="0" speed="13.89" length="136.60" shape="133.49,573.76 109.80,439.22"/>
    </edge>
    <edge id="44" from="25" to="43" priority="-1">
        <lane id="44_0" index="0" speed="13.89" length="185.09" shape="545.18,586.20 456.56,423.71"/>
    </edge>
    <edge id="440" from="290" to="439" priority="-1">
        <lane id="440_0" index="0" speed="13.89" length="161.26" shape="1142.31,420.92 1303.32,429.94"/>
    </edge>
    <edge id="442" from="290" to="441" priority="-1">
        <lane id="442_0" index="0" speed="13.89" length="133.44" shape="1136.50,429.51 1138.15,562.94"/>
    </edge>
    <edge id="46" from="25" to="45" priority="-1">
        <lane id="46_0" index="0" speed="13.89" length="137.51" shape="544.46,596.61 423.50,662.01"/>
    </edge>
    <edge id="464" from="290" to="463" priority="-1">
        <lane id="464_0" index="0" speed="13.89" length="169.20" shape="1131.37,413.98 1094.81,248.78"/>
    </edge>
    <edge id="52" from="16" to="51" priority="-1">
        <lane id="52_0" index="0" speed="13.89" length="67.61" shape="667.81,551.67 641.54,489.37"/>
    </edge>
    <edge id="575" from="409" to="574" priority="-1">
        <lane id="575_0" index="0" speed="13.89" length="96.16" shape="103.23,435.85 16.54,477.47"/>
    </edge>
    <edge id="577" from="409" to="576" priority="-1">
        <lane id="577_0" index="0" speed="13.89" length="179.03" shape="104.27,425.23 4.86,276.33"/>
    </edge>
    <edge id="579" from="417" to="576" priority="-1">
        <lane id="579_0" index="0" speed="13.89" length="206.93" shape="212.86,238.99 8.60,272.08"/>
    </edge>
    <edge id="589" from="276" to="463" priority="-1">
        <lane id="589_0" index="0" speed="13.89" length="136.09" shape="981.42,156.35 1091.42,236.48"/>
    </edge>
    <edge id="593" from="439" to="592" priority="-1">
        <lane id="593_0" index="0" speed="13.89" length="165.70" shape="1317.98,429.81 1483.13,416.23"/>
    </edge>
    <edge id="603" from="463" to="602" priority="-1">
        <lane id="603_0" index="0" speed="13.89" length="173.79" shape="1102.37,238.82 1275.91,229.49"/>
    </edge>
    <edge id="61" from="45" to="60" priority="-1">
        <lane id="61_0" index="0" speed="13.89" length="171.96" shape="412.99,673.31 361.41,837.35"/>
    </edge>
    <edge id="626" from="233" to="625" priority="-1">
        <lane id="626_0" index="0" speed="13.89" length="154.08" shape="616.91,318.94 744.79,232.98"/>
    </edge>
    <edge id="65" from="45" to="64" priority="-1">
        <lane id="65_0" index="0" speed="13.89" length="66.34" shape="423.61,668.53 483.03,698.04"/>
    </edge>
    <edge id="730" from="33" to="729" priority="-1">
        <lane id="730_0" index="0" speed="13.89" length="136.62" shape="745.58,785.75 812.91,904.63"/>
    </edge>
    <edge id="738" from="33" to="737" priority="-1">
        <lane id="738_0" index="0" speed="13.89" length="117.79" shape="736.13,787.39 680.32,891.12"/>
    </edge>
    <edge id="764" from="33" to="763" priority="-1">
        <lane id="764_0" index="0" speed="13.89" length="152.50" shape="742.80,772.07 847.95,661.61"/>
    </edge>
    <edge id="782" from="428" to="781" priority="-1">
        <lane id="782_0" index="0" speed="13.89" length="66.05" shape="292.33,805.81 226.60,812.26"/>
    </edge>
    <edge id="785" from="431" to="781" priority="-1">
        <lane id="785_0" index="0" speed="13.89" length="142.59" shape="99.00,877.37 224.47,809.63"/>
    </edge>
    <edge id="791" from="288" to="625" priority="-1">
        <lane id="791_0" index="0" speed="13.89" length="75.63" shape="710.08,158.62 750.60,222.48"/>
    </edge>
    <edge id="793" from="592" to="792" priority="-1">
        <lane id="793_0" index="0" speed="13.89" length="91.67" shape="1491.65,425.37 1477.80,515.99"/>
    </edge>
    <edge id="795" from="592" to="794" priority="-1">
        <lane id="795_0" index="0" speed="13.89" length="143.63" shape="1491.85,410.94 1541.02,275.98"/>
    </edge>
    <edge id="798" from="602" to="439" priority="-1">
        <lane id="798_0" index="0" speed="13.89" length="187.39" shape="1285.61,238.36 1311.60,423.94"/>
    </edge>
    <edge id="800" from="602" to="799" priority="-1">
        <lane id="800_0" index="0" speed="13.89" length="188.99" shape="1290.95,229.66 1479.51,242.44"/>
    </edge>
    <edge id="801" from="294" to="763" priority="-1">
        <lane id="801_0" index="0" speed="13.89" length="91.78" shape="842.69,559.90 855.85,650.73"/>
    </edge>
    <edge id="81" from="45" to="80" priority="-1">
        <lane id="81_0" index="0" speed="13.89" length="138.16" shape="408.05,662.57 303.81,571.89"/>
    </edge>
    <edge id="815" from="294" to="814" priority="-1">
        <lane id="815_0" index="0" speed="13.89" length="167.89" shape="849.14,552.63 1006.22,611.92"/>
    </edge>
    <edge id="817" from="625" to="816" priority="-1">
        <lane id="817_0" index="0" speed="13.89" length="77.21" shape="756.22,237.81 770.02,313.77"/>
    </edge>
    <edge id="87" from="51" to="86" priority="-1">
        <lane id="87_0" index="0" speed="13.89" length="108.78" shape="646.73,478.01 750.17,444.36"/>
    </edge>
    <edge id="92" from="14" to="86" priority="-1">
        <lane id="92_0" index="0" speed="13.89" length="91.02" shape="795.39,534.26 761.29,449.87"/>
    </edge>
    <edge id="920" from="729" to="737" priority="-1">
        <lane id="920_0" index="0" speed="13.89" length="123.74" shape="806.18,914.78 683.26,900.63"/>
    </edge>
    <edge id="928" from="729" to="927" priority="-1">
        <lane id="928_0" index="0" speed="13.89" length="208.48" shape="816.77,922.49 780.18,1127.73"/>
    </edge>
    <edge id="932" from="729" to="931" priority="-1">
        <lane id="932_0" index="0" speed="13.89" length="93.09" shape="820.81,906.58 879.19,834.08"/>
    </edge>
    <edge id="94" from="43" to="80" priority="-1">
        <lane id="94_0" index="0" speed="13.89" length="199.76" shape="449.15,422.69 305.70,561.71"/>
    </edge>
    <edge id="946" from="729" to="945" priority="-1">
        <lane id="946_0" index="0" speed="13.89" length="163.28" shape="824.87,916.03 975.98,977.89"/>
    </edge>
    <edge id="954" from="737" to="953" priority="-1">
        <lane id="954_0" index="0" speed="13.89" length="89.46" shape="672.45,903.57 616.98,973.75"/>
    </edge>
    <edge id="956" from="763" to="955" priority="-1">
        <lane id="956_0" index="0" speed="13.89" length="192.65" shape="860.24,663.55 943.73,837.17"/>
    </edge>
    <edge id="974" from="428" to="973" priority="-1">
        <lane id="974_0" index="0" speed="13.89" length="160.19" shape="303.19,811.15 291.13,970.88"/>
    </edge>
    <edge id="978" from="431" to="977" priority="-1">
        <lane id="978_0" index="0" speed="13.89" length="104.76" shape="87.54,887.83 0.90,946.72"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="37" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
    </tlLogic>
    <tlLogic id="106" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="246" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="25" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="263" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="265" type="static" programID="0" offset="0">
        <phase duration="18" state="GrrrrrrrrGGG"/>
        <phase duration="3"  state="Grrrrrrrryyy"/>
        <phase duration="20" state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrr"/>
        <phase duration="20" state="rrrrrrGGGGrr"/>
        <phase duration="3"  state="rrrrrrGyyyrr"/>
        <phase duration="20" state="rrrGGGGrrrrr"/>
        <phase duration="3"  state="rrryyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="290" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="33" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="409" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="45" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="729" type="static" programID="0" offset="0">
        <phase duration="27" state="GGggrrrrrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrryyyyrrrr"/>
        <phase duration="27" state="rrrrGGggrrrrrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrryyyy"/>
        <phase duration="27" state="rrrrrrrrGGGGGrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyGrrrrrrr"/>
    </tlLogic>
    <tlLogic id="86" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="715.85" y="659.21" incLanes="-3_0 -15_0 -17_0 -11_0" intLanes=":1_0_0 :1_1_0 :1_12_0 :1_3_0 :1_4_0 :1_13_0 :1_6_0 :1_7_0 :1_14_0 :1_9_0 :1_10_0 :1_15_0" shape="726.14,662.23 726.03,655.83 724.06,655.50 723.60,655.06 723.49,654.43 723.72,653.61 724.31,652.61 719.04,648.97 717.46,650.60 716.74,650.81 716.08,650.60 715.47,649.99 714.92,648.97 709.04,651.50 709.85,653.65 710.33,655.57 710.48,657.25 710.29,658.70 709.78,659.91 708.93,660.89 713.07,665.77 715.36,663.99 717.25,662.93 719.00,662.40 720.89,662.23 723.18,662.23">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="10" type="priority" x="647.41" y="717.36" incLanes="-34_0 11_0 -35_0" intLanes=":10_0_0 :10_6_0 :10_2_0 :10_3_0 :10_4_0 :10_5_0" shape="652.55,724.58 656.07,719.24 654.55,717.73 654.33,716.94 654.46,716.13 654.94,715.30 655.78,714.45 651.64,709.57 649.28,710.99 648.21,711.17 647.22,711.00 646.29,710.47 645.44,709.59 640.38,713.51 642.55,716.28 644.25,718.27 645.78,719.79 647.46,721.14 649.61,722.64">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="106" type="traffic_light" x="202.84" y="637.97" incLanes="-218_0 107_0 -226_0 -220_0" intLanes=":106_0_0 :106_1_0 :106_12_0 :106_3_0 :106_4_0 :106_13_0 :106_6_0 :106_7_0 :106_14_0 :106_9_0 :106_10_0 :106_15_0" shape="202.92,647.71 208.95,645.56 208.34,643.52 208.05,641.69 208.09,640.08 208.44,638.68 209.12,637.49 210.11,636.52 206.27,631.40 204.13,632.39 203.04,632.42 201.96,632.15 200.86,631.58 199.76,630.69 195.38,635.36 196.55,637.36 196.54,638.49 196.14,639.71 195.36,641.02 194.18,642.42 198.81,646.84 200.50,645.65 201.22,645.61 201.86,645.94 202.43,646.64">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="14" type="priority" x="799.02" y="538.97" incLanes="-408_0 -92_0 15_0" intLanes=":14_0_0 :14_1_0 :14_2_0 :14_6_0 :14_4_0 :14_5_0" shape="799.53,549.61 805.54,547.39 799.84,532.46 793.91,534.86 794.21,537.69 793.83,539.38 793.11,541.24 792.03,543.28 790.61,545.50 795.87,549.14 797.29,547.73 797.93,547.62 798.51,547.89 799.05,548.55">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="672.25" y="558.09" incLanes="17_0 -52_0 -26_0" intLanes=":16_0_0 :16_1_0 :16_2_0 :16_6_0 :16_4_0 :16_5_0" shape="672.00,565.59 677.88,563.05 672.23,549.80 666.33,552.29 666.77,554.45 666.53,555.32 666.00,556.04 665.16,556.61 664.03,557.04 665.73,563.21 668.51,562.90 669.64,563.16 670.60,563.69 671.38,564.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="842.55" y="656.97" incLanes="408_0 3_0" intLanes=":2_0_0 :2_1_0" shape="843.99,651.64 837.99,653.85 838.10,660.25 840.77,659.97 842.76,659.22 844.08,658.02 844.72,656.35 844.70,654.22">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="217" type="priority" x="231.70" y="718.83" incLanes="-429_0 218_0" intLanes=":217_0_0 :217_1_0" shape="229.61,721.32 234.52,717.22 228.49,719.37 228.79,720.15 228.92,720.42 229.08,720.67 229.30,720.95">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="219" type="priority" x="97.30" y="748.76" incLanes="220_0 -432_0" intLanes=":219_0_0 :219_1_0" shape="100.44,750.10 95.81,745.69 94.69,746.98 94.39,747.52 94.21,748.11 94.11,748.84 94.05,749.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="225" type="priority" x="135.25" y="574.53" incLanes="226_0 -434_0" intLanes=":225_0_0 :225_1_0" shape="133.84,577.59 138.22,572.93 131.91,574.04 132.24,575.54 132.45,576.04 132.76,576.50 133.21,576.99">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="227" type="priority" x="910.90" y="322.84" incLanes="-249_0 -247_0 228_0" intLanes=":227_0_0 :227_1_0 :227_2_0 :227_6_0 :227_4_0 :227_5_0" shape="913.07,329.97 917.80,325.65 916.03,323.70 914.74,322.23 913.75,320.96 912.85,319.63 911.85,317.95 910.56,315.65 904.97,318.76 905.63,320.85 905.55,321.83 905.19,322.77 904.55,323.67 903.64,324.53 907.63,329.53 909.53,328.55 910.45,328.48 911.35,328.69 912.22,329.19">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="233" type="priority" x="610.84" y="324.95" incLanes="234_0 -626_0 420_0" intLanes=":233_0_0 :233_6_0 :233_2_0 :233_3_0 :233_4_0 :233_5_0" shape="615.44,332.66 619.41,327.64 618.03,326.01 617.88,325.22 618.09,324.44 618.66,323.68 619.59,322.93 616.02,317.61 612.77,319.30 611.31,319.66 609.94,319.71 608.68,319.44 607.53,318.86 603.95,324.16">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="239" type="priority" x="386.06" y="378.52" incLanes="240_0 -266_0 -264_0" intLanes=":239_0_0 :239_6_0 :239_2_0 :239_3_0 :239_4_0 :239_5_0" shape="393.34,386.15 396.41,380.54 394.86,379.27 394.67,378.64 394.87,378.02 395.47,377.41 396.46,376.80 393.55,371.10 391.17,372.21 389.00,373.01 387.06,373.50 385.33,373.67 383.82,373.53 382.53,373.07 379.57,378.74">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="246" type="traffic_light" x="810.48" y="142.25" incLanes="247_0 -277_0 -273_0 -289_0" intLanes=":246_0_0 :246_1_0 :246_12_0 :246_3_0 :246_4_0 :246_13_0 :246_6_0 :246_7_0 :246_14_0 :246_9_0 :246_10_0 :246_15_0" shape="812.56,152.57 818.15,149.46 817.51,147.56 817.69,146.93 818.19,146.51 819.03,146.31 820.19,146.32 820.75,139.94 818.74,139.65 817.13,139.18 815.91,138.51 815.10,137.66 814.69,136.62 814.67,135.40 808.33,134.51 807.52,137.20 806.84,138.18 805.97,138.91 804.92,139.40 803.68,139.64 804.24,146.01 807.14,146.57 808.55,147.46 809.92,148.75 811.25,150.46">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="248" type="priority" x="979.91" y="398.46" incLanes="-291_0 249_0 -295_0" intLanes=":248_0_0 :248_1_0 :248_2_0 :248_6_0 :248_4_0 :248_5_0" shape="984.73,402.43 985.70,396.11 982.33,395.34 981.22,394.78 980.23,393.99 979.17,392.90 977.83,391.43 973.10,395.74 974.20,397.55 974.33,398.45 974.19,399.35 973.78,400.25 973.09,401.15 977.80,405.48 980.04,403.54 981.19,402.92 982.35,402.53 983.54,402.36">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="25" type="traffic_light" x="550.04" y="591.77" incLanes="35_0 26_0 -44_0 -46_0" intLanes=":25_0_0 :25_1_0 :25_12_0 :25_3_0 :25_4_0 :25_13_0 :25_6_0 :25_7_0 :25_14_0 :25_9_0 :25_10_0 :25_15_0" shape="552.89,600.67 557.95,596.75 557.01,594.87 557.07,594.11 557.48,593.46 558.24,592.94 559.35,592.52 557.65,586.35 554.06,586.82 552.58,586.57 551.31,586.00 550.25,585.11 549.40,583.91 543.78,586.97 544.45,589.13 544.33,590.08 543.92,590.94 543.20,591.71 542.17,592.39 545.22,598.01 547.83,597.36 549.11,597.61 550.39,598.24 551.64,599.26">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="263" type="traffic_light" x="242.18" y="303.40" incLanes="264_0 -416_0 -418_0 -410_0" intLanes=":263_0_0 :263_1_0 :263_12_0 :263_3_0 :263_4_0 :263_13_0 :263_6_0 :263_7_0 :263_14_0 :263_9_0 :263_10_0 :263_15_0" shape="247.87,309.98 250.83,304.31 249.23,302.85 249.01,301.97 249.17,300.97 249.71,299.86 250.64,298.65 245.84,294.41 244.20,295.67 243.48,295.74 242.82,295.43 242.22,294.76 241.69,293.71 235.76,296.12 236.48,298.18 236.89,300.04 236.99,301.70 236.78,303.16 236.26,304.41 235.42,305.47 239.86,310.08 242.03,308.83 243.30,308.67 244.70,308.80 246.22,309.24">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="265" type="traffic_light" x="559.11" y="290.08" incLanes="-421_0 -420_0 -419_0 266_0" intLanes=":265_0_0 :265_1_0 :265_2_0 :265_3_0 :265_4_0 :265_5_0 :265_6_0 :265_7_0 :265_8_0 :265_9_0 :265_10_0 :265_11_0" shape="556.93,301.10 563.31,300.50 563.47,298.53 563.85,298.07 564.45,297.95 565.24,298.18 566.25,298.75 569.83,293.44 568.18,292.21 567.02,291.03 566.32,289.90 566.10,288.84 566.36,287.83 567.08,286.88 562.66,282.26 560.24,284.54 558.39,286.18 556.77,287.42 555.03,288.50 552.86,289.68 549.89,291.20 552.81,296.90 554.85,296.55 555.62,297.04 556.22,297.95 556.66,299.31">
        <request index="0"  response="000100000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000000" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110000000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="272" type="dead_end" x="830.43" y="0.00" incLanes="273_0" intLanes="" shape="830.43,0.00 827.26,-0.44 830.43,0.00"/>
    <junction id="276" type="priority" x="979.76" y="157.12" incLanes="-589_0 277_0" intLanes=":276_0_0 :276_1_0" shape="978.59,160.23 982.36,155.06 981.29,154.33 980.88,154.13 980.44,154.01 979.89,153.93 979.15,153.85">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="288" type="priority" x="703.77" y="151.66" incLanes="-791_0 289_0 419_0" intLanes=":288_0_0 :288_1_0 :288_2_0 :288_3_0 :288_4_0 :288_6_0" shape="706.03,161.19 711.43,157.76 710.68,155.85 710.82,155.14 711.30,154.60 712.12,154.24 713.27,154.03 712.71,147.66 708.75,148.03 705.75,148.46 703.34,149.16 701.13,150.32 698.76,152.14 695.85,154.81 700.27,159.44 702.19,158.40 703.15,158.49 704.11,158.99 705.07,159.89">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="290" type="traffic_light" x="1134.81" y="422.10" incLanes="-442_0 -440_0 -464_0 291_0" intLanes=":290_0_0 :290_1_0 :290_12_0 :290_3_0 :290_4_0 :290_13_0 :290_6_0 :290_7_0 :290_14_0 :290_9_0 :290_10_0 :290_15_0" shape="1131.70,429.57 1138.10,429.49 1138.52,427.29 1139.06,426.54 1139.83,426.03 1140.83,425.75 1142.05,425.71 1142.40,419.32 1139.48,418.49 1138.32,417.59 1137.37,416.36 1136.61,414.81 1136.06,412.94 1129.81,414.33 1129.85,416.43 1129.47,417.10 1128.82,417.53 1127.91,417.70 1126.72,417.63 1125.76,423.96 1129.03,424.98 1130.19,425.81 1131.02,426.85 1131.52,428.10">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="294" type="priority" x="839.76" y="550.80" incLanes="-801_0 -815_0 295_0" intLanes=":294_0_0 :294_6_0 :294_2_0 :294_3_0 :294_4_0 :294_5_0" shape="837.94,560.59 844.28,559.67 844.37,557.63 844.78,557.05 845.43,556.78 846.32,556.80 847.45,557.12 849.71,551.13 847.57,549.89 847.10,549.16 847.01,548.36 847.33,547.48 848.03,546.54 843.32,542.20 841.24,544.81 839.64,547.60 838.50,550.57 837.84,553.73 837.66,557.07">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="303" type="priority" x="578.70" y="497.80" incLanes="304_0 421_0" intLanes=":303_0_0 :303_1_0" shape="583.14,499.95 581.53,493.76 575.16,494.36 575.58,496.59 576.36,498.31 577.51,499.50 579.02,500.17 580.90,500.32">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="33" type="traffic_light" x="739.36" y="778.01" incLanes="-730_0 -764_0 34_0 -738_0" intLanes=":33_0_0 :33_1_0 :33_12_0 :33_3_0 :33_4_0 :33_13_0 :33_6_0 :33_7_0 :33_14_0 :33_9_0 :33_10_0 :33_15_0" shape="741.40,788.11 746.97,784.96 745.94,782.90 745.27,781.02 744.97,779.33 745.04,777.83 745.48,776.51 746.28,775.38 741.65,770.97 739.72,772.32 738.69,772.56 737.62,772.50 736.50,772.16 735.34,771.53 731.82,776.87 733.31,778.76 733.51,780.03 733.34,781.51 732.80,783.21 731.90,785.12 737.54,788.15 738.81,786.58 739.45,786.38 740.10,786.57 740.75,787.15">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110011110" cont="1"/>
    </junction>
    <junction id="409" type="traffic_light" x="109.95" y="430.85" incLanes="434_0 410_0 -577_0 -575_0" intLanes=":409_0_0 :409_1_0 :409_12_0 :409_3_0 :409_4_0 :409_13_0 :409_6_0 :409_7_0 :409_14_0 :409_9_0 :409_10_0 :409_15_0" shape="108.22,439.50 114.53,438.39 114.30,436.31 114.39,434.35 114.78,432.51 115.48,430.80 116.49,429.20 117.81,427.72 113.37,423.11 111.52,424.29 110.65,424.36 109.82,424.10 109.02,423.50 108.26,422.56 102.94,426.12 103.77,428.25 103.64,429.19 103.17,430.05 102.34,430.83 101.15,431.52 103.92,437.29 106.00,436.77 106.80,436.98 107.44,437.50 107.91,438.35">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110011110" cont="1"/>
    </junction>
    <junction id="415" type="dead_end" x="367.84" y="161.02" incLanes="416_0" intLanes="" shape="367.84,161.02 365.44,158.90 367.84,161.02"/>
    <junction id="417" type="priority" x="215.12" y="237.00" incLanes="418_0 -579_0" intLanes=":417_0_0 :417_1_0" shape="213.12,240.57 219.04,238.15 217.42,235.62 216.35,234.82 215.10,234.32 213.68,234.13 212.09,234.25">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="428" type="priority" x="302.18" y="803.24" incLanes="429_0 -782_0 -974_0" intLanes=":428_0_0 :428_6_0 :428_2_0 :428_3_0 :428_4_0 :428_5_0" shape="298.19,793.47 293.28,797.58 294.26,799.32 294.21,799.98 293.79,800.48 293.01,800.83 291.86,801.04 292.49,807.41 295.91,807.51 297.07,807.95 297.88,808.64 298.32,809.58 298.40,810.79 304.78,811.27 304.97,807.17 304.74,804.07 304.04,801.55 302.76,799.22 300.84,796.66">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="43" type="priority" x="454.03" y="415.74" incLanes="44_0 -240_0 -94_0" intLanes=":43_0_0 :43_1_0 :43_2_0 :43_6_0 :43_4_0 :43_5_0" shape="455.15,424.48 460.77,421.41 458.91,418.09 457.37,415.67 455.83,413.85 454.00,412.33 451.58,410.79 448.25,408.93 445.18,414.54 446.81,415.92 447.09,416.68 447.02,417.49 446.59,418.34 445.81,419.25 450.27,423.84 452.13,422.63 452.97,422.56 453.76,422.85 454.48,423.48">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="431" type="priority" x="91.27" y="883.36" incLanes="-785_0 432_0 -978_0" intLanes=":431_0_0 :431_6_0 :431_2_0 :431_3_0 :431_4_0 :431_5_0" shape="101.28,881.59 98.24,875.96 96.30,876.57 95.64,876.39 95.19,875.87 94.94,875.03 94.90,873.87 88.50,873.58 88.30,876.10 87.94,878.29 87.41,880.17 86.71,881.72 85.86,882.95 84.84,883.86 88.43,889.16 91.07,887.39 93.05,886.12 94.71,885.13 96.40,884.20 98.48,883.09">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="439" type="priority" x="1311.11" y="431.98" incLanes="-593_0 798_0 440_0" intLanes=":439_0_0 :439_6_0 :439_2_0 :439_3_0 :439_4_0 :439_5_0" shape="1318.37,434.59 1317.85,428.22 1315.56,427.86 1314.69,427.25 1314.00,426.36 1313.50,425.18 1313.18,423.72 1306.85,424.61 1306.71,426.78 1306.26,427.52 1305.56,428.03 1304.61,428.30 1303.41,428.34 1303.05,434.73 1306.31,434.92 1308.72,435.03 1310.71,435.06 1312.70,435.00 1315.12,434.85">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="441" type="dead_end" x="1136.55" y="562.96" incLanes="442_0" intLanes="" shape="1136.55,562.96 1139.75,562.92 1136.55,562.96"/>
    <junction id="45" type="traffic_light" x="413.79" y="665.44" incLanes="-65_0 46_0 -81_0 -61_0" intLanes=":45_0_0 :45_1_0 :45_12_0 :45_3_0 :45_4_0 :45_13_0 :45_6_0 :45_7_0 :45_14_0 :45_9_0 :45_10_0 :45_15_0" shape="421.48,672.83 424.32,667.10 422.72,665.90 422.52,665.29 422.70,664.67 423.28,664.05 424.26,663.42 421.22,657.79 418.99,658.87 416.99,659.60 415.21,659.97 413.65,659.98 412.32,659.64 411.20,658.95 407.00,663.77 408.54,665.88 408.91,667.15 409.01,668.57 408.85,670.15 408.41,671.87 414.52,673.79 415.83,671.98 416.86,671.64 418.15,671.67 419.68,672.06">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="463" type="priority" x="1094.69" y="240.84" incLanes="464_0 -603_0 589_0" intLanes=":463_0_0 :463_1_0 :463_2_0 :463_3_0 :463_4_0 :463_5_0" shape="1093.25,249.12 1099.49,247.74 1099.46,245.54 1099.84,244.76 1100.50,244.17 1101.43,243.79 1102.62,243.62 1102.28,237.23 1100.07,237.38 1098.37,237.48 1096.96,237.43 1095.63,237.10 1094.17,236.39 1092.36,235.19 1088.59,240.36 1090.26,241.69 1091.34,242.85 1092.02,244.02 1092.45,245.35 1092.81,246.99">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001000" foes="001110" cont="0"/>
    </junction>
    <junction id="51" type="priority" x="640.11" y="481.85" incLanes="52_0 -87_0 -304_0" intLanes=":51_0_0 :51_1_0 :51_2_0 :51_3_0 :51_4_0 :51_6_0" shape="640.07,489.99 645.97,487.50 645.52,485.32 645.75,484.43 646.27,483.68 647.10,483.06 648.22,482.58 646.23,476.49 632.76,480.45 634.36,486.65 636.72,486.57 637.73,486.98 638.62,487.69 639.40,488.69">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="574" type="dead_end" x="15.85" y="476.03" incLanes="575_0" intLanes="" shape="15.85,476.03 17.24,478.91 15.85,476.03"/>
    <junction id="576" type="priority" x="3.43" y="271.30" incLanes="577_0 579_0" intLanes=":576_0_0 :576_1_0" shape="3.53,277.22 8.86,273.66 7.83,267.35 4.98,268.06 2.99,269.15 1.84,270.61 1.55,272.44 2.12,274.64">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="592" type="priority" x="1491.28" y="417.17" incLanes="-795_0 593_0 -793_0" intLanes=":592_0_0 :592_6_0 :592_2_0 :592_3_0 :592_4_0 :592_5_0" shape="1496.36,412.58 1490.34,410.39 1488.92,412.53 1487.82,413.33 1486.47,413.95 1484.86,414.39 1482.99,414.64 1483.52,421.02 1485.67,421.28 1486.36,421.76 1486.79,422.48 1486.97,423.45 1486.90,424.65 1493.23,425.61 1493.65,422.78 1493.98,420.69 1494.31,418.97 1494.75,417.29 1495.40,415.27">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="60" type="dead_end" x="359.88" y="836.87" incLanes="61_0" intLanes="" shape="359.88,836.87 362.93,837.83 359.88,836.87"/>
    <junction id="602" type="priority" x="1282.92" y="230.72" incLanes="-798_0 -800_0 603_0" intLanes=":602_0_0 :602_1_0 :602_2_0 :602_3_0 :602_4_0 :602_6_0" shape="1280.85,239.03 1287.19,238.14 1287.33,235.97 1287.77,235.24 1288.47,234.74 1289.42,234.48 1290.63,234.45 1291.06,228.06 1287.82,227.84 1285.42,227.70 1283.44,227.63 1281.46,227.64 1279.06,227.73 1275.82,227.90 1276.16,234.29 1278.46,234.72 1279.33,235.37 1280.02,236.30 1280.53,237.52">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="625" type="priority" x="753.06" y="229.35" incLanes="-817_0 791_0 626_0" intLanes=":625_0_0 :625_1_0 :625_2_0 :625_6_0 :625_4_0 :625_5_0" shape="751.50,238.67 757.80,237.53 757.15,233.95 756.62,231.29 756.01,229.13 755.15,227.08 753.85,224.71 751.95,221.63 746.55,225.06 747.20,227.29 746.95,228.39 746.32,229.49 745.30,230.58 743.90,231.65 747.47,236.97 749.39,236.16 750.13,236.28 750.73,236.73 751.19,237.53">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="64" type="dead_end" x="482.32" y="699.47" incLanes="65_0" intLanes="" shape="482.32,699.47 483.74,696.60 482.32,699.47"/>
    <junction id="729" type="traffic_light" x="816.59" y="914.37" incLanes="-946_0 -932_0 730_0 -920_0 -928_0" intLanes=":729_0_0 :729_1_0 :729_20_0 :729_21_0 :729_4_0 :729_5_0 :729_22_0 :729_23_0 :729_8_0 :729_9_0 :729_10_0 :729_11_0 :729_12_0 :729_13_0 :729_14_0 :729_24_0 :729_16_0 :729_17_0 :729_18_0 :729_25_0" shape="823.05,920.47 825.48,914.55 823.73,913.33 823.39,912.55 823.42,911.67 823.80,910.69 824.55,909.59 819.56,905.58 817.86,906.77 816.99,906.70 816.11,906.19 815.21,905.23 814.30,903.84 808.73,906.99 809.39,908.87 809.22,909.49 808.72,909.88 807.89,910.06 806.73,910.01 806.00,916.37 808.07,916.74 809.71,917.31 810.93,918.08 811.73,919.07 812.10,920.25 812.04,921.65 818.34,922.77 819.18,920.77 819.87,920.23 820.75,920.00 821.81,920.08">
        <request index="0"  response="00000000000000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="10000000000001000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="10000111000011000000" foes="11101111110011100000" cont="1"/>
        <request index="3"  response="10000110000011000000" foes="11000110001111100000" cont="1"/>
        <request index="4"  response="00000100000000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00001100000000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01111100010000001110" foes="11111100111000001110" cont="1"/>
        <request index="7"  response="01100011010000001100" foes="01100011111000001100" cont="1"/>
        <request index="8"  response="01000010000000001000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="11000110000011111000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="10001110000011100111" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00111110000011000110" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00000000000010000000" foes="00100000000010000100" cont="0"/>
        <request index="13" response="00000000000010000000" foes="01100000111110001100" cont="0"/>
        <request index="14" response="10000000000001000000" foes="11100000111001111100" cont="0"/>
        <request index="15" response="10000000000001000111" foes="11100000110001100111" cont="1"/>
        <request index="16" response="00000000000000000010" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111000000000110" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00001110010000001110" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011001111110" foes="00001100011001111110" cont="1"/>
    </junction>
    <junction id="737" type="priority" x="674.78" y="898.04" incLanes="920_0 738_0 -954_0" intLanes=":737_0_0 :737_1_0 :737_2_0 :737_3_0 :737_4_0 :737_6_0" shape="683.08,902.22 683.81,895.86 681.81,895.21 681.30,894.63 681.12,893.89 681.26,892.97 681.73,891.88 676.09,888.85 674.70,891.46 673.67,893.40 672.77,894.97 671.79,896.48 670.50,898.26 668.68,900.59 673.70,904.56 675.85,902.91 677.29,902.41 678.97,902.12 680.90,902.06">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="763" type="priority" x="855.06" y="656.46" incLanes="-956_0 801_0 764_0" intLanes=":763_0_0 :763_1_0 :763_2_0 :763_6_0 :763_4_0 :763_5_0" shape="855.92,665.63 861.69,662.85 859.53,658.47 858.85,656.90 858.32,655.27 857.87,653.25 857.43,650.50 851.10,651.42 850.87,654.19 850.31,655.67 849.44,657.22 848.27,658.83 846.79,660.51 851.43,664.92 853.15,663.71 853.93,663.65 854.65,663.95 855.31,664.61">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="781" type="priority" x="225.80" y="810.73" incLanes="782_0 785_0" intLanes=":781_0_0 :781_1_0" shape="226.75,813.85 226.13,807.48 225.19,807.60 224.87,807.67 224.55,807.79 224.19,807.97 223.71,808.22">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="792" type="dead_end" x="1476.22" y="515.75" incLanes="793_0" intLanes="" shape="1476.22,515.75 1479.38,516.23 1476.22,515.75"/>
    <junction id="794" type="dead_end" x="1542.52" y="276.53" incLanes="795_0" intLanes="" shape="1542.52,276.53 1539.51,275.43 1542.52,276.53"/>
    <junction id="799" type="dead_end" x="1479.40" y="244.04" incLanes="800_0" intLanes="" shape="1479.40,244.04 1479.62,240.85 1479.40,244.04"/>
    <junction id="80" type="priority" x="299.21" y="565.77" incLanes="81_0 94_0 -107_0" intLanes=":80_0_0 :80_1_0 :80_2_0 :80_3_0 :80_4_0 :80_6_0" shape="302.76,573.10 306.96,568.27 305.60,566.50 305.41,565.60 305.55,564.70 306.02,563.78 306.81,562.86 302.36,558.26 300.27,560.29 298.71,561.77 297.40,562.96 296.04,564.09 294.34,565.41 292.02,567.16 295.86,572.28 298.05,571.30 299.18,571.28 300.35,571.58 301.54,572.18">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="814" type="dead_end" x="1005.65" y="613.42" incLanes="815_0" intLanes="" shape="1005.65,613.42 1006.78,610.43 1005.65,613.42"/>
    <junction id="816" type="dead_end" x="768.45" y="314.06" incLanes="817_0" intLanes="" shape="768.45,314.06 771.60,313.49 768.45,314.06"/>
    <junction id="86" type="traffic_light" x="760.16" y="442.79" incLanes="92_0 -228_0 -234_0 87_0" intLanes=":86_0_0 :86_1_0 :86_12_0 :86_3_0 :86_4_0 :86_13_0 :86_6_0 :86_7_0 :86_14_0 :86_9_0 :86_10_0 :86_15_0" shape="759.81,450.47 765.74,448.07 765.15,445.41 765.26,444.23 765.66,443.13 766.32,442.13 767.27,441.22 763.28,436.22 760.89,437.09 759.47,436.93 757.90,436.38 756.18,435.44 754.31,434.10 750.34,439.12 751.67,440.63 751.75,441.29 751.44,441.87 750.75,442.39 749.68,442.83 751.66,448.92 753.73,448.36 755.52,448.13 757.02,448.22 758.24,448.65 759.17,449.39">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="927" type="dead_end" x="778.60" y="1127.45" incLanes="928_0" intLanes="" shape="778.60,1127.45 781.75,1128.01 778.60,1127.45"/>
    <junction id="931" type="dead_end" x="880.44" y="835.08" incLanes="932_0" intLanes="" shape="880.44,835.08 877.95,833.07 880.44,835.08"/>
    <junction id="945" type="dead_end" x="975.37" y="979.37" incLanes="946_0" intLanes="" shape="975.37,979.37 976.58,976.41 975.37,979.37"/>
    <junction id="953" type="dead_end" x="615.72" y="972.76" incLanes="954_0" intLanes="" shape="615.72,972.76 618.23,974.74 615.72,972.76"/>
    <junction id="955" type="dead_end" x="942.29" y="837.86" incLanes="956_0" intLanes="" shape="942.29,837.86 945.17,836.47 942.29,837.86"/>
    <junction id="973" type="dead_end" x="289.53" y="970.76" incLanes="974_0" intLanes="" shape="289.53,970.76 292.72,971.00 289.53,970.76"/>
    <junction id="977" type="dead_end" x="0.00" y="945.40" incLanes="978_0" intLanes="" shape="0.00,945.40 1.80,948.05 0.00,945.40"/>

    <junction id=":1_12_0" type="internal" x="718.68" y="658.55" incLanes=":1_2_0 -17_0" intLanes=":1_4_0 :1_5_0 :1_6_0 :1_7_0 :1_10_0 :1_11_0"/>
    <junction id=":1_13_0" type="internal" x="719.28" y="655.74" incLanes=":1_5_0 -11_0" intLanes=":1_1_0 :1_2_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0"/>
    <junction id=":1_14_0" type="internal" x="714.43" y="652.62" incLanes=":1_8_0 -3_0" intLanes=":1_0_0 :1_1_0 :1_4_0 :1_5_0 :1_10_0 :1_11_0"/>
    <junction id=":1_15_0" type="internal" x="712.81" y="660.38" incLanes=":1_11_0 -15_0" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_7_0 :1_8_0"/>
    <junction id=":10_6_0" type="internal" x="650.00" y="720.00" incLanes=":10_1_0 -35_0" intLanes=":10_3_0 :10_4_0 :10_5_0"/>
    <junction id=":106_12_0" type="internal" x="203.38" y="642.95" incLanes=":106_2_0 -226_0" intLanes=":106_4_0 :106_5_0 :106_6_0 :106_7_0 :106_10_0 :106_11_0"/>
    <junction id=":106_13_0" type="internal" x="205.95" y="636.98" incLanes=":106_5_0 -220_0" intLanes=":106_1_0 :106_2_0 :106_7_0 :106_8_0 :106_9_0 :106_10_0"/>
    <junction id=":106_14_0" type="internal" x="201.10" y="635.45" incLanes=":106_8_0 -218_0" intLanes=":106_0_0 :106_1_0 :106_4_0 :106_5_0 :106_10_0 :106_11_0"/>
    <junction id=":106_15_0" type="internal" x="199.15" y="640.48" incLanes=":106_11_0 107_0" intLanes=":106_1_0 :106_2_0 :106_3_0 :106_4_0 :106_7_0 :106_8_0"/>
    <junction id=":14_6_0" type="internal" x="799.01" y="536.64" incLanes=":14_3_0 -408_0" intLanes=":14_0_0 :14_1_0 :14_5_0"/>
    <junction id=":16_6_0" type="internal" x="671.79" y="554.40" incLanes=":16_3_0 17_0" intLanes=":16_0_0 :16_1_0 :16_5_0"/>
    <junction id=":227_6_0" type="internal" x="910.43" y="319.86" incLanes=":227_3_0 -249_0" intLanes=":227_0_0 :227_1_0 :227_5_0"/>
    <junction id=":233_6_0" type="internal" x="613.58" y="328.41" incLanes=":233_1_0 420_0" intLanes=":233_3_0 :233_4_0 :233_5_0"/>
    <junction id=":239_6_0" type="internal" x="389.97" y="381.74" incLanes=":239_1_0 -264_0" intLanes=":239_3_0 :239_4_0 :239_5_0"/>
    <junction id=":246_12_0" type="internal" x="812.09" y="146.16" incLanes=":246_2_0 -273_0" intLanes=":246_4_0 :246_5_0 :246_6_0 :246_7_0 :246_10_0 :246_11_0"/>
    <junction id=":246_13_0" type="internal" x="815.30" y="143.71" incLanes=":246_5_0 -289_0" intLanes=":246_1_0 :246_2_0 :246_7_0 :246_8_0 :246_9_0 :246_10_0"/>
    <junction id=":246_14_0" type="internal" x="812.39" y="137.80" incLanes=":246_8_0 247_0" intLanes=":246_0_0 :246_1_0 :246_4_0 :246_5_0 :246_10_0 :246_11_0"/>
    <junction id=":246_15_0" type="internal" x="807.75" y="141.68" incLanes=":246_11_0 -277_0" intLanes=":246_1_0 :246_2_0 :246_3_0 :246_4_0 :246_7_0 :246_8_0"/>
    <junction id=":248_6_0" type="internal" x="978.68" y="395.49" incLanes=":248_3_0 -291_0" intLanes=":248_0_0 :248_1_0 :248_5_0"/>
    <junction id=":25_12_0" type="internal" x="551.83" y="595.54" incLanes=":25_2_0 -44_0" intLanes=":25_4_0 :25_5_0 :25_6_0 :25_7_0 :25_10_0 :25_11_0"/>
    <junction id=":25_13_0" type="internal" x="554.44" y="591.68" incLanes=":25_5_0 -46_0" intLanes=":25_1_0 :25_2_0 :25_7_0 :25_8_0 :25_9_0 :25_10_0"/>
    <junction id=":25_14_0" type="internal" x="549.35" y="588.32" incLanes=":25_8_0 35_0" intLanes=":25_0_0 :25_1_0 :25_4_0 :25_5_0 :25_10_0 :25_11_0"/>
    <junction id=":25_15_0" type="internal" x="546.93" y="592.53" incLanes=":25_11_0 26_0" intLanes=":25_1_0 :25_2_0 :25_3_0 :25_4_0 :25_7_0 :25_8_0"/>
    <junction id=":263_12_0" type="internal" x="244.72" y="305.08" incLanes=":263_2_0 -418_0" intLanes=":263_4_0 :263_5_0 :263_6_0 :263_7_0 :263_10_0 :263_11_0"/>
    <junction id=":263_13_0" type="internal" x="245.59" y="300.80" incLanes=":263_5_0 -410_0" intLanes=":263_1_0 :263_2_0 :263_7_0 :263_8_0 :263_9_0 :263_10_0"/>
    <junction id=":263_14_0" type="internal" x="241.26" y="297.80" incLanes=":263_8_0 264_0" intLanes=":263_0_0 :263_1_0 :263_4_0 :263_5_0 :263_10_0 :263_11_0"/>
    <junction id=":263_15_0" type="internal" x="239.39" y="304.63" incLanes=":263_11_0 -416_0" intLanes=":263_1_0 :263_2_0 :263_3_0 :263_4_0 :263_7_0 :263_8_0"/>
    <junction id=":288_6_0" type="internal" x="701.32" y="153.49" incLanes=":288_5_0 289_0" intLanes=":288_1_0 :288_2_0 :288_3_0"/>
    <junction id=":290_12_0" type="internal" x="1133.81" y="425.70" incLanes=":290_2_0 -464_0" intLanes=":290_4_0 :290_5_0 :290_6_0 :290_7_0 :290_10_0 :290_11_0"/>
    <junction id=":290_13_0" type="internal" x="1138.01" y="423.16" incLanes=":290_5_0 291_0" intLanes=":290_1_0 :290_2_0 :290_7_0 :290_8_0 :290_9_0 :290_10_0"/>
    <junction id=":290_14_0" type="internal" x="1134.79" y="418.05" incLanes=":290_8_0 -442_0" intLanes=":290_0_0 :290_1_0 :290_4_0 :290_5_0 :290_10_0 :290_11_0"/>
    <junction id=":290_15_0" type="internal" x="1130.93" y="420.49" incLanes=":290_11_0 -440_0" intLanes=":290_1_0 :290_2_0 :290_3_0 :290_4_0 :290_7_0 :290_8_0"/>
    <junction id=":294_6_0" type="internal" x="840.12" y="554.18" incLanes=":294_1_0 295_0" intLanes=":294_3_0 :294_4_0 :294_5_0"/>
    <junction id=":33_12_0" type="internal" x="740.92" y="783.13" incLanes=":33_2_0 34_0" intLanes=":33_4_0 :33_5_0 :33_6_0 :33_7_0 :33_10_0 :33_11_0"/>
    <junction id=":33_13_0" type="internal" x="742.35" y="776.47" incLanes=":33_5_0 -738_0" intLanes=":33_1_0 :33_2_0 :33_7_0 :33_8_0 :33_9_0 :33_10_0"/>
    <junction id=":33_14_0" type="internal" x="737.35" y="775.94" incLanes=":33_8_0 -730_0" intLanes=":33_0_0 :33_1_0 :33_4_0 :33_5_0 :33_10_0 :33_11_0"/>
    <junction id=":33_15_0" type="internal" x="736.46" y="781.62" incLanes=":33_11_0 -764_0" intLanes=":33_1_0 :33_2_0 :33_3_0 :33_4_0 :33_7_0 :33_8_0"/>
    <junction id=":409_12_0" type="internal" x="109.84" y="435.04" incLanes=":409_2_0 -577_0" intLanes=":409_4_0 :409_5_0 :409_6_0 :409_7_0 :409_10_0 :409_11_0"/>
    <junction id=":409_13_0" type="internal" x="112.83" y="429.11" incLanes=":409_5_0 -575_0" intLanes=":409_1_0 :409_2_0 :409_7_0 :409_8_0 :409_9_0 :409_10_0"/>
    <junction id=":409_14_0" type="internal" x="107.73" y="428.02" incLanes=":409_8_0 434_0" intLanes=":409_0_0 :409_1_0 :409_4_0 :409_5_0 :409_10_0 :409_11_0"/>
    <junction id=":409_15_0" type="internal" x="105.51" y="431.81" incLanes=":409_11_0 410_0" intLanes=":409_1_0 :409_2_0 :409_3_0 :409_4_0 :409_7_0 :409_8_0"/>
    <junction id=":428_6_0" type="internal" x="299.88" y="800.05" incLanes=":428_1_0 -974_0" intLanes=":428_3_0 :428_4_0 :428_5_0"/>
    <junction id=":43_6_0" type="internal" x="451.42" y="413.74" incLanes=":43_3_0 44_0" intLanes=":43_0_0 :43_1_0 :43_5_0"/>
    <junction id=":431_6_0" type="internal" x="95.92" y="881.93" incLanes=":431_1_0 -978_0" intLanes=":431_3_0 :431_4_0 :431_5_0"/>
    <junction id=":439_6_0" type="internal" x="1314.23" y="432.61" incLanes=":439_1_0 440_0" intLanes=":439_3_0 :439_4_0 :439_5_0"/>
    <junction id=":45_12_0" type="internal" x="417.72" y="668.42" incLanes=":45_2_0 -81_0" intLanes=":45_4_0 :45_5_0 :45_6_0 :45_7_0 :45_10_0 :45_11_0"/>
    <junction id=":45_13_0" type="internal" x="419.99" y="663.54" incLanes=":45_5_0 -61_0" intLanes=":45_1_0 :45_2_0 :45_7_0 :45_8_0 :45_9_0 :45_10_0"/>
    <junction id=":45_14_0" type="internal" x="412.38" y="662.76" incLanes=":45_8_0 -65_0" intLanes=":45_0_0 :45_1_0 :45_4_0 :45_5_0 :45_10_0 :45_11_0"/>
    <junction id=":45_15_0" type="internal" x="412.68" y="668.16" incLanes=":45_11_0 46_0" intLanes=":45_1_0 :45_2_0 :45_3_0 :45_4_0 :45_7_0 :45_8_0"/>
    <junction id=":51_6_0" type="internal" x="636.82" y="481.62" incLanes=":51_5_0 -87_0" intLanes=":51_1_0 :51_2_0 :51_3_0"/>
    <junction id=":592_6_0" type="internal" x="1493.23" y="414.99" incLanes=":592_1_0 -793_0" intLanes=":592_3_0 :592_4_0 :592_5_0"/>
    <junction id=":602_6_0" type="internal" x="1279.85" y="229.99" incLanes=":602_5_0 -800_0" intLanes=":602_1_0 :602_2_0 :602_3_0"/>
    <junction id=":625_6_0" type="internal" x="752.07" y="226.44" incLanes=":625_3_0 -817_0" intLanes=":625_0_0 :625_1_0 :625_5_0"/>
    <junction id=":729_20_0" type="internal" x="820.58" y="917.18" incLanes=":729_2_0 -920_0" intLanes=":729_5_0 :729_6_0 :729_7_0 :729_10_0 :729_11_0 :729_12_0 :729_13_0 :729_14_0 :729_17_0 :729_18_0 :729_19_0"/>
    <junction id=":729_21_0" type="internal" x="820.66" y="917.21" incLanes=":729_3_0 -920_0" intLanes=":729_5_0 :729_6_0 :729_7_0 :729_8_0 :729_9_0 :729_13_0 :729_14_0 :729_18_0 :729_19_0"/>
    <junction id=":729_22_0" type="internal" x="820.72" y="911.06" incLanes=":729_6_0 -928_0" intLanes=":729_1_0 :729_2_0 :729_3_0 :729_9_0 :729_10_0 :729_11_0 :729_14_0 :729_15_0 :729_16_0 :729_17_0 :729_18_0"/>
    <junction id=":729_23_0" type="internal" x="820.98" y="910.68" incLanes=":729_7_0 -928_0" intLanes=":729_2_0 :729_3_0 :729_9_0 :729_10_0 :729_11_0 :729_12_0 :729_13_0 :729_17_0 :729_18_0"/>
    <junction id=":729_24_0" type="internal" x="812.29" y="913.21" incLanes=":729_15_0 -946_0" intLanes=":729_0_0 :729_1_0 :729_5_0 :729_6_0 :729_10_0 :729_11_0 :729_17_0 :729_18_0 :729_19_0"/>
    <junction id=":729_25_0" type="internal" x="815.49" y="917.37" incLanes=":729_19_0 -932_0" intLanes=":729_1_0 :729_2_0 :729_3_0 :729_4_0 :729_5_0 :729_9_0 :729_10_0 :729_14_0 :729_15_0"/>
    <junction id=":737_6_0" type="internal" x="672.46" y="899.31" incLanes=":737_5_0 738_0" intLanes=":737_1_0 :737_2_0 :737_3_0"/>
    <junction id=":763_6_0" type="internal" x="855.84" y="653.90" incLanes=":763_3_0 -956_0" intLanes=":763_0_0 :763_1_0 :763_5_0"/>
    <junction id=":80_6_0" type="internal" x="296.26" y="566.72" incLanes=":80_5_0 94_0" intLanes=":80_1_0 :80_2_0 :80_3_0"/>
    <junction id=":86_12_0" type="internal" x="760.52" y="446.95" incLanes=":86_2_0 -234_0" intLanes=":86_4_0 :86_5_0 :86_6_0 :86_7_0 :86_10_0 :86_11_0"/>
    <junction id=":86_13_0" type="internal" x="762.66" y="441.69" incLanes=":86_5_0 87_0" intLanes=":86_1_0 :86_2_0 :86_7_0 :86_8_0 :86_9_0 :86_10_0"/>
    <junction id=":86_14_0" type="internal" x="757.12" y="439.56" incLanes=":86_8_0 92_0" intLanes=":86_0_0 :86_1_0 :86_4_0 :86_5_0 :86_10_0 :86_11_0"/>
    <junction id=":86_15_0" type="internal" x="754.93" y="443.34" incLanes=":86_11_0 -228_0" intLanes=":86_1_0 :86_2_0 :86_3_0 :86_4_0 :86_7_0 :86_8_0"/>

    <connection from="-107" to="-94" fromLane="0" toLane="0" via=":80_4_0" dir="s" state="M"/>
    <connection from="-107" to="-81" fromLane="0" toLane="0" via=":80_5_0" dir="l" state="m"/>
    <connection from="-11" to="17" fromLane="0" toLane="0" via=":1_9_0" tl="1" linkIndex="9" dir="r" state="O"/>
    <connection from="-11" to="15" fromLane="0" toLane="0" via=":1_10_0" tl="1" linkIndex="10" dir="s" state="O"/>
    <connection from="-11" to="3" fromLane="0" toLane="0" via=":1_11_0" tl="1" linkIndex="11" dir="L" state="o"/>
    <connection from="-15" to="3" fromLane="0" toLane="0" via=":1_3_0" tl="1" linkIndex="3" dir="r" state="O"/>
    <connection from="-15" to="11" fromLane="0" toLane="0" via=":1_4_0" tl="1" linkIndex="4" dir="s" state="O"/>
    <connection from="-15" to="17" fromLane="0" toLane="0" via=":1_5_0" tl="1" linkIndex="5" dir="l" state="o"/>
    <connection from="-17" to="15" fromLane="0" toLane="0" via=":1_6_0" tl="1" linkIndex="6" dir="r" state="o"/>
    <connection from="-17" to="3" fromLane="0" toLane="0" via=":1_7_0" tl="1" linkIndex="7" dir="R" state="o"/>
    <connection from="-17" to="11" fromLane="0" toLane="0" via=":1_8_0" tl="1" linkIndex="8" dir="l" state="o"/>
    <connection from="-218" to="220" fromLane="0" toLane="0" via=":106_0_0" tl="106" linkIndex="0" dir="r" state="o"/>
    <connection from="-218" to="226" fromLane="0" toLane="0" via=":106_1_0" tl="106" linkIndex="1" dir="s" state="o"/>
    <connection from="-218" to="-107" fromLane="0" toLane="0" via=":106_2_0" tl="106" linkIndex="2" dir="l" state="o"/>
    <connection from="-220" to="226" fromLane="0" toLane="0" via=":106_9_0" tl="106" linkIndex="9" dir="r" state="O"/>
    <connection from="-220" to="-107" fromLane="0" toLane="0" via=":106_10_0" tl="106" linkIndex="10" dir="s" state="O"/>
    <connection from="-220" to="218" fromLane="0" toLane="0" via=":106_11_0" tl="106" linkIndex="11" dir="l" state="o"/>
    <connection from="-226" to="-107" fromLane="0" toLane="0" via=":106_6_0" tl="106" linkIndex="6" dir="r" state="o"/>
    <connection from="-226" to="218" fromLane="0" toLane="0" via=":106_7_0" tl="106" linkIndex="7" dir="s" state="o"/>
    <connection from="-226" to="220" fromLane="0" toLane="0" via=":106_8_0" tl="106" linkIndex="8" dir="l" state="o"/>
    <connection from="-228" to="-92" fromLane="0" toLane="0" via=":86_3_0" tl="86" linkIndex="3" dir="r" state="O"/>
    <connection from="-228" to="-87" fromLane="0" toLane="0" via=":86_4_0" tl="86" linkIndex="4" dir="s" state="O"/>
    <connection from="-228" to="234" fromLane="0" toLane="0" via=":86_5_0" tl="86" linkIndex="5" dir="l" state="o"/>
    <connection from="-234" to="228" fromLane="0" toLane="0" via=":86_6_0" tl="86" linkIndex="6" dir="r" state="o"/>
    <connection from="-234" to="-92" fromLane="0" toLane="0" via=":86_7_0" tl="86" linkIndex="7" dir="s" state="o"/>
    <connection from="-234" to="-87" fromLane="0" toLane="0" via=":86_8_0" tl="86" linkIndex="8" dir="l" state="o"/>
    <connection from="-240" to="-44" fromLane="0" toLane="0" via=":43_2_0" dir="s" state="M"/>
    <connection from="-240" to="94" fromLane="0" toLane="0" via=":43_3_0" dir="l" state="m"/>
    <connection from="-247" to="249" fromLane="0" toLane="0" via=":227_2_0" dir="s" state="M"/>
    <connection from="-247" to="-228" fromLane="0" toLane="0" via=":227_3_0" dir="l" state="m"/>
    <connection from="-249" to="-228" fromLane="0" toLane="0" via=":227_0_0" dir="r" state="M"/>
    <connection from="-249" to="247" fromLane="0" toLane="0" via=":227_1_0" dir="s" state="M"/>
    <connection from="-26" to="52" fromLane="0" toLane="0" via=":16_4_0" dir="r" state="m"/>
    <connection from="-26" to="-17" fromLane="0" toLane="0" via=":16_5_0" dir="l" state="m"/>
    <connection from="-264" to="266" fromLane="0" toLane="0" via=":239_4_0" dir="r" state="M"/>
    <connection from="-264" to="-240" fromLane="0" toLane="0" via=":239_5_0" dir="s" state="M"/>
    <connection from="-266" to="-240" fromLane="0" toLane="0" via=":239_2_0" dir="r" state="m"/>
    <connection from="-266" to="264" fromLane="0" toLane="0" via=":239_3_0" dir="l" state="m"/>
    <connection from="-273" to="277" fromLane="0" toLane="0" via=":246_6_0" tl="246" linkIndex="6" dir="r" state="o"/>
    <connection from="-273" to="-247" fromLane="0" toLane="0" via=":246_7_0" tl="246" linkIndex="7" dir="s" state="o"/>
    <connection from="-273" to="289" fromLane="0" toLane="0" via=":246_8_0" tl="246" linkIndex="8" dir="l" state="o"/>
    <connection from="-277" to="-247" fromLane="0" toLane="0" via=":246_3_0" tl="246" linkIndex="3" dir="r" state="O"/>
    <connection from="-277" to="289" fromLane="0" toLane="0" via=":246_4_0" tl="246" linkIndex="4" dir="s" state="O"/>
    <connection from="-277" to="273" fromLane="0" toLane="0" via=":246_5_0" tl="246" linkIndex="5" dir="l" state="o"/>
    <connection from="-289" to="273" fromLane="0" toLane="0" via=":246_9_0" tl="246" linkIndex="9" dir="r" state="O"/>
    <connection from="-289" to="277" fromLane="0" toLane="0" via=":246_10_0" tl="246" linkIndex="10" dir="s" state="O"/>
    <connection from="-289" to="-247" fromLane="0" toLane="0" via=":246_11_0" tl="246" linkIndex="11" dir="l" state="o"/>
    <connection from="-291" to="295" fromLane="0" toLane="0" via=":248_0_0" dir="r" state="M"/>
    <connection from="-291" to="-249" fromLane="0" toLane="0" via=":248_1_0" dir="s" state="M"/>
    <connection from="-295" to="-249" fromLane="0" toLane="0" via=":248_4_0" dir="r" state="m"/>
    <connection from="-295" to="291" fromLane="0" toLane="0" via=":248_5_0" dir="l" state="m"/>
    <connection from="-3" to="11" fromLane="0" toLane="0" via=":1_0_0" tl="1" linkIndex="0" dir="s" state="o"/>
    <connection from="-3" to="17" fromLane="0" toLane="0" via=":1_1_0" tl="1" linkIndex="1" dir="L" state="o"/>
    <connection from="-3" to="15" fromLane="0" toLane="0" via=":1_2_0" tl="1" linkIndex="2" dir="l" state="o"/>
    <connection from="-304" to="87" fromLane="0" toLane="0" via=":51_4_0" dir="s" state="M"/>
    <connection from="-304" to="-52" fromLane="0" toLane="0" via=":51_5_0" dir="l" state="m"/>
    <connection from="-34" to="35" fromLane="0" toLane="0" via=":10_0_0" dir="s" state="M"/>
    <connection from="-34" to="-11" fromLane="0" toLane="0" via=":10_1_0" dir="l" state="m"/>
    <connection from="-35" to="-11" fromLane="0" toLane="0" via=":10_4_0" dir="r" state="M"/>
    <connection from="-35" to="34" fromLane="0" toLane="0" via=":10_5_0" dir="s" state="M"/>
    <connection from="-408" to="-15" fromLane="0" toLane="0" via=":14_0_0" dir="r" state="M"/>
    <connection from="-408" to="92" fromLane="0" toLane="0" via=":14_1_0" dir="s" state="M"/>
    <connection from="-410" to="418" fromLane="0" toLane="0" via=":263_9_0" tl="263" linkIndex="9" dir="r" state="O"/>
    <connection from="-410" to="416" fromLane="0" toLane="0" via=":263_10_0" tl="263" linkIndex="10" dir="s" state="O"/>
    <connection from="-410" to="-264" fromLane="0" toLane="0" via=":263_11_0" tl="263" linkIndex="11" dir="l" state="o"/>
    <connection from="-416" to="-264" fromLane="0" toLane="0" via=":263_3_0" tl="263" linkIndex="3" dir="r" state="O"/>
    <connection from="-416" to="410" fromLane="0" toLane="0" via=":263_4_0" tl="263" linkIndex="4" dir="s" state="O"/>
    <connection from="-416" to="418" fromLane="0" toLane="0" via=":263_5_0" tl="263" linkIndex="5" dir="l" state="o"/>
    <connection from="-418" to="416" fromLane="0" toLane="0" via=":263_6_0" tl="263" linkIndex="6" dir="r" state="o"/>
    <connection from="-418" to="-264" fromLane="0" toLane="0" via=":263_7_0" tl="263" linkIndex="7" dir="s" state="o"/>
    <connection from="-418" to="410" fromLane="0" toLane="0" via=":263_8_0" tl="263" linkIndex="8" dir="l" state="o"/>
    <connection from="-419" to="420" fromLane="0" toLane="0" via=":265_6_0" tl="265" linkIndex="6" dir="r" state="O"/>
    <connection from="-419" to="421" fromLane="0" toLane="0" via=":265_7_0" tl="265" linkIndex="7" dir="R" state="O"/>
    <connection from="-419" to="-266" fromLane="0" toLane="0" via=":265_8_0" tl="265" linkIndex="8" dir="s" state="O"/>
    <connection from="-420" to="421" fromLane="0" toLane="0" via=":265_3_0" tl="265" linkIndex="3" dir="r" state="o"/>
    <connection from="-420" to="-266" fromLane="0" toLane="0" via=":265_4_0" tl="265" linkIndex="4" dir="R" state="o"/>
    <connection from="-420" to="419" fromLane="0" toLane="0" via=":265_5_0" tl="265" linkIndex="5" dir="l" state="o"/>
    <connection from="-421" to="-266" fromLane="0" toLane="0" via=":265_0_0" tl="265" linkIndex="0" dir="r" state="o"/>
    <connection from="-421" to="419" fromLane="0" toLane="0" via=":265_1_0" tl="265" linkIndex="1" dir="L" state="o"/>
    <connection from="-421" to="420" fromLane="0" toLane="0" via=":265_2_0" tl="265" linkIndex="2" dir="l" state="o"/>
    <connection from="-429" to="-218" fromLane="0" toLane="0" via=":217_0_0" dir="s" state="M"/>
    <connection from="-432" to="-220" fromLane="0" toLane="0" via=":219_1_0" dir="s" state="M"/>
    <connection from="-434" to="-226" fromLane="0" toLane="0" via=":225_1_0" dir="s" state="M"/>
    <connection from="-44" to="-26" fromLane="0" toLane="0" via=":25_6_0" tl="25" linkIndex="6" dir="r" state="O"/>
    <connection from="-44" to="-35" fromLane="0" toLane="0" via=":25_7_0" tl="25" linkIndex="7" dir="s" state="O"/>
    <connection from="-44" to="46" fromLane="0" toLane="0" via=":25_8_0" tl="25" linkIndex="8" dir="l" state="o"/>
    <connection from="-440" to="442" fromLane="0" toLane="0" via=":290_3_0" tl="290" linkIndex="3" dir="r" state="O"/>
    <connection from="-440" to="-291" fromLane="0" toLane="0" via=":290_4_0" tl="290" linkIndex="4" dir="s" state="O"/>
    <connection from="-440" to="464" fromLane="0" toLane="0" via=":290_5_0" tl="290" linkIndex="5" dir="l" state="o"/>
    <connection from="-442" to="-291" fromLane="0" toLane="0" via=":290_0_0" tl="290" linkIndex="0" dir="r" state="o"/>
    <connection from="-442" to="464" fromLane="0" toLane="0" via=":290_1_0" tl="290" linkIndex="1" dir="s" state="o"/>
    <connection from="-442" to="440" fromLane="0" toLane="0" via=":290_2_0" tl="290" linkIndex="2" dir="l" state="o"/>
    <connection from="-46" to="44" fromLane="0" toLane="0" via=":25_9_0" tl="25" linkIndex="9" dir="r" state="o"/>
    <connection from="-46" to="-26" fromLane="0" toLane="0" via=":25_10_0" tl="25" linkIndex="10" dir="s" state="o"/>
    <connection from="-46" to="-35" fromLane="0" toLane="0" via=":25_11_0" tl="25" linkIndex="11" dir="l" state="o"/>
    <connection from="-464" to="440" fromLane="0" toLane="0" via=":290_6_0" tl="290" linkIndex="6" dir="r" state="o"/>
    <connection from="-464" to="442" fromLane="0" toLane="0" via=":290_7_0" tl="290" linkIndex="7" dir="s" state="o"/>
    <connection from="-464" to="-291" fromLane="0" toLane="0" via=":290_8_0" tl="290" linkIndex="8" dir="l" state="o"/>
    <connection from="-52" to="-17" fromLane="0" toLane="0" via=":16_2_0" dir="s" state="M"/>
    <connection from="-52" to="26" fromLane="0" toLane="0" via=":16_3_0" dir="l" state="m"/>
    <connection from="-575" to="577" fromLane="0" toLane="0" via=":409_9_0" tl="409" linkIndex="9" dir="r" state="O"/>
    <connection from="-575" to="-410" fromLane="0" toLane="0" via=":409_10_0" tl="409" linkIndex="10" dir="s" state="O"/>
    <connection from="-575" to="-434" fromLane="0" toLane="0" via=":409_11_0" tl="409" linkIndex="11" dir="l" state="o"/>
    <connection from="-577" to="-410" fromLane="0" toLane="0" via=":409_6_0" tl="409" linkIndex="6" dir="r" state="o"/>
    <connection from="-577" to="-434" fromLane="0" toLane="0" via=":409_7_0" tl="409" linkIndex="7" dir="s" state="o"/>
    <connection from="-577" to="575" fromLane="0" toLane="0" via=":409_8_0" tl="409" linkIndex="8" dir="l" state="o"/>
    <connection from="-579" to="-418" fromLane="0" toLane="0" via=":417_1_0" dir="l" state="M"/>
    <connection from="-589" to="-277" fromLane="0" toLane="0" via=":276_0_0" dir="s" state="M"/>
    <connection from="-593" to="-440" fromLane="0" toLane="0" via=":439_0_0" dir="s" state="M"/>
    <connection from="-593" to="-798" fromLane="0" toLane="0" via=":439_1_0" dir="l" state="m"/>
    <connection from="-603" to="-464" fromLane="0" toLane="0" via=":463_2_0" dir="r" state="m"/>
    <connection from="-603" to="-589" fromLane="0" toLane="0" via=":463_3_0" dir="s" state="M"/>
    <connection from="-61" to="81" fromLane="0" toLane="0" via=":45_9_0" tl="45" linkIndex="9" dir="r" state="o"/>
    <connection from="-61" to="-46" fromLane="0" toLane="0" via=":45_10_0" tl="45" linkIndex="10" dir="L" state="o"/>
    <connection from="-61" to="65" fromLane="0" toLane="0" via=":45_11_0" tl="45" linkIndex="11" dir="l" state="o"/>
    <connection from="-626" to="-234" fromLane="0" toLane="0" via=":233_2_0" dir="r" state="m"/>
    <connection from="-626" to="-420" fromLane="0" toLane="0" via=":233_3_0" dir="l" state="m"/>
    <connection from="-65" to="61" fromLane="0" toLane="0" via=":45_0_0" tl="45" linkIndex="0" dir="r" state="O"/>
    <connection from="-65" to="81" fromLane="0" toLane="0" via=":45_1_0" tl="45" linkIndex="1" dir="s" state="O"/>
    <connection from="-65" to="-46" fromLane="0" toLane="0" via=":45_2_0" tl="45" linkIndex="2" dir="l" state="o"/>
    <connection from="-730" to="738" fromLane="0" toLane="0" via=":33_0_0" tl="33" linkIndex="0" dir="r" state="o"/>
    <connection from="-730" to="-34" fromLane="0" toLane="0" via=":33_1_0" tl="33" linkIndex="1" dir="s" state="o"/>
    <connection from="-730" to="764" fromLane="0" toLane="0" via=":33_2_0" tl="33" linkIndex="2" dir="l" state="o"/>
    <connection from="-738" to="-34" fromLane="0" toLane="0" via=":33_9_0" tl="33" linkIndex="9" dir="r" state="O"/>
    <connection from="-738" to="764" fromLane="0" toLane="0" via=":33_10_0" tl="33" linkIndex="10" dir="s" state="O"/>
    <connection from="-738" to="730" fromLane="0" toLane="0" via=":33_11_0" tl="33" linkIndex="11" dir="l" state="o"/>
    <connection from="-764" to="730" fromLane="0" toLane="0" via=":33_3_0" tl="33" linkIndex="3" dir="r" state="O"/>
    <connection from="-764" to="738" fromLane="0" toLane="0" via=":33_4_0" tl="33" linkIndex="4" dir="s" state="O"/>
    <connection from="-764" to="-34" fromLane="0" toLane="0" via=":33_5_0" tl="33" linkIndex="5" dir="l" state="o"/>
    <connection from="-782" to="-429" fromLane="0" toLane="0" via=":428_2_0" dir="r" state="m"/>
    <connection from="-782" to="974" fromLane="0" toLane="0" via=":428_3_0" dir="l" state="m"/>
    <connection from="-785" to="978" fromLane="0" toLane="0" via=":431_0_0" dir="s" state="M"/>
    <connection from="-785" to="-432" fromLane="0" toLane="0" via=":431_1_0" dir="l" state="m"/>
    <connection from="-791" to="-419" fromLane="0" toLane="0" via=":288_0_0" dir="r" state="m"/>
    <connection from="-791" to="-289" fromLane="0" toLane="0" via=":288_1_0" dir="l" state="m"/>
    <connection from="-793" to="-593" fromLane="0" toLane="0" via=":592_4_0" dir="r" state="M"/>
    <connection from="-793" to="795" fromLane="0" toLane="0" via=":592_5_0" dir="s" state="M"/>
    <connection from="-795" to="793" fromLane="0" toLane="0" via=":592_0_0" dir="s" state="M"/>
    <connection from="-795" to="-593" fromLane="0" toLane="0" via=":592_1_0" dir="l" state="m"/>
    <connection from="-798" to="-603" fromLane="0" toLane="0" via=":602_0_0" dir="r" state="m"/>
    <connection from="-798" to="800" fromLane="0" toLane="0" via=":602_1_0" dir="l" state="m"/>
    <connection from="-800" to="798" fromLane="0" toLane="0" via=":602_2_0" dir="r" state="M"/>
    <connection from="-800" to="-603" fromLane="0" toLane="0" via=":602_3_0" dir="s" state="M"/>
    <connection from="-801" to="-295" fromLane="0" toLane="0" via=":294_0_0" dir="L" state="M"/>
    <connection from="-801" to="815" fromLane="0" toLane="0" via=":294_1_0" dir="l" state="m"/>
    <connection from="-81" to="-46" fromLane="0" toLane="0" via=":45_6_0" tl="45" linkIndex="6" dir="r" state="O"/>
    <connection from="-81" to="65" fromLane="0" toLane="0" via=":45_7_0" tl="45" linkIndex="7" dir="s" state="O"/>
    <connection from="-81" to="61" fromLane="0" toLane="0" via=":45_8_0" tl="45" linkIndex="8" dir="l" state="o"/>
    <connection from="-815" to="801" fromLane="0" toLane="0" via=":294_2_0" dir="r" state="m"/>
    <connection from="-815" to="-295" fromLane="0" toLane="0" via=":294_3_0" dir="l" state="m"/>
    <connection from="-817" to="-626" fromLane="0" toLane="0" via=":625_0_0" dir="r" state="M"/>
    <connection from="-817" to="-791" fromLane="0" toLane="0" via=":625_1_0" dir="s" state="M"/>
    <connection from="-87" to="-52" fromLane="0" toLane="0" via=":51_2_0" dir="r" state="M"/>
    <connection from="-87" to="304" fromLane="0" toLane="0" via=":51_3_0" dir="s" state="M"/>
    <connection from="-92" to="408" fromLane="0" toLane="0" via=":14_2_0" dir="s" state="M"/>
    <connection from="-92" to="-15" fromLane="0" toLane="0" via=":14_3_0" dir="l" state="m"/>
    <connection from="-920" to="-730" fromLane="0" toLane="0" via=":729_12_0" tl="729" linkIndex="12" dir="r" state="O"/>
    <connection from="-920" to="932" fromLane="0" toLane="0" via=":729_13_0" tl="729" linkIndex="13" dir="R" state="O"/>
    <connection from="-920" to="946" fromLane="0" toLane="0" via=":729_14_0" tl="729" linkIndex="14" dir="s" state="O"/>
    <connection from="-920" to="928" fromLane="0" toLane="0" via=":729_15_0" tl="729" linkIndex="15" dir="l" state="o"/>
    <connection from="-928" to="920" fromLane="0" toLane="0" via=":729_16_0" tl="729" linkIndex="16" dir="r" state="o"/>
    <connection from="-928" to="-730" fromLane="0" toLane="0" via=":729_17_0" tl="729" linkIndex="17" dir="R" state="o"/>
    <connection from="-928" to="932" fromLane="0" toLane="0" via=":729_18_0" tl="729" linkIndex="18" dir="s" state="o"/>
    <connection from="-928" to="946" fromLane="0" toLane="0" via=":729_19_0" tl="729" linkIndex="19" dir="l" state="o"/>
    <connection from="-932" to="946" fromLane="0" toLane="0" via=":729_4_0" tl="729" linkIndex="4" dir="r" state="o"/>
    <connection from="-932" to="928" fromLane="0" toLane="0" via=":729_5_0" tl="729" linkIndex="5" dir="s" state="o"/>
    <connection from="-932" to="920" fromLane="0" toLane="0" via=":729_6_0" tl="729" linkIndex="6" dir="L" state="o"/>
    <connection from="-932" to="-730" fromLane="0" toLane="0" via=":729_7_0" tl="729" linkIndex="7" dir="l" state="o"/>
    <connection from="-94" to="240" fromLane="0" toLane="0" via=":43_4_0" dir="r" state="m"/>
    <connection from="-94" to="-44" fromLane="0" toLane="0" via=":43_5_0" dir="l" state="m"/>
    <connection from="-946" to="928" fromLane="0" toLane="0" via=":729_0_0" tl="729" linkIndex="0" dir="r" state="O"/>
    <connection from="-946" to="920" fromLane="0" toLane="0" via=":729_1_0" tl="729" linkIndex="1" dir="s" state="O"/>
    <connection from="-946" to="-730" fromLane="0" toLane="0" via=":729_2_0" tl="729" linkIndex="2" dir="L" state="o"/>
    <connection from="-946" to="932" fromLane="0" toLane="0" via=":729_3_0" tl="729" linkIndex="3" dir="l" state="o"/>
    <connection from="-954" to="-738" fromLane="0" toLane="0" via=":737_4_0" dir="s" state="M"/>
    <connection from="-954" to="-920" fromLane="0" toLane="0" via=":737_5_0" dir="l" state="m"/>
    <connection from="-956" to="-764" fromLane="0" toLane="0" via=":763_0_0" dir="r" state="M"/>
    <connection from="-956" to="-801" fromLane="0" toLane="0" via=":763_1_0" dir="s" state="M"/>
    <connection from="-974" to="782" fromLane="0" toLane="0" via=":428_4_0" dir="r" state="M"/>
    <connection from="-974" to="-429" fromLane="0" toLane="0" via=":428_5_0" dir="R" state="M"/>
    <connection from="-978" to="-432" fromLane="0" toLane="0" via=":431_4_0" dir="r" state="M"/>
    <connection from="-978" to="785" fromLane="0" toLane="0" via=":431_5_0" dir="s" state="M"/>
    <connection from="107" to="218" fromLane="0" toLane="0" via=":106_3_0" tl="106" linkIndex="3" dir="r" state="O"/>
    <connection from="107" to="220" fromLane="0" toLane="0" via=":106_4_0" tl="106" linkIndex="4" dir="s" state="O"/>
    <connection from="107" to="226" fromLane="0" toLane="0" via=":106_5_0" tl="106" linkIndex="5" dir="l" state="o"/>
    <connection from="11" to="34" fromLane="0" toLane="0" via=":10_2_0" dir="r" state="m"/>
    <connection from="11" to="35" fromLane="0" toLane="0" via=":10_3_0" dir="l" state="m"/>
    <connection from="15" to="92" fromLane="0" toLane="0" via=":14_4_0" dir="r" state="m"/>
    <connection from="15" to="408" fromLane="0" toLane="0" via=":14_5_0" dir="l" state="m"/>
    <connection from="17" to="26" fromLane="0" toLane="0" via=":16_0_0" dir="r" state="M"/>
    <connection from="17" to="52" fromLane="0" toLane="0" via=":16_1_0" dir="s" state="M"/>
    <connection from="218" to="429" fromLane="0" toLane="0" via=":217_1_0" dir="s" state="M"/>
    <connection from="220" to="432" fromLane="0" toLane="0" via=":219_0_0" dir="s" state="M"/>
    <connection from="226" to="434" fromLane="0" toLane="0" via=":225_0_0" dir="s" state="M"/>
    <connection from="228" to="247" fromLane="0" toLane="0" via=":227_4_0" dir="r" state="m"/>
    <connection from="228" to="249" fromLane="0" toLane="0" via=":227_5_0" dir="l" state="m"/>
    <connection from="234" to="-420" fromLane="0" toLane="0" via=":233_0_0" dir="s" state="M"/>
    <connection from="234" to="626" fromLane="0" toLane="0" via=":233_1_0" dir="l" state="m"/>
    <connection from="240" to="264" fromLane="0" toLane="0" via=":239_0_0" dir="s" state="M"/>
    <connection from="240" to="266" fromLane="0" toLane="0" via=":239_1_0" dir="l" state="m"/>
    <connection from="247" to="289" fromLane="0" toLane="0" via=":246_0_0" tl="246" linkIndex="0" dir="r" state="o"/>
    <connection from="247" to="273" fromLane="0" toLane="0" via=":246_1_0" tl="246" linkIndex="1" dir="s" state="o"/>
    <connection from="247" to="277" fromLane="0" toLane="0" via=":246_2_0" tl="246" linkIndex="2" dir="l" state="o"/>
    <connection from="249" to="291" fromLane="0" toLane="0" via=":248_2_0" dir="s" state="M"/>
    <connection from="249" to="295" fromLane="0" toLane="0" via=":248_3_0" dir="l" state="m"/>
    <connection from="26" to="-35" fromLane="0" toLane="0" via=":25_3_0" tl="25" linkIndex="3" dir="r" state="o"/>
    <connection from="26" to="46" fromLane="0" toLane="0" via=":25_4_0" tl="25" linkIndex="4" dir="s" state="o"/>
    <connection from="26" to="44" fromLane="0" toLane="0" via=":25_5_0" tl="25" linkIndex="5" dir="l" state="o"/>
    <connection from="264" to="410" fromLane="0" toLane="0" via=":263_0_0" tl="263" linkIndex="0" dir="r" state="o"/>
    <connection from="264" to="418" fromLane="0" toLane="0" via=":263_1_0" tl="263" linkIndex="1" dir="s" state="o"/>
    <connection from="264" to="416" fromLane="0" toLane="0" via=":263_2_0" tl="263" linkIndex="2" dir="l" state="o"/>
    <connection from="266" to="419" fromLane="0" toLane="0" via=":265_9_0" tl="265" linkIndex="9" dir="s" state="O"/>
    <connection from="266" to="420" fromLane="0" toLane="0" via=":265_10_0" tl="265" linkIndex="10" dir="L" state="o"/>
    <connection from="266" to="421" fromLane="0" toLane="0" via=":265_11_0" tl="265" linkIndex="11" dir="l" state="o"/>
    <connection from="277" to="589" fromLane="0" toLane="0" via=":276_1_0" dir="s" state="M"/>
    <connection from="289" to="791" fromLane="0" toLane="0" via=":288_2_0" dir="r" state="M"/>
    <connection from="289" to="-419" fromLane="0" toLane="0" via=":288_3_0" dir="s" state="M"/>
    <connection from="291" to="464" fromLane="0" toLane="0" via=":290_9_0" tl="290" linkIndex="9" dir="r" state="O"/>
    <connection from="291" to="440" fromLane="0" toLane="0" via=":290_10_0" tl="290" linkIndex="10" dir="s" state="O"/>
    <connection from="291" to="442" fromLane="0" toLane="0" via=":290_11_0" tl="290" linkIndex="11" dir="l" state="o"/>
    <connection from="295" to="815" fromLane="0" toLane="0" via=":294_4_0" dir="r" state="M"/>
    <connection from="295" to="801" fromLane="0" toLane="0" via=":294_5_0" dir="R" state="M"/>
    <connection from="3" to="-408" fromLane="0" toLane="0" via=":2_1_0" dir="r" state="M"/>
    <connection from="304" to="-421" fromLane="0" toLane="0" via=":303_0_0" dir="l" state="M"/>
    <connection from="34" to="764" fromLane="0" toLane="0" via=":33_6_0" tl="33" linkIndex="6" dir="r" state="o"/>
    <connection from="34" to="730" fromLane="0" toLane="0" via=":33_7_0" tl="33" linkIndex="7" dir="s" state="o"/>
    <connection from="34" to="738" fromLane="0" toLane="0" via=":33_8_0" tl="33" linkIndex="8" dir="l" state="o"/>
    <connection from="35" to="46" fromLane="0" toLane="0" via=":25_0_0" tl="25" linkIndex="0" dir="r" state="O"/>
    <connection from="35" to="44" fromLane="0" toLane="0" via=":25_1_0" tl="25" linkIndex="1" dir="s" state="O"/>
    <connection from="35" to="-26" fromLane="0" toLane="0" via=":25_2_0" tl="25" linkIndex="2" dir="l" state="o"/>
    <connection from="408" to="-3" fromLane="0" toLane="0" via=":2_0_0" dir="l" state="M"/>
    <connection from="410" to="-434" fromLane="0" toLane="0" via=":409_3_0" tl="409" linkIndex="3" dir="r" state="O"/>
    <connection from="410" to="575" fromLane="0" toLane="0" via=":409_4_0" tl="409" linkIndex="4" dir="s" state="O"/>
    <connection from="410" to="577" fromLane="0" toLane="0" via=":409_5_0" tl="409" linkIndex="5" dir="l" state="o"/>
    <connection from="418" to="579" fromLane="0" toLane="0" via=":417_0_0" dir="r" state="M"/>
    <connection from="419" to="-289" fromLane="0" toLane="0" via=":288_4_0" dir="s" state="M"/>
    <connection from="419" to="791" fromLane="0" toLane="0" via=":288_5_0" dir="l" state="m"/>
    <connection from="420" to="626" fromLane="0" toLane="0" via=":233_4_0" dir="r" state="M"/>
    <connection from="420" to="-234" fromLane="0" toLane="0" via=":233_5_0" dir="s" state="M"/>
    <connection from="421" to="-304" fromLane="0" toLane="0" via=":303_1_0" dir="r" state="M"/>
    <connection from="429" to="974" fromLane="0" toLane="0" via=":428_0_0" dir="L" state="M"/>
    <connection from="429" to="782" fromLane="0" toLane="0" via=":428_1_0" dir="l" state="m"/>
    <connection from="432" to="785" fromLane="0" toLane="0" via=":431_2_0" dir="r" state="m"/>
    <connection from="432" to="978" fromLane="0" toLane="0" via=":431_3_0" dir="l" state="m"/>
    <connection from="434" to="575" fromLane="0" toLane="0" via=":409_0_0" tl="409" linkIndex="0" dir="r" state="o"/>
    <connection from="434" to="577" fromLane="0" toLane="0" via=":409_1_0" tl="409" linkIndex="1" dir="s" state="o"/>
    <connection from="434" to="-410" fromLane="0" toLane="0" via=":409_2_0" tl="409" linkIndex="2" dir="l" state="o"/>
    <connection from="44" to="94" fromLane="0" toLane="0" via=":43_0_0" dir="r" state="M"/>
    <connection from="44" to="240" fromLane="0" toLane="0" via=":43_1_0" dir="s" state="M"/>
    <connection from="440" to="-798" fromLane="0" toLane="0" via=":439_4_0" dir="r" state="M"/>
    <connection from="440" to="593" fromLane="0" toLane="0" via=":439_5_0" dir="s" state="M"/>
    <connection from="46" to="65" fromLane="0" toLane="0" via=":45_3_0" tl="45" linkIndex="3" dir="r" state="o"/>
    <connection from="46" to="61" fromLane="0" toLane="0" via=":45_4_0" tl="45" linkIndex="4" dir="R" state="o"/>
    <connection from="46" to="81" fromLane="0" toLane="0" via=":45_5_0" tl="45" linkIndex="5" dir="l" state="o"/>
    <connection from="464" to="-589" fromLane="0" toLane="0" via=":463_0_0" dir="s" state="m"/>
    <connection from="464" to="603" fromLane="0" toLane="0" via=":463_1_0" dir="l" state="m"/>
    <connection from="52" to="304" fromLane="0" toLane="0" via=":51_0_0" dir="r" state="m"/>
    <connection from="52" to="87" fromLane="0" toLane="0" via=":51_1_0" dir="l" state="m"/>
    <connection from="577" to="-579" fromLane="0" toLane="0" via=":576_0_0" dir="l" state="M"/>
    <connection from="579" to="-577" fromLane="0" toLane="0" via=":576_1_0" dir="r" state="M"/>
    <connection from="589" to="603" fromLane="0" toLane="0" via=":463_4_0" dir="R" state="M"/>
    <connection from="589" to="-464" fromLane="0" toLane="0" via=":463_5_0" dir="s" state="m"/>
    <connection from="593" to="795" fromLane="0" toLane="0" via=":592_2_0" dir="r" state="m"/>
    <connection from="593" to="793" fromLane="0" toLane="0" via=":592_3_0" dir="l" state="m"/>
    <connection from="603" to="800" fromLane="0" toLane="0" via=":602_4_0" dir="s" state="M"/>
    <connection from="603" to="798" fromLane="0" toLane="0" via=":602_5_0" dir="l" state="m"/>
    <connection from="626" to="-791" fromLane="0" toLane="0" via=":625_4_0" dir="r" state="m"/>
    <connection from="626" to="817" fromLane="0" toLane="0" via=":625_5_0" dir="l" state="m"/>
    <connection from="730" to="932" fromLane="0" toLane="0" via=":729_8_0" tl="729" linkIndex="8" dir="r" state="o"/>
    <connection from="730" to="946" fromLane="0" toLane="0" via=":729_9_0" tl="729" linkIndex="9" dir="R" state="o"/>
    <connection from="730" to="928" fromLane="0" toLane="0" via=":729_10_0" tl="729" linkIndex="10" dir="s" state="o"/>
    <connection from="730" to="920" fromLane="0" toLane="0" via=":729_11_0" tl="729" linkIndex="11" dir="l" state="o"/>
    <connection from="738" to="-920" fromLane="0" toLane="0" via=":737_2_0" dir="r" state="M"/>
    <connection from="738" to="954" fromLane="0" toLane="0" via=":737_3_0" dir="s" state="M"/>
    <connection from="764" to="-801" fromLane="0" toLane="0" via=":763_4_0" dir="r" state="m"/>
    <connection from="764" to="956" fromLane="0" toLane="0" via=":763_5_0" dir="l" state="m"/>
    <connection from="782" to="-785" fromLane="0" toLane="0" via=":781_0_0" dir="s" state="M"/>
    <connection from="785" to="-782" fromLane="0" toLane="0" via=":781_1_0" dir="s" state="M"/>
    <connection from="791" to="817" fromLane="0" toLane="0" via=":625_2_0" dir="s" state="M"/>
    <connection from="791" to="-626" fromLane="0" toLane="0" via=":625_3_0" dir="l" state="m"/>
    <connection from="798" to="593" fromLane="0" toLane="0" via=":439_2_0" dir="r" state="m"/>
    <connection from="798" to="-440" fromLane="0" toLane="0" via=":439_3_0" dir="l" state="m"/>
    <connection from="801" to="956" fromLane="0" toLane="0" via=":763_2_0" dir="s" state="M"/>
    <connection from="801" to="-764" fromLane="0" toLane="0" via=":763_3_0" dir="l" state="m"/>
    <connection from="81" to="107" fromLane="0" toLane="0" via=":80_0_0" dir="r" state="m"/>
    <connection from="81" to="-94" fromLane="0" toLane="0" via=":80_1_0" dir="l" state="m"/>
    <connection from="87" to="234" fromLane="0" toLane="0" via=":86_9_0" tl="86" linkIndex="9" dir="r" state="O"/>
    <connection from="87" to="228" fromLane="0" toLane="0" via=":86_10_0" tl="86" linkIndex="10" dir="s" state="O"/>
    <connection from="87" to="-92" fromLane="0" toLane="0" via=":86_11_0" tl="86" linkIndex="11" dir="l" state="o"/>
    <connection from="92" to="-87" fromLane="0" toLane="0" via=":86_0_0" tl="86" linkIndex="0" dir="r" state="o"/>
    <connection from="92" to="234" fromLane="0" toLane="0" via=":86_1_0" tl="86" linkIndex="1" dir="s" state="o"/>
    <connection from="92" to="228" fromLane="0" toLane="0" via=":86_2_0" tl="86" linkIndex="2" dir="l" state="o"/>
    <connection from="920" to="954" fromLane="0" toLane="0" via=":737_0_0" dir="r" state="m"/>
    <connection from="920" to="-738" fromLane="0" toLane="0" via=":737_1_0" dir="l" state="m"/>
    <connection from="94" to="-81" fromLane="0" toLane="0" via=":80_2_0" dir="r" state="M"/>
    <connection from="94" to="107" fromLane="0" toLane="0" via=":80_3_0" dir="s" state="M"/>

    <connection from=":1_0" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="17" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1_2" to="15" fromLane="0" toLane="0" via=":1_12_0" dir="l" state="m"/>
    <connection from=":1_12" to="15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_3" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_4" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="17" fromLane="0" toLane="0" via=":1_13_0" dir="l" state="m"/>
    <connection from=":1_13" to="17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_6" to="15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_7" to="3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1_8" to="11" fromLane="0" toLane="0" via=":1_14_0" dir="l" state="m"/>
    <connection from=":1_14" to="11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_9" to="17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_10" to="15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_11" to="3" fromLane="0" toLane="0" via=":1_15_0" dir="L" state="m"/>
    <connection from=":1_15" to="3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":10_0" to="35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_1" to="-11" fromLane="0" toLane="0" via=":10_6_0" dir="l" state="m"/>
    <connection from=":10_6" to="-11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_2" to="34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_3" to="35" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_4" to="-11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_5" to="34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_0" to="220" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_1" to="226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_2" to="-107" fromLane="0" toLane="0" via=":106_12_0" dir="l" state="m"/>
    <connection from=":106_12" to="-107" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":106_3" to="218" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_4" to="220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_5" to="226" fromLane="0" toLane="0" via=":106_13_0" dir="l" state="m"/>
    <connection from=":106_13" to="226" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":106_6" to="-107" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_7" to="218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_8" to="220" fromLane="0" toLane="0" via=":106_14_0" dir="l" state="m"/>
    <connection from=":106_14" to="220" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":106_9" to="226" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_10" to="-107" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_11" to="218" fromLane="0" toLane="0" via=":106_15_0" dir="l" state="m"/>
    <connection from=":106_15" to="218" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_0" to="-15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_1" to="92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_2" to="408" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_3" to="-15" fromLane="0" toLane="0" via=":14_6_0" dir="l" state="m"/>
    <connection from=":14_6" to="-15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":14_4" to="92" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":14_5" to="408" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_0" to="26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_1" to="52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_2" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_3" to="26" fromLane="0" toLane="0" via=":16_6_0" dir="l" state="m"/>
    <connection from=":16_6" to="26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_4" to="52" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_5" to="-17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_1" to="-408" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":217_0" to="-218" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":217_1" to="429" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_0" to="432" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":219_1" to="-220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_0" to="434" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_1" to="-226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":227_0" to="-228" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":227_1" to="247" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":227_2" to="249" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":227_3" to="-228" fromLane="0" toLane="0" via=":227_6_0" dir="l" state="m"/>
    <connection from=":227_6" to="-228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":227_4" to="247" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":227_5" to="249" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":233_0" to="-420" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_1" to="626" fromLane="0" toLane="0" via=":233_6_0" dir="l" state="m"/>
    <connection from=":233_6" to="626" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":233_2" to="-234" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":233_3" to="-420" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":233_4" to="626" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":233_5" to="-234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_0" to="264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_1" to="266" fromLane="0" toLane="0" via=":239_6_0" dir="l" state="m"/>
    <connection from=":239_6" to="266" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":239_2" to="-240" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":239_3" to="264" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":239_4" to="266" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":239_5" to="-240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_0" to="289" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_1" to="273" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_2" to="277" fromLane="0" toLane="0" via=":246_12_0" dir="l" state="m"/>
    <connection from=":246_12" to="277" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":246_3" to="-247" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_4" to="289" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_5" to="273" fromLane="0" toLane="0" via=":246_13_0" dir="l" state="m"/>
    <connection from=":246_13" to="273" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":246_6" to="277" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_7" to="-247" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_8" to="289" fromLane="0" toLane="0" via=":246_14_0" dir="l" state="m"/>
    <connection from=":246_14" to="289" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":246_9" to="273" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_10" to="277" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_11" to="-247" fromLane="0" toLane="0" via=":246_15_0" dir="l" state="m"/>
    <connection from=":246_15" to="-247" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":248_0" to="295" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":248_1" to="-249" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_2" to="291" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":248_3" to="295" fromLane="0" toLane="0" via=":248_6_0" dir="l" state="m"/>
    <connection from=":248_6" to="295" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":248_4" to="-249" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":248_5" to="291" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_0" to="46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_1" to="44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_2" to="-26" fromLane="0" toLane="0" via=":25_12_0" dir="l" state="m"/>
    <connection from=":25_12" to="-26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_3" to="-35" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_4" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_5" to="44" fromLane="0" toLane="0" via=":25_13_0" dir="l" state="m"/>
    <connection from=":25_13" to="44" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_6" to="-26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_7" to="-35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_8" to="46" fromLane="0" toLane="0" via=":25_14_0" dir="l" state="m"/>
    <connection from=":25_14" to="46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_9" to="44" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_10" to="-26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_11" to="-35" fromLane="0" toLane="0" via=":25_15_0" dir="l" state="m"/>
    <connection from=":25_15" to="-35" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_0" to="410" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_1" to="418" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_2" to="416" fromLane="0" toLane="0" via=":263_12_0" dir="l" state="m"/>
    <connection from=":263_12" to="416" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_3" to="-264" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_4" to="410" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_5" to="418" fromLane="0" toLane="0" via=":263_13_0" dir="l" state="m"/>
    <connection from=":263_13" to="418" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_6" to="416" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_7" to="-264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_8" to="410" fromLane="0" toLane="0" via=":263_14_0" dir="l" state="m"/>
    <connection from=":263_14" to="410" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_9" to="418" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_10" to="416" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_11" to="-264" fromLane="0" toLane="0" via=":263_15_0" dir="l" state="m"/>
    <connection from=":263_15" to="-264" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":265_0" to="-266" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":265_1" to="419" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":265_2" to="420" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":265_3" to="421" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":265_4" to="-266" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":265_5" to="419" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":265_6" to="420" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":265_7" to="421" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":265_8" to="-266" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":265_9" to="419" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":265_10" to="420" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":265_11" to="421" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":276_0" to="-277" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276_1" to="589" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":288_0" to="-419" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":288_1" to="-289" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":288_2" to="791" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":288_3" to="-419" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":288_4" to="-289" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":288_5" to="791" fromLane="0" toLane="0" via=":288_6_0" dir="l" state="m"/>
    <connection from=":288_6" to="791" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":290_0" to="-291" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":290_1" to="464" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":290_2" to="440" fromLane="0" toLane="0" via=":290_12_0" dir="l" state="m"/>
    <connection from=":290_12" to="440" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":290_3" to="442" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":290_4" to="-291" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":290_5" to="464" fromLane="0" toLane="0" via=":290_13_0" dir="l" state="m"/>
    <connection from=":290_13" to="464" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":290_6" to="440" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":290_7" to="442" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":290_8" to="-291" fromLane="0" toLane="0" via=":290_14_0" dir="l" state="m"/>
    <connection from=":290_14" to="-291" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":290_9" to="464" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":290_10" to="440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":290_11" to="442" fromLane="0" toLane="0" via=":290_15_0" dir="l" state="m"/>
    <connection from=":290_15" to="442" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":294_0" to="-295" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":294_1" to="815" fromLane="0" toLane="0" via=":294_6_0" dir="l" state="m"/>
    <connection from=":294_6" to="815" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":294_2" to="801" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":294_3" to="-295" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":294_4" to="815" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":294_5" to="801" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":303_0" to="-421" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":303_1" to="-304" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_0" to="738" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_1" to="-34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_2" to="764" fromLane="0" toLane="0" via=":33_12_0" dir="l" state="m"/>
    <connection from=":33_12" to="764" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_3" to="730" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_4" to="738" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_5" to="-34" fromLane="0" toLane="0" via=":33_13_0" dir="l" state="m"/>
    <connection from=":33_13" to="-34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_6" to="764" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_7" to="730" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_8" to="738" fromLane="0" toLane="0" via=":33_14_0" dir="l" state="m"/>
    <connection from=":33_14" to="738" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_9" to="-34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_10" to="764" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_11" to="730" fromLane="0" toLane="0" via=":33_15_0" dir="l" state="m"/>
    <connection from=":33_15" to="730" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":409_0" to="575" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":409_1" to="577" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409_2" to="-410" fromLane="0" toLane="0" via=":409_12_0" dir="l" state="m"/>
    <connection from=":409_12" to="-410" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":409_3" to="-434" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":409_4" to="575" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409_5" to="577" fromLane="0" toLane="0" via=":409_13_0" dir="l" state="m"/>
    <connection from=":409_13" to="577" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":409_6" to="-410" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":409_7" to="-434" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409_8" to="575" fromLane="0" toLane="0" via=":409_14_0" dir="l" state="m"/>
    <connection from=":409_14" to="575" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":409_9" to="577" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":409_10" to="-410" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409_11" to="-434" fromLane="0" toLane="0" via=":409_15_0" dir="l" state="m"/>
    <connection from=":409_15" to="-434" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":417_0" to="579" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":417_1" to="-418" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":428_0" to="974" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":428_1" to="782" fromLane="0" toLane="0" via=":428_6_0" dir="l" state="m"/>
    <connection from=":428_6" to="782" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":428_2" to="-429" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":428_3" to="974" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":428_4" to="782" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":428_5" to="-429" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":43_0" to="94" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43_1" to="240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_2" to="-44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_3" to="94" fromLane="0" toLane="0" via=":43_6_0" dir="l" state="m"/>
    <connection from=":43_6" to="94" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":43_4" to="240" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43_5" to="-44" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":431_0" to="978" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":431_1" to="-432" fromLane="0" toLane="0" via=":431_6_0" dir="l" state="m"/>
    <connection from=":431_6" to="-432" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":431_2" to="785" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":431_3" to="978" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":431_4" to="-432" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":431_5" to="785" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":439_0" to="-440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":439_1" to="-798" fromLane="0" toLane="0" via=":439_6_0" dir="l" state="m"/>
    <connection from=":439_6" to="-798" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":439_2" to="593" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":439_3" to="-440" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":439_4" to="-798" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":439_5" to="593" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_0" to="61" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_1" to="81" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_2" to="-46" fromLane="0" toLane="0" via=":45_12_0" dir="l" state="m"/>
    <connection from=":45_12" to="-46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_3" to="65" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_4" to="61" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":45_5" to="81" fromLane="0" toLane="0" via=":45_13_0" dir="l" state="m"/>
    <connection from=":45_13" to="81" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_6" to="-46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_7" to="65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_8" to="61" fromLane="0" toLane="0" via=":45_14_0" dir="l" state="m"/>
    <connection from=":45_14" to="61" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_9" to="81" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":45_10" to="-46" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":45_11" to="65" fromLane="0" toLane="0" via=":45_15_0" dir="l" state="m"/>
    <connection from=":45_15" to="65" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":463_0" to="-589" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":463_1" to="603" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":463_2" to="-464" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":463_3" to="-589" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":463_4" to="603" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":463_5" to="-464" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_0" to="304" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_1" to="87" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_2" to="-52" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_3" to="304" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_4" to="87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_5" to="-52" fromLane="0" toLane="0" via=":51_6_0" dir="l" state="m"/>
    <connection from=":51_6" to="-52" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":576_0" to="-579" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":576_1" to="-577" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":592_0" to="793" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":592_1" to="-593" fromLane="0" toLane="0" via=":592_6_0" dir="l" state="m"/>
    <connection from=":592_6" to="-593" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":592_2" to="795" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":592_3" to="793" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":592_4" to="-593" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":592_5" to="795" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":602_0" to="-603" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":602_1" to="800" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":602_2" to="798" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":602_3" to="-603" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":602_4" to="800" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":602_5" to="798" fromLane="0" toLane="0" via=":602_6_0" dir="l" state="m"/>
    <connection from=":602_6" to="798" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":625_0" to="-626" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":625_1" to="-791" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":625_2" to="817" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":625_3" to="-626" fromLane="0" toLane="0" via=":625_6_0" dir="l" state="m"/>
    <connection from=":625_6" to="-626" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":625_4" to="-791" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":625_5" to="817" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":729_0" to="928" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":729_1" to="920" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_2" to="-730" fromLane="0" toLane="0" via=":729_20_0" dir="L" state="m"/>
    <connection from=":729_20" to="-730" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":729_3" to="932" fromLane="0" toLane="0" via=":729_21_0" dir="l" state="m"/>
    <connection from=":729_21" to="932" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":729_4" to="946" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":729_5" to="928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_6" to="920" fromLane="0" toLane="0" via=":729_22_0" dir="L" state="m"/>
    <connection from=":729_22" to="920" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":729_7" to="-730" fromLane="0" toLane="0" via=":729_23_0" dir="l" state="m"/>
    <connection from=":729_23" to="-730" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":729_8" to="932" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":729_9" to="946" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":729_10" to="928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_11" to="920" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":729_12" to="-730" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":729_13" to="932" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":729_14" to="946" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_15" to="928" fromLane="0" toLane="0" via=":729_24_0" dir="l" state="m"/>
    <connection from=":729_24" to="928" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":729_16" to="920" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":729_17" to="-730" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":729_18" to="932" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":729_19" to="946" fromLane="0" toLane="0" via=":729_25_0" dir="l" state="m"/>
    <connection from=":729_25" to="946" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":737_0" to="954" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":737_1" to="-738" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":737_2" to="-920" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":737_3" to="954" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":737_4" to="-738" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":737_5" to="-920" fromLane="0" toLane="0" via=":737_6_0" dir="l" state="m"/>
    <connection from=":737_6" to="-920" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":763_0" to="-764" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":763_1" to="-801" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":763_2" to="956" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":763_3" to="-764" fromLane="0" toLane="0" via=":763_6_0" dir="l" state="m"/>
    <connection from=":763_6" to="-764" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":763_4" to="-801" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":763_5" to="956" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":781_0" to="-785" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":781_1" to="-782" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":80_0" to="107" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":80_1" to="-94" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":80_2" to="-81" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":80_3" to="107" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":80_4" to="-94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":80_5" to="-81" fromLane="0" toLane="0" via=":80_6_0" dir="l" state="m"/>
    <connection from=":80_6" to="-81" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_0" to="-87" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":86_1" to="234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_2" to="228" fromLane="0" toLane="0" via=":86_12_0" dir="l" state="m"/>
    <connection from=":86_12" to="228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_3" to="-92" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":86_4" to="-87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_5" to="234" fromLane="0" toLane="0" via=":86_13_0" dir="l" state="m"/>
    <connection from=":86_13" to="234" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_6" to="228" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":86_7" to="-92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_8" to="-87" fromLane="0" toLane="0" via=":86_14_0" dir="l" state="m"/>
    <connection from=":86_14" to="-87" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_9" to="234" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":86_10" to="228" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_11" to="-92" fromLane="0" toLane="0" via=":86_15_0" dir="l" state="m"/>
    <connection from=":86_15" to="-92" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
