<?xml version="1.0" encoding="UTF-8"?>
<!-- merge-capacity demand (docs/kpis.md, capacity): 10 steps of 300 s; step k (0-9)
     has 1000 + 150 k veh/h on each of the 2 main lanes and 200 + 100 k veh/h on the
     ramp (vehsPerHour: evenly spaced); 90 % cars / 10 % trucks (bg_mix). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <route id="cap_main" edges="main_in merge taper main_out"/>
    <route id="cap_ramp" edges="ramp merge taper main_out"/>
    <flow id="cap_main0_0" type="bg_mix" route="cap_main" begin="0" end="300" vehsPerHour="1000" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_0" type="bg_mix" route="cap_main" begin="0" end="300" vehsPerHour="1000" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_0" type="bg_mix" route="cap_ramp" begin="0" end="300" vehsPerHour="200" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_1" type="bg_mix" route="cap_main" begin="300" end="600" vehsPerHour="1150" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_1" type="bg_mix" route="cap_main" begin="300" end="600" vehsPerHour="1150" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_1" type="bg_mix" route="cap_ramp" begin="300" end="600" vehsPerHour="300" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_2" type="bg_mix" route="cap_main" begin="600" end="900" vehsPerHour="1300" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_2" type="bg_mix" route="cap_main" begin="600" end="900" vehsPerHour="1300" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_2" type="bg_mix" route="cap_ramp" begin="600" end="900" vehsPerHour="400" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_3" type="bg_mix" route="cap_main" begin="900" end="1200" vehsPerHour="1450" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_3" type="bg_mix" route="cap_main" begin="900" end="1200" vehsPerHour="1450" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_3" type="bg_mix" route="cap_ramp" begin="900" end="1200" vehsPerHour="500" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_4" type="bg_mix" route="cap_main" begin="1200" end="1500" vehsPerHour="1600" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_4" type="bg_mix" route="cap_main" begin="1200" end="1500" vehsPerHour="1600" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_4" type="bg_mix" route="cap_ramp" begin="1200" end="1500" vehsPerHour="600" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_5" type="bg_mix" route="cap_main" begin="1500" end="1800" vehsPerHour="1750" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_5" type="bg_mix" route="cap_main" begin="1500" end="1800" vehsPerHour="1750" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_5" type="bg_mix" route="cap_ramp" begin="1500" end="1800" vehsPerHour="700" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_6" type="bg_mix" route="cap_main" begin="1800" end="2100" vehsPerHour="1900" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_6" type="bg_mix" route="cap_main" begin="1800" end="2100" vehsPerHour="1900" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_6" type="bg_mix" route="cap_ramp" begin="1800" end="2100" vehsPerHour="800" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_7" type="bg_mix" route="cap_main" begin="2100" end="2400" vehsPerHour="2050" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_7" type="bg_mix" route="cap_main" begin="2100" end="2400" vehsPerHour="2050" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_7" type="bg_mix" route="cap_ramp" begin="2100" end="2400" vehsPerHour="900" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_8" type="bg_mix" route="cap_main" begin="2400" end="2700" vehsPerHour="2200" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_8" type="bg_mix" route="cap_main" begin="2400" end="2700" vehsPerHour="2200" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_8" type="bg_mix" route="cap_ramp" begin="2400" end="2700" vehsPerHour="1000" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main0_9" type="bg_mix" route="cap_main" begin="2700" end="3000" vehsPerHour="2350" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="cap_main1_9" type="bg_mix" route="cap_main" begin="2700" end="3000" vehsPerHour="2350" departLane="1" departSpeed="max" departPos="base"/>
    <flow id="cap_ramp_9" type="bg_mix" route="cap_ramp" begin="2700" end="3000" vehsPerHour="1100" departLane="0" departSpeed="max" departPos="base"/>
</routes>
