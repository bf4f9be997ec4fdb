<?xml version="1.0" encoding="UTF-8"?>
<!-- Background demand "none" on the 2-lane motorway: 0 veh/h/lane, Bernoulli arrivals. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <route id="bg_hw" edges="h1 h2"/>
</routes>
