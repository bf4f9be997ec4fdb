<?xml version="1.0" encoding="UTF-8"?>
<!-- Vehicle types, background.drivers = "calibrated" (docs/realism.md): the vType ids of
     vtypes.add.xml, the background cars and trucks calibrated against the exiD merges
     (Li et al., arXiv 2303.11531) by studies/calibration.toml and calibration-fine.toml
     (cars: lcStrategic 0.3, lcLookaheadLeft 1.0, accel 1.5; trucks: lcStrategic 0.5,
     lcLookaheadLeft 1.0; docs/realism.md has the numbers). LC2013 with SUMO's simple
     continuous lane change (the run adds lanechange.duration) at a lateral speed of
     maxSpeedLat; the ego's and the connected cars' types are those of vtypes.add.xml. -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <vType id="bg_car" vClass="passenger" length="4.6" width="1.8" minGap="2.5" accel="1.5"
           decel="4.5" emergencyDecel="9.0" sigma="0.5" tau="1.2" maxSpeed="38.0"
           speedFactor="normc(1.0,0.1,0.8,1.2)" laneChangeModel="LC2013" maxSpeedLat="1.0"
           lcStrategic="0.3" lcLookaheadLeft="1.0" lcCooperative="1.0" lcSpeedGain="1.0"
           lcAssertive="1.0" color="0.7,0.7,0.7"/>
    <vType id="bg_truck" vClass="truck" length="16.5" width="2.55" minGap="3.0" accel="1.1"
           decel="4.0" emergencyDecel="7.0" sigma="0.5" tau="1.5" maxSpeed="25.0"
           speedFactor="normc(1.0,0.05,0.9,1.1)" laneChangeModel="LC2013" maxSpeedLat="0.8"
           lcStrategic="0.5" lcLookaheadLeft="1.0" lcAssertive="1.0" color="0.45,0.45,0.55"/>
    <vTypeDistribution id="bg_mix">
        <vType id="bg_mix_car" vClass="passenger" length="4.6" width="1.8" minGap="2.5"
               accel="1.5" decel="4.5" emergencyDecel="9.0" sigma="0.5" tau="1.2"
               maxSpeed="38.0" speedFactor="normc(1.0,0.1,0.8,1.2)" probability="0.9"
               laneChangeModel="LC2013" maxSpeedLat="1.0" lcStrategic="0.3"
               lcLookaheadLeft="1.0" lcCooperative="1.0" lcSpeedGain="1.0" lcAssertive="1.0"
               color="0.7,0.7,0.7"/>
        <vType id="bg_mix_truck" vClass="truck" length="16.5" width="2.55" minGap="3.0"
               accel="1.1" decel="4.0" emergencyDecel="7.0" sigma="0.5" tau="1.5"
               maxSpeed="25.0" speedFactor="normc(1.0,0.05,0.9,1.1)" probability="0.1"
               laneChangeModel="LC2013" maxSpeedLat="0.8" lcStrategic="0.5"
               lcLookaheadLeft="1.0" lcAssertive="1.0" color="0.45,0.45,0.55"/>
    </vTypeDistribution>
    <vType id="steady_car" vClass="passenger" length="4.6" width="1.8" minGap="2.5" accel="2.6"
           decel="4.5" emergencyDecel="9.0" sigma="0.0" tau="1.0" maxSpeed="38.0"
           lcStrategic="-1" lcCooperative="0" lcSpeedGain="0" lcKeepRight="0"
           color="0.9,0.8,0.2"/>
    <vType id="ego_car" vClass="passenger" length="4.8" width="1.8" minGap="2.0" accel="3.5"
           decel="8.0" emergencyDecel="9.0" sigma="0.0" maxSpeed="40.0" color="1,0,0"/>
    <vType id="connected_car" vClass="passenger" length="4.8" width="1.8" minGap="2.0"
           accel="3.5" decel="8.0" emergencyDecel="9.0" sigma="0.0" tau="0.5" maxSpeed="40.0"
           color="0,0.4,1"/>
</additional>
