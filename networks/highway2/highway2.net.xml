<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T00:17:59.319196+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="highway2.nod.xml"/>
        <edge-files value="highway2.edg.xml"/>
    </input>

    <output>
        <output-file value="highway2.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,2000.00,0.00" origBoundary="0.00,0.00,2000.00,0.00" projParameter="!"/>

    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="33.33" length="0.10" width="3.50" shape="1000.00,-5.25 1000.00,-5.25"/>
        <lane id=":b_0_1" index="1" speed="33.33" length="0.10" width="3.50" shape="1000.00,-1.75 1000.00,-1.75"/>
    </edge>

    <edge id="h1" from="a" to="b" priority="3">
        <lane id="h1_0" index="0" speed="33.33" length="1000.00" width="3.50" shape="0.00,-5.25 1000.00,-5.25"/>
        <lane id="h1_1" index="1" speed="33.33" length="1000.00" width="3.50" shape="0.00,-1.75 1000.00,-1.75"/>
    </edge>
    <edge id="h2" from="b" to="c" priority="3">
        <lane id="h2_0" index="0" speed="33.33" length="1000.00" width="3.50" shape="1000.00,-5.25 2000.00,-5.25"/>
        <lane id="h2_1" index="1" speed="33.33" length="1000.00" width="3.50" shape="1000.00,-1.75 2000.00,-1.75"/>
    </edge>

    <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>
    <junction id="b" type="priority" x="1000.00" y="0.00" incLanes="h1_0 h1_1" intLanes=":b_0_0 :b_0_1" shape="1000.00,0.00 1000.00,-7.00 1000.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="c" type="dead_end" x="2000.00" y="0.00" incLanes="h2_0 h2_1" intLanes="" shape="2000.00,-7.00 2000.00,0.00"/>

    <connection from="h1" to="h2" fromLane="0" toLane="0" via=":b_0_0" dir="s" state="M"/>
    <connection from="h1" to="h2" fromLane="1" toLane="1" via=":b_0_1" dir="s" state="M"/>

    <connection from=":b_0" to="h2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_0" to="h2" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
