<?xml version="1.0" encoding="UTF-8"?>
<!-- Straight 3-lane motorway, 2 km, for the emergency and static-obstacle studies. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="a" x="0.0"    y="0.0" type="priority"/>
    <node id="b" x="1000.0" y="0.0" type="priority"/>
    <node id="c" x="2000.0" y="0.0" type="priority"/>
</nodes>
