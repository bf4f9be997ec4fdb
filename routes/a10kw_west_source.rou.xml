<?xml version="1.0" encoding="UTF-8"?>
<!-- The SUMO game's own A10KW demand (eclipse-sumo wheel, tools/game/A10KW: the
     osm.passenger*, osm.truck* route files, 1800 s), cut to a10kw_west.net.xml with
     SUMO's tools/route/cutRoutes.py:
       cutRoutes.py a10kw_west.net.xml osm.passenger.rou.xml osm.passenger_mw.rou.xml
         osm.passenger_mwb.rou.xml osm.truck.rou.xml osm.truck_mw.rou.xml
         osm.truck_mwb.rou.xml with the options orig-net=osm.net.xml and min-length=1
     Departure times are extrapolated to the cut's border. Licences: networks/a10kw_west/README.md -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="truck_mw_truck" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="truck" sigma="0.8"/>
    <vType id="truck_mwb_truck" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="truck" sigma="0.8"/>
    <vType id="truck_truck" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="truck" sigma="0.8"/>
    <vType id="veh_mw_passenger" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" sigma="0.8"/>
    <vType id="veh_mwb_passenger" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" sigma="0.8"/>
    <vType id="veh_passenger" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" sigma="0.8"/>
    <vehicle id="veh_mw2" type="veh_mw_passenger" depart="1.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh2" type="veh_passenger" depart="2.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw3" type="veh_mw_passenger" depart="2.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw6" type="veh_mw_passenger" depart="4.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh5" type="veh_passenger" depart="5.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw9" type="veh_mw_passenger" depart="6.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh7" type="veh_passenger" depart="7.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw10" type="veh_mw_passenger" depart="7.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw11" type="veh_mw_passenger" depart="7.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw2" type="truck_mw_truck" depart="8.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw16" type="veh_mw_passenger" depart="11.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw3" type="truck_mw_truck" depart="12.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw18" type="veh_mw_passenger" depart="12.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw19" type="veh_mw_passenger" depart="13.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw20" type="veh_mw_passenger" depart="14.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh15" type="veh_passenger" depart="15.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh16" type="veh_passenger" depart="16.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw23" type="veh_mw_passenger" depart="16.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh18" type="veh_passenger" depart="18.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw26" type="veh_mw_passenger" depart="18.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw27" type="veh_mw_passenger" depart="18.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh19" type="veh_passenger" depart="19.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck2" type="truck_truck" depart="20.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw29" type="veh_mw_passenger" depart="20.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw30" type="veh_mw_passenger" depart="21.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw31" type="veh_mw_passenger" depart="21.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw32" type="veh_mw_passenger" depart="22.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw33" type="veh_mw_passenger" depart="23.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw34" type="veh_mw_passenger" depart="23.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw6" type="truck_mw_truck" depart="24.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw36" type="veh_mw_passenger" depart="25.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw37" type="veh_mw_passenger" depart="25.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw41" type="veh_mw_passenger" depart="28.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw42" type="veh_mw_passenger" depart="29.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh32" type="veh_passenger" depart="32.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw46" type="veh_mw_passenger" depart="32.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw47" type="veh_mw_passenger" depart="32.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw48" type="veh_mw_passenger" depart="33.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh34" type="veh_passenger" depart="34.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw49" type="veh_mw_passenger" depart="34.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw51" type="veh_mw_passenger" depart="35.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh36" type="veh_passenger" depart="36.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw9" type="truck_mw_truck" depart="36.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw52" type="veh_mw_passenger" depart="36.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw54" type="veh_mw_passenger" depart="37.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh38" type="veh_passenger" depart="38.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw55" type="veh_mw_passenger" depart="38.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw10" type="truck_mw_truck" depart="40.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw58" type="veh_mw_passenger" depart="40.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw59" type="veh_mw_passenger" depart="41.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw62" type="veh_mw_passenger" depart="43.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh44" type="veh_passenger" depart="44.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw11" type="truck_mw_truck" depart="44.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw64" type="veh_mw_passenger" depart="44.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw66" type="veh_mw_passenger" depart="46.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw67" type="veh_mw_passenger" depart="46.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw69" type="veh_mw_passenger" depart="48.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh49" type="veh_passenger" depart="49.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw70" type="veh_mw_passenger" depart="49.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw71" type="veh_mw_passenger" depart="49.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck5" type="truck_truck" depart="50.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw72" type="veh_mw_passenger" depart="50.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh52" type="veh_passenger" depart="52.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw75" type="veh_mw_passenger" depart="52.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw77" type="veh_mw_passenger" depart="53.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh54" type="veh_passenger" depart="54.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh56" type="veh_passenger" depart="56.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh57" type="veh_passenger" depart="57.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw84" type="veh_mw_passenger" depart="58.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh59" type="veh_passenger" depart="59.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw85" type="veh_mw_passenger" depart="59.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw86" type="veh_mw_passenger" depart="60.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw88" type="veh_mw_passenger" depart="61.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw90" type="veh_mw_passenger" depart="63.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh64" type="veh_passenger" depart="64.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw16" type="truck_mw_truck" depart="64.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw92" type="veh_mw_passenger" depart="64.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh65" type="veh_passenger" depart="65.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw94" type="veh_mw_passenger" depart="65.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw96" type="veh_mw_passenger" depart="67.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh70" type="veh_passenger" depart="70.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw100" type="veh_mw_passenger" depart="70.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck7" type="truck_truck" depart="70.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw101" type="veh_mw_passenger" depart="70.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh71" type="veh_passenger" depart="71.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh72" type="veh_passenger" depart="72.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw18" type="truck_mw_truck" depart="72.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw103" type="veh_mw_passenger" depart="72.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw105" type="veh_mw_passenger" depart="73.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw106" type="veh_mw_passenger" depart="74.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw107" type="veh_mw_passenger" depart="74.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh29" type="veh_passenger" depart="75.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh76" type="veh_passenger" depart="76.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw19" type="truck_mw_truck" depart="76.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh77" type="veh_passenger" depart="77.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw110" type="veh_mw_passenger" depart="77.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw112" type="veh_mw_passenger" depart="78.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh79" type="veh_passenger" depart="79.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw113" type="veh_mw_passenger" depart="79.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw114" type="veh_mw_passenger" depart="79.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw20" type="truck_mw_truck" depart="80.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw115" type="veh_mw_passenger" depart="80.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh81" type="veh_passenger" depart="81.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw116" type="veh_mw_passenger" depart="81.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh82" type="veh_passenger" depart="82.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw118" type="veh_mw_passenger" depart="82.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw119" type="veh_mw_passenger" depart="83.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh37" type="veh_passenger" depart="83.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh84" type="veh_passenger" depart="84.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw121" type="veh_mw_passenger" depart="84.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw124" type="veh_mw_passenger" depart="86.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh88" type="veh_passenger" depart="88.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw126" type="veh_mw_passenger" depart="88.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh89" type="veh_passenger" depart="89.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw128" type="veh_mw_passenger" depart="89.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh25" type="veh_passenger" depart="90.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh17" type="veh_passenger" depart="90.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw131" type="veh_mw_passenger" depart="91.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw23" type="truck_mw_truck" depart="92.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw132" type="veh_mw_passenger" depart="92.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw135" type="veh_mw_passenger" depart="94.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh95" type="veh_passenger" depart="95.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw137" type="veh_mw_passenger" depart="95.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw139" type="veh_mw_passenger" depart="97.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh98" type="veh_passenger" depart="98.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw140" type="veh_mw_passenger" depart="98.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw143" type="veh_mw_passenger" depart="100.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw145" type="veh_mw_passenger" depart="101.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw146" type="veh_mw_passenger" depart="102.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh103" type="veh_passenger" depart="103.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb2" type="veh_mwb_passenger" depart="103.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw148" type="veh_mw_passenger" depart="103.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw26" type="truck_mw_truck" depart="104.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw149" type="veh_mw_passenger" depart="104.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb3" type="veh_mwb_passenger" depart="104.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh58" type="veh_passenger" depart="104.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw150" type="veh_mw_passenger" depart="105.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw151" type="veh_mw_passenger" depart="105.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh106" type="veh_passenger" depart="106.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb2" type="truck_mwb_truck" depart="106.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh107" type="veh_passenger" depart="107.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw27" type="truck_mw_truck" depart="108.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh109" type="veh_passenger" depart="109.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb3" type="truck_mwb_truck" depart="109.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb6" type="veh_mwb_passenger" depart="109.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw157" type="veh_mw_passenger" depart="109.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh110" type="veh_passenger" depart="110.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh111" type="veh_passenger" depart="111.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh47" type="veh_passenger" depart="112.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh114" type="veh_passenger" depart="114.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw163" type="veh_mw_passenger" depart="114.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb9" type="veh_mwb_passenger" depart="114.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh68" type="veh_passenger" depart="114.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb10" type="veh_mwb_passenger" depart="116.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw29" type="truck_mw_truck" depart="116.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh117" type="veh_passenger" depart="117.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw168" type="veh_mw_passenger" depart="117.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb11" type="veh_mwb_passenger" depart="117.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb6" type="truck_mwb_truck" depart="118.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh53" type="veh_passenger" depart="118.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh120" type="veh_passenger" depart="120.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw30" type="truck_mw_truck" depart="120.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw172" type="veh_mw_passenger" depart="120.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh74" type="veh_passenger" depart="120.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw174" type="veh_mw_passenger" depart="121.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw176" type="veh_mw_passenger" depart="123.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh50" type="veh_passenger" depart="123.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw31" type="truck_mw_truck" depart="124.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw179" type="veh_mw_passenger" depart="125.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb16" type="veh_mwb_passenger" depart="125.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw180" type="veh_mw_passenger" depart="126.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb9" type="truck_mwb_truck" depart="127.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw182" type="veh_mw_passenger" depart="127.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh128" type="veh_passenger" depart="128.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw32" type="truck_mw_truck" depart="128.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw183" type="veh_mw_passenger" depart="128.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw184" type="veh_mw_passenger" depart="128.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb18" type="veh_mwb_passenger" depart="128.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh129" type="veh_passenger" depart="129.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw185" type="veh_mw_passenger" depart="129.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb10" type="truck_mwb_truck" depart="130.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb19" type="veh_mwb_passenger" depart="130.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh131" type="veh_passenger" depart="131.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw188" type="veh_mw_passenger" depart="131.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb20" type="veh_mwb_passenger" depart="132.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw33" type="truck_mw_truck" depart="132.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw189" type="veh_mw_passenger" depart="132.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh133" type="veh_passenger" depart="133.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb11" type="truck_mwb_truck" depart="133.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw191" type="veh_mw_passenger" depart="133.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw194" type="veh_mw_passenger" depart="135.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw34" type="truck_mw_truck" depart="136.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb23" type="veh_mwb_passenger" depart="136.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw197" type="veh_mw_passenger" depart="137.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw198" type="veh_mw_passenger" depart="138.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh139" type="veh_passenger" depart="139.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh75" type="veh_passenger" depart="140.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw201" type="veh_mw_passenger" depart="140.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh67" type="veh_passenger" depart="140.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh141" type="veh_passenger" depart="141.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb26" type="veh_mwb_passenger" depart="141.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb27" type="veh_mwb_passenger" depart="143.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw36" type="truck_mw_truck" depart="144.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw206" type="veh_mw_passenger" depart="144.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh146" type="veh_passenger" depart="146.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb29" type="veh_mwb_passenger" depart="146.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw211" type="veh_mw_passenger" depart="147.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh148" type="veh_passenger" depart="148.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb30" type="veh_mwb_passenger" depart="148.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw37" type="truck_mw_truck" depart="148.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb16" type="truck_mwb_truck" depart="148.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw212" type="veh_mw_passenger" depart="148.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh149" type="veh_passenger" depart="149.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb31" type="veh_mwb_passenger" depart="149.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw214" type="veh_mw_passenger" depart="149.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck15" type="truck_truck" depart="150.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw216" type="veh_mw_passenger" depart="151.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb32" type="veh_mwb_passenger" depart="151.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh152" type="veh_passenger" depart="152.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw218" type="veh_mw_passenger" depart="152.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb33" type="veh_mwb_passenger" depart="152.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw219" type="veh_mw_passenger" depart="153.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh154" type="veh_passenger" depart="154.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw220" type="veh_mw_passenger" depart="154.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb18" type="truck_mwb_truck" depart="154.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb34" type="veh_mwb_passenger" depart="154.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw221" type="veh_mw_passenger" depart="154.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh155" type="veh_passenger" depart="155.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw222" type="veh_mw_passenger" depart="155.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw224" type="veh_mw_passenger" depart="156.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb19" type="truck_mwb_truck" depart="157.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb36" type="veh_mwb_passenger" depart="157.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw226" type="veh_mw_passenger" depart="158.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw227" type="veh_mw_passenger" depart="158.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb37" type="veh_mwb_passenger" depart="159.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw228" type="veh_mw_passenger" depart="159.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck16" type="truck_truck" depart="160.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb20" type="truck_mwb_truck" depart="160.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw229" type="veh_mw_passenger" depart="160.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh161" type="veh_passenger" depart="161.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw232" type="veh_mw_passenger" depart="162.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw234" type="veh_mw_passenger" depart="163.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw41" type="truck_mw_truck" depart="164.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb41" type="veh_mwb_passenger" depart="165.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh166" type="veh_passenger" depart="166.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw238" type="veh_mw_passenger" depart="166.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb42" type="veh_mwb_passenger" depart="167.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw239" type="veh_mw_passenger" depart="167.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh113" type="veh_passenger" depart="167.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh168" type="veh_passenger" depart="168.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw240" type="veh_mw_passenger" depart="168.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw42" type="truck_mw_truck" depart="168.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw241" type="veh_mw_passenger" depart="168.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh169" type="veh_passenger" depart="169.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb23" type="truck_mwb_truck" depart="169.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh104" type="veh_passenger" depart="169.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw242" type="veh_mw_passenger" depart="169.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh170" type="veh_passenger" depart="170.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw243" type="veh_mw_passenger" depart="170.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh172" type="veh_passenger" depart="172.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw247" type="veh_mw_passenger" depart="172.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh173" type="veh_passenger" depart="173.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb46" type="veh_mwb_passenger" depart="173.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh174" type="veh_passenger" depart="174.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh175" type="veh_passenger" depart="175.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb47" type="veh_mwb_passenger" depart="175.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw251" type="veh_mw_passenger" depart="175.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh176" type="veh_passenger" depart="176.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw252" type="veh_mw_passenger" depart="176.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb48" type="veh_mwb_passenger" depart="176.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw254" type="veh_mw_passenger" depart="177.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb26" type="truck_mwb_truck" depart="178.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb49" type="veh_mwb_passenger" depart="178.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw255" type="veh_mw_passenger" depart="178.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw257" type="veh_mw_passenger" depart="179.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck18" type="truck_truck" depart="180.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb27" type="truck_mwb_truck" depart="181.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw259" type="veh_mw_passenger" depart="181.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb51" type="veh_mwb_passenger" depart="181.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh182" type="veh_passenger" depart="182.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh136" type="veh_passenger" depart="182.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb52" type="veh_mwb_passenger" depart="183.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh137" type="veh_passenger" depart="183.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw46" type="truck_mw_truck" depart="184.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw265" type="veh_mw_passenger" depart="185.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw266" type="veh_mw_passenger" depart="186.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb54" type="veh_mwb_passenger" depart="186.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb29" type="truck_mwb_truck" depart="187.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb55" type="veh_mwb_passenger" depart="188.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw47" type="truck_mw_truck" depart="188.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh189" type="veh_passenger" depart="189.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw270" type="veh_mw_passenger" depart="189.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck19" type="truck_truck" depart="190.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb30" type="truck_mwb_truck" depart="190.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw273" type="veh_mw_passenger" depart="191.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw274" type="veh_mw_passenger" depart="191.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh192" type="veh_passenger" depart="192.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw48" type="truck_mw_truck" depart="192.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb58" type="veh_mwb_passenger" depart="192.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb31" type="truck_mwb_truck" depart="193.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb59" type="veh_mwb_passenger" depart="194.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw278" type="veh_mw_passenger" depart="194.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw279" type="veh_mw_passenger" depart="195.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw49" type="truck_mw_truck" depart="196.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb32" type="truck_mwb_truck" depart="196.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw284" type="veh_mw_passenger" depart="198.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb33" type="truck_mwb_truck" depart="199.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb62" type="veh_mwb_passenger" depart="199.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw285" type="veh_mw_passenger" depart="199.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw177" type="veh_mw_passenger" depart="200.93" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057"/>
    </vehicle>
    <vehicle id="veh201" type="veh_passenger" depart="201.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb34" type="truck_mwb_truck" depart="202.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb64" type="veh_mwb_passenger" depart="202.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh203" type="veh_passenger" depart="203.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw291" type="veh_mw_passenger" depart="203.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh204" type="veh_passenger" depart="204.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw51" type="truck_mw_truck" depart="204.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw292" type="veh_mw_passenger" depart="204.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb66" type="veh_mwb_passenger" depart="205.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw294" type="veh_mw_passenger" depart="205.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh160" type="veh_passenger" depart="206.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh207" type="veh_passenger" depart="207.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw296" type="veh_mw_passenger" depart="207.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb67" type="veh_mwb_passenger" depart="207.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh208" type="veh_passenger" depart="208.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw52" type="truck_mw_truck" depart="208.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb36" type="truck_mwb_truck" depart="208.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw299" type="veh_mw_passenger" depart="209.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh210" type="veh_passenger" depart="210.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw300" type="veh_mw_passenger" depart="210.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb69" type="veh_mwb_passenger" depart="210.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh211" type="veh_passenger" depart="211.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb37" type="truck_mwb_truck" depart="211.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb70" type="veh_mwb_passenger" depart="212.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw305" type="veh_mw_passenger" depart="213.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb71" type="veh_mwb_passenger" depart="213.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw307" type="veh_mw_passenger" depart="214.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh215" type="veh_passenger" depart="215.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb72" type="veh_mwb_passenger" depart="215.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw308" type="veh_mw_passenger" depart="215.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh216" type="veh_passenger" depart="216.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw54" type="truck_mw_truck" depart="216.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw309" type="veh_mw_passenger" depart="216.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw312" type="veh_mw_passenger" depart="218.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw313" type="veh_mw_passenger" depart="219.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb75" type="veh_mwb_passenger" depart="220.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw55" type="truck_mw_truck" depart="220.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw315" type="veh_mw_passenger" depart="220.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw316" type="veh_mw_passenger" depart="221.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw318" type="veh_mw_passenger" depart="222.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh223" type="veh_passenger" depart="223.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb41" type="truck_mwb_truck" depart="223.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb77" type="veh_mwb_passenger" depart="223.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw319" type="veh_mw_passenger" depart="223.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh224" type="veh_passenger" depart="224.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw321" type="veh_mw_passenger" depart="224.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh225" type="veh_passenger" depart="225.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb42" type="truck_mwb_truck" depart="226.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw324" type="veh_mw_passenger" depart="226.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw325" type="veh_mw_passenger" depart="227.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh228" type="veh_passenger" depart="228.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw58" type="truck_mw_truck" depart="232.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh178" type="veh_passenger" depart="232.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh233" type="veh_passenger" depart="233.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw333" type="veh_mw_passenger" depart="233.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb84" type="veh_mwb_passenger" depart="234.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw335" type="veh_mw_passenger" depart="234.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw336" type="veh_mw_passenger" depart="235.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb85" type="veh_mwb_passenger" depart="236.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw59" type="truck_mw_truck" depart="236.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb86" type="veh_mwb_passenger" depart="237.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw340" type="veh_mw_passenger" depart="238.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb46" type="truck_mwb_truck" depart="238.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw341" type="veh_mw_passenger" depart="238.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw342" type="veh_mw_passenger" depart="239.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw343" type="veh_mw_passenger" depart="240.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw344" type="veh_mw_passenger" depart="240.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb88" type="veh_mwb_passenger" depart="240.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh241" type="veh_passenger" depart="241.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb47" type="truck_mwb_truck" depart="241.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw345" type="veh_mw_passenger" depart="241.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw346" type="veh_mw_passenger" depart="242.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck17" type="truck_truck" depart="243.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb90" type="veh_mwb_passenger" depart="244.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb48" type="truck_mwb_truck" depart="244.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh245" type="veh_passenger" depart="245.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw350" type="veh_mw_passenger" depart="245.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw351" type="veh_mw_passenger" depart="245.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw352" type="veh_mw_passenger" depart="246.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb49" type="truck_mwb_truck" depart="247.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw353" type="veh_mw_passenger" depart="247.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb92" type="veh_mwb_passenger" depart="247.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh248" type="veh_passenger" depart="248.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw62" type="truck_mw_truck" depart="248.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw356" type="veh_mw_passenger" depart="249.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh187" type="veh_passenger" depart="249.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb94" type="veh_mwb_passenger" depart="250.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh251" type="veh_passenger" depart="251.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw360" type="veh_mw_passenger" depart="252.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh253" type="veh_passenger" depart="253.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb51" type="truck_mwb_truck" depart="253.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb96" type="veh_mwb_passenger" depart="253.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw363" type="veh_mw_passenger" depart="254.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw364" type="veh_mw_passenger" depart="254.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw365" type="veh_mw_passenger" depart="255.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw64" type="truck_mw_truck" depart="256.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb52" type="truck_mwb_truck" depart="256.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw368" type="veh_mw_passenger" depart="257.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw369" type="veh_mw_passenger" depart="258.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh259" type="veh_passenger" depart="259.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw370" type="veh_mw_passenger" depart="259.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb100" type="veh_mwb_passenger" depart="260.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh195" type="veh_passenger" depart="260.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw372" type="veh_mw_passenger" depart="260.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh261" type="veh_passenger" depart="261.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw373" type="veh_mw_passenger" depart="261.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb101" type="veh_mwb_passenger" depart="261.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw374" type="veh_mw_passenger" depart="261.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb54" type="truck_mwb_truck" depart="262.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw376" type="veh_mw_passenger" depart="263.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw377" type="veh_mw_passenger" depart="263.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh264" type="veh_passenger" depart="264.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw66" type="truck_mw_truck" depart="264.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw378" type="veh_mw_passenger" depart="264.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb103" type="veh_mwb_passenger" depart="264.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb55" type="truck_mwb_truck" depart="265.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw381" type="veh_mw_passenger" depart="266.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh268" type="veh_passenger" depart="268.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb105" type="veh_mwb_passenger" depart="268.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw67" type="truck_mw_truck" depart="268.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw383" type="veh_mw_passenger" depart="268.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw384" type="veh_mw_passenger" depart="268.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw385" type="veh_mw_passenger" depart="269.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb106" type="veh_mwb_passenger" depart="269.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw386" type="veh_mw_passenger" depart="270.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb107" type="veh_mwb_passenger" depart="271.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw388" type="veh_mw_passenger" depart="271.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw389" type="veh_mw_passenger" depart="272.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh273" type="veh_passenger" depart="273.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw390" type="veh_mw_passenger" depart="273.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw391" type="veh_mw_passenger" depart="273.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb58" type="truck_mwb_truck" depart="274.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw392" type="veh_mw_passenger" depart="274.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw393" type="veh_mw_passenger" depart="275.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw394" type="veh_mw_passenger" depart="275.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh276" type="veh_passenger" depart="276.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb110" type="veh_mwb_passenger" depart="276.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw69" type="truck_mw_truck" depart="276.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb59" type="truck_mwb_truck" depart="277.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw396" type="veh_mw_passenger" depart="277.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh214" type="veh_passenger" depart="279.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb112" type="veh_mwb_passenger" depart="279.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw399" type="veh_mw_passenger" depart="279.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh280" type="veh_passenger" depart="280.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw400" type="veh_mw_passenger" depart="280.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw70" type="truck_mw_truck" depart="280.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw401" type="veh_mw_passenger" depart="280.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb113" type="veh_mwb_passenger" depart="280.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh281" type="veh_passenger" depart="281.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw402" type="veh_mw_passenger" depart="281.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh282" type="veh_passenger" depart="282.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb114" type="veh_mwb_passenger" depart="282.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw404" type="veh_mw_passenger" depart="282.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw405" type="veh_mw_passenger" depart="283.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh284" type="veh_passenger" depart="284.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb115" type="veh_mwb_passenger" depart="284.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw71" type="truck_mw_truck" depart="284.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw407" type="veh_mw_passenger" depart="284.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw408" type="veh_mw_passenger" depart="285.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb116" type="veh_mwb_passenger" depart="285.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb62" type="truck_mwb_truck" depart="286.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw409" type="veh_mw_passenger" depart="286.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh287" type="veh_passenger" depart="287.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw72" type="truck_mw_truck" depart="288.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb118" type="veh_mwb_passenger" depart="288.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw414" type="veh_mw_passenger" depart="289.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb119" type="veh_mwb_passenger" depart="290.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw416" type="veh_mw_passenger" depart="291.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb64" type="truck_mwb_truck" depart="292.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw419" type="veh_mw_passenger" depart="293.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb121" type="veh_mwb_passenger" depart="293.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw423" type="veh_mw_passenger" depart="296.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw424" type="veh_mw_passenger" depart="296.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh297" type="veh_passenger" depart="297.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw425" type="veh_mw_passenger" depart="297.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh298" type="veh_passenger" depart="298.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb66" type="truck_mwb_truck" depart="298.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw426" type="veh_mw_passenger" depart="298.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb124" type="veh_mwb_passenger" depart="298.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw428" type="veh_mw_passenger" depart="299.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw75" type="truck_mw_truck" depart="300.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw429" type="veh_mw_passenger" depart="300.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw430" type="veh_mw_passenger" depart="301.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb67" type="truck_mwb_truck" depart="301.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh236" type="veh_passenger" depart="301.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb126" type="veh_mwb_passenger" depart="301.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw432" type="veh_mw_passenger" depart="302.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb128" type="veh_mwb_passenger" depart="304.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw437" type="veh_mw_passenger" depart="305.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh306" type="veh_passenger" depart="306.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw438" type="veh_mw_passenger" depart="306.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh307" type="veh_passenger" depart="307.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb69" type="truck_mwb_truck" depart="307.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw440" type="veh_mw_passenger" depart="308.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw77" type="truck_mw_truck" depart="308.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw442" type="veh_mw_passenger" depart="309.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb131" type="veh_mwb_passenger" depart="309.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh310" type="veh_passenger" depart="310.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb70" type="truck_mwb_truck" depart="310.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw444" type="veh_mw_passenger" depart="310.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb132" type="veh_mwb_passenger" depart="311.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw445" type="veh_mw_passenger" depart="311.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh312" type="veh_passenger" depart="312.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw446" type="veh_mw_passenger" depart="312.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh258" type="veh_passenger" depart="312.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb71" type="truck_mwb_truck" depart="313.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw450" type="veh_mw_passenger" depart="315.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck25" type="truck_truck" depart="315.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh316" type="veh_passenger" depart="316.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb135" type="veh_mwb_passenger" depart="316.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb72" type="truck_mwb_truck" depart="316.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh317" type="veh_passenger" depart="317.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw453" type="veh_mw_passenger" depart="317.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw455" type="veh_mw_passenger" depart="318.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw456" type="veh_mw_passenger" depart="319.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb137" type="veh_mwb_passenger" depart="319.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh320" type="veh_passenger" depart="320.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck32" type="truck_truck" depart="320.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh322" type="veh_passenger" depart="322.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw460" type="veh_mw_passenger" depart="322.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb139" type="veh_mwb_passenger" depart="322.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw461" type="veh_mw_passenger" depart="322.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh323" type="veh_passenger" depart="323.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw462" type="veh_mw_passenger" depart="323.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb140" type="veh_mwb_passenger" depart="324.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw464" type="veh_mw_passenger" depart="324.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb75" type="truck_mwb_truck" depart="325.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw466" type="veh_mw_passenger" depart="326.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw467" type="veh_mw_passenger" depart="326.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh327" type="veh_passenger" depart="327.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw468" type="veh_mw_passenger" depart="327.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb143" type="veh_mwb_passenger" depart="328.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw470" type="veh_mw_passenger" depart="329.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh331" type="veh_passenger" depart="331.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb77" type="truck_mwb_truck" depart="331.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw473" type="veh_mw_passenger" depart="331.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw474" type="veh_mw_passenger" depart="331.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb145" type="veh_mwb_passenger" depart="332.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh333" type="veh_passenger" depart="333.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw476" type="veh_mw_passenger" depart="333.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb146" type="veh_mwb_passenger" depart="333.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw478" type="veh_mw_passenger" depart="334.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw479" type="veh_mw_passenger" depart="335.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh336" type="veh_passenger" depart="336.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw480" type="veh_mw_passenger" depart="336.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw84" type="truck_mw_truck" depart="336.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb148" type="veh_mwb_passenger" depart="336.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck29" type="truck_truck" depart="336.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw482" type="veh_mw_passenger" depart="337.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw483" type="veh_mw_passenger" depart="338.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb149" type="veh_mwb_passenger" depart="338.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh265" type="veh_passenger" depart="338.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb150" type="veh_mwb_passenger" depart="340.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck34" type="truck_truck" depart="340.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw85" type="truck_mw_truck" depart="340.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw486" type="veh_mw_passenger" depart="340.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw487" type="veh_mw_passenger" depart="340.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb151" type="veh_mwb_passenger" depart="341.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw490" type="veh_mw_passenger" depart="343.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw86" type="truck_mw_truck" depart="344.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw493" type="veh_mw_passenger" depart="345.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh272" type="veh_passenger" depart="345.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw495" type="veh_mw_passenger" depart="346.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh347" type="veh_passenger" depart="347.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw496" type="veh_mw_passenger" depart="347.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw499" type="veh_mw_passenger" depart="349.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw500" type="veh_mw_passenger" depart="350.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw501" type="veh_mw_passenger" depart="350.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb157" type="veh_mwb_passenger" depart="351.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw502" type="veh_mw_passenger" depart="351.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw88" type="truck_mw_truck" depart="352.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb84" type="truck_mwb_truck" depart="352.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw504" type="veh_mw_passenger" depart="352.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw505" type="veh_mw_passenger" depart="353.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh354" type="veh_passenger" depart="354.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw507" type="veh_mw_passenger" depart="354.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb85" type="truck_mwb_truck" depart="355.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh309" type="veh_passenger" depart="355.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh356" type="veh_passenger" depart="356.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw509" type="veh_mw_passenger" depart="356.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh357" type="veh_passenger" depart="357.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw510" type="veh_mw_passenger" depart="357.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw511" type="veh_mw_passenger" depart="357.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb86" type="truck_mwb_truck" depart="358.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh305" type="veh_passenger" depart="359.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh360" type="veh_passenger" depart="360.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck36" type="truck_truck" depart="360.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw90" type="truck_mw_truck" depart="360.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw515" type="veh_mw_passenger" depart="360.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb163" type="veh_mwb_passenger" depart="360.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh314" type="veh_passenger" depart="360.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw516" type="veh_mw_passenger" depart="361.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw517" type="veh_mw_passenger" depart="361.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw518" type="veh_mw_passenger" depart="362.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw519" type="veh_mw_passenger" depart="363.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb88" type="truck_mwb_truck" depart="364.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh300" type="veh_passenger" depart="365.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw522" type="veh_mw_passenger" depart="365.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw523" type="veh_mw_passenger" depart="366.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw524" type="veh_mw_passenger" depart="366.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw92" type="truck_mw_truck" depart="368.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh303" type="veh_passenger" depart="368.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw526" type="veh_mw_passenger" depart="368.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb168" type="veh_mwb_passenger" depart="368.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw527" type="veh_mw_passenger" depart="368.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh315" type="veh_passenger" depart="369.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb90" type="truck_mwb_truck" depart="370.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw529" type="veh_mw_passenger" depart="370.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw530" type="veh_mw_passenger" depart="371.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh372" type="veh_passenger" depart="372.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw532" type="veh_mw_passenger" depart="372.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh328" type="veh_passenger" depart="374.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw536" type="veh_mw_passenger" depart="375.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb172" type="veh_mwb_passenger" depart="375.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw537" type="veh_mw_passenger" depart="375.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw94" type="truck_mw_truck" depart="376.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb92" type="truck_mwb_truck" depart="376.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw538" type="veh_mw_passenger" depart="376.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh330" type="veh_passenger" depart="376.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh377" type="veh_passenger" depart="377.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw539" type="veh_mw_passenger" depart="377.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh378" type="veh_passenger" depart="378.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw540" type="veh_mw_passenger" depart="378.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb174" type="veh_mwb_passenger" depart="378.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw541" type="veh_mw_passenger" depart="378.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw542" type="veh_mw_passenger" depart="379.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck38" type="truck_truck" depart="380.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw543" type="veh_mw_passenger" depart="380.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw544" type="veh_mw_passenger" depart="380.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw545" type="veh_mw_passenger" depart="381.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb176" type="veh_mwb_passenger" depart="381.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb94" type="truck_mwb_truck" depart="382.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw546" type="veh_mw_passenger" depart="382.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw548" type="veh_mw_passenger" depart="383.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh384" type="veh_passenger" depart="384.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw96" type="truck_mw_truck" depart="384.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh385" type="veh_passenger" depart="385.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw550" type="veh_mw_passenger" depart="385.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb179" type="veh_mwb_passenger" depart="386.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw553" type="veh_mw_passenger" depart="387.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw554" type="veh_mw_passenger" depart="387.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375"/>
    </vehicle>
    <vehicle id="veh_mwb180" type="veh_mwb_passenger" depart="388.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb96" type="truck_mwb_truck" depart="388.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw555" type="veh_mw_passenger" depart="388.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw556" type="veh_mw_passenger" depart="389.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw557" type="veh_mw_passenger" depart="389.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh335" type="veh_passenger" depart="389.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw558" type="veh_mw_passenger" depart="390.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh344" type="veh_passenger" depart="390.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh391" type="veh_passenger" depart="391.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb182" type="veh_mwb_passenger" depart="391.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw559" type="veh_mw_passenger" depart="391.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw561" type="veh_mw_passenger" depart="392.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb183" type="veh_mwb_passenger" depart="392.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw562" type="veh_mw_passenger" depart="393.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw563" type="veh_mw_passenger" depart="394.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb184" type="veh_mwb_passenger" depart="394.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw564" type="veh_mw_passenger" depart="394.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh395" type="veh_passenger" depart="395.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb185" type="veh_mwb_passenger" depart="396.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw566" type="veh_mw_passenger" depart="396.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw567" type="veh_mw_passenger" depart="396.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh397" type="veh_passenger" depart="397.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh399" type="veh_passenger" depart="399.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw570" type="veh_mw_passenger" depart="399.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw100" type="truck_mw_truck" depart="400.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb100" type="truck_mwb_truck" depart="400.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw572" type="veh_mw_passenger" depart="400.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb188" type="veh_mwb_passenger" depart="400.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh402" type="veh_passenger" depart="402.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb189" type="veh_mwb_passenger" depart="402.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw575" type="veh_mw_passenger" depart="402.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh403" type="veh_passenger" depart="403.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb101" type="truck_mwb_truck" depart="403.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh338" type="veh_passenger" depart="403.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw576" type="veh_mw_passenger" depart="403.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw101" type="truck_mw_truck" depart="404.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw578" type="veh_mw_passenger" depart="404.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb191" type="veh_mwb_passenger" depart="405.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw582" type="veh_mw_passenger" depart="407.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw583" type="veh_mw_passenger" depart="408.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw584" type="veh_mw_passenger" depart="408.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh409" type="veh_passenger" depart="409.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb103" type="truck_mwb_truck" depart="409.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh345" type="veh_passenger" depart="410.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw586" type="veh_mw_passenger" depart="410.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb194" type="veh_mwb_passenger" depart="410.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh411" type="veh_passenger" depart="411.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw103" type="truck_mw_truck" depart="412.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw589" type="veh_mw_passenger" depart="412.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw590" type="veh_mw_passenger" depart="413.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb105" type="truck_mwb_truck" depart="415.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb197" type="veh_mwb_passenger" depart="415.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw594" type="veh_mw_passenger" depart="415.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw595" type="veh_mw_passenger" depart="416.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb198" type="veh_mwb_passenger" depart="416.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck37" type="truck_truck" depart="416.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh352" type="veh_passenger" depart="417.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw596" type="veh_mw_passenger" depart="417.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh418" type="veh_passenger" depart="418.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb106" type="truck_mwb_truck" depart="418.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw599" type="veh_mw_passenger" depart="419.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw105" type="truck_mw_truck" depart="420.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb107" type="truck_mwb_truck" depart="421.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw602" type="veh_mw_passenger" depart="421.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb201" type="veh_mwb_passenger" depart="421.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw603" type="veh_mw_passenger" depart="422.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw604" type="veh_mw_passenger" depart="422.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw106" type="truck_mw_truck" depart="424.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw608" type="veh_mw_passenger" depart="425.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh427" type="veh_passenger" depart="427.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw107" type="truck_mw_truck" depart="428.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw613" type="veh_mw_passenger" depart="429.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb206" type="veh_mwb_passenger" depart="429.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb110" type="truck_mwb_truck" depart="430.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw615" type="veh_mw_passenger" depart="430.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw616" type="veh_mw_passenger" depart="431.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw618" type="veh_mw_passenger" depart="432.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw619" type="veh_mw_passenger" depart="433.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="4054057 264308376"/>
    </vehicle>
    <vehicle id="veh434" type="veh_passenger" depart="434.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh369" type="veh_passenger" depart="434.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh436" type="veh_passenger" depart="436.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb112" type="truck_mwb_truck" depart="436.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw624" type="veh_mw_passenger" depart="436.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh437" type="veh_passenger" depart="437.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb211" type="veh_mwb_passenger" depart="437.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh438" type="veh_passenger" depart="438.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw626" type="veh_mw_passenger" depart="438.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb113" type="truck_mwb_truck" depart="439.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb212" type="veh_mwb_passenger" depart="439.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck44" type="truck_truck" depart="440.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw110" type="truck_mw_truck" depart="440.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh394" type="veh_passenger" depart="440.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw630" type="veh_mw_passenger" depart="441.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh442" type="veh_passenger" depart="442.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb114" type="truck_mwb_truck" depart="442.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw632" type="veh_mw_passenger" depart="442.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb214" type="veh_mwb_passenger" depart="442.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw634" type="veh_mw_passenger" depart="443.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh444" type="veh_passenger" depart="444.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw635" type="veh_mw_passenger" depart="444.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb115" type="truck_mwb_truck" depart="445.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb216" type="veh_mwb_passenger" depart="445.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh446" type="veh_passenger" depart="446.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh381" type="veh_passenger" depart="446.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw639" type="veh_mw_passenger" depart="447.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw640" type="veh_mw_passenger" depart="448.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw112" type="truck_mw_truck" depart="448.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb116" type="truck_mwb_truck" depart="448.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb218" type="veh_mwb_passenger" depart="448.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh450" type="veh_passenger" depart="450.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb219" type="veh_mwb_passenger" depart="450.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw645" type="veh_mw_passenger" depart="451.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb220" type="veh_mwb_passenger" depart="452.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw113" type="truck_mw_truck" depart="452.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw646" type="veh_mw_passenger" depart="452.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw648" type="veh_mw_passenger" depart="453.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb221" type="veh_mwb_passenger" depart="453.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb118" type="truck_mwb_truck" depart="454.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw649" type="veh_mw_passenger" depart="454.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh455" type="veh_passenger" depart="455.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh390" type="veh_passenger" depart="455.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb222" type="veh_mwb_passenger" depart="455.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw651" type="veh_mw_passenger" depart="455.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw114" type="truck_mw_truck" depart="456.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb119" type="truck_mwb_truck" depart="457.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw653" type="veh_mw_passenger" depart="457.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb224" type="veh_mwb_passenger" depart="458.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw115" type="truck_mw_truck" depart="460.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb177" type="veh_mwb_passenger" depart="460.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057"/>
    </vehicle>
    <vehicle id="veh_mwb226" type="veh_mwb_passenger" depart="461.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw660" type="veh_mw_passenger" depart="462.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw661" type="veh_mw_passenger" depart="462.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh416" type="veh_passenger" depart="462.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb121" type="truck_mwb_truck" depart="463.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb227" type="veh_mwb_passenger" depart="463.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw662" type="veh_mw_passenger" depart="463.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw116" type="truck_mw_truck" depart="464.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw664" type="veh_mw_passenger" depart="464.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb228" type="veh_mwb_passenger" depart="464.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh465" type="veh_passenger" depart="465.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw665" type="veh_mw_passenger" depart="465.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb229" type="veh_mwb_passenger" depart="466.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw667" type="veh_mw_passenger" depart="466.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw668" type="veh_mw_passenger" depart="467.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh471" type="veh_passenger" depart="471.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw673" type="veh_mw_passenger" depart="471.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb232" type="veh_mwb_passenger" depart="471.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw118" type="truck_mw_truck" depart="472.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb124" type="truck_mwb_truck" depart="472.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh473" type="veh_passenger" depart="473.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw676" type="veh_mw_passenger" depart="473.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh474" type="veh_passenger" depart="474.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb234" type="veh_mwb_passenger" depart="474.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw678" type="veh_mw_passenger" depart="474.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh476" type="veh_passenger" depart="476.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw680" type="veh_mw_passenger" depart="476.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw119" type="truck_mw_truck" depart="476.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh477" type="veh_passenger" depart="477.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw682" type="veh_mw_passenger" depart="477.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb126" type="truck_mwb_truck" depart="478.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw683" type="veh_mw_passenger" depart="478.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh414" type="veh_passenger" depart="479.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw685" type="veh_mw_passenger" depart="479.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw686" type="veh_mw_passenger" depart="480.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb238" type="veh_mwb_passenger" depart="480.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh482" type="veh_passenger" depart="482.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb239" type="veh_mwb_passenger" depart="482.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh483" type="veh_passenger" depart="483.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw690" type="veh_mw_passenger" depart="483.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw691" type="veh_mw_passenger" depart="483.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh484" type="veh_passenger" depart="484.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb240" type="veh_mwb_passenger" depart="484.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw121" type="truck_mw_truck" depart="484.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb128" type="truck_mwb_truck" depart="484.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw693" type="veh_mw_passenger" depart="485.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb241" type="veh_mwb_passenger" depart="485.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw695" type="veh_mw_passenger" depart="486.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh487" type="veh_passenger" depart="487.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw696" type="veh_mw_passenger" depart="487.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb242" type="veh_mwb_passenger" depart="487.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh441" type="veh_passenger" depart="487.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh488" type="veh_passenger" depart="488.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb243" type="veh_mwb_passenger" depart="488.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw699" type="veh_mw_passenger" depart="489.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh443" type="veh_passenger" depart="489.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck49" type="truck_truck" depart="490.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw702" type="veh_mw_passenger" depart="491.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb131" type="truck_mwb_truck" depart="493.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh494" type="veh_passenger" depart="494.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw706" type="veh_mw_passenger" depart="494.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw707" type="veh_mw_passenger" depart="494.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb247" type="veh_mwb_passenger" depart="495.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw708" type="veh_mw_passenger" depart="495.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh496" type="veh_passenger" depart="496.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw124" type="truck_mw_truck" depart="496.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb132" type="truck_mwb_truck" depart="496.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh431" type="veh_passenger" depart="496.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh497" type="veh_passenger" depart="497.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh432" type="veh_passenger" depart="497.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh498" type="veh_passenger" depart="498.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw713" type="veh_mw_passenger" depart="499.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw714" type="veh_mw_passenger" depart="499.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh435" type="veh_passenger" depart="500.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw715" type="veh_mw_passenger" depart="500.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw716" type="veh_mw_passenger" depart="501.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb251" type="veh_mwb_passenger" depart="501.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw717" type="veh_mw_passenger" depart="501.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb252" type="veh_mwb_passenger" depart="503.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw126" type="truck_mw_truck" depart="504.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh505" type="veh_passenger" depart="505.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb135" type="truck_mwb_truck" depart="505.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw722" type="veh_mw_passenger" depart="505.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb254" type="veh_mwb_passenger" depart="506.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb255" type="veh_mwb_passenger" depart="508.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh463" type="veh_passenger" depart="509.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh510" type="veh_passenger" depart="510.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw729" type="veh_mw_passenger" depart="510.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb137" type="truck_mwb_truck" depart="511.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb257" type="veh_mwb_passenger" depart="511.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw731" type="veh_mw_passenger" depart="511.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw128" type="truck_mw_truck" depart="512.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb259" type="veh_mwb_passenger" depart="514.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw735" type="veh_mw_passenger" depart="514.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh515" type="veh_passenger" depart="515.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh516" type="veh_passenger" depart="516.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh451" type="veh_passenger" depart="516.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh517" type="veh_passenger" depart="517.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb139" type="truck_mwb_truck" depart="517.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh452" type="veh_passenger" depart="517.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw739" type="veh_mw_passenger" depart="517.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw740" type="veh_mw_passenger" depart="518.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw741" type="veh_mw_passenger" depart="518.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw742" type="veh_mw_passenger" depart="519.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck52" type="truck_truck" depart="520.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb140" type="truck_mwb_truck" depart="520.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw744" type="veh_mw_passenger" depart="520.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh475" type="veh_passenger" depart="521.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh522" type="veh_passenger" depart="522.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw746" type="veh_mw_passenger" depart="522.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw748" type="veh_mw_passenger" depart="523.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh524" type="veh_passenger" depart="524.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb265" type="veh_mwb_passenger" depart="524.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw131" type="truck_mw_truck" depart="524.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb266" type="veh_mwb_passenger" depart="525.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw752" type="veh_mw_passenger" depart="526.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw753" type="veh_mw_passenger" depart="527.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw754" type="veh_mw_passenger" depart="527.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh528" type="veh_passenger" depart="528.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw132" type="truck_mw_truck" depart="528.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb143" type="truck_mwb_truck" depart="529.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw756" type="veh_mw_passenger" depart="529.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh530" type="veh_passenger" depart="530.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh531" type="veh_passenger" depart="531.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh485" type="veh_passenger" depart="531.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb270" type="veh_mwb_passenger" depart="532.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh467" type="veh_passenger" depart="532.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw761" type="veh_mw_passenger" depart="532.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh533" type="veh_passenger" depart="533.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw762" type="veh_mw_passenger" depart="533.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh534" type="veh_passenger" depart="534.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw764" type="veh_mw_passenger" depart="534.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh535" type="veh_passenger" depart="535.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb145" type="truck_mwb_truck" depart="535.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck47" type="truck_truck" depart="535.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw766" type="veh_mw_passenger" depart="536.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb273" type="veh_mwb_passenger" depart="536.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw768" type="veh_mw_passenger" depart="537.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb146" type="truck_mwb_truck" depart="538.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb274" type="veh_mwb_passenger" depart="538.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw771" type="veh_mw_passenger" depart="539.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck54" type="truck_truck" depart="540.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw135" type="truck_mw_truck" depart="540.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw774" type="veh_mw_passenger" depart="541.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw777" type="veh_mw_passenger" depart="543.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh544" type="veh_passenger" depart="544.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb148" type="truck_mwb_truck" depart="544.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw778" type="veh_mw_passenger" depart="544.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb278" type="veh_mwb_passenger" depart="544.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw779" type="veh_mw_passenger" depart="545.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh546" type="veh_passenger" depart="546.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb279" type="veh_mwb_passenger" depart="546.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb149" type="truck_mwb_truck" depart="547.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw782" type="veh_mw_passenger" depart="547.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw137" type="truck_mw_truck" depart="548.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw783" type="veh_mw_passenger" depart="548.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw784" type="veh_mw_passenger" depart="548.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw785" type="veh_mw_passenger" depart="549.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb150" type="truck_mwb_truck" depart="550.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw787" type="veh_mw_passenger" depart="550.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh551" type="veh_passenger" depart="551.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh552" type="veh_passenger" depart="552.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw789" type="veh_mw_passenger" depart="552.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh553" type="veh_passenger" depart="553.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb151" type="truck_mwb_truck" depart="553.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh554" type="veh_passenger" depart="554.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb284" type="veh_mwb_passenger" depart="554.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw794" type="veh_mw_passenger" depart="555.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh501" type="veh_passenger" depart="555.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh556" type="veh_passenger" depart="556.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb285" type="veh_mwb_passenger" depart="556.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw139" type="truck_mw_truck" depart="556.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw795" type="veh_mw_passenger" depart="556.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh557" type="veh_passenger" depart="557.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw796" type="veh_mw_passenger" depart="557.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw797" type="veh_mw_passenger" depart="557.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh558" type="veh_passenger" depart="558.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw798" type="veh_mw_passenger" depart="558.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh559" type="veh_passenger" depart="559.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw799" type="veh_mw_passenger" depart="559.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck56" type="truck_truck" depart="560.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw140" type="truck_mw_truck" depart="560.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw801" type="veh_mw_passenger" depart="560.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh561" type="veh_passenger" depart="561.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw803" type="veh_mw_passenger" depart="562.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh563" type="veh_passenger" depart="563.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh564" type="veh_passenger" depart="564.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh499" type="veh_passenger" depart="564.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw807" type="veh_mw_passenger" depart="564.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh565" type="veh_passenger" depart="565.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw808" type="veh_mw_passenger" depart="565.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb291" type="veh_mwb_passenger" depart="565.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh566" type="veh_passenger" depart="566.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw809" type="veh_mw_passenger" depart="566.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb292" type="veh_mwb_passenger" depart="567.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw811" type="veh_mw_passenger" depart="567.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh568" type="veh_passenger" depart="568.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh569" type="veh_passenger" depart="569.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw814" type="veh_mw_passenger" depart="569.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck57" type="truck_truck" depart="570.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb294" type="veh_mwb_passenger" depart="570.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh571" type="veh_passenger" depart="571.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb157" type="truck_mwb_truck" depart="571.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw816" type="veh_mw_passenger" depart="571.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh572" type="veh_passenger" depart="572.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw143" type="truck_mw_truck" depart="572.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb296" type="veh_mwb_passenger" depart="573.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck50" type="truck_truck" depart="573.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh575" type="veh_passenger" depart="575.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh576" type="veh_passenger" depart="576.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw823" type="veh_mw_passenger" depart="576.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw825" type="veh_mw_passenger" depart="577.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw826" type="veh_mw_passenger" depart="578.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb299" type="veh_mwb_passenger" depart="578.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw827" type="veh_mw_passenger" depart="578.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh579" type="veh_passenger" depart="579.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh514" type="veh_passenger" depart="579.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh580" type="veh_passenger" depart="580.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb300" type="veh_mwb_passenger" depart="580.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw145" type="truck_mw_truck" depart="580.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw829" type="veh_mw_passenger" depart="580.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw769" type="veh_mw_passenger" depart="580.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw830" type="veh_mw_passenger" depart="581.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw831" type="veh_mw_passenger" depart="581.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh582" type="veh_passenger" depart="582.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw834" type="veh_mw_passenger" depart="583.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw146" type="truck_mw_truck" depart="584.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw835" type="veh_mw_passenger" depart="584.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh585" type="veh_passenger" depart="585.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh586" type="veh_passenger" depart="586.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh521" type="veh_passenger" depart="586.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw838" type="veh_mw_passenger" depart="586.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw839" type="veh_mw_passenger" depart="587.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh541" type="veh_passenger" depart="587.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb305" type="veh_mwb_passenger" depart="588.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw841" type="veh_mw_passenger" depart="588.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb163" type="truck_mwb_truck" depart="589.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck59" type="truck_truck" depart="590.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw843" type="veh_mw_passenger" depart="590.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh591" type="veh_passenger" depart="591.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh526" type="veh_passenger" depart="591.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb307" type="veh_mwb_passenger" depart="591.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw148" type="truck_mw_truck" depart="592.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw846" type="veh_mw_passenger" depart="592.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb308" type="veh_mwb_passenger" depart="592.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw847" type="veh_mw_passenger" depart="592.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw848" type="veh_mw_passenger" depart="593.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh594" type="veh_passenger" depart="594.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw849" type="veh_mw_passenger" depart="594.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb309" type="veh_mwb_passenger" depart="594.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh595" type="veh_passenger" depart="595.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw850" type="veh_mw_passenger" depart="595.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck53" type="truck_truck" depart="595.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw851" type="veh_mw_passenger" depart="595.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw149" type="truck_mw_truck" depart="596.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw852" type="veh_mw_passenger" depart="596.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh550" type="veh_passenger" depart="596.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh597" type="veh_passenger" depart="597.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw853" type="veh_mw_passenger" depart="597.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw854" type="veh_mw_passenger" depart="597.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh598" type="veh_passenger" depart="598.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh599" type="veh_passenger" depart="599.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw856" type="veh_mw_passenger" depart="599.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb312" type="veh_mwb_passenger" depart="599.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw150" type="truck_mw_truck" depart="600.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb313" type="veh_mwb_passenger" depart="600.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh602" type="veh_passenger" depart="602.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw860" type="veh_mw_passenger" depart="602.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw861" type="veh_mw_passenger" depart="602.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh538" type="veh_passenger" depart="603.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw862" type="veh_mw_passenger" depart="603.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb315" type="veh_mwb_passenger" depart="604.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw151" type="truck_mw_truck" depart="604.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb168" type="truck_mwb_truck" depart="604.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw863" type="veh_mw_passenger" depart="604.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb316" type="veh_mwb_passenger" depart="605.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw866" type="veh_mw_passenger" depart="606.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw867" type="veh_mw_passenger" depart="606.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh607" type="veh_passenger" depart="607.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw758" type="veh_mw_passenger" depart="607.63" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057"/>
    </vehicle>
    <vehicle id="veh608" type="veh_passenger" depart="608.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb318" type="veh_mwb_passenger" depart="608.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw872" type="veh_mw_passenger" depart="610.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb319" type="veh_mwb_passenger" depart="610.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh611" type="veh_passenger" depart="611.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw874" type="veh_mw_passenger" depart="611.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh613" type="veh_passenger" depart="613.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb321" type="veh_mwb_passenger" depart="613.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh615" type="veh_passenger" depart="615.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh616" type="veh_passenger" depart="616.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb172" type="truck_mwb_truck" depart="616.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw881" type="veh_mw_passenger" depart="616.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw882" type="veh_mw_passenger" depart="617.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh618" type="veh_passenger" depart="618.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb324" type="veh_mwb_passenger" depart="618.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb325" type="veh_mwb_passenger" depart="620.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw887" type="veh_mw_passenger" depart="620.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw888" type="veh_mw_passenger" depart="621.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh548" type="veh_passenger" depart="621.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb174" type="truck_mwb_truck" depart="622.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw890" type="veh_mw_passenger" depart="623.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh624" type="veh_passenger" depart="624.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw892" type="veh_mw_passenger" depart="624.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw895" type="veh_mw_passenger" depart="626.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck58" type="truck_truck" depart="626.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw896" type="veh_mw_passenger" depart="627.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw897" type="veh_mw_passenger" depart="627.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh628" type="veh_passenger" depart="628.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw157" type="truck_mw_truck" depart="628.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb176" type="truck_mwb_truck" depart="628.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw898" type="veh_mw_passenger" depart="628.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh630" type="veh_passenger" depart="630.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw900" type="veh_mw_passenger" depart="630.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh631" type="veh_passenger" depart="631.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw902" type="veh_mw_passenger" depart="631.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb333" type="veh_mwb_passenger" depart="632.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw906" type="veh_mw_passenger" depart="634.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb335" type="veh_mwb_passenger" depart="636.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh590" type="veh_passenger" depart="636.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw910" type="veh_mw_passenger" depart="637.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb179" type="truck_mwb_truck" depart="637.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb336" type="veh_mwb_passenger" depart="637.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh640" type="veh_passenger" depart="640.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck64" type="truck_truck" depart="640.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb180" type="truck_mwb_truck" depart="640.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw916" type="veh_mw_passenger" depart="641.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw917" type="veh_mw_passenger" depart="641.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw918" type="veh_mw_passenger" depart="642.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw919" type="veh_mw_passenger" depart="643.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh644" type="veh_passenger" depart="644.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb340" type="veh_mwb_passenger" depart="644.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw921" type="veh_mw_passenger" depart="644.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb341" type="veh_mwb_passenger" depart="645.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb182" type="truck_mwb_truck" depart="646.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw924" type="veh_mw_passenger" depart="646.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh600" type="veh_passenger" depart="646.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb342" type="veh_mwb_passenger" depart="647.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh648" type="veh_passenger" depart="648.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb343" type="veh_mwb_passenger" depart="648.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw927" type="veh_mw_passenger" depart="648.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb183" type="truck_mwb_truck" depart="649.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh650" type="veh_passenger" depart="650.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck65" type="truck_truck" depart="650.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw929" type="veh_mw_passenger" depart="650.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb344" type="veh_mwb_passenger" depart="650.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb345" type="veh_mwb_passenger" depart="652.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw163" type="truck_mw_truck" depart="652.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb184" type="truck_mwb_truck" depart="652.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw933" type="veh_mw_passenger" depart="653.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb346" type="veh_mwb_passenger" depart="653.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh654" type="veh_passenger" depart="654.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw935" type="veh_mw_passenger" depart="654.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb185" type="truck_mwb_truck" depart="655.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh609" type="veh_passenger" depart="655.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw938" type="veh_mw_passenger" depart="656.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh659" type="veh_passenger" depart="659.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw942" type="veh_mw_passenger" depart="659.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb350" type="veh_mwb_passenger" depart="660.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh661" type="veh_passenger" depart="661.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb351" type="veh_mwb_passenger" depart="661.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw946" type="veh_mw_passenger" depart="662.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb352" type="veh_mwb_passenger" depart="663.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw948" type="veh_mw_passenger" depart="663.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh617" type="veh_passenger" depart="663.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh664" type="veh_passenger" depart="664.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb188" type="truck_mwb_truck" depart="664.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb353" type="veh_mwb_passenger" depart="664.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw950" type="veh_mw_passenger" depart="665.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh666" type="veh_passenger" depart="666.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh620" type="veh_passenger" depart="666.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb189" type="truck_mwb_truck" depart="667.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw953" type="veh_mw_passenger" depart="667.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw954" type="veh_mw_passenger" depart="667.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh621" type="veh_passenger" depart="667.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw955" type="veh_mw_passenger" depart="668.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw956" type="veh_mw_passenger" depart="669.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb356" type="veh_mwb_passenger" depart="669.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh670" type="veh_passenger" depart="670.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw958" type="veh_mw_passenger" depart="670.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw168" type="truck_mw_truck" depart="672.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw961" type="veh_mw_passenger" depart="672.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb191" type="truck_mwb_truck" depart="673.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw963" type="veh_mw_passenger" depart="674.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh675" type="veh_passenger" depart="675.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw965" type="veh_mw_passenger" depart="675.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb360" type="veh_mwb_passenger" depart="676.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw966" type="veh_mw_passenger" depart="676.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw968" type="veh_mw_passenger" depart="677.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw969" type="veh_mw_passenger" depart="678.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh679" type="veh_passenger" depart="679.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw970" type="veh_mw_passenger" depart="679.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb363" type="veh_mwb_passenger" depart="680.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw973" type="veh_mw_passenger" depart="681.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw974" type="veh_mw_passenger" depart="681.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh682" type="veh_passenger" depart="682.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb194" type="truck_mwb_truck" depart="682.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb364" type="veh_mwb_passenger" depart="682.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw975" type="veh_mw_passenger" depart="682.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw976" type="veh_mw_passenger" depart="683.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh637" type="veh_passenger" depart="683.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb365" type="veh_mwb_passenger" depart="684.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh685" type="veh_passenger" depart="685.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw979" type="veh_mw_passenger" depart="685.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw981" type="veh_mw_passenger" depart="686.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw172" type="truck_mw_truck" depart="688.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw983" type="veh_mw_passenger" depart="688.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb368" type="veh_mwb_passenger" depart="688.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh642" type="veh_passenger" depart="688.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh690" type="veh_passenger" depart="690.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb369" type="veh_mwb_passenger" depart="690.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw987" type="veh_mw_passenger" depart="690.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb197" type="truck_mwb_truck" depart="691.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw988" type="veh_mw_passenger" depart="691.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh692" type="veh_passenger" depart="692.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb370" type="veh_mwb_passenger" depart="692.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw989" type="veh_mw_passenger" depart="692.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw991" type="veh_mw_passenger" depart="693.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh694" type="veh_passenger" depart="694.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb198" type="truck_mwb_truck" depart="694.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw992" type="veh_mw_passenger" depart="694.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb372" type="veh_mwb_passenger" depart="695.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw994" type="veh_mw_passenger" depart="695.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw174" type="truck_mw_truck" depart="696.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb373" type="veh_mwb_passenger" depart="696.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh697" type="veh_passenger" depart="697.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw997" type="veh_mw_passenger" depart="697.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb374" type="veh_mwb_passenger" depart="698.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw998" type="veh_mw_passenger" depart="698.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw999" type="veh_mw_passenger" depart="699.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh700" type="veh_passenger" depart="700.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1000" type="veh_mw_passenger" depart="700.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck70" type="truck_truck" depart="700.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1001" type="veh_mw_passenger" depart="700.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh701" type="veh_passenger" depart="701.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb376" type="veh_mwb_passenger" depart="701.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh702" type="veh_passenger" depart="702.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1003" type="veh_mw_passenger" depart="702.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1004" type="veh_mw_passenger" depart="702.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh703" type="veh_passenger" depart="703.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb201" type="truck_mwb_truck" depart="703.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb377" type="veh_mwb_passenger" depart="703.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw176" type="truck_mw_truck" depart="704.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1006" type="veh_mw_passenger" depart="704.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb378" type="veh_mwb_passenger" depart="704.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1007" type="veh_mw_passenger" depart="704.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1008" type="veh_mw_passenger" depart="705.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh708" type="veh_passenger" depart="708.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb177" type="truck_mwb_truck" depart="708.03" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057"/>
    </vehicle>
    <vehicle id="veh709" type="veh_passenger" depart="709.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb381" type="veh_mwb_passenger" depart="709.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck71" type="truck_truck" depart="710.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh711" type="veh_passenger" depart="711.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh712" type="veh_passenger" depart="712.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh647" type="veh_passenger" depart="712.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1018" type="veh_mw_passenger" depart="712.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb383" type="veh_mwb_passenger" depart="712.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1020" type="veh_mw_passenger" depart="714.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb384" type="veh_mwb_passenger" depart="714.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1021" type="veh_mw_passenger" depart="714.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh715" type="veh_passenger" depart="715.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1022" type="veh_mw_passenger" depart="715.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh716" type="veh_passenger" depart="716.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb385" type="veh_mwb_passenger" depart="716.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw179" type="truck_mw_truck" depart="716.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1024" type="veh_mw_passenger" depart="716.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1025" type="veh_mw_passenger" depart="717.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb386" type="veh_mwb_passenger" depart="717.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="4054057 264308376"/>
    </vehicle>
    <vehicle id="veh718" type="veh_passenger" depart="718.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb206" type="truck_mwb_truck" depart="718.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh720" type="veh_passenger" depart="720.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck72" type="truck_truck" depart="720.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw180" type="truck_mw_truck" depart="720.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb388" type="veh_mwb_passenger" depart="720.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh721" type="veh_passenger" depart="721.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1030" type="veh_mw_passenger" depart="721.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1031" type="veh_mw_passenger" depart="721.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1032" type="veh_mw_passenger" depart="722.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb389" type="veh_mwb_passenger" depart="722.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh723" type="veh_passenger" depart="723.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1034" type="veh_mw_passenger" depart="723.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh724" type="veh_passenger" depart="724.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb390" type="veh_mwb_passenger" depart="724.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1035" type="veh_mw_passenger" depart="724.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1036" type="veh_mw_passenger" depart="725.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb391" type="veh_mwb_passenger" depart="725.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1037" type="veh_mw_passenger" depart="725.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1038" type="veh_mw_passenger" depart="726.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck68" type="truck_truck" depart="726.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb392" type="veh_mwb_passenger" depart="727.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh728" type="veh_passenger" depart="728.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1040" type="veh_mw_passenger" depart="728.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw182" type="truck_mw_truck" depart="728.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb393" type="veh_mwb_passenger" depart="728.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh729" type="veh_passenger" depart="729.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh730" type="veh_passenger" depart="730.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb394" type="veh_mwb_passenger" depart="730.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1044" type="veh_mw_passenger" depart="730.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh732" type="veh_passenger" depart="732.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw183" type="truck_mw_truck" depart="732.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1046" type="veh_mw_passenger" depart="732.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh733" type="veh_passenger" depart="733.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb211" type="truck_mwb_truck" depart="733.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1048" type="veh_mw_passenger" depart="733.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb396" type="veh_mwb_passenger" depart="733.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1049" type="veh_mw_passenger" depart="734.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh735" type="veh_passenger" depart="735.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw184" type="truck_mw_truck" depart="736.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb212" type="truck_mwb_truck" depart="736.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1053" type="veh_mw_passenger" depart="737.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1054" type="veh_mw_passenger" depart="737.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh738" type="veh_passenger" depart="738.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb399" type="veh_mwb_passenger" depart="738.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1055" type="veh_mw_passenger" depart="738.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1056" type="veh_mw_passenger" depart="739.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb400" type="veh_mwb_passenger" depart="740.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw185" type="truck_mw_truck" depart="740.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1059" type="veh_mw_passenger" depart="741.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb401" type="veh_mwb_passenger" depart="741.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1060" type="veh_mw_passenger" depart="742.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb214" type="truck_mwb_truck" depart="742.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1061" type="veh_mw_passenger" depart="742.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb402" type="veh_mwb_passenger" depart="743.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck67" type="truck_truck" depart="743.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh689" type="veh_passenger" depart="743.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh744" type="veh_passenger" depart="744.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh698" type="veh_passenger" depart="744.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1065" type="veh_mw_passenger" depart="745.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb404" type="veh_mwb_passenger" depart="746.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1067" type="veh_mw_passenger" depart="746.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh747" type="veh_passenger" depart="747.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb405" type="veh_mwb_passenger" depart="748.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb216" type="truck_mwb_truck" depart="748.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1069" type="veh_mw_passenger" depart="748.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1072" type="veh_mw_passenger" depart="750.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh751" type="veh_passenger" depart="751.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb407" type="veh_mwb_passenger" depart="751.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1074" type="veh_mw_passenger" depart="751.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw188" type="truck_mw_truck" depart="752.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1075" type="veh_mw_passenger" depart="752.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb408" type="veh_mwb_passenger" depart="752.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh754" type="veh_passenger" depart="754.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb218" type="truck_mwb_truck" depart="754.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb409" type="veh_mwb_passenger" depart="754.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh755" type="veh_passenger" depart="755.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1079" type="veh_mw_passenger" depart="755.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh756" type="veh_passenger" depart="756.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw189" type="truck_mw_truck" depart="756.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1081" type="veh_mw_passenger" depart="756.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh757" type="veh_passenger" depart="757.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb219" type="truck_mwb_truck" depart="757.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1082" type="veh_mw_passenger" depart="757.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1083" type="veh_mw_passenger" depart="758.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1084" type="veh_mw_passenger" depart="758.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh760" type="veh_passenger" depart="760.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck76" type="truck_truck" depart="760.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb220" type="truck_mwb_truck" depart="760.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1087" type="veh_mw_passenger" depart="760.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh761" type="veh_passenger" depart="761.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb414" type="veh_mwb_passenger" depart="762.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1090" type="veh_mw_passenger" depart="763.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb221" type="truck_mwb_truck" depart="763.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh764" type="veh_passenger" depart="764.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw191" type="truck_mw_truck" depart="764.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1092" type="veh_mw_passenger" depart="764.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1093" type="veh_mw_passenger" depart="765.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb416" type="veh_mwb_passenger" depart="765.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1094" type="veh_mw_passenger" depart="765.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb222" type="truck_mwb_truck" depart="766.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1096" type="veh_mw_passenger" depart="767.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1097" type="veh_mw_passenger" depart="767.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1098" type="veh_mw_passenger" depart="768.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh769" type="veh_passenger" depart="769.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck77" type="truck_truck" depart="770.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb419" type="veh_mwb_passenger" depart="770.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1101" type="veh_mw_passenger" depart="770.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb224" type="truck_mwb_truck" depart="772.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1105" type="veh_mw_passenger" depart="773.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1106" type="veh_mw_passenger" depart="774.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1107" type="veh_mw_passenger" depart="774.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1108" type="veh_mw_passenger" depart="775.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh776" type="veh_passenger" depart="776.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw194" type="truck_mw_truck" depart="776.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1109" type="veh_mw_passenger" depart="776.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb423" type="veh_mwb_passenger" depart="776.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1110" type="veh_mw_passenger" depart="777.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1111" type="veh_mw_passenger" depart="777.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb226" type="truck_mwb_truck" depart="778.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb424" type="veh_mwb_passenger" depart="778.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh779" type="veh_passenger" depart="779.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1113" type="veh_mw_passenger" depart="779.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1114" type="veh_mw_passenger" depart="779.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb425" type="veh_mwb_passenger" depart="780.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1115" type="veh_mw_passenger" depart="780.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb227" type="truck_mwb_truck" depart="781.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1116" type="veh_mw_passenger" depart="781.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb426" type="veh_mwb_passenger" depart="781.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1118" type="veh_mw_passenger" depart="782.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb228" type="truck_mwb_truck" depart="784.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb428" type="veh_mwb_passenger" depart="784.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh785" type="veh_passenger" depart="785.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw177" type="truck_mw_truck" depart="785.03" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057"/>
    </vehicle>
    <vehicle id="veh786" type="veh_passenger" depart="786.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1123" type="veh_mw_passenger" depart="786.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb429" type="veh_mwb_passenger" depart="786.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1124" type="veh_mw_passenger" depart="786.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck74" type="truck_truck" depart="786.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb229" type="truck_mwb_truck" depart="787.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb430" type="veh_mwb_passenger" depart="788.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw197" type="truck_mw_truck" depart="788.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1126" type="veh_mw_passenger" depart="788.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1127" type="veh_mw_passenger" depart="788.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck79" type="truck_truck" depart="790.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1130" type="veh_mw_passenger" depart="791.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb432" type="veh_mwb_passenger" depart="791.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1131" type="veh_mw_passenger" depart="791.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw198" type="truck_mw_truck" depart="792.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1132" type="veh_mw_passenger" depart="792.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh793" type="veh_passenger" depart="793.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1134" type="veh_mw_passenger" depart="793.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1136" type="veh_mw_passenger" depart="795.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb232" type="truck_mwb_truck" depart="796.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh798" type="veh_passenger" depart="798.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1141" type="veh_mw_passenger" depart="798.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb437" type="veh_mwb_passenger" depart="799.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1142" type="veh_mw_passenger" depart="799.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1144" type="veh_mw_passenger" depart="800.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb438" type="veh_mwb_passenger" depart="800.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1145" type="veh_mw_passenger" depart="801.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh802" type="veh_passenger" depart="802.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb234" type="truck_mwb_truck" depart="802.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1146" type="veh_mw_passenger" depart="802.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1147" type="veh_mw_passenger" depart="802.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh803" type="veh_passenger" depart="803.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb440" type="veh_mwb_passenger" depart="804.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw201" type="truck_mw_truck" depart="804.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1149" type="veh_mw_passenger" depart="804.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh750" type="veh_passenger" depart="804.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1150" type="veh_mw_passenger" depart="805.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh807" type="veh_passenger" depart="807.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb442" type="veh_mwb_passenger" depart="807.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh809" type="veh_passenger" depart="809.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1157" type="veh_mw_passenger" depart="809.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck81" type="truck_truck" depart="810.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb444" type="veh_mwb_passenger" depart="810.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1158" type="veh_mw_passenger" depart="810.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1160" type="veh_mw_passenger" depart="812.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb445" type="veh_mwb_passenger" depart="812.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1161" type="veh_mw_passenger" depart="812.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh813" type="veh_passenger" depart="813.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh748" type="veh_passenger" depart="813.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb446" type="veh_mwb_passenger" depart="813.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb238" type="truck_mwb_truck" depart="814.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1163" type="veh_mw_passenger" depart="814.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh815" type="veh_passenger" depart="815.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck75" type="truck_truck" depart="815.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1165" type="veh_mw_passenger" depart="815.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh816" type="veh_passenger" depart="816.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1166" type="veh_mw_passenger" depart="816.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1167" type="veh_mw_passenger" depart="816.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb239" type="truck_mwb_truck" depart="817.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1169" type="veh_mw_passenger" depart="818.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1170" type="veh_mw_passenger" depart="819.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1171" type="veh_mw_passenger" depart="819.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb450" type="veh_mwb_passenger" depart="820.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck82" type="truck_truck" depart="820.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb240" type="truck_mwb_truck" depart="820.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1172" type="veh_mw_passenger" depart="820.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh822" type="veh_passenger" depart="822.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1175" type="veh_mw_passenger" depart="822.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb241" type="truck_mwb_truck" depart="823.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1176" type="veh_mw_passenger" depart="823.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1177" type="veh_mw_passenger" depart="823.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh824" type="veh_passenger" depart="824.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw206" type="truck_mw_truck" depart="824.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb453" type="veh_mwb_passenger" depart="824.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb242" type="truck_mwb_truck" depart="826.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh827" type="veh_passenger" depart="827.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh828" type="veh_passenger" depart="828.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb455" type="veh_mwb_passenger" depart="828.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1184" type="veh_mw_passenger" depart="828.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb243" type="truck_mwb_truck" depart="829.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1185" type="veh_mw_passenger" depart="829.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb456" type="veh_mwb_passenger" depart="829.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh830" type="veh_passenger" depart="830.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh766" type="veh_passenger" depart="831.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1188" type="veh_mw_passenger" depart="831.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1193" type="veh_mw_passenger" depart="835.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1194" type="veh_mw_passenger" depart="835.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383"/>
    </vehicle>
    <vehicle id="veh_mwb460" type="veh_mwb_passenger" depart="836.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1195" type="veh_mw_passenger" depart="836.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh772" type="veh_passenger" depart="837.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb461" type="veh_mwb_passenger" depart="837.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh773" type="veh_passenger" depart="838.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1198" type="veh_mw_passenger" depart="838.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb462" type="veh_mwb_passenger" depart="839.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck84" type="truck_truck" depart="840.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1201" type="veh_mw_passenger" depart="840.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb247" type="truck_mwb_truck" depart="841.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1202" type="veh_mw_passenger" depart="841.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1203" type="veh_mw_passenger" depart="842.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb464" type="veh_mwb_passenger" depart="842.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1204" type="veh_mw_passenger" depart="842.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh843" type="veh_passenger" depart="843.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1205" type="veh_mw_passenger" depart="843.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh797" type="veh_passenger" depart="843.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw211" type="truck_mw_truck" depart="844.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1207" type="veh_mw_passenger" depart="844.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1208" type="veh_mw_passenger" depart="845.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb466" type="veh_mwb_passenger" depart="845.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh846" type="veh_passenger" depart="846.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1209" type="veh_mw_passenger" depart="846.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb467" type="veh_mwb_passenger" depart="847.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1211" type="veh_mw_passenger" depart="847.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh848" type="veh_passenger" depart="848.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw212" type="truck_mw_truck" depart="848.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1212" type="veh_mw_passenger" depart="848.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb468" type="veh_mwb_passenger" depart="848.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1213" type="veh_mw_passenger" depart="849.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh850" type="veh_passenger" depart="850.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1215" type="veh_mw_passenger" depart="850.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb470" type="veh_mwb_passenger" depart="852.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb251" type="truck_mwb_truck" depart="853.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw214" type="truck_mw_truck" depart="856.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb252" type="truck_mwb_truck" depart="856.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1224" type="veh_mw_passenger" depart="856.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb473" type="veh_mwb_passenger" depart="856.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh857" type="veh_passenger" depart="857.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1225" type="veh_mw_passenger" depart="857.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh858" type="veh_passenger" depart="858.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1226" type="veh_mw_passenger" depart="858.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb474" type="veh_mwb_passenger" depart="858.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1229" type="veh_mw_passenger" depart="860.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1230" type="veh_mw_passenger" depart="861.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb476" type="veh_mwb_passenger" depart="861.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1231" type="veh_mw_passenger" depart="861.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb254" type="truck_mwb_truck" depart="862.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1233" type="veh_mw_passenger" depart="863.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1234" type="veh_mw_passenger" depart="863.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh864" type="veh_passenger" depart="864.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw216" type="truck_mw_truck" depart="864.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh799" type="veh_passenger" depart="864.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1235" type="veh_mw_passenger" depart="864.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb478" type="veh_mwb_passenger" depart="864.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh865" type="veh_passenger" depart="865.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb255" type="truck_mwb_truck" depart="865.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1237" type="veh_mw_passenger" depart="865.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb479" type="veh_mwb_passenger" depart="866.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1238" type="veh_mw_passenger" depart="866.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh867" type="veh_passenger" depart="867.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1239" type="veh_mw_passenger" depart="867.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh868" type="veh_passenger" depart="868.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb480" type="veh_mwb_passenger" depart="868.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh870" type="veh_passenger" depart="870.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1244" type="veh_mw_passenger" depart="870.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb257" type="truck_mwb_truck" depart="871.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb482" type="veh_mwb_passenger" depart="871.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw218" type="truck_mw_truck" depart="872.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1246" type="veh_mw_passenger" depart="872.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb483" type="veh_mwb_passenger" depart="872.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1247" type="veh_mw_passenger" depart="872.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh808" type="veh_passenger" depart="873.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh874" type="veh_passenger" depart="874.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1250" type="veh_mw_passenger" depart="875.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1251" type="veh_mw_passenger" depart="875.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw219" type="truck_mw_truck" depart="876.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb259" type="truck_mwb_truck" depart="877.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1253" type="veh_mw_passenger" depart="877.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb486" type="veh_mwb_passenger" depart="877.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1255" type="veh_mw_passenger" depart="878.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1256" type="veh_mw_passenger" depart="879.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb487" type="veh_mwb_passenger" depart="879.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1257" type="veh_mw_passenger" depart="879.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh880" type="veh_passenger" depart="880.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck88" type="truck_truck" depart="880.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw220" type="truck_mw_truck" depart="880.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh881" type="veh_passenger" depart="881.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh882" type="veh_passenger" depart="882.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1262" type="veh_mw_passenger" depart="883.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh884" type="veh_passenger" depart="884.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb490" type="veh_mwb_passenger" depart="884.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw221" type="truck_mw_truck" depart="884.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1263" type="veh_mw_passenger" depart="884.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1264" type="veh_mw_passenger" depart="884.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh885" type="veh_passenger" depart="885.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1266" type="veh_mw_passenger" depart="886.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1267" type="veh_mw_passenger" depart="886.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1268" type="veh_mw_passenger" depart="887.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh888" type="veh_passenger" depart="888.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw222" type="truck_mw_truck" depart="888.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb493" type="veh_mwb_passenger" depart="888.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1271" type="veh_mw_passenger" depart="889.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck89" type="truck_truck" depart="890.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1272" type="veh_mw_passenger" depart="890.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh891" type="veh_passenger" depart="891.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1273" type="veh_mw_passenger" depart="891.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1274" type="veh_mw_passenger" depart="891.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh892" type="veh_passenger" depart="892.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb495" type="veh_mwb_passenger" depart="892.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1275" type="veh_mw_passenger" depart="892.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1276" type="veh_mw_passenger" depart="893.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb496" type="veh_mwb_passenger" depart="893.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1278" type="veh_mw_passenger" depart="894.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb265" type="truck_mwb_truck" depart="895.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1279" type="veh_mw_passenger" depart="895.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1280" type="veh_mw_passenger" depart="896.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw224" type="truck_mw_truck" depart="896.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1281" type="veh_mw_passenger" depart="896.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh897" type="veh_passenger" depart="897.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh898" type="veh_passenger" depart="898.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb266" type="truck_mwb_truck" depart="898.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb499" type="veh_mwb_passenger" depart="898.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh899" type="veh_passenger" depart="899.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1285" type="veh_mw_passenger" depart="899.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh853" type="veh_passenger" depart="899.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb500" type="veh_mwb_passenger" depart="900.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb501" type="veh_mwb_passenger" depart="901.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh838" type="veh_passenger" depart="903.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb502" type="veh_mwb_passenger" depart="903.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw226" type="truck_mw_truck" depart="904.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1294" type="veh_mw_passenger" depart="905.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb504" type="veh_mwb_passenger" depart="906.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1296" type="veh_mw_passenger" depart="907.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh908" type="veh_passenger" depart="908.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb505" type="veh_mwb_passenger" depart="908.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw227" type="truck_mw_truck" depart="908.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1298" type="veh_mw_passenger" depart="908.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1299" type="veh_mw_passenger" depart="909.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1300" type="veh_mw_passenger" depart="910.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb270" type="truck_mwb_truck" depart="910.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1301" type="veh_mw_passenger" depart="910.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb507" type="veh_mwb_passenger" depart="911.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw228" type="truck_mw_truck" depart="912.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1303" type="veh_mw_passenger" depart="912.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1305" type="veh_mw_passenger" depart="913.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1306" type="veh_mw_passenger" depart="914.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb509" type="veh_mwb_passenger" depart="914.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh915" type="veh_passenger" depart="915.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1308" type="veh_mw_passenger" depart="915.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb510" type="veh_mwb_passenger" depart="916.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw229" type="truck_mw_truck" depart="916.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1309" type="veh_mw_passenger" depart="916.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb511" type="veh_mwb_passenger" depart="917.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1311" type="veh_mw_passenger" depart="917.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh918" type="veh_passenger" depart="918.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1312" type="veh_mw_passenger" depart="918.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh845" type="veh_passenger" depart="918.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb273" type="truck_mwb_truck" depart="919.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1313" type="veh_mw_passenger" depart="919.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb274" type="truck_mwb_truck" depart="922.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh923" type="veh_passenger" depart="923.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1319" type="veh_mw_passenger" depart="923.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh924" type="veh_passenger" depart="924.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb515" type="veh_mwb_passenger" depart="924.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb516" type="veh_mwb_passenger" depart="925.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh926" type="veh_passenger" depart="926.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1323" type="veh_mw_passenger" depart="926.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1324" type="veh_mw_passenger" depart="926.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb517" type="veh_mwb_passenger" depart="927.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw232" type="truck_mw_truck" depart="928.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb518" type="veh_mwb_passenger" depart="928.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1327" type="veh_mw_passenger" depart="928.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh929" type="veh_passenger" depart="929.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1328" type="veh_mw_passenger" depart="929.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb519" type="veh_mwb_passenger" depart="930.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1334" type="veh_mw_passenger" depart="933.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh934" type="veh_passenger" depart="934.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375"/>
    </vehicle>
    <vehicle id="truck_mwb278" type="truck_mwb_truck" depart="934.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1336" type="veh_mw_passenger" depart="935.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb522" type="veh_mwb_passenger" depart="935.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh873" type="veh_passenger" depart="935.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1337" type="veh_mw_passenger" depart="935.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw234" type="truck_mw_truck" depart="936.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb523" type="veh_mwb_passenger" depart="936.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh937" type="veh_passenger" depart="937.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb279" type="truck_mwb_truck" depart="937.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1339" type="veh_mw_passenger" depart="937.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb524" type="veh_mwb_passenger" depart="938.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1341" type="veh_mw_passenger" depart="938.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh939" type="veh_passenger" depart="939.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1344" type="veh_mw_passenger" depart="940.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb526" type="veh_mwb_passenger" depart="941.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh942" type="veh_passenger" depart="942.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1346" type="veh_mw_passenger" depart="942.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1347" type="veh_mw_passenger" depart="942.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh943" type="veh_passenger" depart="943.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb527" type="veh_mwb_passenger" depart="943.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1350" type="veh_mw_passenger" depart="945.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb529" type="veh_mwb_passenger" depart="946.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1353" type="veh_mw_passenger" depart="947.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1354" type="veh_mw_passenger" depart="947.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh948" type="veh_passenger" depart="948.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb530" type="veh_mwb_passenger" depart="948.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1355" type="veh_mw_passenger" depart="948.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh949" type="veh_passenger" depart="949.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1356" type="veh_mw_passenger" depart="949.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh950" type="veh_passenger" depart="950.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck95" type="truck_truck" depart="950.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh951" type="veh_passenger" depart="951.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb532" type="veh_mwb_passenger" depart="951.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw238" type="truck_mw_truck" depart="952.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb284" type="truck_mwb_truck" depart="952.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1361" type="veh_mw_passenger" depart="952.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1362" type="veh_mw_passenger" depart="953.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1364" type="veh_mw_passenger" depart="954.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb285" type="truck_mwb_truck" depart="955.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1365" type="veh_mw_passenger" depart="955.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw239" type="truck_mw_truck" depart="956.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1367" type="veh_mw_passenger" depart="956.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh957" type="veh_passenger" depart="957.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb536" type="veh_mwb_passenger" depart="957.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh903" type="veh_passenger" depart="957.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1370" type="veh_mw_passenger" depart="959.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb537" type="veh_mwb_passenger" depart="959.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw240" type="truck_mw_truck" depart="960.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1372" type="veh_mw_passenger" depart="960.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb538" type="veh_mwb_passenger" depart="960.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb539" type="veh_mwb_passenger" depart="962.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb540" type="veh_mwb_passenger" depart="964.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw241" type="truck_mw_truck" depart="964.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1378" type="veh_mw_passenger" depart="964.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1379" type="veh_mw_passenger" depart="965.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb541" type="veh_mwb_passenger" depart="965.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1381" type="veh_mw_passenger" depart="966.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh967" type="veh_passenger" depart="967.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb542" type="veh_mwb_passenger" depart="967.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1382" type="veh_mw_passenger" depart="967.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh968" type="veh_passenger" depart="968.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw242" type="truck_mw_truck" depart="968.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb543" type="veh_mwb_passenger" depart="968.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb544" type="veh_mwb_passenger" depart="970.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1388" type="veh_mw_passenger" depart="971.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb545" type="veh_mwb_passenger" depart="972.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw243" type="truck_mw_truck" depart="972.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb291" type="truck_mwb_truck" depart="973.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb546" type="veh_mwb_passenger" depart="973.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1392" type="veh_mw_passenger" depart="974.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1393" type="veh_mw_passenger" depart="975.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1394" type="veh_mw_passenger" depart="975.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb292" type="truck_mwb_truck" depart="976.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb548" type="veh_mwb_passenger" depart="976.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1397" type="veh_mw_passenger" depart="977.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh978" type="veh_passenger" depart="978.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh979" type="veh_passenger" depart="979.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1399" type="veh_mw_passenger" depart="979.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1400" type="veh_mw_passenger" depart="980.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb550" type="veh_mwb_passenger" depart="980.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck98" type="truck_truck" depart="980.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1401" type="veh_mw_passenger" depart="980.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh982" type="veh_passenger" depart="982.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb294" type="truck_mwb_truck" depart="982.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1403" type="veh_mw_passenger" depart="982.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1404" type="veh_mw_passenger" depart="982.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh983" type="veh_passenger" depart="983.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb553" type="veh_mwb_passenger" depart="984.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1409" type="veh_mw_passenger" depart="986.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb554" type="veh_mwb_passenger" depart="986.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375"/>
    </vehicle>
    <vehicle id="veh_mw1410" type="veh_mw_passenger" depart="987.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh941" type="veh_passenger" depart="987.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh988" type="veh_passenger" depart="988.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb555" type="veh_mwb_passenger" depart="988.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw247" type="truck_mw_truck" depart="988.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb296" type="truck_mwb_truck" depart="988.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1412" type="veh_mw_passenger" depart="988.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1413" type="veh_mw_passenger" depart="989.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb556" type="veh_mwb_passenger" depart="989.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1414" type="veh_mw_passenger" depart="989.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh928" type="veh_passenger" depart="990.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb557" type="veh_mwb_passenger" depart="991.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1418" type="veh_mw_passenger" depart="992.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb558" type="veh_mwb_passenger" depart="992.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh994" type="veh_passenger" depart="994.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb559" type="veh_mwb_passenger" depart="994.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh995" type="veh_passenger" depart="995.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1422" type="veh_mw_passenger" depart="995.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1423" type="veh_mw_passenger" depart="996.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh997" type="veh_passenger" depart="997.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb299" type="truck_mwb_truck" depart="997.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh932" type="veh_passenger" depart="997.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1425" type="veh_mw_passenger" depart="997.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb561" type="veh_mwb_passenger" depart="997.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh998" type="veh_passenger" depart="998.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1426" type="veh_mw_passenger" depart="998.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1427" type="veh_mw_passenger" depart="998.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb562" type="veh_mwb_passenger" depart="999.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1428" type="veh_mw_passenger" depart="999.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb300" type="truck_mwb_truck" depart="1000.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh935" type="veh_passenger" depart="1000.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb563" type="veh_mwb_passenger" depart="1000.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1430" type="veh_mw_passenger" depart="1001.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1431" type="veh_mw_passenger" depart="1001.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb564" type="veh_mwb_passenger" depart="1002.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1434" type="veh_mw_passenger" depart="1003.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw251" type="truck_mw_truck" depart="1004.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1005" type="veh_passenger" depart="1005.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1436" type="veh_mw_passenger" depart="1005.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb566" type="veh_mwb_passenger" depart="1005.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1438" type="veh_mw_passenger" depart="1006.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1007" type="veh_passenger" depart="1007.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb567" type="veh_mwb_passenger" depart="1007.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1439" type="veh_mw_passenger" depart="1007.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw252" type="truck_mw_truck" depart="1008.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1442" type="veh_mw_passenger" depart="1009.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1443" type="veh_mw_passenger" depart="1010.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1011" type="veh_passenger" depart="1011.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb570" type="veh_mwb_passenger" depart="1012.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1448" type="veh_mw_passenger" depart="1013.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1015" type="veh_passenger" depart="1015.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb305" type="truck_mwb_truck" depart="1015.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb572" type="veh_mwb_passenger" depart="1015.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw254" type="truck_mw_truck" depart="1016.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1452" type="veh_mw_passenger" depart="1016.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1454" type="veh_mw_passenger" depart="1017.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1457" type="veh_mw_passenger" depart="1019.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb575" type="veh_mwb_passenger" depart="1020.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw255" type="truck_mw_truck" depart="1020.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1458" type="veh_mw_passenger" depart="1020.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb307" type="truck_mwb_truck" depart="1021.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb576" type="veh_mwb_passenger" depart="1021.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1461" type="veh_mw_passenger" depart="1022.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb308" type="truck_mwb_truck" depart="1024.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1463" type="veh_mw_passenger" depart="1024.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375"/>
    </vehicle>
    <vehicle id="veh959" type="veh_passenger" depart="1024.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb578" type="veh_mwb_passenger" depart="1024.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1025" type="veh_passenger" depart="1025.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1465" type="veh_mw_passenger" depart="1025.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1466" type="veh_mw_passenger" depart="1026.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb309" type="truck_mwb_truck" depart="1027.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1468" type="veh_mw_passenger" depart="1027.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1028" type="veh_passenger" depart="1028.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw257" type="truck_mw_truck" depart="1028.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1471" type="veh_mw_passenger" depart="1029.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck103" type="truck_truck" depart="1030.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1031" type="veh_passenger" depart="1031.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb582" type="veh_mwb_passenger" depart="1031.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh958" type="veh_passenger" depart="1031.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1474" type="veh_mw_passenger" depart="1031.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb583" type="veh_mwb_passenger" depart="1032.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1477" type="veh_mw_passenger" depart="1033.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1034" type="veh_passenger" depart="1034.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb584" type="veh_mwb_passenger" depart="1034.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1035" type="veh_passenger" depart="1035.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1479" type="veh_mw_passenger" depart="1035.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1036" type="veh_passenger" depart="1036.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1480" type="veh_mw_passenger" depart="1036.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw259" type="truck_mw_truck" depart="1036.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb312" type="truck_mwb_truck" depart="1036.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1481" type="veh_mw_passenger" depart="1036.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb586" type="veh_mwb_passenger" depart="1037.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1483" type="veh_mw_passenger" depart="1038.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1484" type="veh_mw_passenger" depart="1038.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1039" type="veh_passenger" depart="1039.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb313" type="truck_mwb_truck" depart="1039.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1485" type="veh_mw_passenger" depart="1039.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb589" type="veh_mwb_passenger" depart="1042.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh981" type="veh_passenger" depart="1043.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb590" type="veh_mwb_passenger" depart="1044.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1492" type="veh_mw_passenger" depart="1044.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh990" type="veh_passenger" depart="1044.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb315" type="truck_mwb_truck" depart="1045.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1493" type="veh_mw_passenger" depart="1045.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1494" type="veh_mw_passenger" depart="1045.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1496" type="veh_mw_passenger" depart="1047.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh985" type="veh_passenger" depart="1047.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1497" type="veh_mw_passenger" depart="1047.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1048" type="veh_passenger" depart="1048.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb316" type="truck_mwb_truck" depart="1048.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1499" type="veh_mw_passenger" depart="1049.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1500" type="veh_mw_passenger" depart="1050.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb594" type="veh_mwb_passenger" depart="1050.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1501" type="veh_mw_passenger" depart="1050.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1051" type="veh_passenger" depart="1051.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1502" type="veh_mw_passenger" depart="1051.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1052" type="veh_passenger" depart="1052.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb595" type="veh_mwb_passenger" depart="1052.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1503" type="veh_mw_passenger" depart="1052.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1053" type="veh_passenger" depart="1053.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb596" type="veh_mwb_passenger" depart="1053.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb318" type="truck_mwb_truck" depart="1054.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1506" type="veh_mw_passenger" depart="1054.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1055" type="veh_passenger" depart="1055.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1057" type="veh_passenger" depart="1057.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb319" type="truck_mwb_truck" depart="1057.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb599" type="veh_mwb_passenger" depart="1058.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1513" type="veh_mw_passenger" depart="1059.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1514" type="veh_mw_passenger" depart="1059.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck106" type="truck_truck" depart="1060.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw265" type="truck_mw_truck" depart="1060.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1515" type="veh_mw_passenger" depart="1060.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1516" type="veh_mw_passenger" depart="1061.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1062" type="veh_passenger" depart="1062.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1063" type="veh_passenger" depart="1063.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb321" type="truck_mwb_truck" depart="1063.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb602" type="veh_mwb_passenger" depart="1063.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1519" type="veh_mw_passenger" depart="1063.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1520" type="veh_mw_passenger" depart="1064.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw266" type="truck_mw_truck" depart="1064.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1521" type="veh_mw_passenger" depart="1064.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb603" type="veh_mwb_passenger" depart="1064.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1018" type="veh_passenger" depart="1064.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1065" type="veh_passenger" depart="1065.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb604" type="veh_mwb_passenger" depart="1066.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1524" type="veh_mw_passenger" depart="1066.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1525" type="veh_mw_passenger" depart="1067.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1527" type="veh_mw_passenger" depart="1068.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1528" type="veh_mw_passenger" depart="1069.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh996" type="veh_passenger" depart="1069.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1023" type="veh_passenger" depart="1069.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1070" type="veh_passenger" depart="1070.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck107" type="truck_truck" depart="1070.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1529" type="veh_mw_passenger" depart="1070.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1024" type="veh_passenger" depart="1070.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1071" type="veh_passenger" depart="1071.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1530" type="veh_mw_passenger" depart="1071.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1072" type="veh_passenger" depart="1072.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb324" type="truck_mwb_truck" depart="1072.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1532" type="veh_mw_passenger" depart="1072.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb608" type="veh_mwb_passenger" depart="1072.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1534" type="veh_mw_passenger" depart="1073.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1074" type="veh_passenger" depart="1074.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb325" type="truck_mwb_truck" depart="1075.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1536" type="veh_mw_passenger" depart="1075.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1537" type="veh_mw_passenger" depart="1075.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1076" type="veh_passenger" depart="1076.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1538" type="veh_mw_passenger" depart="1076.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1540" type="veh_mw_passenger" depart="1078.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1541" type="veh_mw_passenger" depart="1078.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1080" type="veh_passenger" depart="1080.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw270" type="truck_mw_truck" depart="1080.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1543" type="veh_mw_passenger" depart="1080.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb613" type="veh_mwb_passenger" depart="1080.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1547" type="veh_mw_passenger" depart="1082.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb615" type="veh_mwb_passenger" depart="1084.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1549" type="veh_mw_passenger" depart="1084.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb616" type="veh_mwb_passenger" depart="1085.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1552" type="veh_mw_passenger" depart="1086.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1088" type="veh_passenger" depart="1088.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb618" type="veh_mwb_passenger" depart="1088.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1556" type="veh_mw_passenger" depart="1089.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1090" type="veh_passenger" depart="1090.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck109" type="truck_truck" depart="1090.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb619" type="veh_mwb_passenger" depart="1090.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1558" type="veh_mw_passenger" depart="1090.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1559" type="veh_mw_passenger" depart="1091.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1029" type="veh_passenger" depart="1091.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1560" type="veh_mw_passenger" depart="1092.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw273" type="truck_mw_truck" depart="1092.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1561" type="veh_mw_passenger" depart="1092.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1093" type="veh_passenger" depart="1093.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1094" type="veh_passenger" depart="1094.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1564" type="veh_mw_passenger" depart="1094.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1096" type="veh_passenger" depart="1096.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw274" type="truck_mw_truck" depart="1096.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1097" type="veh_passenger" depart="1097.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb624" type="veh_mwb_passenger" depart="1098.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1099" type="veh_passenger" depart="1099.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb333" type="truck_mwb_truck" depart="1099.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1100" type="veh_passenger" depart="1100.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck110" type="truck_truck" depart="1100.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1572" type="veh_mw_passenger" depart="1100.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb626" type="veh_mwb_passenger" depart="1101.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1574" type="veh_mw_passenger" depart="1101.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1037" type="veh_passenger" depart="1102.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1578" type="veh_mw_passenger" depart="1104.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb335" type="truck_mwb_truck" depart="1105.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck104" type="truck_truck" depart="1105.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1579" type="veh_mw_passenger" depart="1105.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1106" type="veh_passenger" depart="1106.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1581" type="veh_mw_passenger" depart="1106.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1060" type="veh_passenger" depart="1106.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1107" type="veh_passenger" depart="1107.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1582" type="veh_mw_passenger" depart="1107.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb630" type="veh_mwb_passenger" depart="1108.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb336" type="truck_mwb_truck" depart="1108.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1583" type="veh_mw_passenger" depart="1108.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1584" type="veh_mw_passenger" depart="1108.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1110" type="veh_passenger" depart="1110.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck111" type="truck_truck" depart="1110.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1045" type="veh_passenger" depart="1110.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1586" type="veh_mw_passenger" depart="1110.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1587" type="veh_mw_passenger" depart="1110.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1064" type="veh_passenger" depart="1110.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb632" type="veh_mwb_passenger" depart="1111.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1588" type="veh_mw_passenger" depart="1111.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1112" type="veh_passenger" depart="1112.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw278" type="truck_mw_truck" depart="1112.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1589" type="veh_mw_passenger" depart="1112.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1590" type="veh_mw_passenger" depart="1113.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1114" type="veh_passenger" depart="1114.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1592" type="veh_mw_passenger" depart="1114.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb634" type="veh_mwb_passenger" depart="1114.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1116" type="veh_passenger" depart="1116.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb635" type="veh_mwb_passenger" depart="1116.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw279" type="truck_mw_truck" depart="1116.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1596" type="veh_mw_passenger" depart="1117.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1597" type="veh_mw_passenger" depart="1117.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1054" type="veh_passenger" depart="1119.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb340" type="truck_mwb_truck" depart="1120.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1602" type="veh_mw_passenger" depart="1121.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1603" type="veh_mw_passenger" depart="1122.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb639" type="veh_mwb_passenger" depart="1122.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1604" type="veh_mw_passenger" depart="1122.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383"/>
    </vehicle>
    <vehicle id="veh1123" type="veh_passenger" depart="1123.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb341" type="truck_mwb_truck" depart="1123.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1058" type="veh_passenger" depart="1123.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1605" type="veh_mw_passenger" depart="1123.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1077" type="veh_passenger" depart="1123.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb640" type="veh_mwb_passenger" depart="1124.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1606" type="veh_mw_passenger" depart="1124.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1607" type="veh_mw_passenger" depart="1124.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1126" type="veh_passenger" depart="1126.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb342" type="truck_mwb_truck" depart="1126.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1610" type="veh_mw_passenger" depart="1127.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1128" type="veh_passenger" depart="1128.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1612" type="veh_mw_passenger" depart="1128.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1129" type="veh_passenger" depart="1129.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb343" type="truck_mwb_truck" depart="1129.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1614" type="veh_mw_passenger" depart="1129.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1130" type="veh_passenger" depart="1130.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1615" type="veh_mw_passenger" depart="1130.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1131" type="veh_passenger" depart="1131.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1616" type="veh_mw_passenger" depart="1131.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1617" type="veh_mw_passenger" depart="1131.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb645" type="veh_mwb_passenger" depart="1132.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb344" type="truck_mwb_truck" depart="1132.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1618" type="veh_mw_passenger" depart="1132.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb646" type="veh_mwb_passenger" depart="1133.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1134" type="veh_passenger" depart="1134.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb345" type="truck_mwb_truck" depart="1135.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1622" type="veh_mw_passenger" depart="1135.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1081" type="veh_passenger" depart="1135.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1136" type="veh_passenger" depart="1136.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw284" type="truck_mw_truck" depart="1136.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1623" type="veh_mw_passenger" depart="1136.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb648" type="veh_mwb_passenger" depart="1136.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1138" type="veh_passenger" depart="1138.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb346" type="truck_mwb_truck" depart="1138.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1626" type="veh_mw_passenger" depart="1138.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb649" type="veh_mwb_passenger" depart="1138.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1627" type="veh_mw_passenger" depart="1138.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1092" type="veh_passenger" depart="1138.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck114" type="truck_truck" depart="1140.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw285" type="truck_mw_truck" depart="1140.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1629" type="veh_mw_passenger" depart="1140.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb651" type="veh_mwb_passenger" depart="1141.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1142" type="veh_passenger" depart="1142.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1143" type="veh_passenger" depart="1143.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1144" type="veh_passenger" depart="1144.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb653" type="veh_mwb_passenger" depart="1144.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1637" type="veh_mw_passenger" depart="1145.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1638" type="veh_mw_passenger" depart="1146.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1639" type="veh_mw_passenger" depart="1147.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1101" type="veh_passenger" depart="1147.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1640" type="veh_mw_passenger" depart="1148.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1149" type="veh_passenger" depart="1149.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1150" type="veh_passenger" depart="1150.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb350" type="truck_mwb_truck" depart="1150.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1644" type="veh_mw_passenger" depart="1150.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1104" type="veh_passenger" depart="1150.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1151" type="veh_passenger" depart="1151.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1645" type="veh_mw_passenger" depart="1151.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1646" type="veh_mw_passenger" depart="1152.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1647" type="veh_mw_passenger" depart="1152.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb351" type="truck_mwb_truck" depart="1153.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1648" type="veh_mw_passenger" depart="1153.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1651" type="veh_mw_passenger" depart="1155.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb660" type="veh_mwb_passenger" depart="1156.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb352" type="truck_mwb_truck" depart="1156.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1652" type="veh_mw_passenger" depart="1156.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1157" type="veh_passenger" depart="1157.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb661" type="veh_mwb_passenger" depart="1157.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1654" type="veh_mw_passenger" depart="1157.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1655" type="veh_mw_passenger" depart="1158.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb353" type="truck_mwb_truck" depart="1159.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1656" type="veh_mw_passenger" depart="1159.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb662" type="veh_mwb_passenger" depart="1159.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1657" type="veh_mw_passenger" depart="1159.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1160" type="veh_passenger" depart="1160.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1161" type="veh_passenger" depart="1161.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1660" type="veh_mw_passenger" depart="1162.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb664" type="veh_mwb_passenger" depart="1162.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1661" type="veh_mw_passenger" depart="1162.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1662" type="veh_mw_passenger" depart="1163.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1117" type="veh_passenger" depart="1163.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb665" type="veh_mwb_passenger" depart="1164.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw291" type="truck_mw_truck" depart="1164.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1663" type="veh_mw_passenger" depart="1164.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1665" type="veh_mw_passenger" depart="1165.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1666" type="veh_mw_passenger" depart="1166.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb667" type="veh_mwb_passenger" depart="1167.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1668" type="veh_mw_passenger" depart="1167.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw292" type="truck_mw_truck" depart="1168.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb356" type="truck_mwb_truck" depart="1168.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb668" type="veh_mwb_passenger" depart="1168.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1122" type="veh_passenger" depart="1168.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1170" type="veh_passenger" depart="1170.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck117" type="truck_truck" depart="1170.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1672" type="veh_mw_passenger" depart="1170.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1171" type="veh_passenger" depart="1171.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1674" type="veh_mw_passenger" depart="1171.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1675" type="veh_mw_passenger" depart="1172.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1119" type="veh_passenger" depart="1173.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw294" type="truck_mw_truck" depart="1176.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1681" type="veh_mw_passenger" depart="1176.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb673" type="veh_mwb_passenger" depart="1176.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1177" type="veh_passenger" depart="1177.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1682" type="veh_mw_passenger" depart="1177.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1178" type="veh_passenger" depart="1178.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1684" type="veh_mw_passenger" depart="1178.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb360" type="truck_mwb_truck" depart="1180.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1686" type="veh_mw_passenger" depart="1180.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1687" type="veh_mw_passenger" depart="1180.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1688" type="veh_mw_passenger" depart="1181.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb676" type="veh_mwb_passenger" depart="1181.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1691" type="veh_mw_passenger" depart="1183.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw296" type="truck_mw_truck" depart="1184.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1692" type="veh_mw_passenger" depart="1184.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb678" type="veh_mwb_passenger" depart="1184.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck113" type="truck_truck" depart="1184.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1693" type="veh_mw_passenger" depart="1185.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1694" type="veh_mw_passenger" depart="1185.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1187" type="veh_passenger" depart="1187.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1697" type="veh_mw_passenger" depart="1187.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1188" type="veh_passenger" depart="1188.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb680" type="veh_mwb_passenger" depart="1188.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1698" type="veh_mw_passenger" depart="1188.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1189" type="veh_passenger" depart="1189.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb363" type="truck_mwb_truck" depart="1189.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1699" type="veh_mw_passenger" depart="1189.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1135" type="veh_passenger" depart="1189.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1700" type="veh_mw_passenger" depart="1190.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1701" type="veh_mw_passenger" depart="1190.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb682" type="veh_mwb_passenger" depart="1191.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1702" type="veh_mw_passenger" depart="1191.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb364" type="truck_mwb_truck" depart="1192.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb683" type="veh_mwb_passenger" depart="1192.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1706" type="veh_mw_passenger" depart="1194.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1195" type="veh_passenger" depart="1195.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb365" type="truck_mwb_truck" depart="1195.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb685" type="veh_mwb_passenger" depart="1196.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw299" type="truck_mw_truck" depart="1196.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb686" type="veh_mwb_passenger" depart="1197.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1711" type="veh_mw_passenger" depart="1197.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1198" type="veh_passenger" depart="1198.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1133" type="veh_passenger" depart="1198.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1712" type="veh_mw_passenger" depart="1198.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1199" type="veh_passenger" depart="1199.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1714" type="veh_mw_passenger" depart="1199.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1200" type="veh_passenger" depart="1200.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck120" type="truck_truck" depart="1200.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw300" type="truck_mw_truck" depart="1200.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1715" type="veh_mw_passenger" depart="1200.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1716" type="veh_mw_passenger" depart="1201.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1718" type="veh_mw_passenger" depart="1202.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1720" type="veh_mw_passenger" depart="1204.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb690" type="veh_mwb_passenger" depart="1204.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb368" type="truck_mwb_truck" depart="1204.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1721" type="veh_mw_passenger" depart="1204.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb691" type="veh_mwb_passenger" depart="1205.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1723" type="veh_mw_passenger" depart="1206.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1724" type="veh_mw_passenger" depart="1206.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb369" type="truck_mwb_truck" depart="1207.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb693" type="veh_mwb_passenger" depart="1208.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1727" type="veh_mw_passenger" depart="1208.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1162" type="veh_passenger" depart="1208.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1210" type="veh_passenger" depart="1210.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb370" type="truck_mwb_truck" depart="1210.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1145" type="veh_passenger" depart="1210.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1729" type="veh_mw_passenger" depart="1210.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1211" type="veh_passenger" depart="1211.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1730" type="veh_mw_passenger" depart="1211.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1212" type="veh_passenger" depart="1212.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb695" type="veh_mwb_passenger" depart="1212.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1732" type="veh_mw_passenger" depart="1212.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1213" type="veh_passenger" depart="1213.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1733" type="veh_mw_passenger" depart="1213.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb696" type="veh_mwb_passenger" depart="1213.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1734" type="veh_mw_passenger" depart="1213.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1214" type="veh_passenger" depart="1214.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb372" type="truck_mwb_truck" depart="1216.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1738" type="veh_mw_passenger" depart="1216.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1739" type="veh_mw_passenger" depart="1217.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1740" type="veh_mw_passenger" depart="1218.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb699" type="veh_mwb_passenger" depart="1218.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1741" type="veh_mw_passenger" depart="1218.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb373" type="truck_mwb_truck" depart="1219.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1742" type="veh_mw_passenger" depart="1219.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1220" type="veh_passenger" depart="1220.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw305" type="truck_mw_truck" depart="1220.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1743" type="veh_mw_passenger" depart="1220.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1221" type="veh_passenger" depart="1221.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1745" type="veh_mw_passenger" depart="1221.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb374" type="truck_mwb_truck" depart="1222.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1747" type="veh_mw_passenger" depart="1222.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb702" type="veh_mwb_passenger" depart="1223.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1748" type="veh_mw_passenger" depart="1223.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1224" type="veh_passenger" depart="1224.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1749" type="veh_mw_passenger" depart="1224.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1227" type="veh_passenger" depart="1227.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1753" type="veh_mw_passenger" depart="1227.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1754" type="veh_mw_passenger" depart="1227.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1181" type="veh_passenger" depart="1227.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw307" type="truck_mw_truck" depart="1228.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb376" type="truck_mwb_truck" depart="1228.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1755" type="veh_mw_passenger" depart="1228.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb706" type="veh_mwb_passenger" depart="1229.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1231" type="veh_passenger" depart="1231.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb377" type="truck_mwb_truck" depart="1231.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb707" type="veh_mwb_passenger" depart="1231.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1759" type="veh_mw_passenger" depart="1231.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw308" type="truck_mw_truck" depart="1232.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1761" type="veh_mw_passenger" depart="1232.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb708" type="veh_mwb_passenger" depart="1232.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1233" type="veh_passenger" depart="1233.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb378" type="truck_mwb_truck" depart="1234.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1763" type="veh_mw_passenger" depart="1234.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1765" type="veh_mw_passenger" depart="1235.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw309" type="truck_mw_truck" depart="1236.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1767" type="veh_mw_passenger" depart="1236.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1770" type="veh_mw_passenger" depart="1239.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1167" type="veh_passenger" depart="1240.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb713" type="veh_mwb_passenger" depart="1240.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb714" type="veh_mwb_passenger" depart="1242.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1775" type="veh_mw_passenger" depart="1242.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1243" type="veh_passenger" depart="1243.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb381" type="truck_mwb_truck" depart="1243.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1776" type="veh_mw_passenger" depart="1243.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1244" type="veh_passenger" depart="1244.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb715" type="veh_mwb_passenger" depart="1244.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1779" type="veh_mw_passenger" depart="1245.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb716" type="veh_mwb_passenger" depart="1245.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1191" type="veh_passenger" depart="1245.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1781" type="veh_mw_passenger" depart="1246.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb717" type="veh_mwb_passenger" depart="1247.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1248" type="veh_passenger" depart="1248.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw312" type="truck_mw_truck" depart="1248.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1784" type="veh_mw_passenger" depart="1248.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb383" type="truck_mwb_truck" depart="1249.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1786" type="veh_mw_passenger" depart="1250.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1788" type="veh_mw_passenger" depart="1251.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw313" type="truck_mw_truck" depart="1252.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb384" type="truck_mwb_truck" depart="1252.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1253" type="veh_passenger" depart="1253.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1790" type="veh_mw_passenger" depart="1253.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1791" type="veh_mw_passenger" depart="1253.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1792" type="veh_mw_passenger" depart="1254.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1255" type="veh_passenger" depart="1255.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb385" type="truck_mwb_truck" depart="1255.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1190" type="veh_passenger" depart="1255.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb722" type="veh_mwb_passenger" depart="1255.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1796" type="veh_mw_passenger" depart="1257.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1797" type="veh_mw_passenger" depart="1257.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb386" type="truck_mwb_truck" depart="1258.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1193" type="veh_passenger" depart="1258.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1799" type="veh_mw_passenger" depart="1259.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1260" type="veh_passenger" depart="1260.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw315" type="truck_mw_truck" depart="1260.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1801" type="veh_mw_passenger" depart="1260.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1802" type="veh_mw_passenger" depart="1261.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1804" type="veh_mw_passenger" depart="1262.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1264" type="veh_passenger" depart="1264.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw316" type="truck_mw_truck" depart="1264.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb388" type="truck_mwb_truck" depart="1264.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1807" type="veh_mw_passenger" depart="1264.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1266" type="veh_passenger" depart="1266.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1809" type="veh_mw_passenger" depart="1266.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb729" type="veh_mwb_passenger" depart="1266.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb389" type="truck_mwb_truck" depart="1267.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1811" type="veh_mw_passenger" depart="1267.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1203" type="veh_passenger" depart="1268.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1269" type="veh_passenger" depart="1269.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb731" type="veh_mwb_passenger" depart="1269.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb390" type="truck_mwb_truck" depart="1270.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1815" type="veh_mw_passenger" depart="1270.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1272" type="veh_passenger" depart="1272.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw318" type="truck_mw_truck" depart="1272.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1818" type="veh_mw_passenger" depart="1272.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1273" type="veh_passenger" depart="1273.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb391" type="truck_mwb_truck" depart="1273.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1820" type="veh_mw_passenger" depart="1274.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1822" type="veh_mw_passenger" depart="1275.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb735" type="veh_mwb_passenger" depart="1276.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw319" type="truck_mw_truck" depart="1276.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb392" type="truck_mwb_truck" depart="1276.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1823" type="veh_mw_passenger" depart="1276.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1824" type="veh_mw_passenger" depart="1276.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1825" type="veh_mw_passenger" depart="1277.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1278" type="veh_passenger" depart="1278.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1827" type="veh_mw_passenger" depart="1278.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1279" type="veh_passenger" depart="1279.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb393" type="truck_mwb_truck" depart="1279.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1828" type="veh_mw_passenger" depart="1279.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck128" type="truck_truck" depart="1280.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1830" type="veh_mw_passenger" depart="1281.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1282" type="veh_passenger" depart="1282.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb394" type="truck_mwb_truck" depart="1282.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1217" type="veh_passenger" depart="1282.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1832" type="veh_mw_passenger" depart="1282.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb739" type="veh_mwb_passenger" depart="1282.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1833" type="veh_mw_passenger" depart="1283.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb740" type="veh_mwb_passenger" depart="1284.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw321" type="truck_mw_truck" depart="1284.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1238" type="veh_passenger" depart="1284.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1836" type="veh_mw_passenger" depart="1285.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb741" type="veh_mwb_passenger" depart="1285.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1837" type="veh_mw_passenger" depart="1285.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1286" type="veh_passenger" depart="1286.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1838" type="veh_mw_passenger" depart="1286.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1240" type="veh_passenger" depart="1286.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb742" type="veh_mwb_passenger" depart="1287.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1288" type="veh_passenger" depart="1288.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1840" type="veh_mw_passenger" depart="1288.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb396" type="truck_mwb_truck" depart="1288.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1841" type="veh_mw_passenger" depart="1288.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck129" type="truck_truck" depart="1290.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb744" type="veh_mwb_passenger" depart="1290.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1845" type="veh_mw_passenger" depart="1291.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1292" type="veh_passenger" depart="1292.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1293" type="veh_passenger" depart="1293.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1848" type="veh_mw_passenger" depart="1293.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb746" type="veh_mwb_passenger" depart="1293.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1849" type="veh_mw_passenger" depart="1294.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1249" type="veh_passenger" depart="1295.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1296" type="veh_passenger" depart="1296.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw324" type="truck_mw_truck" depart="1296.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb748" type="veh_mwb_passenger" depart="1296.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb399" type="truck_mwb_truck" depart="1297.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1854" type="veh_mw_passenger" depart="1297.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1855" type="veh_mw_passenger" depart="1298.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1299" type="veh_passenger" depart="1299.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1857" type="veh_mw_passenger" depart="1299.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw325" type="truck_mw_truck" depart="1300.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb400" type="truck_mwb_truck" depart="1300.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb401" type="truck_mwb_truck" depart="1303.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb752" type="veh_mwb_passenger" depart="1303.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb753" type="veh_mwb_passenger" depart="1304.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb402" type="truck_mwb_truck" depart="1306.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb754" type="veh_mwb_passenger" depart="1306.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1869" type="veh_mw_passenger" depart="1308.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb756" type="veh_mwb_passenger" depart="1309.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1310" type="veh_passenger" depart="1310.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck131" type="truck_truck" depart="1310.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1872" type="veh_mw_passenger" depart="1310.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1874" type="veh_mw_passenger" depart="1311.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb404" type="truck_mwb_truck" depart="1312.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1875" type="veh_mw_passenger" depart="1312.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1877" type="veh_mw_passenger" depart="1313.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb405" type="truck_mwb_truck" depart="1315.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1261" type="veh_passenger" depart="1315.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1881" type="veh_mw_passenger" depart="1316.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb761" type="veh_mwb_passenger" depart="1317.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1884" type="veh_mw_passenger" depart="1318.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb762" type="veh_mwb_passenger" depart="1319.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1320" type="veh_passenger" depart="1320.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1886" type="veh_mw_passenger" depart="1320.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1887" type="veh_mw_passenger" depart="1320.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb407" type="truck_mwb_truck" depart="1321.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb764" type="veh_mwb_passenger" depart="1322.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1890" type="veh_mw_passenger" depart="1323.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1891" type="veh_mw_passenger" depart="1323.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb408" type="truck_mwb_truck" depart="1324.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1893" type="veh_mw_passenger" depart="1325.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb766" type="veh_mwb_passenger" depart="1325.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1894" type="veh_mw_passenger" depart="1325.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1895" type="veh_mw_passenger" depart="1326.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1327" type="veh_passenger" depart="1327.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb409" type="truck_mwb_truck" depart="1327.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1262" type="veh_passenger" depart="1327.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1896" type="veh_mw_passenger" depart="1327.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1897" type="veh_mw_passenger" depart="1327.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1328" type="veh_passenger" depart="1328.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1898" type="veh_mw_passenger" depart="1328.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb768" type="veh_mwb_passenger" depart="1328.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1899" type="veh_mw_passenger" depart="1329.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck133" type="truck_truck" depart="1330.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1331" type="veh_passenger" depart="1331.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1902" type="veh_mw_passenger" depart="1331.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1277" type="veh_passenger" depart="1331.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1332" type="veh_passenger" depart="1332.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw333" type="truck_mw_truck" depart="1332.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1903" type="veh_mw_passenger" depart="1332.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1905" type="veh_mw_passenger" depart="1333.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb771" type="veh_mwb_passenger" depart="1333.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1287" type="veh_passenger" depart="1333.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1907" type="veh_mw_passenger" depart="1334.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1908" type="veh_mw_passenger" depart="1335.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1910" type="veh_mw_passenger" depart="1337.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1911" type="veh_mw_passenger" depart="1337.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1275" type="veh_passenger" depart="1337.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1291" type="veh_passenger" depart="1337.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb774" type="veh_mwb_passenger" depart="1338.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1339" type="veh_passenger" depart="1339.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1913" type="veh_mw_passenger" depart="1339.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1914" type="veh_mw_passenger" depart="1339.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw335" type="truck_mw_truck" depart="1340.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1915" type="veh_mw_passenger" depart="1340.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1917" type="veh_mw_passenger" depart="1341.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb414" type="truck_mwb_truck" depart="1342.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb777" type="veh_mwb_passenger" depart="1343.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1919" type="veh_mw_passenger" depart="1343.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1344" type="veh_passenger" depart="1344.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw336" type="truck_mw_truck" depart="1344.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1921" type="veh_mw_passenger" depart="1344.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb778" type="veh_mwb_passenger" depart="1344.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1922" type="veh_mw_passenger" depart="1345.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1346" type="veh_passenger" depart="1346.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb779" type="veh_mwb_passenger" depart="1346.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1924" type="veh_mw_passenger" depart="1346.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1300" type="veh_passenger" depart="1346.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1925" type="veh_mw_passenger" depart="1347.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb416" type="truck_mwb_truck" depart="1348.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1926" type="veh_mw_passenger" depart="1348.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1927" type="veh_mw_passenger" depart="1348.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1930" type="veh_mw_passenger" depart="1351.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb782" type="veh_mwb_passenger" depart="1351.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1931" type="veh_mw_passenger" depart="1351.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1352" type="veh_passenger" depart="1352.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1932" type="veh_mw_passenger" depart="1352.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb783" type="veh_mwb_passenger" depart="1352.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1933" type="veh_mw_passenger" depart="1353.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1934" type="veh_mw_passenger" depart="1353.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb784" type="veh_mwb_passenger" depart="1354.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1936" type="veh_mw_passenger" depart="1355.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb785" type="veh_mwb_passenger" depart="1356.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb419" type="truck_mwb_truck" depart="1357.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1358" type="veh_passenger" depart="1358.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1941" type="veh_mw_passenger" depart="1358.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb787" type="veh_mwb_passenger" depart="1359.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1360" type="veh_passenger" depart="1360.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw340" type="truck_mw_truck" depart="1360.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1944" type="veh_mw_passenger" depart="1360.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1945" type="veh_mw_passenger" depart="1361.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1362" type="veh_passenger" depart="1362.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb789" type="veh_mwb_passenger" depart="1362.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1363" type="veh_passenger" depart="1363.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1298" type="veh_passenger" depart="1363.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw341" type="truck_mw_truck" depart="1364.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1949" type="veh_mw_passenger" depart="1364.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1365" type="veh_passenger" depart="1365.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw1951" type="veh_mw_passenger" depart="1365.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1954" type="veh_mw_passenger" depart="1367.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1368" type="veh_passenger" depart="1368.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw342" type="truck_mw_truck" depart="1368.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb423" type="truck_mwb_truck" depart="1369.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1956" type="veh_mw_passenger" depart="1369.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb794" type="veh_mwb_passenger" depart="1370.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1958" type="veh_mw_passenger" depart="1370.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1371" type="veh_passenger" depart="1371.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1306" type="veh_passenger" depart="1371.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1959" type="veh_mw_passenger" depart="1371.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb795" type="veh_mwb_passenger" depart="1372.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw343" type="truck_mw_truck" depart="1372.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb424" type="truck_mwb_truck" depart="1372.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1307" type="veh_passenger" depart="1372.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb769" type="veh_mwb_passenger" depart="1372.89" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1962" type="veh_mw_passenger" depart="1373.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb796" type="veh_mwb_passenger" depart="1373.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1964" type="veh_mw_passenger" depart="1374.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb425" type="truck_mwb_truck" depart="1375.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb797" type="veh_mwb_passenger" depart="1375.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1965" type="veh_mw_passenger" depart="1375.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw344" type="truck_mw_truck" depart="1376.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1966" type="veh_mw_passenger" depart="1376.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb798" type="veh_mwb_passenger" depart="1376.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1967" type="veh_mw_passenger" depart="1376.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1377" type="veh_passenger" depart="1377.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb426" type="truck_mwb_truck" depart="1378.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1969" type="veh_mw_passenger" depart="1378.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb799" type="veh_mwb_passenger" depart="1378.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1970" type="veh_mw_passenger" depart="1379.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw345" type="truck_mw_truck" depart="1380.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1972" type="veh_mw_passenger" depart="1380.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1381" type="veh_passenger" depart="1381.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb801" type="veh_mwb_passenger" depart="1381.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1976" type="veh_mw_passenger" depart="1383.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1384" type="veh_passenger" depart="1384.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw346" type="truck_mw_truck" depart="1384.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb428" type="truck_mwb_truck" depart="1384.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb803" type="veh_mwb_passenger" depart="1384.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1979" type="veh_mw_passenger" depart="1385.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1980" type="veh_mw_passenger" depart="1386.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1981" type="veh_mw_passenger" depart="1386.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1324" type="veh_passenger" depart="1386.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb429" type="truck_mwb_truck" depart="1387.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1983" type="veh_mw_passenger" depart="1388.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1323" type="veh_passenger" depart="1388.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1984" type="veh_mw_passenger" depart="1388.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1985" type="veh_mw_passenger" depart="1389.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb758" type="veh_mwb_passenger" depart="1389.83" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057"/>
    </vehicle>
    <vehicle id="truck139" type="truck_truck" depart="1390.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb430" type="truck_mwb_truck" depart="1390.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1325" type="veh_passenger" depart="1390.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1986" type="veh_mw_passenger" depart="1390.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1987" type="veh_mw_passenger" depart="1390.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb807" type="veh_mwb_passenger" depart="1391.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1988" type="veh_mw_passenger" depart="1391.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1392" type="veh_passenger" depart="1392.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb808" type="veh_mwb_passenger" depart="1392.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1990" type="veh_mw_passenger" depart="1393.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1991" type="veh_mw_passenger" depart="1393.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1347" type="veh_passenger" depart="1393.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb809" type="veh_mwb_passenger" depart="1394.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1348" type="veh_passenger" depart="1394.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1993" type="veh_mw_passenger" depart="1395.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1333" type="veh_passenger" depart="1395.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1994" type="veh_mw_passenger" depart="1395.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb432" type="truck_mwb_truck" depart="1396.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1995" type="veh_mw_passenger" depart="1396.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1397" type="veh_passenger" depart="1397.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1996" type="veh_mw_passenger" depart="1397.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb811" type="veh_mwb_passenger" depart="1397.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1997" type="veh_mw_passenger" depart="1397.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1398" type="veh_passenger" depart="1398.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw1998" type="veh_mw_passenger" depart="1398.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1399" type="veh_passenger" depart="1399.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1400" type="veh_passenger" depart="1400.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2000" type="veh_mw_passenger" depart="1400.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw350" type="truck_mw_truck" depart="1400.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2001" type="veh_mw_passenger" depart="1400.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2002" type="veh_mw_passenger" depart="1401.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb814" type="veh_mwb_passenger" depart="1402.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1403" type="veh_passenger" depart="1403.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1404" type="veh_passenger" depart="1404.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw351" type="truck_mw_truck" depart="1404.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2006" type="veh_mw_passenger" depart="1404.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2007" type="veh_mw_passenger" depart="1404.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2008" type="veh_mw_passenger" depart="1405.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb816" type="veh_mwb_passenger" depart="1405.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck136" type="truck_truck" depart="1406.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2010" type="veh_mw_passenger" depart="1407.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw352" type="truck_mw_truck" depart="1408.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2013" type="veh_mw_passenger" depart="1409.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1410" type="veh_passenger" depart="1410.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck141" type="truck_truck" depart="1410.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb437" type="truck_mwb_truck" depart="1411.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2017" type="veh_mw_passenger" depart="1411.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw353" type="truck_mw_truck" depart="1412.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2019" type="veh_mw_passenger" depart="1413.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1414" type="veh_passenger" depart="1414.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2020" type="veh_mw_passenger" depart="1414.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb438" type="truck_mwb_truck" depart="1414.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2021" type="veh_mw_passenger" depart="1414.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2024" type="veh_mw_passenger" depart="1416.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb823" type="veh_mwb_passenger" depart="1416.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck137" type="truck_truck" depart="1416.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1418" type="veh_passenger" depart="1418.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2027" type="veh_mw_passenger" depart="1418.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1419" type="veh_passenger" depart="1419.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1420" type="veh_passenger" depart="1420.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb825" type="veh_mwb_passenger" depart="1420.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb440" type="truck_mwb_truck" depart="1420.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2030" type="veh_mw_passenger" depart="1421.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb826" type="veh_mwb_passenger" depart="1421.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1367" type="veh_passenger" depart="1421.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1422" type="veh_passenger" depart="1422.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2032" type="veh_mw_passenger" depart="1422.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb827" type="veh_mwb_passenger" depart="1423.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2034" type="veh_mw_passenger" depart="1423.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1369" type="veh_passenger" depart="1423.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw356" type="truck_mw_truck" depart="1424.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2035" type="veh_mw_passenger" depart="1424.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1425" type="veh_passenger" depart="1425.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2037" type="veh_mw_passenger" depart="1425.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb442" type="truck_mwb_truck" depart="1426.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1361" type="veh_passenger" depart="1426.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb829" type="veh_mwb_passenger" depart="1426.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2038" type="veh_mw_passenger" depart="1426.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb830" type="veh_mwb_passenger" depart="1428.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb831" type="veh_mwb_passenger" depart="1429.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2045" type="veh_mw_passenger" depart="1431.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb444" type="truck_mwb_truck" depart="1432.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2048" type="veh_mw_passenger" depart="1433.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2049" type="veh_mw_passenger" depart="1434.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb834" type="veh_mwb_passenger" depart="1434.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1435" type="veh_passenger" depart="1435.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2050" type="veh_mw_passenger" depart="1435.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb445" type="truck_mwb_truck" depart="1435.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb835" type="veh_mwb_passenger" depart="1436.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb446" type="truck_mwb_truck" depart="1438.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2055" type="veh_mw_passenger" depart="1438.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw360" type="truck_mw_truck" depart="1440.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb838" type="veh_mwb_passenger" depart="1440.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2060" type="veh_mw_passenger" depart="1442.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb839" type="veh_mwb_passenger" depart="1442.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2061" type="veh_mw_passenger" depart="1442.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2064" type="veh_mw_passenger" depart="1444.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2065" type="veh_mw_passenger" depart="1445.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb841" type="veh_mwb_passenger" depart="1445.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1446" type="veh_passenger" depart="1446.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2066" type="veh_mw_passenger" depart="1446.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2067" type="veh_mw_passenger" depart="1446.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2068" type="veh_mw_passenger" depart="1447.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2069" type="veh_mw_passenger" depart="1448.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb843" type="veh_mwb_passenger" depart="1448.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2070" type="veh_mw_passenger" depart="1449.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1376" type="veh_passenger" depart="1449.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb450" type="truck_mwb_truck" depart="1450.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2072" type="veh_mw_passenger" depart="1450.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1451" type="veh_passenger" depart="1451.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2073" type="veh_mw_passenger" depart="1451.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1389" type="veh_passenger" depart="1451.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1452" type="veh_passenger" depart="1452.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw363" type="truck_mw_truck" depart="1452.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2075" type="veh_mw_passenger" depart="1452.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2076" type="veh_mw_passenger" depart="1453.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb846" type="veh_mwb_passenger" depart="1453.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1454" type="veh_passenger" depart="1454.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2078" type="veh_mw_passenger" depart="1454.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb847" type="veh_mwb_passenger" depart="1455.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1456" type="veh_passenger" depart="1456.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2080" type="veh_mw_passenger" depart="1456.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw364" type="truck_mw_truck" depart="1456.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2081" type="veh_mw_passenger" depart="1456.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb848" type="veh_mwb_passenger" depart="1456.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb849" type="veh_mwb_passenger" depart="1458.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2084" type="veh_mw_passenger" depart="1458.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1412" type="veh_passenger" depart="1458.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb453" type="truck_mwb_truck" depart="1459.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1460" type="veh_passenger" depart="1460.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb850" type="veh_mwb_passenger" depart="1460.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck146" type="truck_truck" depart="1460.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw365" type="truck_mw_truck" depart="1460.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2086" type="veh_mw_passenger" depart="1460.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2087" type="veh_mw_passenger" depart="1460.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2088" type="veh_mw_passenger" depart="1461.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb851" type="veh_mwb_passenger" depart="1461.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb852" type="veh_mwb_passenger" depart="1463.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2092" type="veh_mw_passenger" depart="1464.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb853" type="veh_mwb_passenger" depart="1464.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1465" type="veh_passenger" depart="1465.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb455" type="truck_mwb_truck" depart="1465.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2094" type="veh_mw_passenger" depart="1465.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1466" type="veh_passenger" depart="1466.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb854" type="veh_mwb_passenger" depart="1466.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1467" type="veh_passenger" depart="1467.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2097" type="veh_mw_passenger" depart="1467.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1468" type="veh_passenger" depart="1468.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb456" type="truck_mwb_truck" depart="1468.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2099" type="veh_mw_passenger" depart="1469.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb856" type="veh_mwb_passenger" depart="1469.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2101" type="veh_mw_passenger" depart="1470.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1416" type="veh_passenger" depart="1470.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1471" type="veh_passenger" depart="1471.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2102" type="veh_mw_passenger" depart="1471.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1472" type="veh_passenger" depart="1472.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw368" type="truck_mw_truck" depart="1472.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2104" type="veh_mw_passenger" depart="1472.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2105" type="veh_mw_passenger" depart="1473.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1429" type="veh_passenger" depart="1475.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1476" type="veh_passenger" depart="1476.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb860" type="veh_mwb_passenger" depart="1476.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw369" type="truck_mw_truck" depart="1476.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb861" type="veh_mwb_passenger" depart="1477.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1478" type="veh_passenger" depart="1478.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb862" type="veh_mwb_passenger" depart="1479.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck148" type="truck_truck" depart="1480.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw370" type="truck_mw_truck" depart="1480.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb460" type="truck_mwb_truck" depart="1480.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb863" type="veh_mwb_passenger" depart="1480.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1482" type="veh_passenger" depart="1482.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2118" type="veh_mw_passenger" depart="1482.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb461" type="truck_mwb_truck" depart="1483.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2119" type="veh_mw_passenger" depart="1483.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2120" type="veh_mw_passenger" depart="1484.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2122" type="veh_mw_passenger" depart="1485.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb866" type="veh_mwb_passenger" depart="1485.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb462" type="truck_mwb_truck" depart="1486.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2123" type="veh_mw_passenger" depart="1486.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1487" type="veh_passenger" depart="1487.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb867" type="veh_mwb_passenger" depart="1487.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1488" type="veh_passenger" depart="1488.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw372" type="truck_mw_truck" depart="1488.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2126" type="veh_mw_passenger" depart="1488.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2128" type="veh_mw_passenger" depart="1489.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck149" type="truck_truck" depart="1490.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2129" type="veh_mw_passenger" depart="1490.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1444" type="veh_passenger" depart="1490.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1491" type="veh_passenger" depart="1491.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1492" type="veh_passenger" depart="1492.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw373" type="truck_mw_truck" depart="1492.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb464" type="truck_mwb_truck" depart="1492.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2133" type="veh_mw_passenger" depart="1493.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1494" type="veh_passenger" depart="1494.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb872" type="veh_mwb_passenger" depart="1495.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2137" type="veh_mw_passenger" depart="1495.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw374" type="truck_mw_truck" depart="1496.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2138" type="veh_mw_passenger" depart="1496.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2139" type="veh_mw_passenger" depart="1497.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb466" type="truck_mwb_truck" depart="1498.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb874" type="veh_mwb_passenger" depart="1498.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2141" type="veh_mw_passenger" depart="1498.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1453" type="veh_passenger" depart="1499.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1500" type="veh_passenger" depart="1500.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2143" type="veh_mw_passenger" depart="1500.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2144" type="veh_mw_passenger" depart="1500.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1501" type="veh_passenger" depart="1501.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb467" type="truck_mwb_truck" depart="1501.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1437" type="veh_passenger" depart="1502.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2146" type="veh_mw_passenger" depart="1502.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw376" type="truck_mw_truck" depart="1504.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb468" type="truck_mwb_truck" depart="1504.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2149" type="veh_mw_passenger" depart="1504.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1505" type="veh_passenger" depart="1505.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2150" type="veh_mw_passenger" depart="1505.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2151" type="veh_mw_passenger" depart="1505.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1459" type="veh_passenger" depart="1505.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2152" type="veh_mw_passenger" depart="1506.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1507" type="veh_passenger" depart="1507.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2153" type="veh_mw_passenger" depart="1507.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1442" type="veh_passenger" depart="1507.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw377" type="truck_mw_truck" depart="1508.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2155" type="veh_mw_passenger" depart="1508.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb881" type="veh_mwb_passenger" depart="1509.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb470" type="truck_mwb_truck" depart="1510.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb882" type="veh_mwb_passenger" depart="1511.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1438" type="veh_passenger" depart="1511.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1457" type="veh_passenger" depart="1511.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1512" type="veh_passenger" depart="1512.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw378" type="truck_mw_truck" depart="1512.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2161" type="veh_mw_passenger" depart="1512.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2162" type="veh_mw_passenger" depart="1513.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1514" type="veh_passenger" depart="1514.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2163" type="veh_mw_passenger" depart="1514.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1449" type="veh_passenger" depart="1514.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2164" type="veh_mw_passenger" depart="1514.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1515" type="veh_passenger" depart="1515.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2167" type="veh_mw_passenger" depart="1516.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1517" type="veh_passenger" depart="1517.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2168" type="veh_mw_passenger" depart="1517.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1518" type="veh_passenger" depart="1518.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2169" type="veh_mw_passenger" depart="1518.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2170" type="veh_mw_passenger" depart="1519.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb473" type="truck_mwb_truck" depart="1519.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb887" type="veh_mwb_passenger" depart="1519.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2171" type="veh_mw_passenger" depart="1519.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck152" type="truck_truck" depart="1520.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb888" type="veh_mwb_passenger" depart="1520.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1521" type="veh_passenger" depart="1521.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2174" type="veh_mw_passenger" depart="1521.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1522" type="veh_passenger" depart="1522.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb474" type="truck_mwb_truck" depart="1522.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2175" type="veh_mw_passenger" depart="1522.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1523" type="veh_passenger" depart="1523.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2177" type="veh_mw_passenger" depart="1523.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb890" type="veh_mwb_passenger" depart="1524.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw381" type="truck_mw_truck" depart="1524.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2179" type="veh_mw_passenger" depart="1525.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1526" type="veh_passenger" depart="1526.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2181" type="veh_mw_passenger" depart="1526.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb892" type="veh_mwb_passenger" depart="1527.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb476" type="truck_mwb_truck" depart="1528.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2183" type="veh_mw_passenger" depart="1528.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1529" type="veh_passenger" depart="1529.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1530" type="veh_passenger" depart="1530.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2186" type="veh_mw_passenger" depart="1530.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1469" type="veh_passenger" depart="1531.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb895" type="veh_mwb_passenger" depart="1532.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw383" type="truck_mw_truck" depart="1532.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2189" type="veh_mw_passenger" depart="1532.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb896" type="veh_mwb_passenger" depart="1533.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb478" type="truck_mwb_truck" depart="1534.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2193" type="veh_mw_passenger" depart="1535.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb897" type="veh_mwb_passenger" depart="1535.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2194" type="veh_mw_passenger" depart="1535.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw384" type="truck_mw_truck" depart="1536.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb898" type="veh_mwb_passenger" depart="1536.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1537" type="veh_passenger" depart="1537.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb479" type="truck_mwb_truck" depart="1537.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2196" type="veh_mw_passenger" depart="1537.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2197" type="veh_mw_passenger" depart="1537.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1539" type="veh_passenger" depart="1539.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2200" type="veh_mw_passenger" depart="1540.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb900" type="veh_mwb_passenger" depart="1540.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck154" type="truck_truck" depart="1540.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw385" type="truck_mw_truck" depart="1540.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb480" type="truck_mwb_truck" depart="1540.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2201" type="veh_mw_passenger" depart="1540.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2202" type="veh_mw_passenger" depart="1541.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1495" type="veh_passenger" depart="1541.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1542" type="veh_passenger" depart="1542.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1477" type="veh_passenger" depart="1542.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1543" type="veh_passenger" depart="1543.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb902" type="veh_mwb_passenger" depart="1543.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2205" type="veh_mw_passenger" depart="1543.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw386" type="truck_mw_truck" depart="1544.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2206" type="veh_mw_passenger" depart="1544.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2207" type="veh_mw_passenger" depart="1544.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2208" type="veh_mw_passenger" depart="1545.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1546" type="veh_passenger" depart="1546.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb482" type="truck_mwb_truck" depart="1546.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1473" type="veh_passenger" depart="1546.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1547" type="veh_passenger" depart="1547.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2211" type="veh_mw_passenger" depart="1547.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb483" type="truck_mwb_truck" depart="1549.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2213" type="veh_mw_passenger" depart="1549.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb906" type="veh_mwb_passenger" depart="1549.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1550" type="veh_passenger" depart="1550.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck155" type="truck_truck" depart="1550.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2215" type="veh_mw_passenger" depart="1550.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2216" type="veh_mw_passenger" depart="1551.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2217" type="veh_mw_passenger" depart="1551.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw388" type="truck_mw_truck" depart="1552.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2220" type="veh_mw_passenger" depart="1554.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2221" type="veh_mw_passenger" depart="1554.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2222" type="veh_mw_passenger" depart="1555.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb910" type="veh_mwb_passenger" depart="1556.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw389" type="truck_mw_truck" depart="1556.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2223" type="veh_mw_passenger" depart="1556.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1503" type="veh_passenger" depart="1557.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb486" type="truck_mwb_truck" depart="1558.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2226" type="veh_mw_passenger" depart="1558.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1559" type="veh_passenger" depart="1559.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1560" type="veh_passenger" depart="1560.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw390" type="truck_mw_truck" depart="1560.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2229" type="veh_mw_passenger" depart="1560.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1561" type="veh_passenger" depart="1561.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb487" type="truck_mwb_truck" depart="1561.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2231" type="veh_mw_passenger" depart="1561.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1562" type="veh_passenger" depart="1562.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw391" type="truck_mw_truck" depart="1564.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1502" type="veh_passenger" depart="1564.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1565" type="veh_passenger" depart="1565.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb916" type="veh_mwb_passenger" depart="1565.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2237" type="veh_mw_passenger" depart="1565.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1519" type="veh_passenger" depart="1565.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1567" type="veh_passenger" depart="1567.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb917" type="veh_mwb_passenger" depart="1567.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2239" type="veh_mw_passenger" depart="1567.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1568" type="veh_passenger" depart="1568.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw392" type="truck_mw_truck" depart="1568.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2241" type="veh_mw_passenger" depart="1568.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb918" type="veh_mwb_passenger" depart="1568.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb490" type="truck_mwb_truck" depart="1570.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb919" type="veh_mwb_passenger" depart="1570.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2244" type="veh_mw_passenger" depart="1570.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw393" type="truck_mw_truck" depart="1572.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb921" type="veh_mwb_passenger" depart="1573.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2250" type="veh_mw_passenger" depart="1575.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw394" type="truck_mw_truck" depart="1576.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2254" type="veh_mw_passenger" depart="1577.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1578" type="veh_passenger" depart="1578.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb924" type="veh_mwb_passenger" depart="1578.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb493" type="truck_mwb_truck" depart="1579.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2256" type="veh_mw_passenger" depart="1579.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2257" type="veh_mw_passenger" depart="1579.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1582" type="veh_passenger" depart="1582.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2260" type="veh_mw_passenger" depart="1582.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2261" type="veh_mw_passenger" depart="1582.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb927" type="veh_mwb_passenger" depart="1583.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw396" type="truck_mw_truck" depart="1584.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb495" type="truck_mwb_truck" depart="1585.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2265" type="veh_mw_passenger" depart="1585.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2266" type="veh_mw_passenger" depart="1586.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb929" type="veh_mwb_passenger" depart="1586.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb496" type="truck_mwb_truck" depart="1588.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2269" type="veh_mw_passenger" depart="1588.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1591" type="veh_passenger" depart="1591.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1592" type="veh_passenger" depart="1592.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb933" type="veh_mwb_passenger" depart="1592.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1593" type="veh_passenger" depart="1593.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2276" type="veh_mw_passenger" depart="1593.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2277" type="veh_mw_passenger" depart="1593.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2278" type="veh_mw_passenger" depart="1594.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1596" type="veh_passenger" depart="1596.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2280" type="veh_mw_passenger" depart="1596.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb935" type="veh_mwb_passenger" depart="1596.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw399" type="truck_mw_truck" depart="1596.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2281" type="veh_mw_passenger" depart="1596.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb499" type="truck_mwb_truck" depart="1597.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2283" type="veh_mw_passenger" depart="1598.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2284" type="veh_mw_passenger" depart="1598.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2285" type="veh_mw_passenger" depart="1599.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw400" type="truck_mw_truck" depart="1600.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb500" type="truck_mwb_truck" depart="1600.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb938" type="veh_mwb_passenger" depart="1600.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1601" type="veh_passenger" depart="1601.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1602" type="veh_passenger" depart="1602.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1556" type="veh_passenger" depart="1602.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1603" type="veh_passenger" depart="1603.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb501" type="truck_mwb_truck" depart="1603.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2291" type="veh_mw_passenger" depart="1603.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1549" type="veh_passenger" depart="1603.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1604" type="veh_passenger" depart="1604.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw401" type="truck_mw_truck" depart="1604.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2294" type="veh_mw_passenger" depart="1605.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb502" type="truck_mwb_truck" depart="1606.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1607" type="veh_passenger" depart="1607.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2296" type="veh_mw_passenger" depart="1607.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb942" type="veh_mwb_passenger" depart="1607.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2297" type="veh_mw_passenger" depart="1607.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw402" type="truck_mw_truck" depart="1608.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1609" type="veh_passenger" depart="1609.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck161" type="truck_truck" depart="1610.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1545" type="veh_passenger" depart="1610.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2301" type="veh_mw_passenger" depart="1610.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1612" type="veh_passenger" depart="1612.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb504" type="truck_mwb_truck" depart="1612.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2303" type="veh_mw_passenger" depart="1612.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1613" type="veh_passenger" depart="1613.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2305" type="veh_mw_passenger" depart="1613.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb946" type="veh_mwb_passenger" depart="1613.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2307" type="veh_mw_passenger" depart="1614.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb505" type="truck_mwb_truck" depart="1615.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw404" type="truck_mw_truck" depart="1616.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2309" type="veh_mw_passenger" depart="1616.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb948" type="veh_mwb_passenger" depart="1616.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1617" type="veh_passenger" depart="1617.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2311" type="veh_mw_passenger" depart="1617.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2312" type="veh_mw_passenger" depart="1618.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1619" type="veh_passenger" depart="1619.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1554" type="veh_passenger" depart="1619.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb950" type="veh_mwb_passenger" depart="1620.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw405" type="truck_mw_truck" depart="1620.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1558" type="veh_passenger" depart="1620.75" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb507" type="truck_mwb_truck" depart="1621.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1622" type="veh_passenger" depart="1622.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2318" type="veh_mw_passenger" depart="1622.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1623" type="veh_passenger" depart="1623.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2319" type="veh_mw_passenger" depart="1623.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2320" type="veh_mw_passenger" depart="1624.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2321" type="veh_mw_passenger" depart="1624.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb953" type="veh_mwb_passenger" depart="1624.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb954" type="veh_mwb_passenger" depart="1626.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1553" type="veh_passenger" depart="1626.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2324" type="veh_mw_passenger" depart="1626.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1627" type="veh_passenger" depart="1627.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb509" type="truck_mwb_truck" depart="1627.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2325" type="veh_mw_passenger" depart="1627.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb955" type="veh_mwb_passenger" depart="1628.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw407" type="truck_mw_truck" depart="1628.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2326" type="veh_mw_passenger" depart="1628.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb956" type="veh_mwb_passenger" depart="1629.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb510" type="truck_mwb_truck" depart="1630.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1632" type="veh_passenger" depart="1632.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw408" type="truck_mw_truck" depart="1632.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2332" type="veh_mw_passenger" depart="1632.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb958" type="veh_mwb_passenger" depart="1632.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb511" type="truck_mwb_truck" depart="1633.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1634" type="veh_passenger" depart="1634.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2337" type="veh_mw_passenger" depart="1635.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw409" type="truck_mw_truck" depart="1636.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2339" type="veh_mw_passenger" depart="1637.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb961" type="veh_mwb_passenger" depart="1637.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2344" type="veh_mw_passenger" depart="1640.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb963" type="veh_mwb_passenger" depart="1640.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2345" type="veh_mw_passenger" depart="1641.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1642" type="veh_passenger" depart="1642.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1643" type="veh_passenger" depart="1643.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2348" type="veh_mw_passenger" depart="1643.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb965" type="veh_mwb_passenger" depart="1644.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1579" type="veh_passenger" depart="1644.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb515" type="truck_mwb_truck" depart="1645.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb966" type="veh_mwb_passenger" depart="1645.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck160" type="truck_truck" depart="1646.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2353" type="veh_mw_passenger" depart="1647.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2354" type="veh_mw_passenger" depart="1647.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1648" type="veh_passenger" depart="1648.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb516" type="truck_mwb_truck" depart="1648.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2355" type="veh_mw_passenger" depart="1648.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb968" type="veh_mwb_passenger" depart="1648.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2356" type="veh_mw_passenger" depart="1649.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1585" type="veh_passenger" depart="1650.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb969" type="veh_mwb_passenger" depart="1650.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1651" type="veh_passenger" depart="1651.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb517" type="truck_mwb_truck" depart="1651.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb970" type="veh_mwb_passenger" depart="1652.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2361" type="veh_mw_passenger" depart="1652.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1606" type="veh_passenger" depart="1652.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1654" type="veh_passenger" depart="1654.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb518" type="truck_mwb_truck" depart="1654.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2363" type="veh_mw_passenger" depart="1654.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2364" type="veh_mw_passenger" depart="1654.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1608" type="veh_passenger" depart="1654.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1590" type="veh_passenger" depart="1655.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2365" type="veh_mw_passenger" depart="1655.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw414" type="truck_mw_truck" depart="1656.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2366" type="veh_mw_passenger" depart="1656.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb973" type="veh_mwb_passenger" depart="1656.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2367" type="veh_mw_passenger" depart="1656.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1657" type="veh_passenger" depart="1657.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb519" type="truck_mwb_truck" depart="1657.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2368" type="veh_mw_passenger" depart="1657.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2369" type="veh_mw_passenger" depart="1658.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb974" type="veh_mwb_passenger" depart="1658.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2371" type="veh_mw_passenger" depart="1659.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb975" type="veh_mwb_passenger" depart="1660.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck166" type="truck_truck" depart="1660.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2372" type="veh_mw_passenger" depart="1660.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb976" type="veh_mwb_passenger" depart="1661.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2374" type="veh_mw_passenger" depart="1661.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1662" type="veh_passenger" depart="1662.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2376" type="veh_mw_passenger" depart="1663.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2377" type="veh_mw_passenger" depart="1663.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1664" type="veh_passenger" depart="1664.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw416" type="truck_mw_truck" depart="1664.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1665" type="veh_passenger" depart="1665.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2380" type="veh_mw_passenger" depart="1666.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb522" type="truck_mwb_truck" depart="1666.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb979" type="veh_mwb_passenger" depart="1666.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2381" type="veh_mw_passenger" depart="1666.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1668" type="veh_passenger" depart="1668.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2383" type="veh_mw_passenger" depart="1668.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb523" type="truck_mwb_truck" depart="1669.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2385" type="veh_mw_passenger" depart="1669.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb981" type="veh_mwb_passenger" depart="1669.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2386" type="veh_mw_passenger" depart="1670.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1671" type="veh_passenger" depart="1671.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2388" type="veh_mw_passenger" depart="1671.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb524" type="truck_mwb_truck" depart="1672.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb983" type="veh_mwb_passenger" depart="1672.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2390" type="veh_mw_passenger" depart="1673.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2392" type="veh_mw_passenger" depart="1674.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1675" type="veh_passenger" depart="1675.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1676" type="veh_passenger" depart="1676.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw419" type="truck_mw_truck" depart="1676.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1611" type="veh_passenger" depart="1676.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2395" type="veh_mw_passenger" depart="1676.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1678" type="veh_passenger" depart="1678.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375"/>
    </vehicle>
    <vehicle id="truck_mwb526" type="truck_mwb_truck" depart="1678.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2398" type="veh_mw_passenger" depart="1678.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb987" type="veh_mwb_passenger" depart="1679.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2400" type="veh_mw_passenger" depart="1680.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck168" type="truck_truck" depart="1680.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb988" type="veh_mwb_passenger" depart="1680.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1681" type="veh_passenger" depart="1681.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb527" type="truck_mwb_truck" depart="1681.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2403" type="veh_mw_passenger" depart="1682.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb989" type="veh_mwb_passenger" depart="1682.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2404" type="veh_mw_passenger" depart="1682.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1636" type="veh_passenger" depart="1682.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2405" type="veh_mw_passenger" depart="1683.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2407" type="veh_mw_passenger" depart="1684.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb991" type="veh_mwb_passenger" depart="1685.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1686" type="veh_passenger" depart="1686.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2409" type="veh_mw_passenger" depart="1686.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2410" type="veh_mw_passenger" depart="1687.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb529" type="truck_mwb_truck" depart="1687.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb992" type="veh_mwb_passenger" depart="1687.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1635" type="veh_passenger" depart="1689.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1690" type="veh_passenger" depart="1690.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck169" type="truck_truck" depart="1690.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb530" type="truck_mwb_truck" depart="1690.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb994" type="veh_mwb_passenger" depart="1690.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2415" type="veh_mw_passenger" depart="1690.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1692" type="veh_passenger" depart="1692.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw423" type="truck_mw_truck" depart="1692.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2418" type="veh_mw_passenger" depart="1692.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2419" type="veh_mw_passenger" depart="1693.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1694" type="veh_passenger" depart="1694.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2420" type="veh_mw_passenger" depart="1694.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb997" type="veh_mwb_passenger" depart="1695.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw424" type="truck_mw_truck" depart="1696.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb532" type="truck_mwb_truck" depart="1696.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2423" type="veh_mw_passenger" depart="1696.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb998" type="veh_mwb_passenger" depart="1696.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb999" type="veh_mwb_passenger" depart="1698.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1700" type="veh_passenger" depart="1700.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1000" type="veh_mwb_passenger" depart="1700.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck170" type="truck_truck" depart="1700.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw425" type="truck_mw_truck" depart="1700.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1646" type="veh_passenger" depart="1700.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1001" type="veh_mwb_passenger" depart="1701.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1702" type="veh_passenger" depart="1702.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1703" type="veh_passenger" depart="1703.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2433" type="veh_mw_passenger" depart="1703.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2434" type="veh_mw_passenger" depart="1703.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw426" type="truck_mw_truck" depart="1704.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1003" type="veh_mwb_passenger" depart="1704.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2437" type="veh_mw_passenger" depart="1705.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1004" type="veh_mwb_passenger" depart="1706.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1707" type="veh_passenger" depart="1707.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1708" type="veh_passenger" depart="1708.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb536" type="truck_mwb_truck" depart="1708.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1006" type="veh_mwb_passenger" depart="1709.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb537" type="truck_mwb_truck" depart="1711.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1007" type="veh_mwb_passenger" depart="1711.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1712" type="veh_passenger" depart="1712.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw428" type="truck_mw_truck" depart="1712.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2446" type="veh_mw_passenger" depart="1712.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1008" type="veh_mwb_passenger" depart="1712.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2447" type="veh_mw_passenger" depart="1712.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2448" type="veh_mw_passenger" depart="1713.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1714" type="veh_passenger" depart="1714.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb538" type="truck_mwb_truck" depart="1714.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1715" type="veh_passenger" depart="1715.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2450" type="veh_mw_passenger" depart="1715.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw429" type="truck_mw_truck" depart="1716.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb539" type="truck_mwb_truck" depart="1717.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2453" type="veh_mw_passenger" depart="1717.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2455" type="veh_mw_passenger" depart="1718.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2457" type="veh_mw_passenger" depart="1719.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1720" type="veh_passenger" depart="1720.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck172" type="truck_truck" depart="1720.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw430" type="truck_mw_truck" depart="1720.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb540" type="truck_mwb_truck" depart="1720.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2459" type="veh_mw_passenger" depart="1721.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2461" type="veh_mw_passenger" depart="1722.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb541" type="truck_mwb_truck" depart="1723.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2462" type="veh_mw_passenger" depart="1723.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1724" type="veh_passenger" depart="1724.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2464" type="veh_mw_passenger" depart="1724.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb542" type="truck_mwb_truck" depart="1726.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2466" type="veh_mw_passenger" depart="1726.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2467" type="veh_mw_passenger" depart="1726.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw432" type="truck_mw_truck" depart="1728.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2469" type="veh_mw_passenger" depart="1728.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1018" type="veh_mwb_passenger" depart="1728.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb543" type="truck_mwb_truck" depart="1729.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2471" type="veh_mw_passenger" depart="1729.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1730" type="veh_passenger" depart="1730.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck173" type="truck_truck" depart="1730.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2472" type="veh_mw_passenger" depart="1730.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2474" type="veh_mw_passenger" depart="1731.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1732" type="veh_passenger" depart="1732.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1020" type="veh_mwb_passenger" depart="1732.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb544" type="truck_mwb_truck" depart="1732.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1021" type="veh_mwb_passenger" depart="1733.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2478" type="veh_mw_passenger" depart="1734.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1735" type="veh_passenger" depart="1735.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb545" type="truck_mwb_truck" depart="1735.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1022" type="veh_mwb_passenger" depart="1735.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2479" type="veh_mw_passenger" depart="1735.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2481" type="veh_mw_passenger" depart="1736.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb546" type="truck_mwb_truck" depart="1738.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1024" type="veh_mwb_passenger" depart="1738.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2484" type="veh_mw_passenger" depart="1738.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1684" type="veh_passenger" depart="1738.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2485" type="veh_mw_passenger" depart="1739.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1740" type="veh_passenger" depart="1740.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1025" type="veh_mwb_passenger" depart="1740.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck174" type="truck_truck" depart="1740.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2487" type="veh_mw_passenger" depart="1740.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1742" type="veh_passenger" depart="1742.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2489" type="veh_mw_passenger" depart="1742.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb548" type="truck_mwb_truck" depart="1744.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2492" type="veh_mw_passenger" depart="1744.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1746" type="veh_passenger" depart="1746.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2496" type="veh_mw_passenger" depart="1747.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1030" type="veh_mwb_passenger" depart="1748.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw437" type="truck_mw_truck" depart="1748.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1031" type="veh_mwb_passenger" depart="1749.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2500" type="veh_mw_passenger" depart="1750.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck175" type="truck_truck" depart="1750.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb550" type="truck_mwb_truck" depart="1750.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2501" type="veh_mw_passenger" depart="1750.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1032" type="veh_mwb_passenger" depart="1751.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2502" type="veh_mw_passenger" depart="1751.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1705" type="veh_passenger" depart="1751.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1752" type="veh_passenger" depart="1752.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw438" type="truck_mw_truck" depart="1752.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2503" type="veh_mw_passenger" depart="1752.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2504" type="veh_mw_passenger" depart="1752.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1753" type="veh_passenger" depart="1753.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh1688" type="veh_passenger" depart="1753.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2506" type="veh_mw_passenger" depart="1754.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1034" type="veh_mwb_passenger" depart="1754.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1709" type="veh_passenger" depart="1755.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1756" type="veh_passenger" depart="1756.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1035" type="veh_mwb_passenger" depart="1756.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2509" type="veh_mw_passenger" depart="1756.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1036" type="veh_mwb_passenger" depart="1757.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2511" type="veh_mw_passenger" depart="1757.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1758" type="veh_passenger" depart="1758.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1759" type="veh_passenger" depart="1759.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb553" type="truck_mwb_truck" depart="1759.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2513" type="veh_mw_passenger" depart="1759.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1037" type="veh_mwb_passenger" depart="1759.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2514" type="veh_mw_passenger" depart="1759.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck176" type="truck_truck" depart="1760.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw440" type="truck_mw_truck" depart="1760.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1687" type="veh_passenger" depart="1760.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1038" type="veh_mwb_passenger" depart="1760.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2517" type="veh_mw_passenger" depart="1761.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb554" type="truck_mwb_truck" depart="1762.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375"/>
    </vehicle>
    <vehicle id="veh1689" type="veh_passenger" depart="1762.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2519" type="veh_mw_passenger" depart="1763.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2520" type="veh_mw_passenger" depart="1764.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1040" type="veh_mwb_passenger" depart="1764.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb555" type="truck_mwb_truck" depart="1765.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2522" type="veh_mw_passenger" depart="1765.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1766" type="veh_passenger" depart="1766.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2525" type="veh_mw_passenger" depart="1767.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1768" type="veh_passenger" depart="1768.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mw442" type="truck_mw_truck" depart="1768.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb556" type="truck_mwb_truck" depart="1768.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2526" type="veh_mw_passenger" depart="1768.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2527" type="veh_mw_passenger" depart="1768.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1704" type="veh_passenger" depart="1769.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2529" type="veh_mw_passenger" depart="1770.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1044" type="veh_mwb_passenger" depart="1770.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2530" type="veh_mw_passenger" depart="1771.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb557" type="truck_mwb_truck" depart="1771.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2531" type="veh_mw_passenger" depart="1771.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1772" type="veh_passenger" depart="1772.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2533" type="veh_mw_passenger" depart="1773.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1046" type="veh_mwb_passenger" depart="1773.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2534" type="veh_mw_passenger" depart="1773.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb558" type="truck_mwb_truck" depart="1774.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2535" type="veh_mw_passenger" depart="1774.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw444" type="truck_mw_truck" depart="1776.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2538" type="veh_mw_passenger" depart="1776.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1048" type="veh_mwb_passenger" depart="1776.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb559" type="truck_mwb_truck" depart="1777.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2539" type="veh_mw_passenger" depart="1777.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2540" type="veh_mw_passenger" depart="1778.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1049" type="veh_mwb_passenger" depart="1778.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw445" type="truck_mw_truck" depart="1780.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2543" type="veh_mw_passenger" depart="1780.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2545" type="veh_mw_passenger" depart="1781.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1783" type="veh_passenger" depart="1783.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb561" type="truck_mwb_truck" depart="1783.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2548" type="veh_mw_passenger" depart="1783.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mw446" type="truck_mw_truck" depart="1784.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2549" type="veh_mw_passenger" depart="1784.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1053" type="veh_mwb_passenger" depart="1784.80" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1785" type="veh_passenger" depart="1785.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2550" type="veh_mw_passenger" depart="1785.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb562" type="truck_mwb_truck" depart="1786.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1054" type="veh_mwb_passenger" depart="1786.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1787" type="veh_passenger" depart="1787.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mwb1055" type="veh_mwb_passenger" depart="1788.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2555" type="veh_mw_passenger" depart="1788.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1789" type="veh_passenger" depart="1789.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb563" type="truck_mwb_truck" depart="1789.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2556" type="veh_mw_passenger" depart="1789.20" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1056" type="veh_mwb_passenger" depart="1789.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1790" type="veh_passenger" depart="1790.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2558" type="veh_mw_passenger" depart="1790.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1791" type="veh_passenger" depart="1791.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="truck_mwb564" type="truck_mwb_truck" depart="1792.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2562" type="veh_mw_passenger" depart="1793.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2563" type="veh_mw_passenger" depart="1794.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1059" type="veh_mwb_passenger" depart="1794.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1795" type="veh_passenger" depart="1795.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 151495034 -256366919"/>
    </vehicle>
    <vehicle id="veh_mw2565" type="veh_mw_passenger" depart="1795.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1796" type="veh_passenger" depart="1796.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1060" type="veh_mwb_passenger" depart="1796.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2567" type="veh_mw_passenger" depart="1796.90" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1797" type="veh_passenger" depart="1797.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2568" type="veh_mw_passenger" depart="1797.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mwb1061" type="veh_mwb_passenger" depart="1797.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck_mwb566" type="truck_mwb_truck" depart="1798.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2569" type="veh_mw_passenger" depart="1798.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh_mw2570" type="veh_mw_passenger" depart="1799.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="264306385 264308375 264308383 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1748" type="veh_passenger" depart="1802.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1738" type="veh_passenger" depart="1803.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1749" type="veh_passenger" depart="1814.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1771" type="veh_passenger" depart="1817.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="truck178" type="truck_truck" depart="1834.99" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
    <vehicle id="veh1794" type="veh_passenger" depart="1840.97" departLane="best" departPos="last" departSpeed="max">
        <route edges="256366918 24498409 4054057 264308376"/>
    </vehicle>
</routes>
