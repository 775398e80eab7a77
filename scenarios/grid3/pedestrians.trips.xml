<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 05:43:50.986916 by randomTrips.py UNKNOWN
<configuration>
    <begin value="0"/>
    <end value="600"/>
    <min-distance value="50.0"/>
    <net-file value="/work/main/scenarios/grid3/grid3.net.xml"/>
    <pedestrians value="True"/>
    <period value="6.0"/>
    <seed value="22"/>
    <output-trip-file value="/work/main/scenarios/grid3/pedestrians.trips.xml"/>
    <prefix value="ped"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <person id="ped0" depart="0.00">
        <walk from="top0A2" to="A1B1"/>
    </person>
    <person id="ped1" depart="6.00">
        <walk from="A0B0" to="top2C2"/>
    </person>
    <person id="ped2" depart="12.00">
        <walk from="A2A1" to="A1A2"/>
    </person>
    <person id="ped3" depart="18.00">
        <walk from="C1right1" to="B1A1"/>
    </person>
    <person id="ped4" depart="24.00">
        <walk from="right0C0" to="A2top0"/>
    </person>
    <person id="ped5" depart="30.00">
        <walk from="top1B2" to="B0bottom1"/>
    </person>
    <person id="ped6" depart="36.00">
        <walk from="C1B1" to="right2C2"/>
    </person>
    <person id="ped7" depart="42.00">
        <walk from="C2B2" to="right2C2"/>
    </person>
    <person id="ped8" depart="48.00">
        <walk from="C2C1" to="A0bottom0"/>
    </person>
    <person id="ped9" depart="54.00">
        <walk from="right0C0" to="C1B1"/>
    </person>
    <person id="ped10" depart="60.00">
        <walk from="B0C0" to="A2B2"/>
    </person>
    <person id="ped11" depart="66.00">
        <walk from="left1A1" to="C0right0"/>
    </person>
    <person id="ped12" depart="72.00">
        <walk from="top0A2" to="bottom1B0"/>
    </person>
    <person id="ped13" depart="78.00">
        <walk from="top1B2" to="C0right0"/>
    </person>
    <person id="ped14" depart="84.00">
        <walk from="C2C1" to="C1C0"/>
    </person>
    <person id="ped15" depart="90.00">
        <walk from="B0A0" to="top0A2"/>
    </person>
    <person id="ped16" depart="96.00">
        <walk from="B0C0" to="bottom1B0"/>
    </person>
    <person id="ped17" depart="102.00">
        <walk from="top0A2" to="C1right1"/>
    </person>
    <person id="ped18" depart="108.00">
        <walk from="A1B1" to="left0A0"/>
    </person>
    <person id="ped19" depart="114.00">
        <walk from="C2B2" to="A2A1"/>
    </person>
    <person id="ped20" depart="120.00">
        <walk from="A0bottom0" to="C0C1"/>
    </person>
    <person id="ped21" depart="126.00">
        <walk from="A0B0" to="right2C2"/>
    </person>
    <person id="ped22" depart="132.00">
        <walk from="B1C1" to="C1right1"/>
    </person>
    <person id="ped23" depart="138.00">
        <walk from="right1C1" to="B0C0"/>
    </person>
    <person id="ped24" depart="144.00">
        <walk from="B1B0" to="C0right0"/>
    </person>
    <person id="ped25" depart="150.00">
        <walk from="B0C0" to="C1B1"/>
    </person>
    <person id="ped26" depart="156.00">
        <walk from="C0bottom2" to="B2A2"/>
    </person>
    <person id="ped27" depart="162.00">
        <walk from="C2B2" to="C0C1"/>
    </person>
    <person id="ped28" depart="168.00">
        <walk from="A1A0" to="top2C2"/>
    </person>
    <person id="ped29" depart="174.00">
        <walk from="B1B0" to="B2A2"/>
    </person>
    <person id="ped30" depart="180.00">
        <walk from="B1C1" to="right2C2"/>
    </person>
    <person id="ped31" depart="186.00">
        <walk from="top0A2" to="C0B0"/>
    </person>
    <person id="ped32" depart="192.00">
        <walk from="B1C1" to="A1A0"/>
    </person>
    <person id="ped33" depart="198.00">
        <walk from="right0C0" to="A2A1"/>
    </person>
    <person id="ped34" depart="204.00">
        <walk from="C0bottom2" to="B1A1"/>
    </person>
    <person id="ped35" depart="210.00">
        <walk from="B0bottom1" to="B1B0"/>
    </person>
    <person id="ped36" depart="216.00">
        <walk from="A2B2" to="A0B0"/>
    </person>
    <person id="ped37" depart="222.00">
        <walk from="C0C1" to="bottom2C0"/>
    </person>
    <person id="ped38" depart="228.00">
        <walk from="C1right1" to="A2B2"/>
    </person>
    <person id="ped39" depart="234.00">
        <walk from="C2C1" to="A0bottom0"/>
    </person>
    <person id="ped40" depart="240.00">
        <walk from="B1C1" to="left0A0"/>
    </person>
    <person id="ped41" depart="246.00">
        <walk from="right2C2" to="B2C2"/>
    </person>
    <person id="ped42" depart="252.00">
        <walk from="left1A1" to="B2top1"/>
    </person>
    <person id="ped43" depart="258.00">
        <walk from="C0C1" to="C1B1"/>
    </person>
    <person id="ped44" depart="264.00">
        <walk from="top2C2" to="C2top2"/>
    </person>
    <person id="ped45" depart="270.00">
        <walk from="B2C2" to="C2right2"/>
    </person>
    <person id="ped46" depart="276.00">
        <walk from="C1C2" to="B1A1"/>
    </person>
    <person id="ped47" depart="282.00">
        <walk from="bottom1B0" to="left0A0"/>
    </person>
    <person id="ped48" depart="288.00">
        <walk from="C1C0" to="top0A2"/>
    </person>
    <person id="ped49" depart="294.00">
        <walk from="A0A1" to="C0B0"/>
    </person>
    <person id="ped50" depart="300.00">
        <walk from="C1C2" to="B1A1"/>
    </person>
    <person id="ped51" depart="306.00">
        <walk from="A2A1" to="C2C1"/>
    </person>
    <person id="ped52" depart="312.00">
        <walk from="B2A2" to="B0A0"/>
    </person>
    <person id="ped53" depart="318.00">
        <walk from="A0bottom0" to="top1B2"/>
    </person>
    <person id="ped54" depart="324.00">
        <walk from="B1A1" to="A1A2"/>
    </person>
    <person id="ped55" depart="330.00">
        <walk from="A2left2" to="B0A0"/>
    </person>
    <person id="ped56" depart="336.00">
        <walk from="left2A2" to="A2A1"/>
    </person>
    <person id="ped57" depart="342.00">
        <walk from="B0B1" to="A1A0"/>
    </person>
    <person id="ped58" depart="348.00">
        <walk from="B2C2" to="A2B2"/>
    </person>
    <person id="ped59" depart="354.00">
        <walk from="B1A1" to="C2top2"/>
    </person>
    <person id="ped60" depart="360.00">
        <walk from="right2C2" to="left1A1"/>
    </person>
    <person id="ped61" depart="366.00">
        <walk from="A0B0" to="B1B2"/>
    </person>
    <person id="ped62" depart="372.00">
        <walk from="left1A1" to="A0B0"/>
    </person>
    <person id="ped63" depart="378.00">
        <walk from="A2B2" to="B2top1"/>
    </person>
    <person id="ped64" depart="384.00">
        <walk from="B1B2" to="bottom0A0"/>
    </person>
    <person id="ped65" depart="390.00">
        <walk from="C2right2" to="B2C2"/>
    </person>
    <person id="ped66" depart="396.00">
        <walk from="B0A0" to="A0left0"/>
    </person>
    <person id="ped67" depart="402.00">
        <walk from="C1right1" to="A1left1"/>
    </person>
    <person id="ped68" depart="408.00">
        <walk from="right0C0" to="C1right1"/>
    </person>
    <person id="ped69" depart="414.00">
        <walk from="A0bottom0" to="B2top1"/>
    </person>
    <person id="ped70" depart="420.00">
        <walk from="C1B1" to="A0bottom0"/>
    </person>
    <person id="ped71" depart="426.00">
        <walk from="B2top1" to="A0B0"/>
    </person>
    <person id="ped72" depart="432.00">
        <walk from="bottom0A0" to="A0A1"/>
    </person>
    <person id="ped73" depart="438.00">
        <walk from="C1C2" to="top2C2"/>
    </person>
    <person id="ped74" depart="444.00">
        <walk from="left1A1" to="A2top0"/>
    </person>
    <person id="ped75" depart="450.00">
        <walk from="C0C1" to="A1B1"/>
    </person>
    <person id="ped76" depart="456.00">
        <walk from="B1A1" to="left2A2"/>
    </person>
    <person id="ped77" depart="462.00">
        <walk from="left0A0" to="A0A1"/>
    </person>
    <person id="ped78" depart="468.00">
        <walk from="B1B2" to="C1C2"/>
    </person>
    <person id="ped79" depart="474.00">
        <walk from="A2A1" to="bottom2C0"/>
    </person>
    <person id="ped80" depart="480.00">
        <walk from="right0C0" to="C0bottom2"/>
    </person>
    <person id="ped81" depart="486.00">
        <walk from="B1B0" to="left1A1"/>
    </person>
    <person id="ped82" depart="492.00">
        <walk from="C0B0" to="A2B2"/>
    </person>
    <person id="ped83" depart="498.00">
        <walk from="B0B1" to="A1left1"/>
    </person>
    <person id="ped84" depart="504.00">
        <walk from="left1A1" to="C0B0"/>
    </person>
    <person id="ped85" depart="510.00">
        <walk from="C2C1" to="left0A0"/>
    </person>
    <person id="ped86" depart="516.00">
        <walk from="top1B2" to="A2B2"/>
    </person>
    <person id="ped87" depart="522.00">
        <walk from="B1C1" to="left2A2"/>
    </person>
    <person id="ped88" depart="528.00">
        <walk from="bottom0A0" to="B1B2"/>
    </person>
    <person id="ped89" depart="534.00">
        <walk from="C1right1" to="A2B2"/>
    </person>
    <person id="ped90" depart="540.00">
        <walk from="A1left1" to="A0bottom0"/>
    </person>
    <person id="ped91" depart="546.00">
        <walk from="B1B2" to="A2top0"/>
    </person>
    <person id="ped92" depart="552.00">
        <walk from="C0B0" to="top1B2"/>
    </person>
    <person id="ped93" depart="558.00">
        <walk from="A1left1" to="C0bottom2"/>
    </person>
    <person id="ped94" depart="564.00">
        <walk from="left2A2" to="C1B1"/>
    </person>
    <person id="ped95" depart="570.00">
        <walk from="C0C1" to="bottom0A0"/>
    </person>
    <person id="ped96" depart="576.00">
        <walk from="A0B0" to="top0A2"/>
    </person>
    <person id="ped97" depart="582.00">
        <walk from="C2B2" to="bottom2C0"/>
    </person>
    <person id="ped98" depart="588.00">
        <walk from="left0A0" to="A1A0"/>
    </person>
    <person id="ped99" depart="594.00">
        <walk from="A0left0" to="A2A1"/>
    </person>
</routes>
