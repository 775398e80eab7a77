<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 05:51:15 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.x-number value="2"/>
        <grid.y-number value="1"/>
        <grid.x-length value="1500"/>
    </grid_network>

    <output>
        <output-file value="scenarios/paper4/busy_road-1-002/busy_road-1-002.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="27.78"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1500.00,0.00" origBoundary="0.00,0.00,1500.00,0.00" projParameter="!"/>

    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="27.78" length="1500.00" shape="0.00,-4.80 1500.00,-4.80"/>
        <lane id="A0B0_1" index="1" speed="27.78" length="1500.00" shape="0.00,-1.60 1500.00,-1.60"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="27.78" length="1500.00" shape="1500.00,4.80 0.00,4.80"/>
        <lane id="B0A0_1" index="1" speed="27.78" length="1500.00" shape="1500.00,1.60 0.00,1.60"/>
    </edge>

    <junction id="A0" type="dead_end" x="0.00" y="0.00" incLanes="B0A0_0 B0A0_1" intLanes="" shape="0.00,0.00 0.00,6.40 0.00,0.00"/>
    <junction id="B0" type="dead_end" x="1500.00" y="0.00" incLanes="A0B0_0 A0B0_1" intLanes="" shape="1500.00,0.00 1500.00,-6.40 1500.00,0.00"/>

</net>
