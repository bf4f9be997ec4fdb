<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T23:22:27.531244+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="onramp.nod.xml"/>
        <edge-files value="onramp.edg.xml"/>
        <connection-files value="onramp.con.xml"/>
    </input>

    <output>
        <output-file value="onramp.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <report>
        <no-warnings value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-140.00,1700.00,0.00" origBoundary="0.00,-140.00,1700.00,0.00" projParameter="!"/>

    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="27.77" length="3.14" width="3.50" shape="698.50,-8.88 701.64,-8.75"/>
    </edge>
    <edge id=":m1_1" function="internal">
        <lane id=":m1_1_0" index="0" speed="33.33" length="3.14" width="3.50" shape="698.50,-5.25 701.64,-5.25"/>
        <lane id=":m1_1_1" index="1" speed="33.33" length="3.14" width="3.50" shape="698.50,-1.75 701.64,-1.75"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="33.33" length="0.10" width="3.50" shape="950.00,-8.75 950.00,-8.75"/>
        <lane id=":m2_0_1" index="1" speed="33.33" length="0.10" width="3.50" shape="950.00,-5.25 950.00,-5.25"/>
        <lane id=":m2_0_2" index="2" speed="33.33" length="0.10" width="3.50" shape="950.00,-1.75 950.00,-1.75"/>
    </edge>
    <edge id=":m3_0" function="internal">
        <lane id=":m3_0_0" index="0" speed="33.33" length="8.00" width="3.50" shape="1006.00,-5.25 1014.00,-5.25"/>
        <lane id=":m3_0_1" index="1" speed="33.33" length="8.00" width="3.50" shape="1006.00,-1.75 1014.00,-1.75"/>
    </edge>

    <edge id="main_in" from="w" to="m1" priority="3">
        <lane id="main_in_0" index="0" speed="33.33" length="698.50" width="3.50" shape="0.00,-5.25 698.50,-5.25"/>
        <lane id="main_in_1" index="1" speed="33.33" length="698.50" width="3.50" shape="0.00,-1.75 698.50,-1.75"/>
    </edge>
    <edge id="main_out" from="m3" to="e" priority="3">
        <lane id="main_out_0" index="0" speed="33.33" length="686.00" width="3.50" shape="1014.00,-5.25 1700.00,-5.25"/>
        <lane id="main_out_1" index="1" speed="33.33" length="686.00" width="3.50" shape="1014.00,-1.75 1700.00,-1.75"/>
    </edge>
    <edge id="merge" from="m1" to="m2" priority="3">
        <lane id="merge_0" index="0" speed="33.33" length="248.36" width="3.50" acceleration="1" shape="701.64,-8.75 950.00,-8.75"/>
        <lane id="merge_1" index="1" speed="33.33" length="248.36" width="3.50" shape="701.64,-5.25 950.00,-5.25"/>
        <lane id="merge_2" index="2" speed="33.33" length="248.36" width="3.50" shape="701.64,-1.75 950.00,-1.75"/>
    </edge>
    <edge id="ramp" from="r0" to="m1" priority="1" shape="380.00,-140.00 460.00,-94.00 540.00,-50.00 600.00,-24.00 650.00,-11.00 700.00,-7.00">
        <lane id="ramp_0" index="0" speed="22.22" length="348.38" width="3.50" shape="380.87,-141.52 460.86,-95.53 540.77,-51.57 600.57,-25.66 650.29,-12.73 698.50,-8.88"/>
    </edge>
    <edge id="taper" from="m2" to="m3" priority="3">
        <lane id="taper_0" index="0" speed="33.33" length="56.00" width="3.50" shape="950.00,-8.75 1006.00,-8.75"/>
        <lane id="taper_1" index="1" speed="33.33" length="56.00" width="3.50" shape="950.00,-5.25 1006.00,-5.25"/>
        <lane id="taper_2" index="2" speed="33.33" length="56.00" width="3.50" shape="950.00,-1.75 1006.00,-1.75"/>
    </edge>

    <junction id="e" type="dead_end" x="1700.00" y="0.00" incLanes="main_out_0 main_out_1" intLanes="" shape="1700.00,-7.00 1700.00,0.00"/>
    <junction id="m1" type="priority" x="700.00" y="0.00" incLanes="ramp_0 main_in_0 main_in_1" intLanes=":m1_0_0 :m1_1_0 :m1_1_1" shape="701.64,0.00 701.64,-10.50 698.64,-10.62 698.37,-7.13 698.50,-7.00 698.50,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="950.00" y="0.00" incLanes="merge_0 merge_1 merge_2" intLanes=":m2_0_0 :m2_0_1 :m2_0_2" shape="950.00,0.00 950.00,-10.50 950.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="m3" type="priority" x="1010.00" y="0.00" incLanes="taper_0 taper_1 taper_2" intLanes=":m3_0_0 :m3_0_1" shape="1014.00,0.00 1014.00,-7.00 1010.96,-7.91 1009.04,-9.59 1007.81,-10.24 1006.00,-10.50 1006.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r0" type="dead_end" x="380.00" y="-140.00" incLanes="" intLanes="" shape="380.00,-140.00 381.74,-143.03"/>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>

    <connection from="main_in" to="merge" fromLane="0" toLane="1" via=":m1_1_0" dir="s" state="M"/>
    <connection from="main_in" to="merge" fromLane="1" toLane="2" via=":m1_1_1" dir="s" state="M"/>
    <connection from="merge" to="taper" fromLane="0" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="merge" to="taper" fromLane="1" toLane="1" via=":m2_0_1" dir="s" state="M"/>
    <connection from="merge" to="taper" fromLane="2" toLane="2" via=":m2_0_2" dir="s" state="M"/>
    <connection from="ramp" to="merge" fromLane="0" toLane="0" via=":m1_0_0" dir="s" state="M"/>
    <connection from="taper" to="main_out" fromLane="1" toLane="0" via=":m3_0_0" dir="s" state="M"/>
    <connection from="taper" to="main_out" fromLane="2" toLane="1" via=":m3_0_1" dir="s" state="M"/>

    <connection from=":m1_0" to="merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_1" to="merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m1_1" to="merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m2_0" to="taper" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="taper" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_0" to="taper" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m3_0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m3_0" to="main_out" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
