<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 05:51:14 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="scenarios/paper4/green_crossing-1-001/green_crossing-1-001.net.xml"/>
    </input>

    <output>
        <output-file value="scenarios/paper4/green_crossing-1-001/green_crossing-1-001.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,474.00,474.00" origBoundary="0.00,0.00,474.00,474.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="229.00,250.60 228.65,248.15 227.60,246.40 225.85,245.35 223.40,245.00"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="16.67" length="27.20" shape="229.00,250.60 229.00,223.40"/>
        <lane id=":A0_1_1" index="1" speed="16.67" length="27.20" shape="232.20,250.60 232.20,223.40"/>
        <lane id=":A0_1_2" index="2" speed="16.67" length="27.20" shape="235.40,250.60 235.40,223.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="10.36" length="5.01" shape="235.40,250.60 236.11,245.64"/>
    </edge>
    <edge id=":A0_20" function="internal">
        <lane id=":A0_20_0" index="0" speed="10.36" length="19.50" shape="236.11,245.64 236.35,243.95 239.20,239.20 243.95,236.35 250.60,235.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="6.51" length="9.03" shape="250.60,245.00 248.15,245.35 246.40,246.40 245.35,248.15 245.00,250.60"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="16.67" length="27.20" shape="250.60,245.00 223.40,245.00"/>
        <lane id=":A0_6_1" index="1" speed="16.67" length="27.20" shape="250.60,241.80 223.40,241.80"/>
        <lane id=":A0_6_2" index="2" speed="16.67" length="27.20" shape="250.60,238.60 223.40,238.60"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="10.36" length="5.01" shape="250.60,238.60 245.64,237.89"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" speed="10.36" length="19.50" shape="245.64,237.89 243.95,237.65 239.20,234.80 236.35,230.05 235.40,223.40"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="6.51" length="9.03" shape="245.00,223.40 245.35,225.85 246.40,227.60 248.15,228.65 250.60,229.00"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="16.67" length="27.20" shape="245.00,223.40 245.00,250.60"/>
        <lane id=":A0_11_1" index="1" speed="16.67" length="27.20" shape="241.80,223.40 241.80,250.60"/>
        <lane id=":A0_11_2" index="2" speed="16.67" length="27.20" shape="238.60,223.40 238.60,250.60"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" speed="10.36" length="5.01" shape="238.60,223.40 237.89,228.36"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" speed="10.36" length="19.50" shape="237.89,228.36 237.65,230.05 234.80,234.80 230.05,237.65 223.40,238.60"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="6.51" length="9.03" shape="223.40,229.00 225.85,228.65 227.60,227.60 228.65,225.85 229.00,223.40"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="16.67" length="27.20" shape="223.40,229.00 250.60,229.00"/>
        <lane id=":A0_16_1" index="1" speed="16.67" length="27.20" shape="223.40,232.20 250.60,232.20"/>
        <lane id=":A0_16_2" index="2" speed="16.67" length="27.20" shape="223.40,235.40 250.60,235.40"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="10.36" length="5.01" shape="223.40,235.40 228.36,236.11"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" speed="10.36" length="19.50" shape="228.36,236.11 230.05,236.35 234.80,239.20 237.65,243.95 238.60,250.60"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="22.55" width="3.20" shape="227.40,250.60 230.60,250.60 233.80,250.60 237.00,250.60 240.20,250.60 243.40,250.60 246.60,250.60 250.60,246.60 250.60,243.40 250.60,240.20 250.60,237.00 250.60,233.80 250.60,230.60 250.60,227.40 246.60,223.40 243.40,223.40 240.20,223.40 237.00,223.40 233.80,223.40 230.60,223.40 227.40,223.40 223.40,227.40 223.40,230.60 223.40,233.80 223.40,237.00 223.40,240.20 223.40,243.40 223.40,246.60"/>
    </edge>
    <edge id=":bottom0_w0" function="walkingarea">
        <lane id=":bottom0_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="237.00,0.00 240.20,0.00 243.40,0.00 246.60,0.00"/>
    </edge>
    <edge id=":bottom0_w1" function="walkingarea">
        <lane id=":bottom0_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="227.40,0.00 230.60,0.00 233.80,0.00 237.00,0.00"/>
    </edge>
    <edge id=":left0_w0" function="walkingarea">
        <lane id=":left0_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="0.00,237.00 0.00,233.80 0.00,230.60 0.00,227.40"/>
    </edge>
    <edge id=":left0_w1" function="walkingarea">
        <lane id=":left0_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="0.00,246.60 0.00,243.40 0.00,240.20 0.00,237.00"/>
    </edge>
    <edge id=":right0_w0" function="walkingarea">
        <lane id=":right0_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="474.00,237.00 474.00,240.20 474.00,243.40 474.00,246.60"/>
    </edge>
    <edge id=":right0_w1" function="walkingarea">
        <lane id=":right0_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="474.00,227.40 474.00,230.60 474.00,233.80 474.00,237.00"/>
    </edge>
    <edge id=":top0_w0" function="walkingarea">
        <lane id=":top0_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="237.00,474.00 233.80,474.00 230.60,474.00 227.40,474.00"/>
    </edge>
    <edge id=":top0_w1" function="walkingarea">
        <lane id=":top0_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="246.60,474.00 243.40,474.00 240.20,474.00 237.00,474.00"/>
    </edge>

    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="16.67" length="223.40" shape="229.00,223.40 229.00,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="16.67" length="223.40" shape="232.20,223.40 232.20,0.00"/>
        <lane id="A0bottom0_2" index="2" speed="16.67" length="223.40" shape="235.40,223.40 235.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="16.67" length="223.40" shape="223.40,245.00 0.00,245.00"/>
        <lane id="A0left0_1" index="1" speed="16.67" length="223.40" shape="223.40,241.80 0.00,241.80"/>
        <lane id="A0left0_2" index="2" speed="16.67" length="223.40" shape="223.40,238.60 0.00,238.60"/>
    </edge>
    <edge id="A0right0" from="A0" to="right0" priority="-1">
        <lane id="A0right0_0" index="0" speed="16.67" length="223.40" shape="250.60,229.00 474.00,229.00"/>
        <lane id="A0right0_1" index="1" speed="16.67" length="223.40" shape="250.60,232.20 474.00,232.20"/>
        <lane id="A0right0_2" index="2" speed="16.67" length="223.40" shape="250.60,235.40 474.00,235.40"/>
    </edge>
    <edge id="A0top0" from="A0" to="top0" priority="-1">
        <lane id="A0top0_0" index="0" speed="16.67" length="223.40" shape="245.00,250.60 245.00,474.00"/>
        <lane id="A0top0_1" index="1" speed="16.67" length="223.40" shape="241.80,250.60 241.80,474.00"/>
        <lane id="A0top0_2" index="2" speed="16.67" length="223.40" shape="238.60,250.60 238.60,474.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="16.67" length="223.40" shape="245.00,0.00 245.00,223.40"/>
        <lane id="bottom0A0_1" index="1" speed="16.67" length="223.40" shape="241.80,0.00 241.80,223.40"/>
        <lane id="bottom0A0_2" index="2" speed="16.67" length="223.40" shape="238.60,0.00 238.60,223.40"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="16.67" length="223.40" shape="0.00,229.00 223.40,229.00"/>
        <lane id="left0A0_1" index="1" speed="16.67" length="223.40" shape="0.00,232.20 223.40,232.20"/>
        <lane id="left0A0_2" index="2" speed="16.67" length="223.40" shape="0.00,235.40 223.40,235.40"/>
    </edge>
    <edge id="right0A0" from="right0" to="A0" priority="-1">
        <lane id="right0A0_0" index="0" speed="16.67" length="223.40" shape="474.00,245.00 250.60,245.00"/>
        <lane id="right0A0_1" index="1" speed="16.67" length="223.40" shape="474.00,241.80 250.60,241.80"/>
        <lane id="right0A0_2" index="2" speed="16.67" length="223.40" shape="474.00,238.60 250.60,238.60"/>
    </edge>
    <edge id="top0A0" from="top0" to="A0" priority="-1">
        <lane id="top0A0_0" index="0" speed="16.67" length="223.40" shape="229.00,474.00 229.00,250.60"/>
        <lane id="top0A0_1" index="1" speed="16.67" length="223.40" shape="232.20,474.00 232.20,250.60"/>
        <lane id="top0A0_2" index="2" speed="16.67" length="223.40" shape="235.40,474.00 235.40,250.60"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="41" state="GGGGgrrrrrGGGGgrrrrr"/>
        <phase duration="4"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="41" state="rrrrrGGGGgrrrrrGGGGg"/>
        <phase duration="4"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="237.00" y="237.00" incLanes="top0A0_0 top0A0_1 top0A0_2 right0A0_0 right0A0_1 right0A0_2 bottom0A0_0 bottom0A0_1 bottom0A0_2 left0A0_0 left0A0_1 left0A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_1_2 :A0_20_0 :A0_5_0 :A0_6_0 :A0_6_1 :A0_6_2 :A0_21_0 :A0_10_0 :A0_11_0 :A0_11_1 :A0_11_2 :A0_22_0 :A0_15_0 :A0_16_0 :A0_16_1 :A0_16_2 :A0_23_0" shape="227.40,250.60 246.60,250.60 247.04,248.38 247.60,247.60 248.38,247.04 249.38,246.71 250.60,246.60 250.60,227.40 248.38,226.96 247.60,226.40 247.04,225.62 246.71,224.62 246.60,223.40 227.40,223.40 226.96,225.62 226.40,226.40 225.62,226.96 224.62,227.29 223.40,227.40 223.40,246.60 225.62,247.04 226.40,247.60 226.96,248.38 227.29,249.38">
        <request index="0"  response="00000000000000000000" foes="00000000000111000000" cont="0"/>
        <request index="1"  response="10000000001000000000" foes="11111100001111000000" cont="0"/>
        <request index="2"  response="10000000001000000000" foes="11111100001111000000" cont="0"/>
        <request index="3"  response="10000000001000000000" foes="11111100001111000000" cont="0"/>
        <request index="4"  response="10000011101000000000" foes="11110011101111000000" cont="1"/>
        <request index="5"  response="00000011100000000000" foes="00000011100000000000" cont="0"/>
        <request index="6"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="7"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="8"  response="00000111100000011111" foes="10000111100000011111" cont="0"/>
        <request index="9"  response="01110111100000011110" foes="01110111100000011110" cont="1"/>
        <request index="10" response="00000000000000000000" foes="01110000000000000000" cont="0"/>
        <request index="11" response="10000000001000000000" foes="11110000001111110000" cont="0"/>
        <request index="12" response="10000000001000000000" foes="11110000001111110000" cont="0"/>
        <request index="13" response="10000000001000000000" foes="11110000001111110000" cont="0"/>
        <request index="14" response="10000000001000001110" foes="11110000001111001110" cont="1"/>
        <request index="15" response="00000000000000001110" foes="00000000000000001110" cont="0"/>
        <request index="16" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="17" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="18" response="00000111110000011110" foes="00000111111000011110" cont="0"/>
        <request index="19" response="00000111100111011110" foes="00000111100111011110" cont="1"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="237.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1 A0bottom0_2" intLanes="" shape="237.00,0.00 227.40,0.00 237.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="237.00" incLanes="A0left0_0 A0left0_1 A0left0_2" intLanes="" shape="0.00,237.00 0.00,246.60 0.00,237.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="474.00" y="237.00" incLanes="A0right0_0 A0right0_1 A0right0_2" intLanes="" shape="474.00,237.00 474.00,227.40 474.00,237.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="237.00" y="474.00" incLanes="A0top0_0 A0top0_1 A0top0_2" intLanes="" shape="237.00,474.00 246.60,474.00 237.00,474.00" fringe="outer"/>

    <junction id=":A0_20_0" type="internal" x="236.11" y="245.64" incLanes=":A0_4_0 bottom0A0_0 bottom0A0_1 bottom0A0_2" intLanes=":A0_6_0 :A0_6_1 :A0_6_2 :A0_9_0 :A0_10_0 :A0_11_0 :A0_11_1 :A0_11_2 :A0_16_0 :A0_16_1 :A0_16_2 :A0_19_0"/>
    <junction id=":A0_21_0" type="internal" x="245.64" y="237.89" incLanes=":A0_9_0 left0A0_0 left0A0_1 left0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_1_2 :A0_4_0 :A0_11_0 :A0_11_1 :A0_11_2 :A0_14_0 :A0_15_0 :A0_16_0 :A0_16_1 :A0_16_2"/>
    <junction id=":A0_22_0" type="internal" x="237.89" y="228.36" incLanes=":A0_14_0 top0A0_0 top0A0_1 top0A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_1_2 :A0_6_0 :A0_6_1 :A0_6_2 :A0_9_0 :A0_16_0 :A0_16_1 :A0_16_2 :A0_19_0"/>
    <junction id=":A0_23_0" type="internal" x="228.36" y="236.11" incLanes=":A0_19_0 right0A0_0 right0A0_1 right0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_1_2 :A0_4_0 :A0_5_0 :A0_6_0 :A0_6_1 :A0_6_2 :A0_11_0 :A0_11_1 :A0_11_2 :A0_14_0"/>

    <connection from="bottom0A0" to="A0right0" fromLane="0" toLane="0" via=":A0_10_0" tl="A0" linkIndex="10" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0top0" fromLane="0" toLane="0" via=":A0_11_0" tl="A0" linkIndex="11" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0top0" fromLane="1" toLane="1" via=":A0_11_1" tl="A0" linkIndex="12" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0top0" fromLane="2" toLane="2" via=":A0_11_2" tl="A0" linkIndex="13" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_14_0" tl="A0" linkIndex="14" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_15_0" tl="A0" linkIndex="15" dir="r" state="o"/>
    <connection from="left0A0" to="A0right0" fromLane="0" toLane="0" via=":A0_16_0" tl="A0" linkIndex="16" dir="s" state="o"/>
    <connection from="left0A0" to="A0right0" fromLane="1" toLane="1" via=":A0_16_1" tl="A0" linkIndex="17" dir="s" state="o"/>
    <connection from="left0A0" to="A0right0" fromLane="2" toLane="2" via=":A0_16_2" tl="A0" linkIndex="18" dir="s" state="o"/>
    <connection from="left0A0" to="A0top0" fromLane="2" toLane="2" via=":A0_19_0" tl="A0" linkIndex="19" dir="l" state="o"/>
    <connection from="right0A0" to="A0top0" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="r" state="o"/>
    <connection from="right0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_6_1" tl="A0" linkIndex="7" dir="s" state="o"/>
    <connection from="right0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_6_2" tl="A0" linkIndex="8" dir="s" state="o"/>
    <connection from="right0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_9_0" tl="A0" linkIndex="9" dir="l" state="o"/>
    <connection from="top0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="O"/>
    <connection from="top0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_1_2" tl="A0" linkIndex="3" dir="s" state="O"/>
    <connection from="top0A0" to="A0right0" fromLane="2" toLane="2" via=":A0_4_0" tl="A0" linkIndex="4" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_4" to="A0right0" fromLane="0" toLane="2" via=":A0_20_0" dir="l" state="m"/>
    <connection from=":A0_20" to="A0right0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_5" to="A0top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_6" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_6" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_6" to="A0left0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_9" to="A0bottom0" fromLane="0" toLane="2" via=":A0_21_0" dir="l" state="m"/>
    <connection from=":A0_21" to="A0bottom0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_10" to="A0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_11" to="A0top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_11" to="A0top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0top0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_14" to="A0left0" fromLane="0" toLane="2" via=":A0_22_0" dir="l" state="m"/>
    <connection from=":A0_22" to="A0left0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_15" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_16" to="A0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_16" to="A0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_16" to="A0right0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_19" to="A0top0" fromLane="0" toLane="2" via=":A0_23_0" dir="l" state="m"/>
    <connection from=":A0_23" to="A0top0" fromLane="0" toLane="2" dir="l" state="M"/>

    <connection from=":A0_w0" to="A0top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top0A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right0A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom0A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left0A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom0_w0" to="bottom0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0bottom0" to=":bottom0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left0_w0" to="left0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0left0" to=":left0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right0_w0" to="right0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0right0" to=":right0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top0_w0" to="top0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0top0" to=":top0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
