<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 05:51:15 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="scenarios/paper4/red_to_green-1-003/red_to_green-1-003.net.xml"/>
    </input>

    <output>
        <output-file value="scenarios/paper4/red_to_green-1-003/red_to_green-1-003.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,362.00,362.00" origBoundary="0.00,0.00,362.00,362.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="176.20,191.40 175.85,188.95 174.80,187.20 174.60,187.08"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="176.20,191.40 176.20,170.60"/>
        <lane id=":A0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="179.40,191.40 179.40,170.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="179.40,191.40 180.11,186.44"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="174.60,187.08 173.05,186.15 170.60,185.80"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="180.11,186.44 180.15,186.15 182.40,182.40 186.15,180.15 191.40,179.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="191.40,185.80 188.95,186.15 187.20,187.20 187.08,187.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="191.40,185.80 170.60,185.80"/>
        <lane id=":A0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="191.40,182.60 170.60,182.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="191.40,182.60 186.44,181.89"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="187.08,187.40 186.15,188.95 185.80,191.40"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="186.44,181.89 186.15,181.85 182.40,179.60 180.15,175.85 179.40,170.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="185.80,170.60 186.15,173.05 187.20,174.80 187.40,174.92"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="185.80,170.60 185.80,191.40"/>
        <lane id=":A0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="182.60,170.60 182.60,191.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="182.60,170.60 181.89,175.56"/>
    </edge>
    <edge id=":A0_20" function="internal">
        <lane id=":A0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="187.40,174.92 188.95,175.85 191.40,176.20"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="181.89,175.56 181.85,175.85 179.60,179.60 175.85,181.85 170.60,182.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="170.60,176.20 173.05,175.85 174.80,174.80 174.92,174.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="170.60,176.20 191.40,176.20"/>
        <lane id=":A0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="170.60,179.40 191.40,179.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="170.60,179.40 175.56,180.11"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="174.92,174.60 175.85,173.05 176.20,170.60"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="175.56,180.11 175.85,180.15 179.60,182.40 181.85,186.15 182.60,191.40"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0top0 top0A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="187.40,189.40 174.60,189.40"/>
    </edge>
    <edge id=":A0_c1" function="crossing" crossingEdges="A0right0 right0A0">
        <lane id=":A0_c1_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="189.40,174.60 189.40,187.40"/>
    </edge>
    <edge id=":A0_c2" function="crossing" crossingEdges="A0bottom0 bottom0A0">
        <lane id=":A0_c2_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="174.60,172.60 187.40,172.60"/>
    </edge>
    <edge id=":A0_c3" function="crossing" crossingEdges="A0left0 left0A0">
        <lane id=":A0_c3_0" index="0" allow="pedestrian" speed="1.00" length="12.80" width="4.00" shape="172.60,187.40 172.60,174.60"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="170.60,187.40 170.60,189.40 172.60,191.40 174.60,191.40 174.49,190.18 174.16,189.18 173.60,188.40 172.82,187.84 171.82,187.51"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="187.40,191.40 189.40,191.40 191.40,189.40 191.40,187.40 190.18,187.51 189.18,187.84 188.40,188.40 187.84,189.18 187.51,190.18"/>
    </edge>
    <edge id=":A0_w2" function="walkingarea">
        <lane id=":A0_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="191.40,174.60 191.40,172.60 189.40,170.60 187.40,170.60 187.51,171.82 187.84,172.82 188.40,173.60 189.18,174.16 190.18,174.49"/>
    </edge>
    <edge id=":A0_w3" function="walkingarea">
        <lane id=":A0_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="174.60,170.60 172.60,170.60 170.60,172.60 170.60,174.60 171.82,174.49 172.82,174.16 173.60,173.60 174.16,172.82 174.49,171.82"/>
    </edge>

    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" allow="pedestrian" speed="13.89" length="170.60" width="2.00" shape="173.60,170.60 173.60,0.00"/>
        <lane id="A0bottom0_1" index="1" disallow="pedestrian" speed="13.89" length="170.60" shape="176.20,170.60 176.20,0.00"/>
        <lane id="A0bottom0_2" index="2" disallow="pedestrian" speed="13.89" length="170.60" shape="179.40,170.60 179.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" allow="pedestrian" speed="13.89" length="170.60" width="2.00" shape="170.60,188.40 0.00,188.40"/>
        <lane id="A0left0_1" index="1" disallow="pedestrian" speed="13.89" length="170.60" shape="170.60,185.80 0.00,185.80"/>
        <lane id="A0left0_2" index="2" disallow="pedestrian" speed="13.89" length="170.60" shape="170.60,182.60 0.00,182.60"/>
    </edge>
    <edge id="A0right0" from="A0" to="right0" priority="-1">
        <lane id="A0right0_0" index="0" allow="pedestrian" speed="13.89" length="170.60" width="2.00" shape="191.40,173.60 362.00,173.60"/>
        <lane id="A0right0_1" index="1" disallow="pedestrian" speed="13.89" length="170.60" shape="191.40,176.20 362.00,176.20"/>
        <lane id="A0right0_2" index="2" disallow="pedestrian" speed="13.89" length="170.60" shape="191.40,179.40 362.00,179.40"/>
    </edge>
    <edge id="A0top0" from="A0" to="top0" priority="-1">
        <lane id="A0top0_0" index="0" allow="pedestrian" speed="13.89" length="170.60" width="2.00" shape="188.40,191.40 188.40,362.00"/>
        <lane id="A0top0_1" index="1" disallow="pedestrian" speed="13.89" length="170.60" shape="185.80,191.40 185.80,362.00"/>
        <lane id="A0top0_2" index="2" disallow="pedestrian" speed="13.89" length="170.60" shape="182.60,191.40 182.60,362.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" allow="pedestrian" speed="13.89" length="170.60" width="2.00" shape="188.40,0.00 188.40,170.60"/>
        <lane id="bottom0A0_1" index="1" disallow="pedestrian" speed="13.89" length="170.60" shape="185.80,0.00 185.80,170.60"/>
        <lane id="bottom0A0_2" index="2" disallow="pedestrian" speed="13.89" length="170.60" shape="182.60,0.00 182.60,170.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" allow="pedestrian" speed="13.89" length="170.60" width="2.00" shape="0.00,173.60 170.60,173.60"/>
        <lane id="left0A0_1" index="1" disallow="pedestrian" speed="13.89" length="170.60" shape="0.00,176.20 170.60,176.20"/>
        <lane id="left0A0_2" index="2" disallow="pedestrian" speed="13.89" length="170.60" shape="0.00,179.40 170.60,179.40"/>
    </edge>
    <edge id="right0A0" from="right0" to="A0" priority="-1">
        <lane id="right0A0_0" index="0" allow="pedestrian" speed="13.89" length="170.60" width="2.00" shape="362.00,188.40 191.40,188.40"/>
        <lane id="right0A0_1" index="1" disallow="pedestrian" speed="13.89" length="170.60" shape="362.00,185.80 191.40,185.80"/>
        <lane id="right0A0_2" index="2" disallow="pedestrian" speed="13.89" length="170.60" shape="362.00,182.60 191.40,182.60"/>
    </edge>
    <edge id="top0A0" from="top0" to="A0" priority="-1">
        <lane id="top0A0_0" index="0" allow="pedestrian" speed="13.89" length="170.60" width="2.00" shape="173.60,362.00 173.60,191.40"/>
        <lane id="top0A0_1" index="1" disallow="pedestrian" speed="13.89" length="170.60" shape="176.20,362.00 176.20,191.40"/>
        <lane id="top0A0_2" index="2" disallow="pedestrian" speed="13.89" length="170.60" shape="179.40,362.00 179.40,191.40"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="181.00" y="181.00" incLanes="top0A0_0 top0A0_1 top0A0_2 right0A0_0 right0A0_1 right0A0_2 bottom0A0_0 bottom0A0_1 bottom0A0_2 left0A0_0 left0A0_1 left0A0_2 :A0_w1_0 :A0_w2_0 :A0_w3_0 :A0_w0_0" intLanes=":A0_16_0 :A0_1_0 :A0_1_1 :A0_17_0 :A0_18_0 :A0_5_0 :A0_5_1 :A0_19_0 :A0_20_0 :A0_9_0 :A0_9_1 :A0_21_0 :A0_22_0 :A0_13_0 :A0_13_1 :A0_23_0 :A0_c0_0 :A0_c1_0 :A0_c2_0 :A0_c3_0" shape="172.60,191.40 189.40,191.40 189.62,190.29 189.90,189.90 190.29,189.62 190.79,189.46 191.40,189.40 191.40,172.60 190.29,172.38 189.90,172.10 189.62,171.71 189.46,171.21 189.40,170.60 172.60,170.60 172.38,171.71 172.10,172.10 171.71,172.38 171.21,172.54 170.60,172.60 170.60,189.40 171.71,189.62 172.10,189.90 172.38,190.29 172.54,190.79">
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
    <junction id="bottom0" type="dead_end" x="181.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1 A0bottom0_2" intLanes="" shape="181.00,0.00 172.60,0.00 181.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="181.00" incLanes="A0left0_0 A0left0_1 A0left0_2" intLanes="" shape="0.00,181.00 0.00,189.40 0.00,181.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="362.00" y="181.00" incLanes="A0right0_0 A0right0_1 A0right0_2" intLanes="" shape="362.00,181.00 362.00,172.60 362.00,181.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="181.00" y="362.00" incLanes="A0top0_0 A0top0_1 A0top0_2" intLanes="" shape="181.00,362.00 189.40,362.00 181.00,362.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="174.60" y="187.08" incLanes=":A0_0_0" intLanes=":A0_5_0 :A0_5_1 :A0_11_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A0_17_0" type="internal" x="180.11" y="186.44" incLanes=":A0_3_0 bottom0A0_1 bottom0A0_2" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_18_0" type="internal" x="187.08" y="187.40" incLanes=":A0_4_0" intLanes=":A0_9_0 :A0_9_1 :A0_15_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_19_0" type="internal" x="186.44" y="181.89" incLanes=":A0_7_0 left0A0_1 left0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_9_0 :A0_9_1 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_20_0" type="internal" x="187.40" y="174.92" incLanes=":A0_8_0" intLanes=":A0_3_0 :A0_13_0 :A0_13_1 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_21_0" type="internal" x="181.89" y="175.56" incLanes=":A0_11_0 top0A0_1 top0A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_22_0" type="internal" x="174.92" y="174.60" incLanes=":A0_12_0" intLanes=":A0_1_0 :A0_1_1 :A0_7_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_23_0" type="internal" x="175.56" y="180.11" incLanes=":A0_15_0 right0A0_1 right0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_9_0 :A0_9_1 :A0_11_0 :A0_c0_0 :A0_c3_0"/>

    <connection from="bottom0A0" to="A0right0" fromLane="1" toLane="1" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom0A0" to="A0top0" fromLane="1" toLane="1" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0top0" fromLane="2" toLane="2" via=":A0_9_1" tl="A0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="o"/>
    <connection from="left0A0" to="A0right0" fromLane="1" toLane="1" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="left0A0" to="A0right0" fromLane="2" toLane="2" via=":A0_13_1" tl="A0" linkIndex="14" dir="s" state="o"/>
    <connection from="left0A0" to="A0top0" fromLane="2" toLane="2" via=":A0_15_0" tl="A0" linkIndex="15" dir="l" state="o"/>
    <connection from="right0A0" to="A0top0" fromLane="1" toLane="1" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_5_1" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_7_0" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="o"/>
    <connection from="top0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="o"/>
    <connection from="top0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="o"/>
    <connection from="top0A0" to="A0right0" fromLane="2" toLane="2" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="1" via=":A0_16_0" dir="r" state="m"/>
    <connection from=":A0_16" to="A0left0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_3" to="A0right0" fromLane="0" toLane="2" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0right0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_4" to="A0top0" fromLane="0" toLane="1" via=":A0_18_0" dir="r" state="m"/>
    <connection from=":A0_18" to="A0top0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="2" via=":A0_19_0" dir="l" state="m"/>
    <connection from=":A0_19" to="A0bottom0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_8" to="A0right0" fromLane="0" toLane="1" via=":A0_20_0" dir="r" state="m"/>
    <connection from=":A0_20" to="A0right0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_9" to="A0top0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_9" to="A0top0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="2" via=":A0_21_0" dir="l" state="m"/>
    <connection from=":A0_21" to="A0left0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="1" via=":A0_22_0" dir="r" state="m"/>
    <connection from=":A0_22" to="A0bottom0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_13" to="A0right0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_13" to="A0right0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_15" to="A0top0" fromLane="0" toLane="2" via=":A0_23_0" dir="l" state="m"/>
    <connection from=":A0_23" to="A0top0" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c1" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c2" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c3" to=":A0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to=":A0_c3" fromLane="0" toLane="0" tl="A0" linkIndex="19" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top0A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" tl="A0" linkIndex="16" dir="s" state="M"/>
    <connection from=":A0_w1" to="A0top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w2" to=":A0_c1" fromLane="0" toLane="0" tl="A0" linkIndex="17" dir="s" state="M"/>
    <connection from=":A0_w2" to="A0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom0A0" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w3" to=":A0_c2" fromLane="0" toLane="0" tl="A0" linkIndex="18" dir="s" state="M"/>
    <connection from=":A0_w3" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left0A0" to=":A0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
