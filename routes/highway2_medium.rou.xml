<?xml version="1.0" encoding="UTF-8"?>
<!-- Background demand "medium" on the 2-lane motorway: 1000 veh/h/lane, Bernoulli arrivals. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <route id="bg_hw" edges="h1 h2"/>
    <flow id="bg_hw" type="bg_mix" route="bg_hw" begin="0" end="86400" probability="0.555556"
          departLane="random" departSpeed="desired" departPos="base"/>
</routes>
