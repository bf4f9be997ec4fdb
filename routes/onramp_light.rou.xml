<?xml version="1.0" encoding="UTF-8"?>
<!-- Background demand "light": 500 veh/h/lane on the two main lanes, 150 veh/h on the
     ramp; Bernoulli arrivals (SUMO's seed), 90 % cars / 10 % trucks (routes/vtypes.add.xml). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <route id="bg_main" edges="main_in merge taper main_out"/>
    <route id="bg_ramp" edges="ramp merge taper main_out"/>
    <flow id="bg_main" type="bg_mix" route="bg_main" begin="0" end="86400" probability="0.277778"
          departLane="random" departSpeed="desired" departPos="base"/>
    <flow id="bg_ramp" type="bg_mix" route="bg_ramp" begin="0" end="86400" probability="0.041667"
          departLane="0" departSpeed="desired" departPos="base"/>
</routes>
