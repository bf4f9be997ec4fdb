<?xml version="1.0" encoding="UTF-8"?>
<!-- Two edges of 2 lanes (lane 0 rightmost), 3.5 m wide, 33.33 m/s. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="h1" from="a" to="b" priority="3" numLanes="2" speed="33.33" width="3.5"/>
    <edge id="h2" from="b" to="c" priority="3" numLanes="2" speed="33.33" width="3.5"/>
</edges>
