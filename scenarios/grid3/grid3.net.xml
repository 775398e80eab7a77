<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 05:43:49 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="/work/main/scenarios/grid3/grid3.net.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/grid3/grid3.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
        <lefthand value="0"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.limit-turn-speed value="5.50"/>
        <rectangular-lane-cut value="0"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
        <walkingareas value="0"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,600.00,600.00" origBoundary="0.00,0.00,600.00,600.00" projParameter="!"/>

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
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="106.40,108.40 93.60,108.40"/>
    </edge>
    <edge id=":A0_c1" function="crossing" crossingEdges="A0B0 B0A0">
        <lane id=":A0_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="108.40,93.60 108.40,106.40"/>
    </edge>
    <edge id=":A0_c2" function="crossing" crossingEdges="A0bottom0 bottom0A0">
        <lane id=":A0_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="93.60,91.60 106.40,91.60"/>
    </edge>
    <edge id=":A0_c3" function="crossing" crossingEdges="A0left0 left0A0">
        <lane id=":A0_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="91.60,106.40 91.60,93.60"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="89.60,106.40 89.60,108.40 91.60,110.40 93.60,110.40 93.49,109.18 93.16,108.18 92.60,107.40 91.82,106.84 90.82,106.51"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="106.40,110.40 108.40,110.40 110.40,108.40 110.40,106.40 109.18,106.51 108.18,106.84 107.40,107.40 106.84,108.18 106.51,109.18"/>
    </edge>
    <edge id=":A0_w2" function="walkingarea">
        <lane id=":A0_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="110.40,93.60 110.40,91.60 108.40,89.60 106.40,89.60 106.51,90.82 106.84,91.82 107.40,92.60 108.18,93.16 109.18,93.49"/>
    </edge>
    <edge id=":A0_w3" function="walkingarea">
        <lane id=":A0_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="93.60,89.60 91.60,89.60 89.60,91.60 89.60,93.60 90.82,93.49 91.82,93.16 92.60,92.60 93.16,91.82 93.49,90.82"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="95.20,310.40 94.85,307.95 93.80,306.20 93.60,306.08"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="95.20,310.40 95.20,289.60"/>
        <lane id=":A1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="98.40,310.40 98.40,289.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="98.40,310.40 99.11,305.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.60,306.08 92.05,305.15 89.60,304.80"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="99.11,305.44 99.15,305.15 101.40,301.40 105.15,299.15 110.40,298.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="110.40,304.80 107.95,305.15 106.20,306.20 106.08,306.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,304.80 89.60,304.80"/>
        <lane id=":A1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,301.60 89.60,301.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="110.40,301.60 105.44,300.89"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.08,306.40 105.15,307.95 104.80,310.40"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="105.44,300.89 105.15,300.85 101.40,298.60 99.15,294.85 98.40,289.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="104.80,289.60 105.15,292.05 106.20,293.80 106.40,293.92"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="104.80,289.60 104.80,310.40"/>
        <lane id=":A1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="101.60,289.60 101.60,310.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="101.60,289.60 100.89,294.56"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.40,293.92 107.95,294.85 110.40,295.20"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="100.89,294.56 100.85,294.85 98.60,298.60 94.85,300.85 89.60,301.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="89.60,295.20 92.05,294.85 93.80,293.80 93.92,293.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,295.20 110.40,295.20"/>
        <lane id=":A1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,298.40 110.40,298.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="89.60,298.40 94.56,299.11"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.92,293.60 94.85,292.05 95.20,289.60"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="94.56,299.11 94.85,299.15 98.60,301.40 100.85,305.15 101.60,310.40"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="106.40,308.40 93.60,308.40"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="108.40,293.60 108.40,306.40"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="93.60,291.60 106.40,291.60"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1left1 left1A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="91.60,306.40 91.60,293.60"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="89.60,306.40 89.60,308.40 91.60,310.40 93.60,310.40 93.49,309.18 93.16,308.18 92.60,307.40 91.82,306.84 90.82,306.51"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="106.40,310.40 108.40,310.40 110.40,308.40 110.40,306.40 109.18,306.51 108.18,306.84 107.40,307.40 106.84,308.18 106.51,309.18"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="110.40,293.60 110.40,291.60 108.40,289.60 106.40,289.60 106.51,290.82 106.84,291.82 107.40,292.60 108.18,293.16 109.18,293.49"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="93.60,289.60 91.60,289.60 89.60,291.60 89.60,293.60 90.82,293.49 91.82,293.16 92.60,292.60 93.16,291.82 93.49,290.82"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="95.20,510.40 94.85,507.95 93.80,506.20 93.60,506.08"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="95.20,510.40 95.20,489.60"/>
        <lane id=":A2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="98.40,510.40 98.40,489.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="98.40,510.40 99.11,505.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.60,506.08 92.05,505.15 89.60,504.80"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="99.11,505.44 99.15,505.15 101.40,501.40 105.15,499.15 110.40,498.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="110.40,504.80 107.95,505.15 106.20,506.20 106.08,506.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,504.80 89.60,504.80"/>
        <lane id=":A2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="110.40,501.60 89.60,501.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="110.40,501.60 105.44,500.89"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.08,506.40 105.15,507.95 104.80,510.40"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="105.44,500.89 105.15,500.85 101.40,498.60 99.15,494.85 98.40,489.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="104.80,489.60 105.15,492.05 106.20,493.80 106.40,493.92"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="104.80,489.60 104.80,510.40"/>
        <lane id=":A2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="101.60,489.60 101.60,510.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="101.60,489.60 100.89,494.56"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="106.40,493.92 107.95,494.85 110.40,495.20"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="100.89,494.56 100.85,494.85 98.60,498.60 94.85,500.85 89.60,501.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="89.60,495.20 92.05,494.85 93.80,493.80 93.92,493.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,495.20 110.40,495.20"/>
        <lane id=":A2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="89.60,498.40 110.40,498.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="89.60,498.40 94.56,499.11"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="93.92,493.60 94.85,492.05 95.20,489.60"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="94.56,499.11 94.85,499.15 98.60,501.40 100.85,505.15 101.60,510.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2top0 top0A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="106.40,508.40 93.60,508.40"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="108.40,493.60 108.40,506.40"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="93.60,491.60 106.40,491.60"/>
    </edge>
    <edge id=":A2_c3" function="crossing" crossingEdges="A2left2 left2A2">
        <lane id=":A2_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="91.60,506.40 91.60,493.60"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="89.60,506.40 89.60,508.40 91.60,510.40 93.60,510.40 93.49,509.18 93.16,508.18 92.60,507.40 91.82,506.84 90.82,506.51"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="106.40,510.40 108.40,510.40 110.40,508.40 110.40,506.40 109.18,506.51 108.18,506.84 107.40,507.40 106.84,508.18 106.51,509.18"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="110.40,493.60 110.40,491.60 108.40,489.60 106.40,489.60 106.51,490.82 106.84,491.82 107.40,492.60 108.18,493.16 109.18,493.49"/>
    </edge>
    <edge id=":A2_w3" function="walkingarea">
        <lane id=":A2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="93.60,489.60 91.60,489.60 89.60,491.60 89.60,493.60 90.82,493.49 91.82,493.16 92.60,492.60 93.16,491.82 93.49,490.82"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="295.20,110.40 294.85,107.95 293.80,106.20 293.60,106.08"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="295.20,110.40 295.20,89.60"/>
        <lane id=":B0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="298.40,110.40 298.40,89.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="298.40,110.40 299.11,105.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.60,106.08 292.05,105.15 289.60,104.80"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="299.11,105.44 299.15,105.15 301.40,101.40 305.15,99.15 310.40,98.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="310.40,104.80 307.95,105.15 306.20,106.20 306.08,106.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="310.40,104.80 289.60,104.80"/>
        <lane id=":B0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="310.40,101.60 289.60,101.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="310.40,101.60 305.44,100.89"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.08,106.40 305.15,107.95 304.80,110.40"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="305.44,100.89 305.15,100.85 301.40,98.60 299.15,94.85 298.40,89.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="304.80,89.60 305.15,92.05 306.20,93.80 306.40,93.92"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="304.80,89.60 304.80,110.40"/>
        <lane id=":B0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="301.60,89.60 301.60,110.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="301.60,89.60 300.89,94.56"/>
    </edge>
    <edge id=":B0_20" function="internal">
        <lane id=":B0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.40,93.92 307.95,94.85 310.40,95.20"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="300.89,94.56 300.85,94.85 298.60,98.60 294.85,100.85 289.60,101.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="289.60,95.20 292.05,94.85 293.80,93.80 293.92,93.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="289.60,95.20 310.40,95.20"/>
        <lane id=":B0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="289.60,98.40 310.40,98.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="289.60,98.40 294.56,99.11"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.92,93.60 294.85,92.05 295.20,89.60"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="294.56,99.11 294.85,99.15 298.60,101.40 300.85,105.15 301.60,110.40"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="306.40,108.40 293.60,108.40"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="308.40,93.60 308.40,106.40"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0bottom1 bottom1B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="293.60,91.60 306.40,91.60"/>
    </edge>
    <edge id=":B0_c3" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="291.60,106.40 291.60,93.60"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="289.60,106.40 289.60,108.40 291.60,110.40 293.60,110.40 293.49,109.18 293.16,108.18 292.60,107.40 291.82,106.84 290.82,106.51"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="306.40,110.40 308.40,110.40 310.40,108.40 310.40,106.40 309.18,106.51 308.18,106.84 307.40,107.40 306.84,108.18 306.51,109.18"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="310.40,93.60 310.40,91.60 308.40,89.60 306.40,89.60 306.51,90.82 306.84,91.82 307.40,92.60 308.18,93.16 309.18,93.49"/>
    </edge>
    <edge id=":B0_w3" function="walkingarea">
        <lane id=":B0_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="293.60,89.60 291.60,89.60 289.60,91.60 289.60,93.60 290.82,93.49 291.82,93.16 292.60,92.60 293.16,91.82 293.49,90.82"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="295.20,310.40 294.85,307.95 293.80,306.20 293.60,306.08"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="295.20,310.40 295.20,289.60"/>
        <lane id=":B1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="298.40,310.40 298.40,289.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="298.40,310.40 299.11,305.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.60,306.08 292.05,305.15 289.60,304.80"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="299.11,305.44 299.15,305.15 301.40,301.40 305.15,299.15 310.40,298.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="310.40,304.80 307.95,305.15 306.20,306.20 306.08,306.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="310.40,304.80 289.60,304.80"/>
        <lane id=":B1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="310.40,301.60 289.60,301.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="310.40,301.60 305.44,300.89"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.08,306.40 305.15,307.95 304.80,310.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="305.44,300.89 305.15,300.85 301.40,298.60 299.15,294.85 298.40,289.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="304.80,289.60 305.15,292.05 306.20,293.80 306.40,293.92"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="304.80,289.60 304.80,310.40"/>
        <lane id=":B1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="301.60,289.60 301.60,310.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="301.60,289.60 300.89,294.56"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.40,293.92 307.95,294.85 310.40,295.20"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="300.89,294.56 300.85,294.85 298.60,298.60 294.85,300.85 289.60,301.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="289.60,295.20 292.05,294.85 293.80,293.80 293.92,293.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="289.60,295.20 310.40,295.20"/>
        <lane id=":B1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="289.60,298.40 310.40,298.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="289.60,298.40 294.56,299.11"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.92,293.60 294.85,292.05 295.20,289.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="294.56,299.11 294.85,299.15 298.60,301.40 300.85,305.15 301.60,310.40"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="306.40,308.40 293.60,308.40"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="308.40,293.60 308.40,306.40"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="293.60,291.60 306.40,291.60"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="291.60,306.40 291.60,293.60"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="289.60,306.40 289.60,308.40 291.60,310.40 293.60,310.40 293.49,309.18 293.16,308.18 292.60,307.40 291.82,306.84 290.82,306.51"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="306.40,310.40 308.40,310.40 310.40,308.40 310.40,306.40 309.18,306.51 308.18,306.84 307.40,307.40 306.84,308.18 306.51,309.18"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="310.40,293.60 310.40,291.60 308.40,289.60 306.40,289.60 306.51,290.82 306.84,291.82 307.40,292.60 308.18,293.16 309.18,293.49"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="293.60,289.60 291.60,289.60 289.60,291.60 289.60,293.60 290.82,293.49 291.82,293.16 292.60,292.60 293.16,291.82 293.49,290.82"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="295.20,510.40 294.85,507.95 293.80,506.20 293.60,506.08"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="295.20,510.40 295.20,489.60"/>
        <lane id=":B2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="298.40,510.40 298.40,489.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="298.40,510.40 299.11,505.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.60,506.08 292.05,505.15 289.60,504.80"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="299.11,505.44 299.15,505.15 301.40,501.40 305.15,499.15 310.40,498.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="310.40,504.80 307.95,505.15 306.20,506.20 306.08,506.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="310.40,504.80 289.60,504.80"/>
        <lane id=":B2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="310.40,501.60 289.60,501.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="310.40,501.60 305.44,500.89"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.08,506.40 305.15,507.95 304.80,510.40"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="305.44,500.89 305.15,500.85 301.40,498.60 299.15,494.85 298.40,489.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="304.80,489.60 305.15,492.05 306.20,493.80 306.40,493.92"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="304.80,489.60 304.80,510.40"/>
        <lane id=":B2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="301.60,489.60 301.60,510.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="301.60,489.60 300.89,494.56"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="306.40,493.92 307.95,494.85 310.40,495.20"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="300.89,494.56 300.85,494.85 298.60,498.60 294.85,500.85 289.60,501.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="289.60,495.20 292.05,494.85 293.80,493.80 293.92,493.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="289.60,495.20 310.40,495.20"/>
        <lane id=":B2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="289.60,498.40 310.40,498.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="289.60,498.40 294.56,499.11"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="293.92,493.60 294.85,492.05 295.20,489.60"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="294.56,499.11 294.85,499.15 298.60,501.40 300.85,505.15 301.60,510.40"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2top1 top1B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="306.40,508.40 293.60,508.40"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="308.40,493.60 308.40,506.40"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="293.60,491.60 306.40,491.60"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="291.60,506.40 291.60,493.60"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="289.60,506.40 289.60,508.40 291.60,510.40 293.60,510.40 293.49,509.18 293.16,508.18 292.60,507.40 291.82,506.84 290.82,506.51"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="306.40,510.40 308.40,510.40 310.40,508.40 310.40,506.40 309.18,506.51 308.18,506.84 307.40,507.40 306.84,508.18 306.51,509.18"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="310.40,493.60 310.40,491.60 308.40,489.60 306.40,489.60 306.51,490.82 306.84,491.82 307.40,492.60 308.18,493.16 309.18,493.49"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="293.60,489.60 291.60,489.60 289.60,491.60 289.60,493.60 290.82,493.49 291.82,493.16 292.60,492.60 293.16,491.82 293.49,490.82"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="495.20,110.40 494.85,107.95 493.80,106.20 493.60,106.08"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="495.20,110.40 495.20,89.60"/>
        <lane id=":C0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="498.40,110.40 498.40,89.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="498.40,110.40 499.11,105.44"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="493.60,106.08 492.05,105.15 489.60,104.80"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="499.11,105.44 499.15,105.15 501.40,101.40 505.15,99.15 510.40,98.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="510.40,104.80 507.95,105.15 506.20,106.20 506.08,106.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="510.40,104.80 489.60,104.80"/>
        <lane id=":C0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="510.40,101.60 489.60,101.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="510.40,101.60 505.44,100.89"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="506.08,106.40 505.15,107.95 504.80,110.40"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="505.44,100.89 505.15,100.85 501.40,98.60 499.15,94.85 498.40,89.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="504.80,89.60 505.15,92.05 506.20,93.80 506.40,93.92"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="504.80,89.60 504.80,110.40"/>
        <lane id=":C0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="501.60,89.60 501.60,110.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="501.60,89.60 500.89,94.56"/>
    </edge>
    <edge id=":C0_20" function="internal">
        <lane id=":C0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="506.40,93.92 507.95,94.85 510.40,95.20"/>
    </edge>
    <edge id=":C0_21" function="internal">
        <lane id=":C0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="500.89,94.56 500.85,94.85 498.60,98.60 494.85,100.85 489.60,101.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="489.60,95.20 492.05,94.85 493.80,93.80 493.92,93.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="489.60,95.20 510.40,95.20"/>
        <lane id=":C0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="489.60,98.40 510.40,98.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="489.60,98.40 494.56,99.11"/>
    </edge>
    <edge id=":C0_22" function="internal">
        <lane id=":C0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="493.92,93.60 494.85,92.05 495.20,89.60"/>
    </edge>
    <edge id=":C0_23" function="internal">
        <lane id=":C0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="494.56,99.11 494.85,99.15 498.60,101.40 500.85,105.15 501.60,110.40"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="506.40,108.40 493.60,108.40"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0right0 right0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="508.40,93.60 508.40,106.40"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0bottom2 bottom2C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="493.60,91.60 506.40,91.60"/>
    </edge>
    <edge id=":C0_c3" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="491.60,106.40 491.60,93.60"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="489.60,106.40 489.60,108.40 491.60,110.40 493.60,110.40 493.49,109.18 493.16,108.18 492.60,107.40 491.82,106.84 490.82,106.51"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="506.40,110.40 508.40,110.40 510.40,108.40 510.40,106.40 509.18,106.51 508.18,106.84 507.40,107.40 506.84,108.18 506.51,109.18"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="510.40,93.60 510.40,91.60 508.40,89.60 506.40,89.60 506.51,90.82 506.84,91.82 507.40,92.60 508.18,93.16 509.18,93.49"/>
    </edge>
    <edge id=":C0_w3" function="walkingarea">
        <lane id=":C0_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="493.60,89.60 491.60,89.60 489.60,91.60 489.60,93.60 490.82,93.49 491.82,93.16 492.60,92.60 493.16,91.82 493.49,90.82"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="495.20,310.40 494.85,307.95 493.80,306.20 493.60,306.08"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="495.20,310.40 495.20,289.60"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="498.40,310.40 498.40,289.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="498.40,310.40 499.11,305.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="493.60,306.08 492.05,305.15 489.60,304.80"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="499.11,305.44 499.15,305.15 501.40,301.40 505.15,299.15 510.40,298.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="510.40,304.80 507.95,305.15 506.20,306.20 506.08,306.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="510.40,304.80 489.60,304.80"/>
        <lane id=":C1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="510.40,301.60 489.60,301.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="510.40,301.60 505.44,300.89"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="506.08,306.40 505.15,307.95 504.80,310.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="505.44,300.89 505.15,300.85 501.40,298.60 499.15,294.85 498.40,289.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="504.80,289.60 505.15,292.05 506.20,293.80 506.40,293.92"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="504.80,289.60 504.80,310.40"/>
        <lane id=":C1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="501.60,289.60 501.60,310.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="501.60,289.60 500.89,294.56"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="506.40,293.92 507.95,294.85 510.40,295.20"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="500.89,294.56 500.85,294.85 498.60,298.60 494.85,300.85 489.60,301.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="489.60,295.20 492.05,294.85 493.80,293.80 493.92,293.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="489.60,295.20 510.40,295.20"/>
        <lane id=":C1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="489.60,298.40 510.40,298.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="489.60,298.40 494.56,299.11"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="493.92,293.60 494.85,292.05 495.20,289.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="494.56,299.11 494.85,299.15 498.60,301.40 500.85,305.15 501.60,310.40"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="506.40,308.40 493.60,308.40"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1right1 right1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="508.40,293.60 508.40,306.40"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="493.60,291.60 506.40,291.60"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="491.60,306.40 491.60,293.60"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="489.60,306.40 489.60,308.40 491.60,310.40 493.60,310.40 493.49,309.18 493.16,308.18 492.60,307.40 491.82,306.84 490.82,306.51"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="506.40,310.40 508.40,310.40 510.40,308.40 510.40,306.40 509.18,306.51 508.18,306.84 507.40,307.40 506.84,308.18 506.51,309.18"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="510.40,293.60 510.40,291.60 508.40,289.60 506.40,289.60 506.51,290.82 506.84,291.82 507.40,292.60 508.18,293.16 509.18,293.49"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="493.60,289.60 491.60,289.60 489.60,291.60 489.60,293.60 490.82,293.49 491.82,293.16 492.60,292.60 493.16,291.82 493.49,290.82"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="495.20,510.40 494.85,507.95 493.80,506.20 493.60,506.08"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="495.20,510.40 495.20,489.60"/>
        <lane id=":C2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="498.40,510.40 498.40,489.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="498.40,510.40 499.11,505.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="493.60,506.08 492.05,505.15 489.60,504.80"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="499.11,505.44 499.15,505.15 501.40,501.40 505.15,499.15 510.40,498.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="510.40,504.80 507.95,505.15 506.20,506.20 506.08,506.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="510.40,504.80 489.60,504.80"/>
        <lane id=":C2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="510.40,501.60 489.60,501.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="510.40,501.60 505.44,500.89"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="506.08,506.40 505.15,507.95 504.80,510.40"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="505.44,500.89 505.15,500.85 501.40,498.60 499.15,494.85 498.40,489.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="504.80,489.60 505.15,492.05 506.20,493.80 506.40,493.92"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="504.80,489.60 504.80,510.40"/>
        <lane id=":C2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="501.60,489.60 501.60,510.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="501.60,489.60 500.89,494.56"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="506.40,493.92 507.95,494.85 510.40,495.20"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="500.89,494.56 500.85,494.85 498.60,498.60 494.85,500.85 489.60,501.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="489.60,495.20 492.05,494.85 493.80,493.80 493.92,493.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="489.60,495.20 510.40,495.20"/>
        <lane id=":C2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="489.60,498.40 510.40,498.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="489.60,498.40 494.56,499.11"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="493.92,493.60 494.85,492.05 495.20,489.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="494.56,499.11 494.85,499.15 498.60,501.40 500.85,505.15 501.60,510.40"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2top2 top2C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="506.40,508.40 493.60,508.40"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2right2 right2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="508.40,493.60 508.40,506.40"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="493.60,491.60 506.40,491.60"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="491.60,506.40 491.60,493.60"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="489.60,506.40 489.60,508.40 491.60,510.40 493.60,510.40 493.49,509.18 493.16,508.18 492.60,507.40 491.82,506.84 490.82,506.51"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="506.40,510.40 508.40,510.40 510.40,508.40 510.40,506.40 509.18,506.51 508.18,506.84 507.40,507.40 506.84,508.18 506.51,509.18"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="510.40,493.60 510.40,491.60 508.40,489.60 506.40,489.60 506.51,490.82 506.84,491.82 507.40,492.60 508.18,493.16 509.18,493.49"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="493.60,489.60 491.60,489.60 489.60,491.60 489.60,493.60 490.82,493.49 491.82,493.16 492.60,492.60 493.16,491.82 493.49,490.82"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="107.40,110.40 107.40,289.60"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="104.80,110.40 104.80,289.60"/>
        <lane id="A0A1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="101.60,110.40 101.60,289.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="110.40,92.60 289.60,92.60"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="110.40,95.20 289.60,95.20"/>
        <lane id="A0B0_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="110.40,98.40 289.60,98.40"/>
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
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="92.60,289.60 92.60,110.40"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="95.20,289.60 95.20,110.40"/>
        <lane id="A1A0_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="98.40,289.60 98.40,110.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="107.40,310.40 107.40,489.60"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="104.80,310.40 104.80,489.60"/>
        <lane id="A1A2_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="101.60,310.40 101.60,489.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="110.40,292.60 289.60,292.60"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="110.40,295.20 289.60,295.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="110.40,298.40 289.60,298.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="89.60,307.40 0.00,307.40"/>
        <lane id="A1left1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,304.80 0.00,304.80"/>
        <lane id="A1left1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,301.60 0.00,301.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="92.60,489.60 92.60,310.40"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="95.20,489.60 95.20,310.40"/>
        <lane id="A2A1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="98.40,489.60 98.40,310.40"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="110.40,492.60 289.60,492.60"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="110.40,495.20 289.60,495.20"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="110.40,498.40 289.60,498.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="89.60,507.40 0.00,507.40"/>
        <lane id="A2left2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,504.80 0.00,504.80"/>
        <lane id="A2left2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="89.60,501.60 0.00,501.60"/>
    </edge>
    <edge id="A2top0" from="A2" to="top0" priority="-1">
        <lane id="A2top0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="107.40,510.40 107.40,600.00"/>
        <lane id="A2top0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="104.80,510.40 104.80,600.00"/>
        <lane id="A2top0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="101.60,510.40 101.60,600.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="289.60,107.40 110.40,107.40"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="289.60,104.80 110.40,104.80"/>
        <lane id="B0A0_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="289.60,101.60 110.40,101.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="307.40,110.40 307.40,289.60"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="304.80,110.40 304.80,289.60"/>
        <lane id="B0B1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="301.60,110.40 301.60,289.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="310.40,92.60 489.60,92.60"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="310.40,95.20 489.60,95.20"/>
        <lane id="B0C0_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="310.40,98.40 489.60,98.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="292.60,89.60 292.60,0.00"/>
        <lane id="B0bottom1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="295.20,89.60 295.20,0.00"/>
        <lane id="B0bottom1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="298.40,89.60 298.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="289.60,307.40 110.40,307.40"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="289.60,304.80 110.40,304.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="289.60,301.60 110.40,301.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="292.60,289.60 292.60,110.40"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="295.20,289.60 295.20,110.40"/>
        <lane id="B1B0_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="298.40,289.60 298.40,110.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="307.40,310.40 307.40,489.60"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="304.80,310.40 304.80,489.60"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="301.60,310.40 301.60,489.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="310.40,292.60 489.60,292.60"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="310.40,295.20 489.60,295.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="310.40,298.40 489.60,298.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="289.60,507.40 110.40,507.40"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="289.60,504.80 110.40,504.80"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="289.60,501.60 110.40,501.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="292.60,489.60 292.60,310.40"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="295.20,489.60 295.20,310.40"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="298.40,489.60 298.40,310.40"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="310.40,492.60 489.60,492.60"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="310.40,495.20 489.60,495.20"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="310.40,498.40 489.60,498.40"/>
    </edge>
    <edge id="B2top1" from="B2" to="top1" priority="-1">
        <lane id="B2top1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="307.40,510.40 307.40,600.00"/>
        <lane id="B2top1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="304.80,510.40 304.80,600.00"/>
        <lane id="B2top1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="301.60,510.40 301.60,600.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="489.60,107.40 310.40,107.40"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="489.60,104.80 310.40,104.80"/>
        <lane id="C0B0_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="489.60,101.60 310.40,101.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="507.40,110.40 507.40,289.60"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="504.80,110.40 504.80,289.60"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="501.60,110.40 501.60,289.60"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="492.60,89.60 492.60,0.00"/>
        <lane id="C0bottom2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="495.20,89.60 495.20,0.00"/>
        <lane id="C0bottom2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="498.40,89.60 498.40,0.00"/>
    </edge>
    <edge id="C0right0" from="C0" to="right0" priority="-1">
        <lane id="C0right0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="510.40,92.60 600.00,92.60"/>
        <lane id="C0right0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="510.40,95.20 600.00,95.20"/>
        <lane id="C0right0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="510.40,98.40 600.00,98.40"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="489.60,307.40 310.40,307.40"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="489.60,304.80 310.40,304.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="489.60,301.60 310.40,301.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="492.60,289.60 492.60,110.40"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="495.20,289.60 495.20,110.40"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="498.40,289.60 498.40,110.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="507.40,310.40 507.40,489.60"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="504.80,310.40 504.80,489.60"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="501.60,310.40 501.60,489.60"/>
    </edge>
    <edge id="C1right1" from="C1" to="right1" priority="-1">
        <lane id="C1right1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="510.40,292.60 600.00,292.60"/>
        <lane id="C1right1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="510.40,295.20 600.00,295.20"/>
        <lane id="C1right1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="510.40,298.40 600.00,298.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="489.60,507.40 310.40,507.40"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="489.60,504.80 310.40,504.80"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="489.60,501.60 310.40,501.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="179.20" width="2.00" shape="492.60,489.60 492.60,310.40"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="179.20" shape="495.20,489.60 495.20,310.40"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.89" length="179.20" shape="498.40,489.60 498.40,310.40"/>
    </edge>
    <edge id="C2right2" from="C2" to="right2" priority="-1">
        <lane id="C2right2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="510.40,492.60 600.00,492.60"/>
        <lane id="C2right2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="510.40,495.20 600.00,495.20"/>
        <lane id="C2right2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="510.40,498.40 600.00,498.40"/>
    </edge>
    <edge id="C2top2" from="C2" to="top2" priority="-1">
        <lane id="C2top2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="507.40,510.40 507.40,600.00"/>
        <lane id="C2top2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="504.80,510.40 504.80,600.00"/>
        <lane id="C2top2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="501.60,510.40 501.60,600.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="107.40,0.00 107.40,89.60"/>
        <lane id="bottom0A0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="104.80,0.00 104.80,89.60"/>
        <lane id="bottom0A0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="101.60,0.00 101.60,89.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="307.40,0.00 307.40,89.60"/>
        <lane id="bottom1B0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="304.80,0.00 304.80,89.60"/>
        <lane id="bottom1B0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="301.60,0.00 301.60,89.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="507.40,0.00 507.40,89.60"/>
        <lane id="bottom2C0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="504.80,0.00 504.80,89.60"/>
        <lane id="bottom2C0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="501.60,0.00 501.60,89.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="0.00,92.60 89.60,92.60"/>
        <lane id="left0A0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,95.20 89.60,95.20"/>
        <lane id="left0A0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,98.40 89.60,98.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="0.00,292.60 89.60,292.60"/>
        <lane id="left1A1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,295.20 89.60,295.20"/>
        <lane id="left1A1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,298.40 89.60,298.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="0.00,492.60 89.60,492.60"/>
        <lane id="left2A2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,495.20 89.60,495.20"/>
        <lane id="left2A2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="0.00,498.40 89.60,498.40"/>
    </edge>
    <edge id="right0C0" from="right0" to="C0" priority="-1">
        <lane id="right0C0_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="600.00,107.40 510.40,107.40"/>
        <lane id="right0C0_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="600.00,104.80 510.40,104.80"/>
        <lane id="right0C0_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="600.00,101.60 510.40,101.60"/>
    </edge>
    <edge id="right1C1" from="right1" to="C1" priority="-1">
        <lane id="right1C1_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="600.00,307.40 510.40,307.40"/>
        <lane id="right1C1_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="600.00,304.80 510.40,304.80"/>
        <lane id="right1C1_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="600.00,301.60 510.40,301.60"/>
    </edge>
    <edge id="right2C2" from="right2" to="C2" priority="-1">
        <lane id="right2C2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="600.00,507.40 510.40,507.40"/>
        <lane id="right2C2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="600.00,504.80 510.40,504.80"/>
        <lane id="right2C2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="600.00,501.60 510.40,501.60"/>
    </edge>
    <edge id="top0A2" from="top0" to="A2" priority="-1">
        <lane id="top0A2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="92.60,600.00 92.60,510.40"/>
        <lane id="top0A2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="95.20,600.00 95.20,510.40"/>
        <lane id="top0A2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="98.40,600.00 98.40,510.40"/>
    </edge>
    <edge id="top1B2" from="top1" to="B2" priority="-1">
        <lane id="top1B2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="292.60,600.00 292.60,510.40"/>
        <lane id="top1B2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="295.20,600.00 295.20,510.40"/>
        <lane id="top1B2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="298.40,600.00 298.40,510.40"/>
    </edge>
    <edge id="top2C2" from="top2" to="C2" priority="-1">
        <lane id="top2C2_0" index="0" allow="pedestrian" speed="13.89" length="89.60" width="2.00" shape="492.60,600.00 492.60,510.40"/>
        <lane id="top2C2_1" index="1" disallow="pedestrian" speed="13.89" length="89.60" shape="495.20,600.00 495.20,510.40"/>
        <lane id="top2C2_2" index="2" disallow="pedestrian" speed="13.89" length="89.60" shape="498.40,600.00 498.40,510.40"/>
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

    <junction id="A0" type="traffic_light" x="100.00" y="100.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2 bottom0A0_0 bottom0A0_1 bottom0A0_2 left0A0_0 left0A0_1 left0A0_2 :A0_w1_0 :A0_w2_0 :A0_w3_0 :A0_w0_0" intLanes=":A0_16_0 :A0_1_0 :A0_1_1 :A0_17_0 :A0_18_0 :A0_5_0 :A0_5_1 :A0_19_0 :A0_20_0 :A0_9_0 :A0_9_1 :A0_21_0 :A0_22_0 :A0_13_0 :A0_13_1 :A0_23_0 :A0_c0_0 :A0_c1_0 :A0_c2_0 :A0_c3_0" shape="91.60,110.40 108.40,110.40 108.62,109.29 108.90,108.90 109.29,108.62 109.79,108.46 110.40,108.40 110.40,91.60 109.29,91.38 108.90,91.10 108.62,90.71 108.46,90.21 108.40,89.60 91.60,89.60 91.38,90.71 91.10,91.10 90.71,91.38 90.21,91.54 89.60,91.60 89.60,108.40 90.71,108.62 91.10,108.90 91.38,109.29 91.54,109.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="A1" type="traffic_light" x="100.00" y="300.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2 left1A1_0 left1A1_1 left1A1_2 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_16_0 :A1_1_0 :A1_1_1 :A1_17_0 :A1_18_0 :A1_5_0 :A1_5_1 :A1_19_0 :A1_20_0 :A1_9_0 :A1_9_1 :A1_21_0 :A1_22_0 :A1_13_0 :A1_13_1 :A1_23_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="91.60,310.40 108.40,310.40 108.62,309.29 108.90,308.90 109.29,308.62 109.79,308.46 110.40,308.40 110.40,291.60 109.29,291.38 108.90,291.10 108.62,290.71 108.46,290.21 108.40,289.60 91.60,289.60 91.38,290.71 91.10,291.10 90.71,291.38 90.21,291.54 89.60,291.60 89.60,308.40 90.71,308.62 91.10,308.90 91.38,309.29 91.54,309.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="A2" type="traffic_light" x="100.00" y="500.00" incLanes="top0A2_0 top0A2_1 top0A2_2 B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2 left2A2_0 left2A2_1 left2A2_2 :A2_w1_0 :A2_w2_0 :A2_w3_0 :A2_w0_0" intLanes=":A2_16_0 :A2_1_0 :A2_1_1 :A2_17_0 :A2_18_0 :A2_5_0 :A2_5_1 :A2_19_0 :A2_20_0 :A2_9_0 :A2_9_1 :A2_21_0 :A2_22_0 :A2_13_0 :A2_13_1 :A2_23_0 :A2_c0_0 :A2_c1_0 :A2_c2_0 :A2_c3_0" shape="91.60,510.40 108.40,510.40 108.62,509.29 108.90,508.90 109.29,508.62 109.79,508.46 110.40,508.40 110.40,491.60 109.29,491.38 108.90,491.10 108.62,490.71 108.46,490.21 108.40,489.60 91.60,489.60 91.38,490.71 91.10,491.10 90.71,491.38 90.21,491.54 89.60,491.60 89.60,508.40 90.71,508.62 91.10,508.90 91.38,509.29 91.54,509.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="B0" type="traffic_light" x="300.00" y="100.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 bottom1B0_0 bottom1B0_1 bottom1B0_2 A0B0_0 A0B0_1 A0B0_2 :B0_w1_0 :B0_w2_0 :B0_w3_0 :B0_w0_0" intLanes=":B0_16_0 :B0_1_0 :B0_1_1 :B0_17_0 :B0_18_0 :B0_5_0 :B0_5_1 :B0_19_0 :B0_20_0 :B0_9_0 :B0_9_1 :B0_21_0 :B0_22_0 :B0_13_0 :B0_13_1 :B0_23_0 :B0_c0_0 :B0_c1_0 :B0_c2_0 :B0_c3_0" shape="291.60,110.40 308.40,110.40 308.62,109.29 308.90,108.90 309.29,108.62 309.79,108.46 310.40,108.40 310.40,91.60 309.29,91.38 308.90,91.10 308.62,90.71 308.46,90.21 308.40,89.60 291.60,89.60 291.38,90.71 291.10,91.10 290.71,91.38 290.21,91.54 289.60,91.60 289.60,108.40 290.71,108.62 291.10,108.90 291.38,109.29 291.54,109.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="B1" type="traffic_light" x="300.00" y="300.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_16_0 :B1_1_0 :B1_1_1 :B1_17_0 :B1_18_0 :B1_5_0 :B1_5_1 :B1_19_0 :B1_20_0 :B1_9_0 :B1_9_1 :B1_21_0 :B1_22_0 :B1_13_0 :B1_13_1 :B1_23_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="291.60,310.40 308.40,310.40 308.62,309.29 308.90,308.90 309.29,308.62 309.79,308.46 310.40,308.40 310.40,291.60 309.29,291.38 308.90,291.10 308.62,290.71 308.46,290.21 308.40,289.60 291.60,289.60 291.38,290.71 291.10,291.10 290.71,291.38 290.21,291.54 289.60,291.60 289.60,308.40 290.71,308.62 291.10,308.90 291.38,309.29 291.54,309.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="B2" type="traffic_light" x="300.00" y="500.00" incLanes="top1B2_0 top1B2_1 top1B2_2 C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_16_0 :B2_1_0 :B2_1_1 :B2_17_0 :B2_18_0 :B2_5_0 :B2_5_1 :B2_19_0 :B2_20_0 :B2_9_0 :B2_9_1 :B2_21_0 :B2_22_0 :B2_13_0 :B2_13_1 :B2_23_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="291.60,510.40 308.40,510.40 308.62,509.29 308.90,508.90 309.29,508.62 309.79,508.46 310.40,508.40 310.40,491.60 309.29,491.38 308.90,491.10 308.62,490.71 308.46,490.21 308.40,489.60 291.60,489.60 291.38,490.71 291.10,491.10 290.71,491.38 290.21,491.54 289.60,491.60 289.60,508.40 290.71,508.62 291.10,508.90 291.38,509.29 291.54,509.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="C0" type="traffic_light" x="500.00" y="100.00" incLanes="C1C0_0 C1C0_1 C1C0_2 right0C0_0 right0C0_1 right0C0_2 bottom2C0_0 bottom2C0_1 bottom2C0_2 B0C0_0 B0C0_1 B0C0_2 :C0_w1_0 :C0_w2_0 :C0_w3_0 :C0_w0_0" intLanes=":C0_16_0 :C0_1_0 :C0_1_1 :C0_17_0 :C0_18_0 :C0_5_0 :C0_5_1 :C0_19_0 :C0_20_0 :C0_9_0 :C0_9_1 :C0_21_0 :C0_22_0 :C0_13_0 :C0_13_1 :C0_23_0 :C0_c0_0 :C0_c1_0 :C0_c2_0 :C0_c3_0" shape="491.60,110.40 508.40,110.40 508.62,109.29 508.90,108.90 509.29,108.62 509.79,108.46 510.40,108.40 510.40,91.60 509.29,91.38 508.90,91.10 508.62,90.71 508.46,90.21 508.40,89.60 491.60,89.60 491.38,90.71 491.10,91.10 490.71,91.38 490.21,91.54 489.60,91.60 489.60,108.40 490.71,108.62 491.10,108.90 491.38,109.29 491.54,109.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="C1" type="traffic_light" x="500.00" y="300.00" incLanes="C2C1_0 C2C1_1 C2C1_2 right1C1_0 right1C1_1 right1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_16_0 :C1_1_0 :C1_1_1 :C1_17_0 :C1_18_0 :C1_5_0 :C1_5_1 :C1_19_0 :C1_20_0 :C1_9_0 :C1_9_1 :C1_21_0 :C1_22_0 :C1_13_0 :C1_13_1 :C1_23_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="491.60,310.40 508.40,310.40 508.62,309.29 508.90,308.90 509.29,308.62 509.79,308.46 510.40,308.40 510.40,291.60 509.29,291.38 508.90,291.10 508.62,290.71 508.46,290.21 508.40,289.60 491.60,289.60 491.38,290.71 491.10,291.10 490.71,291.38 490.21,291.54 489.60,291.60 489.60,308.40 490.71,308.62 491.10,308.90 491.38,309.29 491.54,309.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="C2" type="traffic_light" x="500.00" y="500.00" incLanes="top2C2_0 top2C2_1 top2C2_2 right2C2_0 right2C2_1 right2C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_16_0 :C2_1_0 :C2_1_1 :C2_17_0 :C2_18_0 :C2_5_0 :C2_5_1 :C2_19_0 :C2_20_0 :C2_9_0 :C2_9_1 :C2_21_0 :C2_22_0 :C2_13_0 :C2_13_1 :C2_23_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="491.60,510.40 508.40,510.40 508.62,509.29 508.90,508.90 509.29,508.62 509.79,508.46 510.40,508.40 510.40,491.60 509.29,491.38 508.90,491.10 508.62,490.71 508.46,490.21 508.40,489.60 491.60,489.60 491.38,490.71 491.10,491.10 490.71,491.38 490.21,491.54 489.60,491.60 489.60,508.40 490.71,508.62 491.10,508.90 491.38,509.29 491.54,509.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011001000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010010000" foes="01011110000011111000" cont="0"/>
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
    <junction id="bottom1" type="dead_end" x="300.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1 B0bottom1_2" intLanes="" shape="300.00,0.00 291.60,0.00 300.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="500.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1 C0bottom2_2" intLanes="" shape="500.00,0.00 491.60,0.00 500.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="100.00" incLanes="A0left0_0 A0left0_1 A0left0_2" intLanes="" shape="0.00,100.00 0.00,108.40 0.00,100.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="300.00" incLanes="A1left1_0 A1left1_1 A1left1_2" intLanes="" shape="0.00,300.00 0.00,308.40 0.00,300.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="500.00" incLanes="A2left2_0 A2left2_1 A2left2_2" intLanes="" shape="0.00,500.00 0.00,508.40 0.00,500.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="600.00" y="100.00" incLanes="C0right0_0 C0right0_1 C0right0_2" intLanes="" shape="600.00,100.00 600.00,91.60 600.00,100.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="600.00" y="300.00" incLanes="C1right1_0 C1right1_1 C1right1_2" intLanes="" shape="600.00,300.00 600.00,291.60 600.00,300.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="600.00" y="500.00" incLanes="C2right2_0 C2right2_1 C2right2_2" intLanes="" shape="600.00,500.00 600.00,491.60 600.00,500.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="100.00" y="600.00" incLanes="A2top0_0 A2top0_1 A2top0_2" intLanes="" shape="100.00,600.00 108.40,600.00 100.00,600.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="300.00" y="600.00" incLanes="B2top1_0 B2top1_1 B2top1_2" intLanes="" shape="300.00,600.00 308.40,600.00 300.00,600.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="500.00" y="600.00" incLanes="C2top2_0 C2top2_1 C2top2_2" intLanes="" shape="500.00,600.00 508.40,600.00 500.00,600.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="93.60" y="106.08" incLanes=":A0_0_0" intLanes=":A0_5_0 :A0_5_1 :A0_11_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A0_17_0" type="internal" x="99.11" y="105.44" incLanes=":A0_3_0 bottom0A0_1 bottom0A0_2" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_18_0" type="internal" x="106.08" y="106.40" incLanes=":A0_4_0" intLanes=":A0_9_0 :A0_9_1 :A0_15_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_19_0" type="internal" x="105.44" y="100.89" incLanes=":A0_7_0 left0A0_1 left0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_9_0 :A0_9_1 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_20_0" type="internal" x="106.40" y="93.92" incLanes=":A0_8_0" intLanes=":A0_3_0 :A0_13_0 :A0_13_1 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_21_0" type="internal" x="100.89" y="94.56" incLanes=":A0_11_0 A1A0_1 A1A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_22_0" type="internal" x="93.92" y="93.60" incLanes=":A0_12_0" intLanes=":A0_1_0 :A0_1_1 :A0_7_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_23_0" type="internal" x="94.56" y="99.11" incLanes=":A0_15_0 B0A0_1 B0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_9_0 :A0_9_1 :A0_11_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A1_16_0" type="internal" x="93.60" y="306.08" incLanes=":A1_0_0" intLanes=":A1_5_0 :A1_5_1 :A1_11_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_17_0" type="internal" x="99.11" y="305.44" incLanes=":A1_3_0 A0A1_1 A0A1_2" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_18_0" type="internal" x="106.08" y="306.40" incLanes=":A1_4_0" intLanes=":A1_9_0 :A1_9_1 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_19_0" type="internal" x="105.44" y="300.89" incLanes=":A1_7_0 left1A1_1 left1A1_2" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_20_0" type="internal" x="106.40" y="293.92" incLanes=":A1_8_0" intLanes=":A1_3_0 :A1_13_0 :A1_13_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_21_0" type="internal" x="100.89" y="294.56" incLanes=":A1_11_0 A2A1_1 A2A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_22_0" type="internal" x="93.92" y="293.60" incLanes=":A1_12_0" intLanes=":A1_1_0 :A1_1_1 :A1_7_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_23_0" type="internal" x="94.56" y="299.11" incLanes=":A1_15_0 B1A1_1 B1A1_2" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A2_16_0" type="internal" x="93.60" y="506.08" incLanes=":A2_0_0" intLanes=":A2_5_0 :A2_5_1 :A2_11_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_17_0" type="internal" x="99.11" y="505.44" incLanes=":A2_3_0 A1A2_1 A1A2_2" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_18_0" type="internal" x="106.08" y="506.40" incLanes=":A2_4_0" intLanes=":A2_9_0 :A2_9_1 :A2_15_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_19_0" type="internal" x="105.44" y="500.89" incLanes=":A2_7_0 left2A2_1 left2A2_2" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_9_0 :A2_9_1 :A2_11_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_20_0" type="internal" x="106.40" y="493.92" incLanes=":A2_8_0" intLanes=":A2_3_0 :A2_13_0 :A2_13_1 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_21_0" type="internal" x="100.89" y="494.56" incLanes=":A2_11_0 top0A2_1 top0A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_22_0" type="internal" x="93.92" y="493.60" incLanes=":A2_12_0" intLanes=":A2_1_0 :A2_1_1 :A2_7_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_23_0" type="internal" x="94.56" y="499.11" incLanes=":A2_15_0 B2A2_1 B2A2_2" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_9_0 :A2_9_1 :A2_11_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":B0_16_0" type="internal" x="293.60" y="106.08" incLanes=":B0_0_0" intLanes=":B0_5_0 :B0_5_1 :B0_11_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B0_17_0" type="internal" x="299.11" y="105.44" incLanes=":B0_3_0 bottom1B0_1 bottom1B0_2" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_18_0" type="internal" x="306.08" y="106.40" incLanes=":B0_4_0" intLanes=":B0_9_0 :B0_9_1 :B0_15_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_19_0" type="internal" x="305.44" y="100.89" incLanes=":B0_7_0 A0B0_1 A0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_9_0 :B0_9_1 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_20_0" type="internal" x="306.40" y="93.92" incLanes=":B0_8_0" intLanes=":B0_3_0 :B0_13_0 :B0_13_1 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_21_0" type="internal" x="300.89" y="94.56" incLanes=":B0_11_0 B1B0_1 B1B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_22_0" type="internal" x="293.92" y="93.60" incLanes=":B0_12_0" intLanes=":B0_1_0 :B0_1_1 :B0_7_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_23_0" type="internal" x="294.56" y="99.11" incLanes=":B0_15_0 C0B0_1 C0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_9_0 :B0_9_1 :B0_11_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B1_16_0" type="internal" x="293.60" y="306.08" incLanes=":B1_0_0" intLanes=":B1_5_0 :B1_5_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_17_0" type="internal" x="299.11" y="305.44" incLanes=":B1_3_0 B0B1_1 B0B1_2" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_18_0" type="internal" x="306.08" y="306.40" incLanes=":B1_4_0" intLanes=":B1_9_0 :B1_9_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_19_0" type="internal" x="305.44" y="300.89" incLanes=":B1_7_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_20_0" type="internal" x="306.40" y="293.92" incLanes=":B1_8_0" intLanes=":B1_3_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_21_0" type="internal" x="300.89" y="294.56" incLanes=":B1_11_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_22_0" type="internal" x="293.92" y="293.60" incLanes=":B1_12_0" intLanes=":B1_1_0 :B1_1_1 :B1_7_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_23_0" type="internal" x="294.56" y="299.11" incLanes=":B1_15_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_16_0" type="internal" x="293.60" y="506.08" incLanes=":B2_0_0" intLanes=":B2_5_0 :B2_5_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_17_0" type="internal" x="299.11" y="505.44" incLanes=":B2_3_0 B1B2_1 B1B2_2" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_18_0" type="internal" x="306.08" y="506.40" incLanes=":B2_4_0" intLanes=":B2_9_0 :B2_9_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_19_0" type="internal" x="305.44" y="500.89" incLanes=":B2_7_0 A2B2_1 A2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_20_0" type="internal" x="306.40" y="493.92" incLanes=":B2_8_0" intLanes=":B2_3_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_21_0" type="internal" x="300.89" y="494.56" incLanes=":B2_11_0 top1B2_1 top1B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_22_0" type="internal" x="293.92" y="493.60" incLanes=":B2_12_0" intLanes=":B2_1_0 :B2_1_1 :B2_7_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_23_0" type="internal" x="294.56" y="499.11" incLanes=":B2_15_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":C0_16_0" type="internal" x="493.60" y="106.08" incLanes=":C0_0_0" intLanes=":C0_5_0 :C0_5_1 :C0_11_0 :C0_c0_0 :C0_c3_0"/>
    <junction id=":C0_17_0" type="internal" x="499.11" y="105.44" incLanes=":C0_3_0 bottom2C0_1 bottom2C0_2" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_18_0" type="internal" x="506.08" y="106.40" incLanes=":C0_4_0" intLanes=":C0_9_0 :C0_9_1 :C0_15_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_19_0" type="internal" x="505.44" y="100.89" incLanes=":C0_7_0 B0C0_1 B0C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_9_0 :C0_9_1 :C0_11_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_c1_0 :C0_c2_0"/>
    <junction id=":C0_20_0" type="internal" x="506.40" y="93.92" incLanes=":C0_8_0" intLanes=":C0_3_0 :C0_13_0 :C0_13_1 :C0_c1_0 :C0_c2_0"/>
    <junction id=":C0_21_0" type="internal" x="500.89" y="94.56" incLanes=":C0_11_0 C1C0_1 C1C0_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0 :C0_c2_0 :C0_c3_0"/>
    <junction id=":C0_22_0" type="internal" x="493.92" y="93.60" incLanes=":C0_12_0" intLanes=":C0_1_0 :C0_1_1 :C0_7_0 :C0_c2_0 :C0_c3_0"/>
    <junction id=":C0_23_0" type="internal" x="494.56" y="99.11" incLanes=":C0_15_0 right0C0_1 right0C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_9_0 :C0_9_1 :C0_11_0 :C0_c0_0 :C0_c3_0"/>
    <junction id=":C1_16_0" type="internal" x="493.60" y="306.08" incLanes=":C1_0_0" intLanes=":C1_5_0 :C1_5_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_17_0" type="internal" x="499.11" y="305.44" incLanes=":C1_3_0 C0C1_1 C0C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_18_0" type="internal" x="506.08" y="306.40" incLanes=":C1_4_0" intLanes=":C1_9_0 :C1_9_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_19_0" type="internal" x="505.44" y="300.89" incLanes=":C1_7_0 B1C1_1 B1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_20_0" type="internal" x="506.40" y="293.92" incLanes=":C1_8_0" intLanes=":C1_3_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_21_0" type="internal" x="500.89" y="294.56" incLanes=":C1_11_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_22_0" type="internal" x="493.92" y="293.60" incLanes=":C1_12_0" intLanes=":C1_1_0 :C1_1_1 :C1_7_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_23_0" type="internal" x="494.56" y="299.11" incLanes=":C1_15_0 right1C1_1 right1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_16_0" type="internal" x="493.60" y="506.08" incLanes=":C2_0_0" intLanes=":C2_5_0 :C2_5_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_17_0" type="internal" x="499.11" y="505.44" incLanes=":C2_3_0 C1C2_1 C1C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_18_0" type="internal" x="506.08" y="506.40" incLanes=":C2_4_0" intLanes=":C2_9_0 :C2_9_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_19_0" type="internal" x="505.44" y="500.89" incLanes=":C2_7_0 B2C2_1 B2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_20_0" type="internal" x="506.40" y="493.92" incLanes=":C2_8_0" intLanes=":C2_3_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_21_0" type="internal" x="500.89" y="494.56" incLanes=":C2_11_0 top2C2_1 top2C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_22_0" type="internal" x="493.92" y="493.60" incLanes=":C2_12_0" intLanes=":C2_1_0 :C2_1_1 :C2_7_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_23_0" type="internal" x="494.56" y="499.11" incLanes=":C2_15_0 right2C2_1 right2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>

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
    <connection from="A1A2" to="A2top0" fromLane="1" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="o"/>
    <connection from="A1A2" to="A2top0" fromLane="2" toLane="2" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="o"/>
    <connection from="A1A2" to="A2left2" fromLane="2" toLane="2" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2top1" fromLane="2" toLane="2" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_5_1" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_7_0" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_12_0" tl="C0" linkIndex="12" dir="r" state="o"/>
    <connection from="B0C0" to="C0right0" fromLane="1" toLane="1" via=":C0_13_0" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0C0" to="C0right0" fromLane="2" toLane="2" via=":C0_13_1" tl="C0" linkIndex="14" dir="s" state="o"/>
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
    <connection from="B1B2" to="B2top1" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="o"/>
    <connection from="B1B2" to="B2top1" fromLane="2" toLane="2" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1right1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1right1" fromLane="2" toLane="2" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2top0" fromLane="1" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="2" toLane="2" via=":A2_5_1" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2right2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2right2" fromLane="2" toLane="2" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2top2" fromLane="2" toLane="2" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="2" toLane="2" via=":B0_7_0" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="C0C1" to="C1right1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="o"/>
    <connection from="C1C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="o"/>
    <connection from="C1C0" to="C0right0" fromLane="2" toLane="2" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C2right2" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="o"/>
    <connection from="C1C2" to="C2top2" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="o"/>
    <connection from="C1C2" to="C2top2" fromLane="2" toLane="2" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C2B2" to="B2top1" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="o"/>
    <connection from="C2C1" to="C1right1" fromLane="2" toLane="2" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_9_1" tl="A0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom1B0" to="B0B1" fromLane="2" toLane="2" via=":B0_9_1" tl="B0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom1B0" to="B0A0" fromLane="2" toLane="2" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0right0" fromLane="1" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_0" tl="C0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom2C0" to="C0C1" fromLane="2" toLane="2" via=":C0_9_1" tl="C0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom2C0" to="C0B0" fromLane="2" toLane="2" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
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
    <connection from="left2A2" to="A2top0" fromLane="2" toLane="2" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="right0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0C0" to="C0B0" fromLane="2" toLane="2" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_7_0" tl="C0" linkIndex="7" dir="l" state="o"/>
    <connection from="right1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="right1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="right1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="right2C2" to="C2top2" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="right2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="right2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="right2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A2" to="A2left2" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="o"/>
    <connection from="top0A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="top0A2" to="A2A1" fromLane="2" toLane="2" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="o"/>
    <connection from="top0A2" to="A2B2" fromLane="2" toLane="2" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="top1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="top1B2" to="B2B1" fromLane="2" toLane="2" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="o"/>
    <connection from="top1B2" to="B2C2" fromLane="2" toLane="2" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="top2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="top2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="o"/>
    <connection from="top2C2" to="C2right2" fromLane="2" toLane="2" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>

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
    <connection from=":A2_4" to="A2top0" fromLane="0" toLane="1" via=":A2_18_0" dir="r" state="m"/>
    <connection from=":A2_18" to="A2top0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="2" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="1" via=":A2_20_0" dir="r" state="m"/>
    <connection from=":A2_20" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_9" to="A2top0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_9" to="A2top0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="2" via=":A2_21_0" dir="l" state="m"/>
    <connection from=":A2_21" to="A2left2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="1" via=":A2_22_0" dir="r" state="m"/>
    <connection from=":A2_22" to="A2A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_15" to="A2top0" fromLane="0" toLane="2" via=":A2_23_0" dir="l" state="m"/>
    <connection from=":A2_23" to="A2top0" fromLane="0" toLane="2" dir="l" state="m"/>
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
    <connection from=":B2_4" to="B2top1" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2top1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="r" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_9" to="B2top1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2top1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="2" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="r" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_15" to="B2top1" fromLane="0" toLane="2" via=":B2_23_0" dir="l" state="m"/>
    <connection from=":B2_23" to="B2top1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" via=":C0_16_0" dir="r" state="m"/>
    <connection from=":C0_16" to="C0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_3" to="C0right0" fromLane="0" toLane="2" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0right0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="1" via=":C0_18_0" dir="r" state="m"/>
    <connection from=":C0_18" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="2" via=":C0_19_0" dir="l" state="m"/>
    <connection from=":C0_19" to="C0bottom2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_8" to="C0right0" fromLane="0" toLane="1" via=":C0_20_0" dir="r" state="m"/>
    <connection from=":C0_20" to="C0right0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="2" via=":C0_21_0" dir="l" state="m"/>
    <connection from=":C0_21" to="C0B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="1" via=":C0_22_0" dir="r" state="m"/>
    <connection from=":C0_22" to="C0bottom2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_13" to="C0right0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_13" to="C0right0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="2" via=":C0_23_0" dir="l" state="m"/>
    <connection from=":C0_23" to="C0C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_16_0" dir="r" state="m"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_3" to="C1right1" fromLane="0" toLane="2" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1right1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_18_0" dir="r" state="m"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="2" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_8" to="C1right1" fromLane="0" toLane="1" via=":C1_20_0" dir="r" state="m"/>
    <connection from=":C1_20" to="C1right1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="2" via=":C1_21_0" dir="l" state="m"/>
    <connection from=":C1_21" to="C1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="1" via=":C1_22_0" dir="r" state="m"/>
    <connection from=":C1_22" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_13" to="C1right1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1right1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="2" via=":C1_23_0" dir="l" state="m"/>
    <connection from=":C1_23" to="C1C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_16_0" dir="r" state="m"/>
    <connection from=":C2_16" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2right2" fromLane="0" toLane="2" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2right2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_4" to="C2top2" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2top2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="2" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_8" to="C2right2" fromLane="0" toLane="1" via=":C2_20_0" dir="r" state="m"/>
    <connection from=":C2_20" to="C2right2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_9" to="C2top2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_9" to="C2top2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="2" via=":C2_21_0" dir="l" state="m"/>
    <connection from=":C2_21" to="C2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="1" via=":C2_22_0" dir="r" state="m"/>
    <connection from=":C2_22" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_13" to="C2right2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2right2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_15" to="C2top2" fromLane="0" toLane="2" via=":C2_23_0" dir="l" state="m"/>
    <connection from=":C2_23" to="C2top2" fromLane="0" toLane="2" dir="l" state="m"/>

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
    <connection from="top0A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="16" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="17" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w3" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="18" dir="s" state="M"/>
    <connection from=":A2_w3" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left2A2" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="top1B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="16" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="17" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="18" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c3" to=":C0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c3" fromLane="0" toLane="0" tl="C0" linkIndex="19" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" tl="C0" linkIndex="16" dir="s" state="M"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" tl="C0" linkIndex="17" dir="s" state="M"/>
    <connection from=":C0_w2" to="C0right0" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="right1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="17" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1right1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="top2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="16" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="17" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="18" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
