<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane 0 is the rightmost lane. On "merge" and "taper", lane 0 is the
     acceleration lane; it ends at m3 (lane drop). Speeds in m/s. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="main_in"  from="w"  to="m1" priority="3" numLanes="2" speed="33.33" width="3.5"/>
    <edge id="merge"    from="m1" to="m2" priority="3" numLanes="3" speed="33.33" width="3.5"/>
    <edge id="taper"    from="m2" to="m3" priority="3" numLanes="3" speed="33.33" width="3.5"/>
    <edge id="main_out" from="m3" to="e"  priority="3" numLanes="2" speed="33.33" width="3.5"/>
    <edge id="ramp"     from="r0" to="m1" priority="1" numLanes="1" speed="22.22" width="3.5"
          shape="380.0,-140.0 460.0,-94.0 540.0,-50.0 600.0,-24.0 650.0,-11.0 700.0,-7.0"/>
</edges>
