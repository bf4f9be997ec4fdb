<?xml version="1.0" encoding="UTF-8"?>
<!-- Highway on-ramp with a parallel acceleration lane (250 m) plus a 60 m taper
     and a lane drop, modelled on a typical two-lane motorway entry. x east, y north, m. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="w"  x="0.0"    y="0.0"    type="priority"/>
    <node id="m1" x="700.0"  y="0.0"    type="priority"/>
    <node id="m2" x="950.0"  y="0.0"    type="priority"/>
    <node id="m3" x="1010.0" y="0.0"    type="priority"/>
    <node id="e"  x="1700.0" y="0.0"    type="priority"/>
    <node id="r0" x="380.0"  y="-140.0" type="priority"/>
</nodes>
