<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 05:51:15.374963 by randomTrips.py UNKNOWN
<configuration>
    <begin value="0"/>
    <end value="400"/>
    <min-distance value="50.0"/>
    <net-file value="scenarios/paper4/green_crossing-1-001/green_crossing-1-001.net.xml"/>
    <pedestrians value="True"/>
    <period value="4.0"/>
    <seed value="1002"/>
    <output-trip-file value="scenarios/paper4/green_crossing-1-001/pedestrians.trips.xml"/>
    <prefix value="ped"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <person id="ped0" depart="0.00">
        <walk from="bottom0A0" to="A0top0"/>
    </person>
    <person id="ped1" depart="4.00">
        <walk from="A0top0" to="left0A0"/>
    </person>
    <person id="ped2" depart="8.00">
        <walk from="bottom0A0" to="left0A0"/>
    </person>
    <person id="ped3" depart="12.00">
        <walk from="A0left0" to="right0A0"/>
    </person>
    <person id="ped4" depart="16.00">
        <walk from="A0top0" to="bottom0A0"/>
    </person>
    <person id="ped5" depart="20.00">
        <walk from="left0A0" to="right0A0"/>
    </person>
    <person id="ped6" depart="24.00">
        <walk from="left0A0" to="top0A0"/>
    </person>
    <person id="ped7" depart="28.00">
        <walk from="A0right0" to="top0A0"/>
    </person>
    <person id="ped8" depart="32.00">
        <walk from="right0A0" to="bottom0A0"/>
    </person>
    <person id="ped9" depart="36.00">
        <walk from="bottom0A0" to="top0A0"/>
    </person>
    <person id="ped10" depart="40.00">
        <walk from="right0A0" to="A0bottom0"/>
    </person>
    <person id="ped11" depart="44.00">
        <walk from="A0top0" to="top0A0"/>
    </person>
    <person id="ped12" depart="48.00">
        <walk from="bottom0A0" to="A0left0"/>
    </person>
    <person id="ped13" depart="52.00">
        <walk from="A0top0" to="top0A0"/>
    </person>
    <person id="ped14" depart="56.00">
        <walk from="A0bottom0" to="right0A0"/>
    </person>
    <person id="ped15" depart="60.00">
        <walk from="bottom0A0" to="right0A0"/>
    </person>
    <person id="ped16" depart="64.00">
        <walk from="top0A0" to="A0bottom0"/>
    </person>
    <person id="ped17" depart="68.00">
        <walk from="A0top0" to="right0A0"/>
    </person>
    <person id="ped18" depart="72.00">
        <walk from="top0A0" to="A0bottom0"/>
    </person>
    <person id="ped19" depart="76.00">
        <walk from="right0A0" to="A0bottom0"/>
    </person>
    <person id="ped20" depart="80.00">
        <walk from="right0A0" to="A0left0"/>
    </person>
    <person id="ped21" depart="84.00">
        <walk from="top0A0" to="left0A0"/>
    </person>
    <person id="ped22" depart="88.00">
        <walk from="top0A0" to="A0top0"/>
    </person>
    <person id="ped23" depart="92.00">
        <walk from="top0A0" to="A0bottom0"/>
    </person>
    <person id="ped24" depart="96.00">
        <walk from="A0right0" to="top0A0"/>
    </person>
    <person id="ped25" depart="100.00">
        <walk from="A0top0" to="left0A0"/>
    </person>
    <person id="ped26" depart="104.00">
        <walk from="left0A0" to="right0A0"/>
    </person>
    <person id="ped27" depart="108.00">
        <walk from="A0bottom0" to="bottom0A0"/>
    </person>
    <person id="ped28" depart="112.00">
        <walk from="bottom0A0" to="A0bottom0"/>
    </person>
    <person id="ped29" depart="116.00">
        <walk from="bottom0A0" to="A0right0"/>
    </person>
    <person id="ped30" depart="120.00">
        <walk from="A0bottom0" to="bottom0A0"/>
    </person>
    <person id="ped31" depart="124.00">
        <walk from="right0A0" to="top0A0"/>
    </person>
    <person id="ped32" depart="128.00">
        <walk from="left0A0" to="A0right0"/>
    </person>
    <person id="ped33" depart="132.00">
        <walk from="right0A0" to="left0A0"/>
    </person>
    <person id="ped34" depart="136.00">
        <walk from="left0A0" to="right0A0"/>
    </person>
    <person id="ped35" depart="140.00">
        <walk from="right0A0" to="top0A0"/>
    </person>
    <person id="ped36" depart="144.00">
        <walk from="A0top0" to="top0A0"/>
    </person>
    <person id="ped37" depart="148.00">
        <walk from="A0bottom0" to="left0A0"/>
    </person>
    <person id="ped38" depart="152.00">
        <walk from="left0A0" to="A0right0"/>
    </person>
    <person id="ped39" depart="156.00">
        <walk from="bottom0A0" to="A0top0"/>
    </person>
    <person id="ped40" depart="160.00">
        <walk from="right0A0" to="bottom0A0"/>
    </person>
    <person id="ped41" depart="164.00">
        <walk from="left0A0" to="right0A0"/>
    </person>
    <person id="ped42" depart="168.00">
        <walk from="top0A0" to="right0A0"/>
    </person>
    <person id="ped43" depart="172.00">
        <walk from="right0A0" to="A0left0"/>
    </person>
    <person id="ped44" depart="176.00">
        <walk from="A0left0" to="bottom0A0"/>
    </person>
    <person id="ped45" depart="180.00">
        <walk from="right0A0" to="A0top0"/>
    </person>
    <person id="ped46" depart="184.00">
        <walk from="left0A0" to="A0right0"/>
    </person>
    <person id="ped47" depart="188.00">
        <walk from="A0left0" to="bottom0A0"/>
    </person>
    <person id="ped48" depart="192.00">
        <walk from="A0bottom0" to="top0A0"/>
    </person>
    <person id="ped49" depart="196.00">
        <walk from="A0left0" to="right0A0"/>
    </person>
    <person id="ped50" depart="200.00">
        <walk from="A0top0" to="bottom0A0"/>
    </person>
    <person id="ped51" depart="204.00">
        <walk from="A0bottom0" to="left0A0"/>
    </person>
    <person id="ped52" depart="208.00">
        <walk from="A0right0" to="left0A0"/>
    </person>
    <person id="ped53" depart="212.00">
        <walk from="right0A0" to="top0A0"/>
    </person>
    <person id="ped54" depart="216.00">
        <walk from="A0left0" to="bottom0A0"/>
    </person>
    <person id="ped55" depart="220.00">
        <walk from="top0A0" to="A0bottom0"/>
    </person>
    <person id="ped56" depart="224.00">
        <walk from="A0left0" to="bottom0A0"/>
    </person>
    <person id="ped57" depart="228.00">
        <walk from="right0A0" to="A0right0"/>
    </person>
    <person id="ped58" depart="232.00">
        <walk from="A0right0" to="left0A0"/>
    </person>
    <person id="ped59" depart="236.00">
        <walk from="bottom0A0" to="left0A0"/>
    </person>
    <person id="ped60" depart="240.00">
        <walk from="top0A0" to="A0right0"/>
    </person>
    <person id="ped61" depart="244.00">
        <walk from="left0A0" to="A0right0"/>
    </person>
    <person id="ped62" depart="248.00">
        <walk from="left0A0" to="top0A0"/>
    </person>
    <person id="ped63" depart="252.00">
        <walk from="A0left0" to="bottom0A0"/>
    </person>
    <person id="ped64" depart="256.00">
        <walk from="top0A0" to="A0left0"/>
    </person>
    <person id="ped65" depart="260.00">
        <walk from="bottom0A0" to="A0top0"/>
    </person>
    <person id="ped66" depart="264.00">
        <walk from="A0bottom0" to="bottom0A0"/>
    </person>
    <person id="ped67" depart="268.00">
        <walk from="A0bottom0" to="top0A0"/>
    </person>
    <person id="ped68" depart="272.00">
        <walk from="A0right0" to="right0A0"/>
    </person>
    <person id="ped69" depart="276.00">
        <walk from="bottom0A0" to="top0A0"/>
    </person>
    <person id="ped70" depart="280.00">
        <walk from="A0left0" to="top0A0"/>
    </person>
    <person id="ped71" depart="284.00">
        <walk from="right0A0" to="top0A0"/>
    </person>
    <person id="ped72" depart="288.00">
        <walk from="bottom0A0" to="A0right0"/>
    </person>
    <person id="ped73" depart="292.00">
        <walk from="A0bottom0" to="left0A0"/>
    </person>
    <person id="ped74" depart="296.00">
        <walk from="A0bottom0" to="left0A0"/>
    </person>
    <person id="ped75" depart="300.00">
        <walk from="left0A0" to="A0left0"/>
    </person>
    <person id="ped76" depart="304.00">
        <walk from="top0A0" to="left0A0"/>
    </person>
    <person id="ped77" depart="308.00">
        <walk from="A0bottom0" to="bottom0A0"/>
    </person>
    <person id="ped78" depart="312.00">
        <walk from="right0A0" to="A0bottom0"/>
    </person>
    <person id="ped79" depart="316.00">
        <walk from="right0A0" to="left0A0"/>
    </person>
    <person id="ped80" depart="320.00">
        <walk from="A0top0" to="right0A0"/>
    </person>
    <person id="ped81" depart="324.00">
        <walk from="bottom0A0" to="top0A0"/>
    </person>
    <person id="ped82" depart="328.00">
        <walk from="A0top0" to="bottom0A0"/>
    </person>
    <person id="ped83" depart="332.00">
        <walk from="bottom0A0" to="A0right0"/>
    </person>
    <person id="ped84" depart="336.00">
        <walk from="left0A0" to="A0right0"/>
    </person>
    <person id="ped85" depart="340.00">
        <walk from="bottom0A0" to="A0top0"/>
    </person>
    <person id="ped86" depart="344.00">
        <walk from="top0A0" to="bottom0A0"/>
    </person>
    <person id="ped87" depart="348.00">
        <walk from="right0A0" to="left0A0"/>
    </person>
    <person id="ped88" depart="352.00">
        <walk from="right0A0" to="bottom0A0"/>
    </person>
    <person id="ped89" depart="356.00">
        <walk from="bottom0A0" to="left0A0"/>
    </person>
    <person id="ped90" depart="360.00">
        <walk from="A0right0" to="right0A0"/>
    </person>
    <person id="ped91" depart="364.00">
        <walk from="top0A0" to="A0bottom0"/>
    </person>
    <person id="ped92" depart="368.00">
        <walk from="A0bottom0" to="left0A0"/>
    </person>
    <person id="ped93" depart="372.00">
        <walk from="top0A0" to="A0right0"/>
    </person>
    <person id="ped94" depart="376.00">
        <walk from="bottom0A0" to="left0A0"/>
    </person>
    <person id="ped95" depart="380.00">
        <walk from="left0A0" to="right0A0"/>
    </person>
    <person id="ped96" depart="384.00">
        <walk from="top0A0" to="A0right0"/>
    </person>
    <person id="ped97" depart="388.00">
        <walk from="A0bottom0" to="top0A0"/>
    </person>
    <person id="ped98" depart="392.00">
        <walk from="top0A0" to="A0top0"/>
    </person>
    <person id="ped99" depart="396.00">
        <walk from="top0A0" to="A0top0"/>
    </person>
</routes>
