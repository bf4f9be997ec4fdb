<?xml version="1.0" encoding="UTF-8"?>
<!-- The SUMO game's own A10KW demand (eclipse-sumo wheel, tools/game/A10KW: the
     osm.passenger*, osm.truck* route files, 1800 s), cut to a10kw_east.net.xml with
     SUMO's tools/route/cutRoutes.py:
       cutRoutes.py a10kw_east.net.xml osm.passenger.rou.xml osm.passenger_mw.rou.xml
         osm.passenger_mwb.rou.xml osm.truck.rou.xml osm.truck_mw.rou.xml
         osm.truck_mwb.rou.xml with the options orig-net=osm.net.xml and min-length=1
     Departure times are extrapolated to the cut's border. Licences: networks/a10kw_east/README.md -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="truck_mw_truck" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="truck" sigma="0.8"/>
    <vType id="truck_mwb_truck" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="truck" sigma="0.8"/>
    <vType id="truck_truck" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="truck" sigma="0.8"/>
    <vType id="veh_mw_passenger" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" sigma="0.8"/>
    <vType id="veh_mwb_passenger" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" sigma="0.8"/>
    <vType id="veh_passenger" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" sigma="0.8"/>
    <vehicle id="veh_mw25" type="veh_mw_passenger" depart="17.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh3" type="veh_passenger" depart="33.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh0" type="veh_passenger" depart="34.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw0" type="veh_mw_passenger" depart="34.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck0" type="truck_truck" depart="34.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw0" type="truck_mw_truck" depart="34.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1" type="veh_mw_passenger" depart="35.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw4" type="veh_mw_passenger" depart="37.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw5" type="veh_mw_passenger" depart="38.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh4" type="veh_passenger" depart="38.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw1" type="truck_mw_truck" depart="38.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw7" type="veh_mw_passenger" depart="39.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw8" type="veh_mw_passenger" depart="40.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh6" type="veh_passenger" depart="40.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw12" type="veh_mw_passenger" depart="42.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw13" type="veh_mw_passenger" depart="43.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw14" type="veh_mw_passenger" depart="44.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh10" type="veh_passenger" depart="44.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw15" type="veh_mw_passenger" depart="45.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh11" type="veh_passenger" depart="45.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw17" type="veh_mw_passenger" depart="46.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh14" type="veh_passenger" depart="48.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw21" type="veh_mw_passenger" depart="49.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw4" type="truck_mw_truck" depart="50.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw24" type="veh_mw_passenger" depart="51.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh12" type="veh_passenger" depart="52.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh13" type="veh_passenger" depart="53.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw28" type="veh_mw_passenger" depart="54.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh20" type="veh_passenger" depart="54.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw5" type="truck_mw_truck" depart="54.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh21" type="veh_passenger" depart="55.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh23" type="veh_passenger" depart="57.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw35" type="veh_mw_passenger" depart="59.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck3" type="truck_truck" depart="60.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh26" type="veh_passenger" depart="60.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw38" type="veh_mw_passenger" depart="61.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw39" type="veh_mw_passenger" depart="61.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw40" type="veh_mw_passenger" depart="62.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw7" type="truck_mw_truck" depart="62.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw91" type="veh_mw_passenger" depart="63.70" departLane="free" departPos="last" departSpeed="max">
        <route edges="151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw43" type="veh_mw_passenger" depart="64.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh31" type="veh_passenger" depart="65.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw45" type="veh_mw_passenger" depart="66.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw8" type="truck_mw_truck" depart="66.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh27" type="veh_passenger" depart="67.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh35" type="veh_passenger" depart="69.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw50" type="veh_mw_passenger" depart="69.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh8" type="veh_passenger" depart="71.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw53" type="veh_mw_passenger" depart="71.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh51" type="veh_passenger" depart="71.70" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh39" type="veh_passenger" depart="73.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh33" type="veh_passenger" depart="73.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw56" type="veh_mw_passenger" depart="73.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw57" type="veh_mw_passenger" depart="74.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh40" type="veh_passenger" depart="74.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck4" type="truck_truck" depart="74.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh41" type="veh_passenger" depart="75.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw60" type="veh_mw_passenger" depart="76.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw61" type="veh_mw_passenger" depart="77.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw63" type="veh_mw_passenger" depart="78.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw65" type="veh_mw_passenger" depart="80.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw68" type="veh_mw_passenger" depart="82.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh48" type="veh_passenger" depart="82.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw12" type="truck_mw_truck" depart="82.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh22" type="veh_passenger" depart="85.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw73" type="veh_mw_passenger" depart="85.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw74" type="veh_mw_passenger" depart="86.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw13" type="truck_mw_truck" depart="86.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh46" type="veh_passenger" depart="86.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw76" type="veh_mw_passenger" depart="87.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw78" type="veh_mw_passenger" depart="89.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh55" type="veh_passenger" depart="89.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw79" type="veh_mw_passenger" depart="89.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw80" type="veh_mw_passenger" depart="90.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw14" type="truck_mw_truck" depart="90.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw81" type="veh_mw_passenger" depart="91.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw82" type="veh_mw_passenger" depart="91.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw83" type="veh_mw_passenger" depart="92.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh60" type="veh_passenger" depart="94.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck6" type="truck_truck" depart="94.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw15" type="truck_mw_truck" depart="94.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw87" type="veh_mw_passenger" depart="95.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw89" type="veh_mw_passenger" depart="96.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh63" type="veh_passenger" depart="97.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw93" type="veh_mw_passenger" depart="99.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw25" type="truck_mw_truck" depart="100.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh66" type="veh_passenger" depart="100.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw95" type="veh_mw_passenger" depart="101.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh61" type="veh_passenger" depart="101.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw97" type="veh_mw_passenger" depart="102.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw17" type="truck_mw_truck" depart="102.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw98" type="veh_mw_passenger" depart="103.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh69" type="veh_passenger" depart="103.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw99" type="veh_mw_passenger" depart="103.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw102" type="veh_mw_passenger" depart="105.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw104" type="veh_mw_passenger" depart="107.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw108" type="veh_mw_passenger" depart="110.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw109" type="veh_mw_passenger" depart="110.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw111" type="veh_mw_passenger" depart="112.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh24" type="veh_passenger" depart="114.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh80" type="veh_passenger" depart="114.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw117" type="veh_mw_passenger" depart="116.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh83" type="veh_passenger" depart="117.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh28" type="veh_passenger" depart="118.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw120" type="veh_mw_passenger" depart="118.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw21" type="truck_mw_truck" depart="118.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw123" type="veh_mw_passenger" depart="120.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw125" type="veh_mw_passenger" depart="122.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw127" type="veh_mw_passenger" depart="123.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh90" type="veh_passenger" depart="124.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw129" type="veh_mw_passenger" depart="124.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh91" type="veh_passenger" depart="125.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw130" type="veh_mw_passenger" depart="125.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh85" type="veh_passenger" depart="125.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh92" type="veh_passenger" depart="126.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh87" type="veh_passenger" depart="127.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw133" type="veh_mw_passenger" depart="127.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw134" type="veh_mw_passenger" depart="128.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw136" type="veh_mw_passenger" depart="129.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh96" type="veh_passenger" depart="130.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw24" type="truck_mw_truck" depart="130.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw138" type="veh_mw_passenger" depart="131.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh97" type="veh_passenger" depart="131.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw141" type="veh_mw_passenger" depart="133.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw142" type="veh_mw_passenger" depart="133.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb0" type="veh_mwb_passenger" depart="134.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck10" type="truck_truck" depart="134.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb0" type="truck_mwb_truck" depart="134.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh94" type="veh_passenger" depart="134.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw144" type="veh_mw_passenger" depart="135.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh101" type="veh_passenger" depart="135.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1" type="veh_mwb_passenger" depart="136.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh102" type="veh_passenger" depart="136.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw147" type="veh_mw_passenger" depart="137.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb1" type="truck_mwb_truck" depart="137.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb25" type="veh_mwb_passenger" depart="140.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw152" type="veh_mw_passenger" depart="140.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb4" type="veh_mwb_passenger" depart="140.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw153" type="veh_mw_passenger" depart="141.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw154" type="veh_mw_passenger" depart="142.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb5" type="veh_mwb_passenger" depart="142.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw155" type="veh_mw_passenger" depart="143.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck8" type="truck_truck" depart="143.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw156" type="veh_mw_passenger" depart="143.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck11" type="truck_truck" depart="144.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw158" type="veh_mw_passenger" depart="145.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb7" type="veh_mwb_passenger" depart="145.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw159" type="veh_mw_passenger" depart="145.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh112" type="veh_passenger" depart="146.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw160" type="veh_mw_passenger" depart="146.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw28" type="truck_mw_truck" depart="146.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb4" type="truck_mwb_truck" depart="146.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw161" type="veh_mw_passenger" depart="147.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb8" type="veh_mwb_passenger" depart="147.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw162" type="veh_mw_passenger" depart="147.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw164" type="veh_mw_passenger" depart="149.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh119" type="veh_passenger" depart="149.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh115" type="veh_passenger" depart="149.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb5" type="truck_mwb_truck" depart="149.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw165" type="veh_mw_passenger" depart="150.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh116" type="veh_passenger" depart="150.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw166" type="veh_mw_passenger" depart="150.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw167" type="veh_mw_passenger" depart="151.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh118" type="veh_passenger" depart="152.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw169" type="veh_mw_passenger" depart="152.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw170" type="veh_mw_passenger" depart="153.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb12" type="veh_mwb_passenger" depart="153.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw171" type="veh_mw_passenger" depart="154.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb13" type="veh_mwb_passenger" depart="155.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb7" type="truck_mwb_truck" depart="155.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw173" type="veh_mw_passenger" depart="155.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh122" type="veh_passenger" depart="156.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb14" type="veh_mwb_passenger" depart="156.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw175" type="veh_mw_passenger" depart="157.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw177" type="veh_mw_passenger" depart="158.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb15" type="veh_mwb_passenger" depart="158.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb8" type="truck_mwb_truck" depart="158.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw178" type="veh_mw_passenger" depart="159.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh126" type="veh_passenger" depart="160.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck12" type="truck_truck" depart="160.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw181" type="veh_mw_passenger" depart="161.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh127" type="veh_passenger" depart="161.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb17" type="veh_mwb_passenger" depart="161.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw186" type="veh_mw_passenger" depart="164.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw187" type="veh_mw_passenger" depart="165.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh125" type="veh_passenger" depart="165.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh132" type="veh_passenger" depart="166.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw190" type="veh_mw_passenger" depart="167.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb21" type="veh_mwb_passenger" depart="168.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh105" type="veh_passenger" depart="168.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh134" type="veh_passenger" depart="168.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw192" type="veh_mw_passenger" depart="168.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw193" type="veh_mw_passenger" depart="169.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb12" type="truck_mwb_truck" depart="170.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck13" type="truck_truck" depart="170.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw195" type="veh_mw_passenger" depart="171.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh108" type="veh_passenger" depart="171.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw196" type="veh_mw_passenger" depart="171.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb24" type="veh_mwb_passenger" depart="172.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh135" type="veh_passenger" depart="173.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb13" type="truck_mwb_truck" depart="173.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw199" type="veh_mw_passenger" depart="173.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313"/>
    </vehicle>
    <vehicle id="veh140" type="veh_passenger" depart="174.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw200" type="veh_mw_passenger" depart="174.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck14" type="truck_truck" depart="174.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw35" type="truck_mw_truck" depart="174.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb25" type="truck_mwb_truck" depart="175.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw202" type="veh_mw_passenger" depart="175.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh142" type="veh_passenger" depart="176.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb14" type="truck_mwb_truck" depart="176.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw203" type="veh_mw_passenger" depart="176.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw204" type="veh_mw_passenger" depart="177.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw205" type="veh_mw_passenger" depart="178.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh144" type="veh_passenger" depart="178.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb28" type="veh_mwb_passenger" depart="179.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw207" type="veh_mw_passenger" depart="179.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh145" type="veh_passenger" depart="179.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb15" type="truck_mwb_truck" depart="179.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw208" type="veh_mw_passenger" depart="180.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw209" type="veh_mw_passenger" depart="180.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh147" type="veh_passenger" depart="181.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw210" type="veh_mw_passenger" depart="181.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh143" type="veh_passenger" depart="183.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw213" type="veh_mw_passenger" depart="183.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh121" type="veh_passenger" depart="184.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh150" type="veh_passenger" depart="184.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw215" type="veh_mw_passenger" depart="185.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb17" type="truck_mwb_truck" depart="185.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh123" type="veh_passenger" depart="186.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw217" type="veh_mw_passenger" depart="186.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw38" type="truck_mw_truck" depart="186.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh124" type="veh_passenger" depart="187.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh156" type="veh_passenger" depart="190.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb35" type="veh_mwb_passenger" depart="190.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw39" type="truck_mw_truck" depart="190.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw223" type="veh_mw_passenger" depart="190.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh151" type="veh_passenger" depart="191.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw225" type="veh_mw_passenger" depart="192.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh158" type="veh_passenger" depart="192.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh159" type="veh_passenger" depart="193.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw40" type="truck_mw_truck" depart="194.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb38" type="veh_mwb_passenger" depart="195.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw230" type="veh_mw_passenger" depart="195.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw231" type="veh_mw_passenger" depart="196.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh162" type="veh_passenger" depart="196.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb39" type="veh_mwb_passenger" depart="196.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh163" type="veh_passenger" depart="197.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb21" type="truck_mwb_truck" depart="197.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw233" type="veh_mw_passenger" depart="197.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb40" type="veh_mwb_passenger" depart="198.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw235" type="veh_mw_passenger" depart="199.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh165" type="veh_passenger" depart="199.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw236" type="veh_mw_passenger" depart="199.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw237" type="veh_mw_passenger" depart="200.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh167" type="veh_passenger" depart="201.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb43" type="veh_mwb_passenger" depart="203.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh164" type="veh_passenger" depart="204.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw244" type="veh_mw_passenger" depart="205.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh171" type="veh_passenger" depart="205.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw245" type="veh_mw_passenger" depart="206.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb45" type="veh_mwb_passenger" depart="206.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw43" type="truck_mw_truck" depart="206.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb24" type="truck_mwb_truck" depart="206.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw246" type="veh_mw_passenger" depart="206.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw248" type="veh_mw_passenger" depart="208.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw249" type="veh_mw_passenger" depart="208.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw250" type="veh_mw_passenger" depart="209.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh180" type="veh_passenger" depart="210.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh177" type="veh_passenger" depart="211.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw253" type="veh_mw_passenger" depart="211.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw256" type="veh_mw_passenger" depart="213.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb50" type="veh_mwb_passenger" depart="214.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw45" type="truck_mw_truck" depart="214.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw258" type="veh_mw_passenger" depart="215.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh181" type="veh_passenger" depart="215.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw260" type="veh_mw_passenger" depart="216.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh179" type="veh_passenger" depart="217.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw261" type="veh_mw_passenger" depart="217.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw262" type="veh_mw_passenger" depart="217.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb28" type="truck_mwb_truck" depart="218.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw263" type="veh_mw_passenger" depart="218.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw264" type="veh_mw_passenger" depart="219.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb53" type="veh_mwb_passenger" depart="219.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw267" type="veh_mw_passenger" depart="221.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw268" type="veh_mw_passenger" depart="222.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh188" type="veh_passenger" depart="222.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw269" type="veh_mw_passenger" depart="222.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb56" type="veh_mwb_passenger" depart="224.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw271" type="veh_mw_passenger" depart="224.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh190" type="veh_passenger" depart="224.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw272" type="veh_mw_passenger" depart="224.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh191" type="veh_passenger" depart="225.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb57" type="veh_mwb_passenger" depart="225.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw275" type="veh_mw_passenger" depart="227.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw276" type="veh_mw_passenger" depart="227.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw277" type="veh_mw_passenger" depart="228.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh194" type="veh_passenger" depart="228.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw280" type="veh_mw_passenger" depart="230.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb60" type="veh_mwb_passenger" depart="230.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw281" type="veh_mw_passenger" depart="231.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh197" type="veh_passenger" depart="231.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw282" type="veh_mw_passenger" depart="231.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb61" type="veh_mwb_passenger" depart="232.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw283" type="veh_mw_passenger" depart="232.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh199" type="veh_passenger" depart="233.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh200" type="veh_passenger" depart="234.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck20" type="truck_truck" depart="234.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw50" type="truck_mw_truck" depart="234.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw286" type="veh_mw_passenger" depart="234.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb63" type="veh_mwb_passenger" depart="235.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw287" type="veh_mw_passenger" depart="235.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw288" type="veh_mw_passenger" depart="236.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh202" type="veh_passenger" depart="236.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw289" type="veh_mw_passenger" depart="236.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw290" type="veh_mw_passenger" depart="237.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb65" type="veh_mwb_passenger" depart="238.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb35" type="truck_mwb_truck" depart="239.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh206" type="veh_passenger" depart="240.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw295" type="veh_mw_passenger" depart="241.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw297" type="veh_mw_passenger" depart="242.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw298" type="veh_mw_passenger" depart="243.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb68" type="veh_mwb_passenger" depart="243.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh209" type="veh_passenger" depart="243.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck21" type="truck_truck" depart="244.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw301" type="veh_mw_passenger" depart="245.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb91" type="veh_mwb_passenger" depart="245.60" departLane="free" departPos="last" departSpeed="max">
        <route edges="151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw302" type="veh_mw_passenger" depart="245.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh212" type="veh_passenger" depart="246.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw53" type="truck_mw_truck" depart="246.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw303" type="veh_mw_passenger" depart="246.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw304" type="veh_mw_passenger" depart="247.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh185" type="veh_passenger" depart="248.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb38" type="truck_mwb_truck" depart="248.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw306" type="veh_mw_passenger" depart="248.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb73" type="veh_mwb_passenger" depart="251.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw310" type="veh_mw_passenger" depart="251.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb39" type="truck_mwb_truck" depart="251.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw311" type="veh_mw_passenger" depart="252.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh218" type="veh_passenger" depart="252.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb74" type="veh_mwb_passenger" depart="252.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh219" type="veh_passenger" depart="253.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw314" type="veh_mw_passenger" depart="254.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh220" type="veh_passenger" depart="254.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb40" type="truck_mwb_truck" depart="254.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh221" type="veh_passenger" depart="255.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb76" type="veh_mwb_passenger" depart="256.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh193" type="veh_passenger" depart="256.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw317" type="veh_mw_passenger" depart="256.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh222" type="veh_passenger" depart="256.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh217" type="veh_passenger" depart="257.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw320" type="veh_mw_passenger" depart="258.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw56" type="truck_mw_truck" depart="258.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb78" type="veh_mwb_passenger" depart="259.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw322" type="veh_mw_passenger" depart="259.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw323" type="veh_mw_passenger" depart="260.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb79" type="veh_mwb_passenger" depart="260.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb80" type="veh_mwb_passenger" depart="262.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw57" type="truck_mw_truck" depart="262.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw326" type="veh_mw_passenger" depart="262.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw327" type="veh_mw_passenger" depart="263.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh229" type="veh_passenger" depart="263.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb43" type="truck_mwb_truck" depart="263.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw328" type="veh_mw_passenger" depart="264.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb81" type="veh_mwb_passenger" depart="264.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck23" type="truck_truck" depart="264.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw329" type="veh_mw_passenger" depart="264.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh231" type="veh_passenger" depart="265.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw330" type="veh_mw_passenger" depart="265.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb82" type="veh_mwb_passenger" depart="265.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw331" type="veh_mw_passenger" depart="266.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh232" type="veh_passenger" depart="266.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw332" type="veh_mw_passenger" depart="266.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb83" type="veh_mwb_passenger" depart="267.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw334" type="veh_mw_passenger" depart="268.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh235" type="veh_passenger" depart="269.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb45" type="truck_mwb_truck" depart="269.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw337" type="veh_mw_passenger" depart="270.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw338" type="veh_mw_passenger" depart="271.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw339" type="veh_mw_passenger" depart="271.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh238" type="veh_passenger" depart="272.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh239" type="veh_passenger" depart="273.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb87" type="veh_mwb_passenger" depart="273.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh184" type="veh_passenger" depart="274.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh240" type="veh_passenger" depart="274.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw60" type="truck_mw_truck" depart="274.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb89" type="veh_mwb_passenger" depart="276.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw347" type="veh_mw_passenger" depart="277.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw348" type="veh_mw_passenger" depart="278.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh244" type="veh_passenger" depart="278.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw61" type="truck_mw_truck" depart="278.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw349" type="veh_mw_passenger" depart="278.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh247" type="veh_passenger" depart="281.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw354" type="veh_mw_passenger" depart="282.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw355" type="veh_mw_passenger" depart="283.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck22" type="truck_truck" depart="283.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb93" type="veh_mwb_passenger" depart="283.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh249" type="veh_passenger" depart="283.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh254" type="veh_passenger" depart="284.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw357" type="veh_mw_passenger" depart="284.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh250" type="veh_passenger" depart="284.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb50" type="truck_mwb_truck" depart="284.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw358" type="veh_mw_passenger" depart="285.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw359" type="veh_mw_passenger" depart="285.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb95" type="veh_mwb_passenger" depart="286.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw63" type="truck_mw_truck" depart="286.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw361" type="veh_mw_passenger" depart="287.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw362" type="veh_mw_passenger" depart="287.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh226" type="veh_passenger" depart="289.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb97" type="veh_mwb_passenger" depart="289.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw366" type="veh_mw_passenger" depart="290.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb98" type="veh_mwb_passenger" depart="291.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw367" type="veh_mw_passenger" depart="291.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh257" type="veh_passenger" depart="291.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb99" type="veh_mwb_passenger" depart="292.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh230" type="veh_passenger" depart="293.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb53" type="truck_mwb_truck" depart="293.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw371" type="veh_mw_passenger" depart="294.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck26" type="truck_truck" depart="294.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw65" type="truck_mw_truck" depart="294.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw375" type="veh_mw_passenger" depart="297.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh234" type="veh_passenger" depart="297.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh263" type="veh_passenger" depart="297.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb102" type="veh_mwb_passenger" depart="297.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw379" type="veh_mw_passenger" depart="299.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh266" type="veh_passenger" depart="300.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw380" type="veh_mw_passenger" depart="300.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb104" type="veh_mwb_passenger" depart="300.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh267" type="veh_passenger" depart="301.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw382" type="veh_mw_passenger" depart="301.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb56" type="truck_mwb_truck" depart="302.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh270" type="veh_passenger" depart="304.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw387" type="veh_mw_passenger" depart="305.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb57" type="truck_mwb_truck" depart="305.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw68" type="truck_mw_truck" depart="306.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb108" type="veh_mwb_passenger" depart="307.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh274" type="veh_passenger" depart="308.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb109" type="veh_mwb_passenger" depart="308.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh275" type="veh_passenger" depart="309.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck27" type="truck_truck" depart="310.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw395" type="veh_mw_passenger" depart="311.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb111" type="veh_mwb_passenger" depart="312.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw397" type="veh_mw_passenger" depart="312.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh278" type="veh_passenger" depart="312.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw398" type="veh_mw_passenger" depart="313.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb60" type="truck_mwb_truck" depart="314.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh252" type="veh_passenger" depart="315.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw403" type="veh_mw_passenger" depart="316.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh283" type="veh_passenger" depart="317.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb61" type="truck_mwb_truck" depart="317.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw406" type="veh_mw_passenger" depart="318.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh285" type="veh_passenger" depart="319.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh286" type="veh_passenger" depart="320.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw410" type="veh_mw_passenger" depart="321.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb117" type="veh_mwb_passenger" depart="321.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw411" type="veh_mw_passenger" depart="322.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh292" type="veh_passenger" depart="322.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh288" type="veh_passenger" depart="322.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw412" type="veh_mw_passenger" depart="322.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh289" type="veh_passenger" depart="323.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb63" type="truck_mwb_truck" depart="323.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw413" type="veh_mw_passenger" depart="323.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh290" type="veh_passenger" depart="324.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw415" type="veh_mw_passenger" depart="325.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw417" type="veh_mw_passenger" depart="326.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb120" type="veh_mwb_passenger" depart="326.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw73" type="truck_mw_truck" depart="326.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw418" type="veh_mw_passenger" depart="327.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh293" type="veh_passenger" depart="327.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh294" type="veh_passenger" depart="328.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw420" type="veh_mw_passenger" depart="328.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw421" type="veh_mw_passenger" depart="329.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh295" type="veh_passenger" depart="329.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb65" type="truck_mwb_truck" depart="329.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw422" type="veh_mw_passenger" depart="329.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck24" type="truck_truck" depart="330.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh296" type="veh_passenger" depart="330.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw74" type="truck_mw_truck" depart="330.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb123" type="veh_mwb_passenger" depart="331.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh242" type="veh_passenger" depart="332.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw427" type="veh_mw_passenger" depart="333.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh299" type="veh_passenger" depart="333.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb125" type="veh_mwb_passenger" depart="334.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw431" type="veh_mw_passenger" depart="336.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh302" type="veh_passenger" depart="336.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw433" type="veh_mw_passenger" depart="337.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb127" type="veh_mwb_passenger" depart="337.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw434" type="veh_mw_passenger" depart="338.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh304" type="veh_passenger" depart="338.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw76" type="truck_mw_truck" depart="338.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb68" type="truck_mwb_truck" depart="338.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw435" type="veh_mw_passenger" depart="339.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw436" type="veh_mw_passenger" depart="339.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh277" type="veh_passenger" depart="340.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb129" type="veh_mwb_passenger" depart="340.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw439" type="veh_mw_passenger" depart="341.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh279" type="veh_passenger" depart="342.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb130" type="veh_mwb_passenger" depart="342.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw441" type="veh_mw_passenger" depart="343.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck31" type="truck_truck" depart="344.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw443" type="veh_mw_passenger" depart="344.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh311" type="veh_passenger" depart="345.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw78" type="truck_mw_truck" depart="346.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb133" type="veh_mwb_passenger" depart="347.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw447" type="veh_mw_passenger" depart="347.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw448" type="veh_mw_passenger" depart="348.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw449" type="veh_mw_passenger" depart="348.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb134" type="veh_mwb_passenger" depart="348.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw424" type="veh_mw_passenger" depart="350.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw451" type="veh_mw_passenger" depart="350.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw79" type="truck_mw_truck" depart="350.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw452" type="veh_mw_passenger" depart="350.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb136" type="veh_mwb_passenger" depart="352.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw454" type="veh_mw_passenger" depart="352.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh318" type="veh_passenger" depart="352.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh319" type="veh_passenger" depart="353.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb73" type="truck_mwb_truck" depart="353.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh291" type="veh_passenger" depart="354.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw457" type="veh_mw_passenger" depart="354.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw80" type="truck_mw_truck" depart="354.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw458" type="veh_mw_passenger" depart="355.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb138" type="veh_mwb_passenger" depart="355.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw459" type="veh_mw_passenger" depart="355.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb74" type="truck_mwb_truck" depart="356.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh324" type="veh_passenger" depart="358.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw81" type="truck_mw_truck" depart="358.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw463" type="veh_mw_passenger" depart="358.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh325" type="veh_passenger" depart="359.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw465" type="veh_mw_passenger" depart="360.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb141" type="veh_mwb_passenger" depart="360.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh326" type="veh_passenger" depart="360.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb142" type="veh_mwb_passenger" depart="361.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw82" type="truck_mw_truck" depart="362.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb76" type="truck_mwb_truck" depart="362.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw469" type="veh_mw_passenger" depart="362.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh329" type="veh_passenger" depart="363.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw91" type="truck_mw_truck" depart="364.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw471" type="veh_mw_passenger" depart="364.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw472" type="veh_mw_passenger" depart="364.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb144" type="veh_mwb_passenger" depart="364.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw83" type="truck_mw_truck" depart="366.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw475" type="veh_mw_passenger" depart="367.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw477" type="veh_mw_passenger" depart="368.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb78" type="truck_mwb_truck" depart="368.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb147" type="veh_mwb_passenger" depart="369.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck28" type="truck_truck" depart="370.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck33" type="truck_truck" depart="370.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw481" type="veh_mw_passenger" depart="371.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb79" type="truck_mwb_truck" depart="371.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb91" type="truck_mwb_truck" depart="373.00" departLane="free" departPos="last" departSpeed="max">
        <route edges="151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw484" type="veh_mw_passenger" depart="373.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw485" type="veh_mw_passenger" depart="374.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb80" type="truck_mwb_truck" depart="374.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh334" type="veh_passenger" depart="374.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh341" type="veh_passenger" depart="375.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw488" type="veh_mw_passenger" depart="376.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw489" type="veh_mw_passenger" depart="376.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh339" type="veh_passenger" depart="377.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb81" type="truck_mwb_truck" depart="377.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb152" type="veh_mwb_passenger" depart="377.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw491" type="veh_mw_passenger" depart="378.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw492" type="veh_mw_passenger" depart="378.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb153" type="veh_mwb_passenger" depart="379.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw494" type="veh_mw_passenger" depart="380.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh346" type="veh_passenger" depart="380.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb82" type="truck_mwb_truck" depart="380.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb154" type="veh_mwb_passenger" depart="380.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw497" type="veh_mw_passenger" depart="382.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh348" type="veh_passenger" depart="382.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb155" type="veh_mwb_passenger" depart="382.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw87" type="truck_mw_truck" depart="382.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw498" type="veh_mw_passenger" depart="383.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh349" type="veh_passenger" depart="383.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb83" type="truck_mwb_truck" depart="383.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb156" type="veh_mwb_passenger" depart="384.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh350" type="veh_passenger" depart="384.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck35" type="truck_truck" depart="384.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw503" type="veh_mw_passenger" depart="386.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb158" type="veh_mwb_passenger" depart="387.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh353" type="veh_passenger" depart="387.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw506" type="veh_mw_passenger" depart="388.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb159" type="veh_mwb_passenger" depart="388.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh351" type="veh_passenger" depart="389.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw508" type="veh_mw_passenger" depart="390.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb160" type="veh_mwb_passenger" depart="390.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw89" type="truck_mw_truck" depart="390.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb161" type="veh_mwb_passenger" depart="392.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh358" type="veh_passenger" depart="392.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw512" type="veh_mw_passenger" depart="392.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw513" type="veh_mw_passenger" depart="393.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb162" type="veh_mwb_passenger" depart="393.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw514" type="veh_mw_passenger" depart="394.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh361" type="veh_passenger" depart="395.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb87" type="truck_mwb_truck" depart="395.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh362" type="veh_passenger" depart="396.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb164" type="veh_mwb_passenger" depart="396.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh363" type="veh_passenger" depart="397.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw520" type="veh_mw_passenger" depart="398.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb165" type="veh_mwb_passenger" depart="398.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb166" type="veh_mwb_passenger" depart="400.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh366" type="veh_passenger" depart="400.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb89" type="truck_mwb_truck" depart="401.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb167" type="veh_mwb_passenger" depart="401.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw525" type="veh_mw_passenger" depart="402.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh368" type="veh_passenger" depart="402.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh313" type="veh_passenger" depart="403.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh340" type="veh_passenger" depart="403.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw528" type="veh_mw_passenger" depart="404.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh364" type="veh_passenger" depart="404.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb169" type="veh_mwb_passenger" depart="404.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh371" type="veh_passenger" depart="405.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw531" type="veh_mw_passenger" depart="406.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb170" type="veh_mwb_passenger" depart="406.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw93" type="truck_mw_truck" depart="406.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh373" type="veh_passenger" depart="407.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb171" type="veh_mwb_passenger" depart="408.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw534" type="veh_mw_passenger" depart="408.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw535" type="veh_mw_passenger" depart="409.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh375" type="veh_passenger" depart="409.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh370" type="veh_passenger" depart="410.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb173" type="veh_mwb_passenger" depart="411.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb93" type="truck_mwb_truck" depart="413.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb175" type="veh_mwb_passenger" depart="414.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw95" type="truck_mw_truck" depart="414.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh382" type="veh_passenger" depart="416.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw547" type="veh_mw_passenger" depart="417.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh383" type="veh_passenger" depart="417.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb177" type="veh_mwb_passenger" depart="417.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw549" type="veh_mw_passenger" depart="418.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb178" type="veh_mwb_passenger" depart="419.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb95" type="truck_mwb_truck" depart="419.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw551" type="veh_mw_passenger" depart="420.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh386" type="veh_passenger" depart="420.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw552" type="veh_mw_passenger" depart="420.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh387" type="veh_passenger" depart="421.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh388" type="veh_passenger" depart="422.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw97" type="truck_mw_truck" depart="422.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh389" type="veh_passenger" depart="423.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb181" type="veh_mwb_passenger" depart="424.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck39" type="truck_truck" depart="424.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb97" type="truck_mwb_truck" depart="425.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh392" type="veh_passenger" depart="426.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw560" type="veh_mw_passenger" depart="426.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw98" type="truck_mw_truck" depart="426.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh393" type="veh_passenger" depart="427.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb98" type="truck_mwb_truck" depart="428.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw565" type="veh_mw_passenger" depart="430.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh396" type="veh_passenger" depart="430.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw99" type="truck_mw_truck" depart="430.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb99" type="truck_mwb_truck" depart="431.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw568" type="veh_mw_passenger" depart="432.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb186" type="veh_mwb_passenger" depart="432.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh398" type="veh_passenger" depart="432.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw569" type="veh_mw_passenger" depart="432.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb187" type="veh_mwb_passenger" depart="433.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw571" type="veh_mw_passenger" depart="434.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh400" type="veh_passenger" depart="434.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck40" type="truck_truck" depart="434.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh401" type="veh_passenger" depart="435.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw573" type="veh_mw_passenger" depart="435.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw574" type="veh_mw_passenger" depart="436.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw577" type="veh_mw_passenger" depart="438.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh404" type="veh_passenger" depart="438.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb190" type="veh_mwb_passenger" depart="438.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh405" type="veh_passenger" depart="439.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw579" type="veh_mw_passenger" depart="439.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh406" type="veh_passenger" depart="440.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw580" type="veh_mw_passenger" depart="440.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb102" type="truck_mwb_truck" depart="440.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw581" type="veh_mw_passenger" depart="441.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh407" type="veh_passenger" depart="441.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb192" type="veh_mwb_passenger" depart="441.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh408" type="veh_passenger" depart="442.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw102" type="truck_mw_truck" depart="442.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb193" type="veh_mwb_passenger" depart="443.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw585" type="veh_mw_passenger" depart="444.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck41" type="truck_truck" depart="444.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw587" type="veh_mw_passenger" depart="445.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw588" type="veh_mw_passenger" depart="446.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb195" type="veh_mwb_passenger" depart="446.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb104" type="truck_mwb_truck" depart="446.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh413" type="veh_passenger" depart="447.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb196" type="veh_mwb_passenger" depart="448.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw591" type="veh_mw_passenger" depart="448.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw592" type="veh_mw_passenger" depart="448.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw593" type="veh_mw_passenger" depart="449.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw104" type="truck_mw_truck" depart="450.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh417" type="veh_passenger" depart="451.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw597" type="veh_mw_passenger" depart="452.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb199" type="veh_mwb_passenger" depart="452.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313"/>
    </vehicle>
    <vehicle id="veh_mw598" type="veh_mw_passenger" depart="453.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh420" type="veh_passenger" depart="454.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw600" type="veh_mw_passenger" depart="454.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb200" type="veh_mwb_passenger" depart="454.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh421" type="veh_passenger" depart="455.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb202" type="veh_mwb_passenger" depart="457.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw605" type="veh_mw_passenger" depart="458.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh424" type="veh_passenger" depart="458.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb108" type="truck_mwb_truck" depart="458.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw606" type="veh_mw_passenger" depart="458.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb203" type="veh_mwb_passenger" depart="459.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw607" type="veh_mw_passenger" depart="459.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh425" type="veh_passenger" depart="459.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh426" type="veh_passenger" depart="460.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw609" type="veh_mw_passenger" depart="460.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb204" type="veh_mwb_passenger" depart="460.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw610" type="veh_mw_passenger" depart="461.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb109" type="truck_mwb_truck" depart="461.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw611" type="veh_mw_passenger" depart="462.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh428" type="veh_passenger" depart="462.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb205" type="veh_mwb_passenger" depart="462.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh422" type="veh_passenger" depart="462.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw612" type="veh_mw_passenger" depart="462.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw614" type="veh_mw_passenger" depart="464.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb207" type="veh_mwb_passenger" depart="465.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw617" type="veh_mw_passenger" depart="466.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw108" type="truck_mw_truck" depart="466.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb208" type="veh_mwb_passenger" depart="467.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh433" type="veh_passenger" depart="467.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb111" type="truck_mwb_truck" depart="467.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw620" type="veh_mw_passenger" depart="468.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb209" type="veh_mwb_passenger" depart="468.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw621" type="veh_mw_passenger" depart="469.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh429" type="veh_passenger" depart="469.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw622" type="veh_mw_passenger" depart="469.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb210" type="veh_mwb_passenger" depart="470.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw109" type="truck_mw_truck" depart="470.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh430" type="veh_passenger" depart="470.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw623" type="veh_mw_passenger" depart="470.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw625" type="veh_mw_passenger" depart="472.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw627" type="veh_mw_passenger" depart="473.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw628" type="veh_mw_passenger" depart="474.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh440" type="veh_passenger" depart="474.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw629" type="veh_mw_passenger" depart="474.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb213" type="veh_mwb_passenger" depart="475.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw631" type="veh_mw_passenger" depart="476.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw633" type="veh_mw_passenger" depart="477.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb215" type="veh_mwb_passenger" depart="478.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw111" type="truck_mw_truck" depart="478.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw636" type="veh_mw_passenger" depart="479.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw637" type="veh_mw_passenger" depart="480.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw638" type="veh_mw_passenger" depart="481.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh447" type="veh_passenger" depart="481.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb217" type="veh_mwb_passenger" depart="481.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh448" type="veh_passenger" depart="482.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw641" type="veh_mw_passenger" depart="483.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh453" type="veh_passenger" depart="483.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw642" type="veh_mw_passenger" depart="483.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw643" type="veh_mw_passenger" depart="484.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw644" type="veh_mw_passenger" depart="485.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb117" type="truck_mwb_truck" depart="485.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh423" type="veh_passenger" depart="486.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw647" type="veh_mw_passenger" depart="487.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh454" type="veh_passenger" depart="488.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw650" type="veh_mw_passenger" depart="489.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh456" type="veh_passenger" depart="490.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw652" type="veh_mw_passenger" depart="490.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb223" type="veh_mwb_passenger" depart="491.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh457" type="veh_passenger" depart="491.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh458" type="veh_passenger" depart="492.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw655" type="veh_mw_passenger" depart="493.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh459" type="veh_passenger" depart="493.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw656" type="veh_mw_passenger" depart="493.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw657" type="veh_mw_passenger" depart="494.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh460" type="veh_passenger" depart="494.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb225" type="veh_mwb_passenger" depart="494.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb120" type="truck_mwb_truck" depart="494.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw658" type="veh_mw_passenger" depart="495.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh461" type="veh_passenger" depart="495.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw659" type="veh_mw_passenger" depart="495.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh464" type="veh_passenger" depart="498.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw663" type="veh_mw_passenger" depart="498.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212"/>
    </vehicle>
    <vehicle id="veh466" type="veh_passenger" depart="500.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck46" type="truck_truck" depart="500.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw666" type="veh_mw_passenger" depart="500.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh472" type="veh_passenger" depart="502.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh468" type="veh_passenger" depart="502.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb230" type="veh_mwb_passenger" depart="502.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw117" type="truck_mw_truck" depart="502.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw669" type="veh_mw_passenger" depart="502.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh469" type="veh_passenger" depart="503.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw670" type="veh_mw_passenger" depart="503.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb123" type="truck_mwb_truck" depart="503.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb231" type="veh_mwb_passenger" depart="504.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw671" type="veh_mw_passenger" depart="504.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw672" type="veh_mw_passenger" depart="504.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw674" type="veh_mw_passenger" depart="506.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw675" type="veh_mw_passenger" depart="507.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb233" type="veh_mwb_passenger" depart="507.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh445" type="veh_passenger" depart="508.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw677" type="veh_mw_passenger" depart="508.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw590" type="veh_mw_passenger" depart="509.49" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374"/>
    </vehicle>
    <vehicle id="truck_mwb125" type="truck_mwb_truck" depart="509.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw679" type="veh_mw_passenger" depart="509.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb235" type="veh_mwb_passenger" depart="510.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw681" type="veh_mw_passenger" depart="511.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb236" type="veh_mwb_passenger" depart="512.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh449" type="veh_passenger" depart="512.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw684" type="veh_mw_passenger" depart="513.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh479" type="veh_passenger" depart="513.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb237" type="veh_mwb_passenger" depart="513.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh480" type="veh_passenger" depart="514.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck48" type="truck_truck" depart="514.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw120" type="truck_mw_truck" depart="514.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw687" type="veh_mw_passenger" depart="515.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb127" type="truck_mwb_truck" depart="515.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw688" type="veh_mw_passenger" depart="516.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw689" type="veh_mw_passenger" depart="516.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh478" type="veh_passenger" depart="518.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw692" type="veh_mw_passenger" depart="518.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw694" type="veh_mw_passenger" depart="520.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb129" type="truck_mwb_truck" depart="521.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh481" type="veh_passenger" depart="521.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw697" type="veh_mw_passenger" depart="522.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw698" type="veh_mw_passenger" depart="523.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh489" type="veh_passenger" depart="523.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040"/>
    </vehicle>
    <vehicle id="veh_mw700" type="veh_mw_passenger" depart="524.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb130" type="truck_mwb_truck" depart="524.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb244" type="veh_mwb_passenger" depart="524.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh491" type="veh_passenger" depart="525.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb245" type="veh_mwb_passenger" depart="526.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw123" type="truck_mw_truck" depart="526.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw703" type="veh_mw_passenger" depart="526.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw704" type="veh_mw_passenger" depart="527.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh493" type="veh_passenger" depart="527.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw705" type="veh_mw_passenger" depart="528.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb246" type="veh_mwb_passenger" depart="528.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh495" type="veh_passenger" depart="529.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh500" type="veh_passenger" depart="530.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck51" type="truck_truck" depart="530.70" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw709" type="veh_mw_passenger" depart="530.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb248" type="veh_mwb_passenger" depart="531.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw710" type="veh_mw_passenger" depart="531.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw711" type="veh_mw_passenger" depart="532.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw712" type="veh_mw_passenger" depart="532.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb249" type="veh_mwb_passenger" depart="532.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb133" type="truck_mwb_truck" depart="533.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb250" type="veh_mwb_passenger" depart="534.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw125" type="truck_mw_truck" depart="534.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb134" type="truck_mwb_truck" depart="536.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw718" type="veh_mw_passenger" depart="537.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw630" type="veh_mw_passenger" depart="537.49" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313"/>
    </vehicle>
    <vehicle id="veh503" type="veh_passenger" depart="537.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw719" type="veh_mw_passenger" depart="537.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw769" type="veh_mw_passenger" depart="538.30" departLane="free" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh504" type="veh_passenger" depart="538.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw720" type="veh_mw_passenger" depart="538.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw721" type="veh_mw_passenger" depart="539.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb253" type="veh_mwb_passenger" depart="539.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh506" type="veh_passenger" depart="540.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw723" type="veh_mw_passenger" depart="540.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw724" type="veh_mw_passenger" depart="541.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw725" type="veh_mw_passenger" depart="542.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh508" type="veh_passenger" depart="542.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw127" type="truck_mw_truck" depart="542.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb136" type="truck_mwb_truck" depart="542.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw726" type="veh_mw_passenger" depart="542.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw727" type="veh_mw_passenger" depart="543.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw728" type="veh_mw_passenger" depart="544.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb256" type="veh_mwb_passenger" depart="544.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh507" type="veh_passenger" depart="545.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw730" type="veh_mw_passenger" depart="545.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh512" type="veh_passenger" depart="546.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw732" type="veh_mw_passenger" depart="546.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb258" type="veh_mwb_passenger" depart="547.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh513" type="veh_passenger" depart="547.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw733" type="veh_mw_passenger" depart="547.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw734" type="veh_mw_passenger" depart="548.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb138" type="truck_mwb_truck" depart="548.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw736" type="veh_mw_passenger" depart="549.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw737" type="veh_mw_passenger" depart="550.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb260" type="veh_mwb_passenger" depart="550.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw129" type="truck_mw_truck" depart="550.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw738" type="veh_mw_passenger" depart="551.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb261" type="veh_mwb_passenger" depart="552.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh518" type="veh_passenger" depart="552.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb262" type="veh_mwb_passenger" depart="553.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw130" type="truck_mw_truck" depart="554.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw743" type="veh_mw_passenger" depart="554.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb263" type="veh_mwb_passenger" depart="555.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw745" type="veh_mw_passenger" depart="556.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb264" type="veh_mwb_passenger" depart="556.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw747" type="veh_mw_passenger" depart="557.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh523" type="veh_passenger" depart="557.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb141" type="truck_mwb_truck" depart="557.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw749" type="veh_mw_passenger" depart="558.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh525" type="veh_passenger" depart="559.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw750" type="veh_mw_passenger" depart="559.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw751" type="veh_mw_passenger" depart="560.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb142" type="truck_mwb_truck" depart="560.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb267" type="veh_mwb_passenger" depart="561.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw755" type="veh_mw_passenger" depart="563.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb268" type="veh_mwb_passenger" depart="563.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh529" type="veh_passenger" depart="563.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw757" type="veh_mw_passenger" depart="564.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb269" type="veh_mwb_passenger" depart="564.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw758" type="veh_mw_passenger" depart="565.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw759" type="veh_mw_passenger" depart="565.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh532" type="veh_passenger" depart="566.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw760" type="veh_mw_passenger" depart="566.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw133" type="truck_mw_truck" depart="566.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb144" type="truck_mwb_truck" depart="566.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb271" type="veh_mwb_passenger" depart="568.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw763" type="veh_mw_passenger" depart="568.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb272" type="veh_mwb_passenger" depart="569.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw765" type="veh_mw_passenger" depart="570.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh536" type="veh_passenger" depart="570.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw134" type="truck_mw_truck" depart="570.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw678" type="veh_mw_passenger" depart="571.09" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374"/>
    </vehicle>
    <vehicle id="veh_mw767" type="veh_mw_passenger" depart="571.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh509" type="veh_passenger" depart="572.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh539" type="veh_passenger" depart="573.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw770" type="veh_mw_passenger" depart="573.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb275" type="veh_mwb_passenger" depart="574.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw772" type="veh_mw_passenger" depart="574.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh545" type="veh_passenger" depart="575.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb147" type="truck_mwb_truck" depart="575.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw773" type="veh_mw_passenger" depart="575.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb276" type="veh_mwb_passenger" depart="576.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh542" type="veh_passenger" depart="576.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw775" type="veh_mw_passenger" depart="577.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw776" type="veh_mw_passenger" depart="577.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb277" type="veh_mwb_passenger" depart="577.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw136" type="truck_mw_truck" depart="578.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh543" type="veh_passenger" depart="579.72" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw780" type="veh_mw_passenger" depart="580.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw781" type="veh_mw_passenger" depart="581.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh492" type="veh_passenger" depart="582.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb280" type="veh_mwb_passenger" depart="582.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh549" type="veh_passenger" depart="583.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb281" type="veh_mwb_passenger" depart="584.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck55" type="truck_truck" depart="584.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw786" type="veh_mw_passenger" depart="584.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb282" type="veh_mwb_passenger" depart="585.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw788" type="veh_mw_passenger" depart="586.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw138" type="truck_mw_truck" depart="586.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb283" type="veh_mwb_passenger" depart="587.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw790" type="veh_mw_passenger" depart="587.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh547" type="veh_passenger" depart="587.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw791" type="veh_mw_passenger" depart="588.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw792" type="veh_mw_passenger" depart="588.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw793" type="veh_mw_passenger" depart="589.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb152" type="truck_mwb_truck" depart="590.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb286" type="veh_mwb_passenger" depart="592.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb153" type="truck_mwb_truck" depart="593.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb287" type="veh_mwb_passenger" depart="593.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh560" type="veh_passenger" depart="594.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw800" type="veh_mw_passenger" depart="594.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb288" type="veh_mwb_passenger" depart="595.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw802" type="veh_mw_passenger" depart="595.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb154" type="truck_mwb_truck" depart="596.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb289" type="veh_mwb_passenger" depart="596.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw804" type="veh_mw_passenger" depart="597.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw805" type="veh_mw_passenger" depart="598.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb290" type="veh_mwb_passenger" depart="598.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw141" type="truck_mw_truck" depart="598.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw806" type="veh_mw_passenger" depart="598.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb155" type="truck_mwb_truck" depart="599.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh537" type="veh_passenger" depart="600.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh567" type="veh_passenger" depart="601.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw810" type="veh_mw_passenger" depart="601.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw142" type="truck_mw_truck" depart="602.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb156" type="truck_mwb_truck" depart="602.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw812" type="veh_mw_passenger" depart="602.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw813" type="veh_mw_passenger" depart="603.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw815" type="veh_mw_passenger" depart="605.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw817" type="veh_mw_passenger" depart="606.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb295" type="veh_mwb_passenger" depart="606.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw818" type="veh_mw_passenger" depart="607.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh573" type="veh_passenger" depart="607.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw819" type="veh_mw_passenger" depart="607.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh574" type="veh_passenger" depart="608.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw820" type="veh_mw_passenger" depart="608.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb158" type="truck_mwb_truck" depart="608.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh519" type="veh_passenger" depart="609.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw821" type="veh_mw_passenger" depart="609.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb297" type="veh_mwb_passenger" depart="609.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw822" type="veh_mw_passenger" depart="609.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw144" type="truck_mw_truck" depart="610.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh570" type="veh_passenger" depart="610.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw824" type="veh_mw_passenger" depart="611.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb298" type="veh_mwb_passenger" depart="611.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb159" type="truck_mwb_truck" depart="611.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw828" type="veh_mw_passenger" depart="614.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb160" type="truck_mwb_truck" depart="614.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh581" type="veh_passenger" depart="615.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb301" type="veh_mwb_passenger" depart="616.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw832" type="veh_mw_passenger" depart="616.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh583" type="veh_passenger" depart="617.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb161" type="truck_mwb_truck" depart="617.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw833" type="veh_mw_passenger" depart="617.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb302" type="veh_mwb_passenger" depart="617.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh584" type="veh_passenger" depart="618.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb303" type="veh_mwb_passenger" depart="619.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw836" type="veh_mw_passenger" depart="619.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw837" type="veh_mw_passenger" depart="620.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb162" type="truck_mwb_truck" depart="620.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb304" type="veh_mwb_passenger" depart="620.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh587" type="veh_passenger" depart="621.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw840" type="veh_mw_passenger" depart="622.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw147" type="truck_mw_truck" depart="622.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh589" type="veh_passenger" depart="623.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw842" type="veh_mw_passenger" depart="623.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb306" type="veh_mwb_passenger" depart="624.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw844" type="veh_mw_passenger" depart="625.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw845" type="veh_mw_passenger" depart="626.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb164" type="truck_mwb_truck" depart="626.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh593" type="veh_passenger" depart="627.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh575" type="veh_passenger" depart="628.39" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb165" type="truck_mwb_truck" depart="629.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh592" type="veh_passenger" depart="630.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh596" type="veh_passenger" depart="630.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb310" type="veh_mwb_passenger" depart="630.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb311" type="veh_mwb_passenger" depart="632.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb166" type="truck_mwb_truck" depart="632.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw855" type="veh_mw_passenger" depart="633.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw857" type="veh_mw_passenger" depart="634.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck60" type="truck_truck" depart="634.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw858" type="veh_mw_passenger" depart="635.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh601" type="veh_passenger" depart="635.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb167" type="truck_mwb_truck" depart="635.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw859" type="veh_mw_passenger" depart="635.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb314" type="veh_mwb_passenger" depart="636.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh603" type="veh_passenger" depart="637.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh604" type="veh_passenger" depart="638.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw864" type="veh_mw_passenger" depart="639.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh605" type="veh_passenger" depart="639.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw865" type="veh_mw_passenger" depart="640.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh577" type="veh_passenger" depart="640.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh578" type="veh_passenger" depart="641.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb169" type="truck_mwb_truck" depart="641.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb317" type="veh_mwb_passenger" depart="641.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw868" type="veh_mw_passenger" depart="642.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw152" type="truck_mw_truck" depart="642.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw869" type="veh_mw_passenger" depart="642.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw870" type="veh_mw_passenger" depart="643.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw871" type="veh_mw_passenger" depart="644.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh610" type="veh_passenger" depart="644.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb170" type="truck_mwb_truck" depart="644.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw873" type="veh_mw_passenger" depart="645.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh612" type="veh_passenger" depart="646.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb320" type="veh_mwb_passenger" depart="646.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw153" type="truck_mw_truck" depart="646.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw875" type="veh_mw_passenger" depart="647.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb171" type="truck_mwb_truck" depart="647.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw876" type="veh_mw_passenger" depart="647.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw877" type="veh_mw_passenger" depart="648.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh614" type="veh_passenger" depart="648.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw878" type="veh_mw_passenger" depart="649.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb322" type="veh_mwb_passenger" depart="649.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw879" type="veh_mw_passenger" depart="649.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw880" type="veh_mw_passenger" depart="650.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw154" type="truck_mw_truck" depart="650.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck61" type="truck_truck" depart="650.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh588" type="veh_passenger" depart="651.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb323" type="veh_mwb_passenger" depart="651.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw883" type="veh_mw_passenger" depart="652.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw884" type="veh_mw_passenger" depart="653.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh619" type="veh_passenger" depart="653.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb173" type="truck_mwb_truck" depart="653.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw885" type="veh_mw_passenger" depart="654.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw155" type="truck_mw_truck" depart="654.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw886" type="veh_mw_passenger" depart="654.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh625" type="veh_passenger" depart="655.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb326" type="veh_mwb_passenger" depart="656.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh622" type="veh_passenger" depart="656.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw889" type="veh_mw_passenger" depart="656.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh623" type="veh_passenger" depart="657.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb327" type="veh_mwb_passenger" depart="657.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw891" type="veh_mw_passenger" depart="658.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw156" type="truck_mw_truck" depart="658.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb328" type="veh_mwb_passenger" depart="659.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb175" type="truck_mwb_truck" depart="659.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw893" type="veh_mw_passenger" depart="659.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw894" type="veh_mw_passenger" depart="660.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb329" type="veh_mwb_passenger" depart="660.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh627" type="veh_passenger" depart="661.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb330" type="veh_mwb_passenger" depart="662.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh629" type="veh_passenger" depart="663.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw899" type="veh_mw_passenger" depart="663.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb331" type="veh_mwb_passenger" depart="664.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck63" type="truck_truck" depart="664.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw901" type="veh_mw_passenger" depart="665.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb177" type="truck_mwb_truck" depart="665.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb332" type="veh_mwb_passenger" depart="665.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw158" type="truck_mw_truck" depart="666.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw903" type="veh_mw_passenger" depart="666.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw904" type="veh_mw_passenger" depart="667.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh633" type="veh_passenger" depart="667.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw905" type="veh_mw_passenger" depart="668.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh634" type="veh_passenger" depart="668.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb178" type="truck_mwb_truck" depart="668.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb334" type="veh_mwb_passenger" depart="668.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw907" type="veh_mw_passenger" depart="669.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw908" type="veh_mw_passenger" depart="670.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw159" type="truck_mw_truck" depart="670.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw909" type="veh_mw_passenger" depart="670.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw911" type="veh_mw_passenger" depart="672.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw912" type="veh_mw_passenger" depart="672.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw913" type="veh_mw_passenger" depart="673.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb337" type="veh_mwb_passenger" depart="673.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw914" type="veh_mw_passenger" depart="674.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw160" type="truck_mw_truck" depart="674.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw915" type="veh_mw_passenger" depart="675.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb338" type="veh_mwb_passenger" depart="675.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh641" type="veh_passenger" depart="675.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb339" type="veh_mwb_passenger" depart="676.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb181" type="truck_mwb_truck" depart="677.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw920" type="veh_mw_passenger" depart="678.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040"/>
    </vehicle>
    <vehicle id="truck_mw161" type="truck_mw_truck" depart="678.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh645" type="veh_passenger" depart="679.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw922" type="veh_mw_passenger" depart="679.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh646" type="veh_passenger" depart="680.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw923" type="veh_mw_passenger" depart="680.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw925" type="veh_mw_passenger" depart="682.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw162" type="truck_mw_truck" depart="682.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw926" type="veh_mw_passenger" depart="682.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh649" type="veh_passenger" depart="683.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw928" type="veh_mw_passenger" depart="684.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw930" type="veh_mw_passenger" depart="685.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw931" type="veh_mw_passenger" depart="686.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh652" type="veh_passenger" depart="686.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw932" type="veh_mw_passenger" depart="686.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw934" type="veh_mw_passenger" depart="688.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw936" type="veh_mw_passenger" depart="689.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb347" type="veh_mwb_passenger" depart="689.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw937" type="veh_mw_passenger" depart="690.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh656" type="veh_passenger" depart="690.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw164" type="truck_mw_truck" depart="690.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb348" type="veh_mwb_passenger" depart="691.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw939" type="veh_mw_passenger" depart="691.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh658" type="veh_passenger" depart="692.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw940" type="veh_mw_passenger" depart="692.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb186" type="truck_mwb_truck" depart="692.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb349" type="veh_mwb_passenger" depart="692.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw941" type="veh_mw_passenger" depart="693.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh653" type="veh_passenger" depart="693.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh660" type="veh_passenger" depart="694.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck66" type="truck_truck" depart="694.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw165" type="truck_mw_truck" depart="694.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw943" type="veh_mw_passenger" depart="694.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw944" type="veh_mw_passenger" depart="695.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb187" type="truck_mwb_truck" depart="695.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw945" type="veh_mw_passenger" depart="696.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw947" type="veh_mw_passenger" depart="697.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw166" type="truck_mw_truck" depart="698.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw949" type="veh_mw_passenger" depart="698.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh665" type="veh_passenger" depart="699.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw951" type="veh_mw_passenger" depart="700.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw952" type="veh_mw_passenger" depart="700.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb354" type="veh_mwb_passenger" depart="700.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh671" type="veh_passenger" depart="701.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh668" type="veh_passenger" depart="702.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb355" type="veh_mwb_passenger" depart="702.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw167" type="truck_mw_truck" depart="702.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh662" type="veh_passenger" depart="702.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh663" type="veh_passenger" depart="703.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw957" type="veh_mw_passenger" depart="704.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb190" type="truck_mwb_truck" depart="704.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb357" type="veh_mwb_passenger" depart="705.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw959" type="veh_mw_passenger" depart="705.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw960" type="veh_mw_passenger" depart="706.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb358" type="veh_mwb_passenger" depart="707.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh667" type="veh_passenger" depart="707.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw962" type="veh_mw_passenger" depart="707.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb359" type="veh_mwb_passenger" depart="708.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw964" type="veh_mw_passenger" depart="709.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh669" type="veh_passenger" depart="709.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh676" type="veh_passenger" depart="710.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw169" type="truck_mw_truck" depart="710.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb192" type="truck_mwb_truck" depart="710.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw967" type="veh_mw_passenger" depart="711.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh677" type="veh_passenger" depart="711.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb361" type="veh_mwb_passenger" depart="712.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb193" type="truck_mwb_truck" depart="713.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb362" type="veh_mwb_passenger" depart="713.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw971" type="veh_mw_passenger" depart="714.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh680" type="veh_passenger" depart="714.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw170" type="truck_mw_truck" depart="714.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw972" type="veh_mw_passenger" depart="714.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh681" type="veh_passenger" depart="715.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh655" type="veh_passenger" depart="718.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw977" type="veh_mw_passenger" depart="718.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh684" type="veh_passenger" depart="718.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw171" type="truck_mw_truck" depart="718.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw978" type="veh_mw_passenger" depart="719.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb195" type="truck_mwb_truck" depart="719.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb366" type="veh_mwb_passenger" depart="720.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh686" type="veh_passenger" depart="720.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw980" type="veh_mw_passenger" depart="720.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh687" type="veh_passenger" depart="721.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb367" type="veh_mwb_passenger" depart="721.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw982" type="veh_mw_passenger" depart="721.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb196" type="truck_mwb_truck" depart="722.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw984" type="veh_mw_passenger" depart="723.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw985" type="veh_mw_passenger" depart="724.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck69" type="truck_truck" depart="724.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw986" type="veh_mw_passenger" depart="724.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw173" type="truck_mw_truck" depart="726.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh693" type="veh_passenger" depart="727.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw990" type="veh_mw_passenger" depart="727.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb371" type="veh_mwb_passenger" depart="728.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw993" type="veh_mw_passenger" depart="729.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh696" type="veh_passenger" depart="730.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw995" type="veh_mw_passenger" depart="731.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb199" type="truck_mwb_truck" depart="731.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313"/>
    </vehicle>
    <vehicle id="veh691" type="veh_passenger" depart="731.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw996" type="veh_mw_passenger" depart="731.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh699" type="veh_passenger" depart="733.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb375" type="veh_mwb_passenger" depart="734.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw175" type="truck_mw_truck" depart="734.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb200" type="truck_mwb_truck" depart="734.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1002" type="veh_mw_passenger" depart="735.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1005" type="veh_mw_passenger" depart="738.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh704" type="veh_passenger" depart="738.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh705" type="veh_passenger" depart="739.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb202" type="truck_mwb_truck" depart="740.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1009" type="veh_mw_passenger" depart="740.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb379" type="veh_mwb_passenger" depart="740.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh707" type="veh_passenger" depart="741.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1010" type="veh_mw_passenger" depart="741.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1011" type="veh_mw_passenger" depart="742.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb380" type="veh_mwb_passenger" depart="742.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw177" type="truck_mw_truck" depart="742.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1012" type="veh_mw_passenger" depart="742.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb203" type="truck_mwb_truck" depart="743.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1013" type="veh_mw_passenger" depart="743.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1014" type="veh_mw_passenger" depart="744.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh710" type="veh_passenger" depart="744.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1015" type="veh_mw_passenger" depart="745.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1016" type="veh_mw_passenger" depart="745.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb382" type="veh_mwb_passenger" depart="745.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1017" type="veh_mw_passenger" depart="746.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw178" type="truck_mw_truck" depart="746.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb204" type="truck_mwb_truck" depart="746.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1019" type="veh_mw_passenger" depart="747.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb205" type="truck_mwb_truck" depart="749.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1023" type="veh_mw_passenger" depart="750.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1026" type="veh_mw_passenger" depart="752.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1027" type="veh_mw_passenger" depart="753.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb387" type="veh_mwb_passenger" depart="753.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1028" type="veh_mw_passenger" depart="754.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1029" type="veh_mw_passenger" depart="754.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb207" type="truck_mwb_truck" depart="755.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh722" type="veh_passenger" depart="756.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1033" type="veh_mw_passenger" depart="757.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw181" type="truck_mw_truck" depart="758.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb208" type="truck_mwb_truck" depart="758.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh725" type="veh_passenger" depart="759.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh726" type="veh_passenger" depart="760.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh727" type="veh_passenger" depart="761.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb209" type="truck_mwb_truck" depart="761.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1039" type="veh_mw_passenger" depart="761.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1041" type="veh_mw_passenger" depart="763.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1042" type="veh_mw_passenger" depart="763.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb210" type="truck_mwb_truck" depart="764.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1043" type="veh_mw_passenger" depart="764.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1045" type="veh_mw_passenger" depart="766.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb395" type="veh_mwb_passenger" depart="766.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1047" type="veh_mw_passenger" depart="767.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh678" type="veh_passenger" depart="768.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1050" type="veh_mw_passenger" depart="769.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb397" type="veh_mwb_passenger" depart="769.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1051" type="veh_mw_passenger" depart="770.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1052" type="veh_mw_passenger" depart="770.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb398" type="veh_mwb_passenger" depart="771.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb213" type="truck_mwb_truck" depart="773.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1057" type="veh_mw_passenger" depart="774.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1058" type="veh_mw_passenger" depart="775.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh741" type="veh_passenger" depart="775.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh746" type="veh_passenger" depart="776.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1062" type="veh_mw_passenger" depart="777.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw186" type="truck_mw_truck" depart="778.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1063" type="veh_mw_passenger" depart="778.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1064" type="veh_mw_passenger" depart="779.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb403" type="veh_mwb_passenger" depart="779.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb215" type="truck_mwb_truck" depart="779.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1066" type="veh_mw_passenger" depart="780.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1068" type="veh_mw_passenger" depart="782.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh719" type="veh_passenger" depart="782.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw187" type="truck_mw_truck" depart="782.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1070" type="veh_mw_passenger" depart="783.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb406" type="veh_mwb_passenger" depart="784.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb217" type="truck_mwb_truck" depart="785.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh745" type="veh_passenger" depart="785.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1073" type="veh_mw_passenger" depart="785.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh752" type="veh_passenger" depart="786.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1076" type="veh_mw_passenger" depart="787.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1077" type="veh_mw_passenger" depart="788.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1078" type="veh_mw_passenger" depart="789.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1080" type="veh_mw_passenger" depart="790.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb410" type="veh_mwb_passenger" depart="790.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb411" type="veh_mwb_passenger" depart="792.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh758" type="veh_passenger" depart="792.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb412" type="veh_mwb_passenger" depart="793.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1085" type="veh_mw_passenger" depart="794.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw190" type="truck_mw_truck" depart="794.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1086" type="veh_mw_passenger" depart="794.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb413" type="veh_mwb_passenger" depart="795.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1088" type="veh_mw_passenger" depart="796.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1089" type="veh_mw_passenger" depart="796.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh763" type="veh_passenger" depart="797.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1091" type="veh_mw_passenger" depart="798.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb415" type="veh_mwb_passenger" depart="798.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1095" type="veh_mw_passenger" depart="801.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh771" type="veh_passenger" depart="801.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb417" type="veh_mwb_passenger" depart="801.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh768" type="veh_passenger" depart="802.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw192" type="truck_mw_truck" depart="802.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb418" type="veh_mwb_passenger" depart="803.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb223" type="truck_mwb_truck" depart="803.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1099" type="veh_mw_passenger" depart="803.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh714" type="veh_passenger" depart="804.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh770" type="veh_passenger" depart="804.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1100" type="veh_mw_passenger" depart="804.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1102" type="veh_mw_passenger" depart="805.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb420" type="veh_mwb_passenger" depart="806.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw193" type="truck_mw_truck" depart="806.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1103" type="veh_mw_passenger" depart="806.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1104" type="veh_mw_passenger" depart="807.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb421" type="veh_mwb_passenger" depart="808.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh775" type="veh_passenger" depart="809.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb225" type="truck_mwb_truck" depart="809.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb422" type="veh_mwb_passenger" depart="809.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh749" type="veh_passenger" depart="812.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1112" type="veh_mw_passenger" depart="812.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh780" type="veh_passenger" depart="814.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw195" type="truck_mw_truck" depart="814.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1117" type="veh_mw_passenger" depart="816.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh777" type="veh_passenger" depart="817.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb427" type="veh_mwb_passenger" depart="817.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1119" type="veh_mw_passenger" depart="817.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1120" type="veh_mw_passenger" depart="818.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw196" type="truck_mw_truck" depart="818.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh778" type="veh_passenger" depart="818.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1121" type="veh_mw_passenger" depart="819.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1122" type="veh_mw_passenger" depart="819.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh787" type="veh_passenger" depart="821.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh781" type="veh_passenger" depart="821.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1125" type="veh_mw_passenger" depart="822.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh789" type="veh_passenger" depart="823.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1128" type="veh_mw_passenger" depart="824.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb431" type="veh_mwb_passenger" depart="824.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh790" type="veh_passenger" depart="824.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb230" type="truck_mwb_truck" depart="824.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1129" type="veh_mw_passenger" depart="824.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh762" type="veh_passenger" depart="825.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh792" type="veh_passenger" depart="826.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb433" type="veh_mwb_passenger" depart="827.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb231" type="truck_mwb_truck" depart="827.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1133" type="veh_mw_passenger" depart="827.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh765" type="veh_passenger" depart="828.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh794" type="veh_passenger" depart="828.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh788" type="veh_passenger" depart="828.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb434" type="veh_mwb_passenger" depart="828.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1135" type="veh_mw_passenger" depart="829.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh795" type="veh_passenger" depart="829.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1137" type="veh_mw_passenger" depart="830.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb435" type="veh_mwb_passenger" depart="830.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw199" type="truck_mw_truck" depart="830.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313"/>
    </vehicle>
    <vehicle id="veh_mwb424" type="veh_mwb_passenger" depart="831.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1139" type="veh_mw_passenger" depart="831.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh742" type="veh_passenger" depart="832.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb436" type="veh_mwb_passenger" depart="832.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1140" type="veh_mw_passenger" depart="832.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb233" type="truck_mwb_truck" depart="833.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh800" type="veh_passenger" depart="834.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck80" type="truck_truck" depart="834.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw200" type="truck_mw_truck" depart="834.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1143" type="veh_mw_passenger" depart="834.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh801" type="veh_passenger" depart="835.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb439" type="veh_mwb_passenger" depart="836.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1148" type="veh_mw_passenger" depart="838.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb235" type="truck_mwb_truck" depart="839.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb441" type="veh_mwb_passenger" depart="840.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1151" type="veh_mw_passenger" depart="840.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1152" type="veh_mw_passenger" depart="840.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1153" type="veh_mw_passenger" depart="841.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1154" type="veh_mw_passenger" depart="842.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw202" type="truck_mw_truck" depart="842.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb236" type="truck_mwb_truck" depart="842.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1155" type="veh_mw_passenger" depart="843.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb443" type="veh_mwb_passenger" depart="843.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1156" type="veh_mw_passenger" depart="843.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh810" type="veh_passenger" depart="844.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh782" type="veh_passenger" depart="845.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh811" type="veh_passenger" depart="845.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb237" type="truck_mwb_truck" depart="845.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1159" type="veh_mw_passenger" depart="845.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw203" type="truck_mw_truck" depart="846.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1162" type="veh_mw_passenger" depart="847.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh814" type="veh_passenger" depart="848.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1164" type="veh_mw_passenger" depart="849.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb447" type="veh_mwb_passenger" depart="849.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw204" type="truck_mw_truck" depart="850.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb448" type="veh_mwb_passenger" depart="851.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh817" type="veh_passenger" depart="851.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1168" type="veh_mw_passenger" depart="852.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh818" type="veh_passenger" depart="852.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb449" type="veh_mwb_passenger" depart="852.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh819" type="veh_passenger" depart="853.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh791" type="veh_passenger" depart="854.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw205" type="truck_mw_truck" depart="854.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh821" type="veh_passenger" depart="855.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb451" type="veh_mwb_passenger" depart="856.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1174" type="veh_mw_passenger" depart="856.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh823" type="veh_passenger" depart="857.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb452" type="veh_mwb_passenger" depart="857.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1178" type="veh_mw_passenger" depart="859.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1179" type="veh_mw_passenger" depart="859.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1180" type="veh_mw_passenger" depart="860.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb454" type="veh_mwb_passenger" depart="860.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1181" type="veh_mw_passenger" depart="861.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh831" type="veh_passenger" depart="861.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1182" type="veh_mw_passenger" depart="861.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw207" type="truck_mw_truck" depart="862.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1183" type="veh_mw_passenger" depart="862.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck83" type="truck_truck" depart="864.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1186" type="veh_mw_passenger" depart="864.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1187" type="veh_mw_passenger" depart="865.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb457" type="veh_mwb_passenger" depart="865.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw208" type="truck_mw_truck" depart="866.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb244" type="truck_mwb_truck" depart="866.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh826" type="veh_passenger" depart="866.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1189" type="veh_mw_passenger" depart="866.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh804" type="veh_passenger" depart="867.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb458" type="veh_mwb_passenger" depart="867.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh833" type="veh_passenger" depart="867.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1190" type="veh_mw_passenger" depart="867.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1191" type="veh_mw_passenger" depart="868.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh834" type="veh_passenger" depart="868.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1192" type="veh_mw_passenger" depart="868.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb459" type="veh_mwb_passenger" depart="868.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh835" type="veh_passenger" depart="869.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb245" type="truck_mwb_truck" depart="869.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh836" type="veh_passenger" depart="870.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw209" type="truck_mw_truck" depart="870.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh837" type="veh_passenger" depart="871.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1196" type="veh_mw_passenger" depart="871.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1197" type="veh_mw_passenger" depart="872.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb246" type="truck_mwb_truck" depart="872.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh839" type="veh_passenger" depart="873.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1199" type="veh_mw_passenger" depart="873.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1111" type="veh_mw_passenger" depart="874.19" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374"/>
    </vehicle>
    <vehicle id="veh840" type="veh_passenger" depart="874.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1200" type="veh_mw_passenger" depart="874.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw210" type="truck_mw_truck" depart="874.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb463" type="veh_mwb_passenger" depart="875.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh841" type="veh_passenger" depart="875.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh844" type="veh_passenger" depart="878.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb465" type="veh_mwb_passenger" depart="878.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb248" type="truck_mwb_truck" depart="878.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1206" type="veh_mw_passenger" depart="878.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh847" type="veh_passenger" depart="881.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1210" type="veh_mw_passenger" depart="881.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb249" type="truck_mwb_truck" depart="881.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1214" type="veh_mw_passenger" depart="884.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb250" type="truck_mwb_truck" depart="884.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb469" type="veh_mwb_passenger" depart="884.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh851" type="veh_passenger" depart="885.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1216" type="veh_mw_passenger" depart="885.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh796" type="veh_passenger" depart="886.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1217" type="veh_mw_passenger" depart="886.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw213" type="truck_mw_truck" depart="886.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1218" type="veh_mw_passenger" depart="887.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1219" type="veh_mw_passenger" depart="887.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb471" type="veh_mwb_passenger" depart="888.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1220" type="veh_mw_passenger" depart="888.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1221" type="veh_mw_passenger" depart="889.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh855" type="veh_passenger" depart="889.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh849" type="veh_passenger" depart="889.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb472" type="veh_mwb_passenger" depart="889.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1222" type="veh_mw_passenger" depart="889.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh856" type="veh_passenger" depart="890.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck85" type="truck_truck" depart="890.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1223" type="veh_mw_passenger" depart="890.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1227" type="veh_mw_passenger" depart="893.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb253" type="truck_mwb_truck" depart="893.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1228" type="veh_mw_passenger" depart="894.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb475" type="veh_mwb_passenger" depart="894.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw215" type="truck_mw_truck" depart="894.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1232" type="veh_mw_passenger" depart="896.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb477" type="veh_mwb_passenger" depart="897.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1236" type="veh_mw_passenger" depart="899.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh866" type="veh_passenger" depart="900.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1240" type="veh_mw_passenger" depart="902.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw217" type="truck_mw_truck" depart="902.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb256" type="truck_mwb_truck" depart="902.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1241" type="veh_mw_passenger" depart="903.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh869" type="veh_passenger" depart="903.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1242" type="veh_mw_passenger" depart="903.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb481" type="veh_mwb_passenger" depart="904.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1243" type="veh_mw_passenger" depart="904.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1245" type="veh_mw_passenger" depart="906.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh872" type="veh_passenger" depart="906.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1248" type="veh_mw_passenger" depart="908.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb258" type="truck_mwb_truck" depart="908.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1249" type="veh_mw_passenger" depart="908.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb484" type="veh_mwb_passenger" depart="908.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh876" type="veh_passenger" depart="910.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb485" type="veh_mwb_passenger" depart="910.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck87" type="truck_truck" depart="910.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1252" type="veh_mw_passenger" depart="910.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh877" type="veh_passenger" depart="911.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1254" type="veh_mw_passenger" depart="912.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh879" type="veh_passenger" depart="913.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb260" type="truck_mwb_truck" depart="914.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1258" type="veh_mw_passenger" depart="915.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb488" type="veh_mwb_passenger" depart="915.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1259" type="veh_mw_passenger" depart="915.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1260" type="veh_mw_passenger" depart="916.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb489" type="veh_mwb_passenger" depart="916.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1261" type="veh_mw_passenger" depart="917.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh883" type="veh_passenger" depart="917.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb261" type="truck_mwb_truck" depart="917.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh829" type="veh_passenger" depart="919.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1265" type="veh_mw_passenger" depart="920.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb491" type="veh_mwb_passenger" depart="920.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb262" type="truck_mwb_truck" depart="920.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh887" type="veh_passenger" depart="921.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb492" type="veh_mwb_passenger" depart="921.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1269" type="veh_mw_passenger" depart="922.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1270" type="veh_mw_passenger" depart="923.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb263" type="truck_mwb_truck" depart="923.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh861" type="veh_passenger" depart="924.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh890" type="veh_passenger" depart="924.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212"/>
    </vehicle>
    <vehicle id="veh_mwb494" type="veh_mwb_passenger" depart="924.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh862" type="veh_passenger" depart="925.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw223" type="truck_mw_truck" depart="926.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb264" type="truck_mwb_truck" depart="926.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh893" type="veh_passenger" depart="927.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1277" type="veh_mw_passenger" depart="928.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh894" type="veh_passenger" depart="928.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh895" type="veh_passenger" depart="929.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh889" type="veh_passenger" depart="929.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb497" type="veh_mwb_passenger" depart="929.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb498" type="veh_mwb_passenger" depart="931.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1282" type="veh_mw_passenger" depart="931.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1283" type="veh_mw_passenger" depart="932.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1284" type="veh_mw_passenger" depart="933.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh900" type="veh_passenger" depart="934.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck90" type="truck_truck" depart="934.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw225" type="truck_mw_truck" depart="934.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1286" type="veh_mw_passenger" depart="934.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1287" type="veh_mw_passenger" depart="935.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb267" type="truck_mwb_truck" depart="935.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1288" type="veh_mw_passenger" depart="936.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh902" type="veh_passenger" depart="936.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1289" type="veh_mw_passenger" depart="936.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1290" type="veh_mw_passenger" depart="937.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh875" type="veh_passenger" depart="938.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1291" type="veh_mw_passenger" depart="938.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb268" type="truck_mwb_truck" depart="938.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1292" type="veh_mw_passenger" depart="938.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb503" type="veh_mwb_passenger" depart="939.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1293" type="veh_mw_passenger" depart="939.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh906" type="veh_passenger" depart="940.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1295" type="veh_mw_passenger" depart="941.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh878" type="veh_passenger" depart="941.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb269" type="truck_mwb_truck" depart="941.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1297" type="veh_mw_passenger" depart="942.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh909" type="veh_passenger" depart="943.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb506" type="veh_mwb_passenger" depart="944.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh910" type="veh_passenger" depart="944.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck91" type="truck_truck" depart="944.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh905" type="veh_passenger" depart="945.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1302" type="veh_mw_passenger" depart="945.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1352" type="veh_mw_passenger" depart="946.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1304" type="veh_mw_passenger" depart="947.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb508" type="veh_mwb_passenger" depart="947.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh913" type="veh_passenger" depart="947.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb271" type="truck_mwb_truck" depart="947.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh914" type="veh_passenger" depart="948.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1307" type="veh_mw_passenger" depart="949.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313"/>
    </vehicle>
    <vehicle id="truck_mwb272" type="truck_mwb_truck" depart="950.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh917" type="veh_passenger" depart="951.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1310" type="veh_mw_passenger" depart="951.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh911" type="veh_passenger" depart="951.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh919" type="veh_passenger" depart="953.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb512" type="veh_mwb_passenger" depart="953.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1314" type="veh_mw_passenger" depart="954.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck92" type="truck_truck" depart="954.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw230" type="truck_mw_truck" depart="954.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1315" type="veh_mw_passenger" depart="955.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb513" type="veh_mwb_passenger" depart="955.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh921" type="veh_passenger" depart="955.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1316" type="veh_mw_passenger" depart="955.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1317" type="veh_mw_passenger" depart="956.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh916" type="veh_passenger" depart="956.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb514" type="veh_mwb_passenger" depart="956.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1318" type="veh_mw_passenger" depart="957.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1320" type="veh_mw_passenger" depart="958.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw231" type="truck_mw_truck" depart="958.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1321" type="veh_mw_passenger" depart="959.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh925" type="veh_passenger" depart="959.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb275" type="truck_mwb_truck" depart="959.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1322" type="veh_mw_passenger" depart="959.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh927" type="veh_passenger" depart="961.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1325" type="veh_mw_passenger" depart="962.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb276" type="truck_mwb_truck" depart="962.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh922" type="veh_passenger" depart="962.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1326" type="veh_mw_passenger" depart="962.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh930" type="veh_passenger" depart="964.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1329" type="veh_mw_passenger" depart="964.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh931" type="veh_passenger" depart="965.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1330" type="veh_mw_passenger" depart="965.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb277" type="truck_mwb_truck" depart="965.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1331" type="veh_mw_passenger" depart="966.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb520" type="veh_mwb_passenger" depart="966.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw233" type="truck_mw_truck" depart="966.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1332" type="veh_mw_passenger" depart="966.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh904" type="veh_passenger" depart="967.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh933" type="veh_passenger" depart="967.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1333" type="veh_mw_passenger" depart="967.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1335" type="veh_mw_passenger" depart="969.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh936" type="veh_passenger" depart="970.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh971" type="veh_passenger" depart="971.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1338" type="veh_mw_passenger" depart="971.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh938" type="veh_passenger" depart="972.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1340" type="veh_mw_passenger" depart="972.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1342" type="veh_mw_passenger" depart="973.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh940" type="veh_passenger" depart="974.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb525" type="veh_mwb_passenger" depart="974.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw235" type="truck_mw_truck" depart="974.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb280" type="truck_mwb_truck" depart="974.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1343" type="veh_mw_passenger" depart="974.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1345" type="veh_mw_passenger" depart="976.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb281" type="truck_mwb_truck" depart="977.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1348" type="veh_mw_passenger" depart="978.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh944" type="veh_passenger" depart="978.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw236" type="truck_mw_truck" depart="978.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1349" type="veh_mw_passenger" depart="978.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb528" type="veh_mwb_passenger" depart="979.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1323" type="veh_mw_passenger" depart="979.49" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1351" type="veh_mw_passenger" depart="980.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh946" type="veh_passenger" depart="980.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb282" type="truck_mwb_truck" depart="980.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck94" type="truck_truck" depart="980.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh947" type="veh_passenger" depart="981.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw237" type="truck_mw_truck" depart="982.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb283" type="truck_mwb_truck" depart="983.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb531" type="veh_mwb_passenger" depart="984.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1357" type="veh_mw_passenger" depart="984.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1358" type="veh_mw_passenger" depart="985.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1359" type="veh_mw_passenger" depart="985.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh952" type="veh_passenger" depart="986.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1360" type="veh_mw_passenger" depart="986.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1363" type="veh_mw_passenger" depart="988.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb534" type="veh_mwb_passenger" depart="988.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh955" type="veh_passenger" depart="989.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh956" type="veh_passenger" depart="990.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb535" type="veh_mwb_passenger" depart="990.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1366" type="veh_mw_passenger" depart="990.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1368" type="veh_mw_passenger" depart="992.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb286" type="truck_mwb_truck" depart="992.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1369" type="veh_mw_passenger" depart="992.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1371" type="veh_mw_passenger" depart="994.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck96" type="truck_truck" depart="994.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh961" type="veh_passenger" depart="995.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb287" type="truck_mwb_truck" depart="995.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1373" type="veh_mw_passenger" depart="995.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1374" type="veh_mw_passenger" depart="996.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1375" type="veh_mw_passenger" depart="997.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh963" type="veh_passenger" depart="997.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1376" type="veh_mw_passenger" depart="997.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1377" type="veh_mw_passenger" depart="998.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh964" type="veh_passenger" depart="998.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb288" type="truck_mwb_truck" depart="998.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh966" type="veh_passenger" depart="1000.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1380" type="veh_mw_passenger" depart="1000.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb289" type="truck_mwb_truck" depart="1001.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1383" type="veh_mw_passenger" depart="1002.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1384" type="veh_mw_passenger" depart="1003.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh969" type="veh_passenger" depart="1003.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1385" type="veh_mw_passenger" depart="1004.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck97" type="truck_truck" depart="1004.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb290" type="truck_mwb_truck" depart="1004.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1386" type="veh_mw_passenger" depart="1004.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1387" type="veh_mw_passenger" depart="1005.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh972" type="veh_passenger" depart="1006.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1389" type="veh_mw_passenger" depart="1006.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh973" type="veh_passenger" depart="1007.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1390" type="veh_mw_passenger" depart="1007.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1391" type="veh_mw_passenger" depart="1008.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh975" type="veh_passenger" depart="1009.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb547" type="veh_mwb_passenger" depart="1009.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw244" type="truck_mw_truck" depart="1010.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1395" type="veh_mw_passenger" depart="1011.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh977" type="veh_passenger" depart="1011.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1396" type="veh_mw_passenger" depart="1011.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb549" type="veh_mwb_passenger" depart="1012.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1398" type="veh_mw_passenger" depart="1013.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh980" type="veh_passenger" depart="1014.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw245" type="truck_mw_truck" depart="1014.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh974" type="veh_passenger" depart="1014.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1402" type="veh_mw_passenger" depart="1015.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb551" type="veh_mwb_passenger" depart="1016.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh987" type="veh_passenger" depart="1017.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb552" type="veh_mwb_passenger" depart="1017.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1405" type="veh_mw_passenger" depart="1018.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw246" type="truck_mw_truck" depart="1018.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1406" type="veh_mw_passenger" depart="1018.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1407" type="veh_mw_passenger" depart="1019.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb295" type="truck_mwb_truck" depart="1019.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1408" type="veh_mw_passenger" depart="1020.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh986" type="veh_passenger" depart="1020.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1411" type="veh_mw_passenger" depart="1022.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh960" type="veh_passenger" depart="1023.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh989" type="veh_passenger" depart="1023.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1415" type="veh_mw_passenger" depart="1025.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh991" type="veh_passenger" depart="1025.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb297" type="truck_mwb_truck" depart="1025.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1416" type="veh_mw_passenger" depart="1025.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1417" type="veh_mw_passenger" depart="1026.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh992" type="veh_passenger" depart="1026.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw248" type="truck_mw_truck" depart="1026.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh993" type="veh_passenger" depart="1027.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1419" type="veh_mw_passenger" depart="1027.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh965" type="veh_passenger" depart="1028.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1420" type="veh_mw_passenger" depart="1028.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb298" type="truck_mwb_truck" depart="1028.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1421" type="veh_mw_passenger" depart="1029.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb560" type="veh_mwb_passenger" depart="1030.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw249" type="truck_mw_truck" depart="1030.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1424" type="veh_mw_passenger" depart="1031.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh970" type="veh_passenger" depart="1033.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh999" type="veh_passenger" depart="1033.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw250" type="truck_mw_truck" depart="1034.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1429" type="veh_mw_passenger" depart="1034.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1001" type="veh_passenger" depart="1035.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1432" type="veh_mw_passenger" depart="1036.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1003" type="veh_passenger" depart="1037.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb301" type="truck_mwb_truck" depart="1037.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1433" type="veh_mw_passenger" depart="1037.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb565" type="veh_mwb_passenger" depart="1038.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1435" type="veh_mw_passenger" depart="1039.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1437" type="veh_mw_passenger" depart="1040.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1006" type="veh_passenger" depart="1040.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb302" type="truck_mwb_truck" depart="1040.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1440" type="veh_mw_passenger" depart="1042.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1441" type="veh_mw_passenger" depart="1043.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb568" type="veh_mwb_passenger" depart="1043.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb303" type="truck_mwb_truck" depart="1043.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1010" type="veh_passenger" depart="1044.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck101" type="truck_truck" depart="1044.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb569" type="veh_mwb_passenger" depart="1044.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1444" type="veh_mw_passenger" depart="1045.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1445" type="veh_mw_passenger" depart="1046.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1012" type="veh_passenger" depart="1046.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw253" type="truck_mw_truck" depart="1046.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb304" type="truck_mwb_truck" depart="1046.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1446" type="veh_mw_passenger" depart="1046.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh984" type="veh_passenger" depart="1047.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1447" type="veh_mw_passenger" depart="1047.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb571" type="veh_mwb_passenger" depart="1048.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1449" type="veh_mw_passenger" depart="1048.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1450" type="veh_mw_passenger" depart="1049.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1451" type="veh_mw_passenger" depart="1050.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1016" type="veh_passenger" depart="1050.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb573" type="veh_mwb_passenger" depart="1051.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1453" type="veh_mw_passenger" depart="1051.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb306" type="truck_mwb_truck" depart="1052.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb574" type="veh_mwb_passenger" depart="1052.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1455" type="veh_mw_passenger" depart="1053.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1013" type="veh_passenger" depart="1053.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1456" type="veh_mw_passenger" depart="1053.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck102" type="truck_truck" depart="1054.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1459" type="veh_mw_passenger" depart="1055.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1460" type="veh_mw_passenger" depart="1056.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb577" type="veh_mwb_passenger" depart="1057.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1462" type="veh_mw_passenger" depart="1057.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw256" type="truck_mw_truck" depart="1058.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1464" type="veh_mw_passenger" depart="1059.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1026" type="veh_passenger" depart="1060.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb579" type="veh_mwb_passenger" depart="1060.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1467" type="veh_mw_passenger" depart="1061.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1027" type="veh_passenger" depart="1061.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1021" type="veh_passenger" depart="1061.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb580" type="veh_mwb_passenger" depart="1062.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1469" type="veh_mw_passenger" depart="1062.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1470" type="veh_mw_passenger" depart="1063.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb581" type="veh_mwb_passenger" depart="1064.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb310" type="truck_mwb_truck" depart="1064.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1472" type="veh_mw_passenger" depart="1064.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1473" type="veh_mw_passenger" depart="1065.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw258" type="truck_mw_truck" depart="1066.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1475" type="veh_mw_passenger" depart="1067.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb311" type="truck_mwb_truck" depart="1067.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1476" type="veh_mw_passenger" depart="1067.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1478" type="veh_mw_passenger" depart="1069.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb585" type="veh_mwb_passenger" depart="1070.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1482" type="veh_mw_passenger" depart="1071.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb587" type="veh_mwb_passenger" depart="1073.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw260" type="truck_mw_truck" depart="1074.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1486" type="veh_mw_passenger" depart="1074.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb588" type="veh_mwb_passenger" depart="1075.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1487" type="veh_mw_passenger" depart="1075.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1041" type="veh_passenger" depart="1075.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1488" type="veh_mw_passenger" depart="1076.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1042" type="veh_passenger" depart="1076.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb314" type="truck_mwb_truck" depart="1076.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1489" type="veh_mw_passenger" depart="1076.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1490" type="veh_mw_passenger" depart="1077.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1491" type="veh_mw_passenger" depart="1078.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1044" type="veh_passenger" depart="1078.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw261" type="truck_mw_truck" depart="1078.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb591" type="veh_mwb_passenger" depart="1080.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1046" type="veh_passenger" depart="1080.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1495" type="veh_mw_passenger" depart="1081.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb592" type="veh_mwb_passenger" depart="1081.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1019" type="veh_passenger" depart="1082.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw262" type="truck_mw_truck" depart="1082.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1498" type="veh_mw_passenger" depart="1083.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1020" type="veh_passenger" depart="1083.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb593" type="veh_mwb_passenger" depart="1083.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1049" type="veh_passenger" depart="1083.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1043" type="veh_passenger" depart="1083.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb317" type="truck_mwb_truck" depart="1085.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw263" type="truck_mw_truck" depart="1086.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1504" type="veh_mw_passenger" depart="1087.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1505" type="veh_mw_passenger" depart="1088.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1507" type="veh_mw_passenger" depart="1089.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb597" type="veh_mwb_passenger" depart="1089.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1000" type="veh_passenger" depart="1090.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1508" type="veh_mw_passenger" depart="1090.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw264" type="truck_mw_truck" depart="1090.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1050" type="veh_passenger" depart="1090.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1509" type="veh_mw_passenger" depart="1090.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb598" type="veh_mwb_passenger" depart="1091.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1510" type="veh_mw_passenger" depart="1091.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1511" type="veh_mw_passenger" depart="1092.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1512" type="veh_mw_passenger" depart="1092.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1059" type="veh_passenger" depart="1093.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040"/>
    </vehicle>
    <vehicle id="veh_mwb600" type="veh_mwb_passenger" depart="1094.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb320" type="truck_mwb_truck" depart="1094.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1061" type="veh_passenger" depart="1095.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1033" type="veh_passenger" depart="1096.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1517" type="veh_mw_passenger" depart="1096.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1056" type="veh_passenger" depart="1096.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1518" type="veh_mw_passenger" depart="1097.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1522" type="veh_mw_passenger" depart="1099.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1066" type="veh_passenger" depart="1100.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb322" type="truck_mwb_truck" depart="1100.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1523" type="veh_mw_passenger" depart="1100.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1067" type="veh_passenger" depart="1101.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb605" type="veh_mwb_passenger" depart="1102.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw267" type="truck_mw_truck" depart="1102.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1526" type="veh_mw_passenger" depart="1102.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1069" type="veh_passenger" depart="1103.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb323" type="truck_mwb_truck" depart="1103.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb606" type="veh_mwb_passenger" depart="1104.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb607" type="veh_mwb_passenger" depart="1105.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1531" type="veh_mw_passenger" depart="1106.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw268" type="truck_mw_truck" depart="1106.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1533" type="veh_mw_passenger" depart="1107.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb609" type="veh_mwb_passenger" depart="1108.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1535" type="veh_mw_passenger" depart="1109.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1075" type="veh_passenger" depart="1109.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb610" type="veh_mwb_passenger" depart="1110.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw269" type="truck_mw_truck" depart="1110.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1539" type="veh_mw_passenger" depart="1111.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb611" type="veh_mwb_passenger" depart="1112.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb326" type="truck_mwb_truck" depart="1112.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck105" type="truck_truck" depart="1113.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1079" type="veh_passenger" depart="1113.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb612" type="veh_mwb_passenger" depart="1113.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1542" type="veh_mw_passenger" depart="1113.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1544" type="veh_mw_passenger" depart="1115.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb327" type="truck_mwb_truck" depart="1115.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1545" type="veh_mw_passenger" depart="1116.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1546" type="veh_mw_passenger" depart="1116.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb614" type="veh_mwb_passenger" depart="1116.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1083" type="veh_passenger" depart="1117.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1548" type="veh_mw_passenger" depart="1118.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw271" type="truck_mw_truck" depart="1118.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb328" type="truck_mwb_truck" depart="1118.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1085" type="veh_passenger" depart="1119.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1550" type="veh_mw_passenger" depart="1119.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1551" type="veh_mw_passenger" depart="1120.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1091" type="veh_passenger" depart="1121.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1087" type="veh_passenger" depart="1121.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb329" type="truck_mwb_truck" depart="1121.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1553" type="veh_mw_passenger" depart="1121.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb617" type="veh_mwb_passenger" depart="1121.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1554" type="veh_mw_passenger" depart="1122.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw272" type="truck_mw_truck" depart="1122.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1555" type="veh_mw_passenger" depart="1123.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1089" type="veh_passenger" depart="1123.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1557" type="veh_mw_passenger" depart="1124.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb330" type="truck_mwb_truck" depart="1124.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb620" type="veh_mwb_passenger" depart="1126.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb331" type="truck_mwb_truck" depart="1127.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1562" type="veh_mw_passenger" depart="1127.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb621" type="veh_mwb_passenger" depart="1128.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1563" type="veh_mw_passenger" depart="1128.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb622" type="veh_mwb_passenger" depart="1129.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1565" type="veh_mw_passenger" depart="1130.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb332" type="truck_mwb_truck" depart="1130.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1566" type="veh_mw_passenger" depart="1130.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb623" type="veh_mwb_passenger" depart="1131.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1567" type="veh_mw_passenger" depart="1131.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1568" type="veh_mw_passenger" depart="1132.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1098" type="veh_passenger" depart="1132.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1569" type="veh_mw_passenger" depart="1132.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1570" type="veh_mw_passenger" depart="1133.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1571" type="veh_mw_passenger" depart="1134.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb625" type="veh_mwb_passenger" depart="1134.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw275" type="truck_mw_truck" depart="1134.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1573" type="veh_mw_passenger" depart="1135.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb334" type="truck_mwb_truck" depart="1136.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1575" type="veh_mw_passenger" depart="1137.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1103" type="veh_passenger" depart="1137.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1576" type="veh_mw_passenger" depart="1137.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb627" type="veh_mwb_passenger" depart="1137.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1577" type="veh_mw_passenger" depart="1138.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw276" type="truck_mw_truck" depart="1138.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb628" type="veh_mwb_passenger" depart="1139.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1105" type="veh_passenger" depart="1139.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb590" type="veh_mwb_passenger" depart="1140.49" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374"/>
    </vehicle>
    <vehicle id="veh_mw1580" type="veh_mw_passenger" depart="1140.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb629" type="veh_mwb_passenger" depart="1140.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1108" type="veh_passenger" depart="1142.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw277" type="truck_mw_truck" depart="1142.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck108" type="truck_truck" depart="1143.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1585" type="veh_mw_passenger" depart="1144.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb631" type="veh_mwb_passenger" depart="1144.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1111" type="veh_passenger" depart="1145.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb337" type="truck_mwb_truck" depart="1145.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb633" type="veh_mwb_passenger" depart="1147.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1591" type="veh_mw_passenger" depart="1148.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb338" type="truck_mwb_truck" depart="1148.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1086" type="veh_passenger" depart="1149.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1115" type="veh_passenger" depart="1149.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1593" type="veh_mw_passenger" depart="1149.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1594" type="veh_mw_passenger" depart="1150.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1595" type="veh_mw_passenger" depart="1151.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb339" type="truck_mwb_truck" depart="1151.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb636" type="veh_mwb_passenger" depart="1152.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1598" type="veh_mw_passenger" depart="1153.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb637" type="veh_mwb_passenger" depart="1153.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1599" type="veh_mw_passenger" depart="1153.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1120" type="veh_passenger" depart="1154.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1600" type="veh_mw_passenger" depart="1154.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck112" type="truck_truck" depart="1154.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw280" type="truck_mw_truck" depart="1154.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1601" type="veh_mw_passenger" depart="1155.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb638" type="veh_mwb_passenger" depart="1155.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1121" type="veh_passenger" depart="1155.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw281" type="truck_mw_truck" depart="1158.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1608" type="veh_mw_passenger" depart="1160.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb641" type="veh_mwb_passenger" depart="1160.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1609" type="veh_mw_passenger" depart="1160.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb642" type="veh_mwb_passenger" depart="1161.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1611" type="veh_mw_passenger" depart="1162.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw282" type="truck_mw_truck" depart="1162.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1125" type="veh_passenger" depart="1163.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb643" type="veh_mwb_passenger" depart="1163.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1613" type="veh_mw_passenger" depart="1163.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb644" type="veh_mwb_passenger" depart="1164.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw283" type="truck_mw_truck" depart="1166.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1619" type="veh_mw_passenger" depart="1167.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1620" type="veh_mw_passenger" depart="1168.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1621" type="veh_mw_passenger" depart="1169.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb647" type="veh_mwb_passenger" depart="1169.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1624" type="veh_mw_passenger" depart="1171.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1625" type="veh_mw_passenger" depart="1172.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1537" type="veh_mw_passenger" depart="1172.39" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374"/>
    </vehicle>
    <vehicle id="veh1139" type="veh_passenger" depart="1173.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1628" type="veh_mw_passenger" depart="1174.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1140" type="veh_passenger" depart="1174.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb650" type="veh_mwb_passenger" depart="1174.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1141" type="veh_passenger" depart="1175.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1630" type="veh_mw_passenger" depart="1175.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb347" type="truck_mwb_truck" depart="1175.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1631" type="veh_mw_passenger" depart="1176.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1632" type="veh_mw_passenger" depart="1176.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1633" type="veh_mw_passenger" depart="1177.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb652" type="veh_mwb_passenger" depart="1177.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1634" type="veh_mw_passenger" depart="1178.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1148" type="veh_passenger" depart="1178.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw286" type="truck_mw_truck" depart="1178.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb348" type="truck_mwb_truck" depart="1178.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1635" type="veh_mw_passenger" depart="1179.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1636" type="veh_mw_passenger" depart="1179.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1146" type="veh_passenger" depart="1180.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb349" type="truck_mwb_truck" depart="1181.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb655" type="veh_mwb_passenger" depart="1182.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw287" type="truck_mw_truck" depart="1182.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1641" type="veh_mw_passenger" depart="1183.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1642" type="veh_mw_passenger" depart="1183.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb656" type="veh_mwb_passenger" depart="1184.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck115" type="truck_truck" depart="1184.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1643" type="veh_mw_passenger" depart="1184.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb657" type="veh_mwb_passenger" depart="1185.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1152" type="veh_passenger" depart="1186.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw288" type="truck_mw_truck" depart="1186.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb658" type="veh_mwb_passenger" depart="1187.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1153" type="veh_passenger" depart="1187.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1649" type="veh_mw_passenger" depart="1188.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb659" type="veh_mwb_passenger" depart="1188.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1155" type="veh_passenger" depart="1189.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1650" type="veh_mw_passenger" depart="1189.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1156" type="veh_passenger" depart="1190.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw289" type="truck_mw_truck" depart="1190.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1653" type="veh_mw_passenger" depart="1191.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1154" type="veh_passenger" depart="1192.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1158" type="veh_passenger" depart="1192.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1159" type="veh_passenger" depart="1193.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck116" type="truck_truck" depart="1194.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw290" type="truck_mw_truck" depart="1194.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1658" type="veh_mw_passenger" depart="1195.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb663" type="veh_mwb_passenger" depart="1195.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212"/>
    </vehicle>
    <vehicle id="veh_mw1659" type="veh_mw_passenger" depart="1195.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb354" type="truck_mwb_truck" depart="1196.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1163" type="veh_passenger" depart="1197.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1164" type="veh_passenger" depart="1198.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1664" type="veh_mw_passenger" depart="1199.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1165" type="veh_passenger" depart="1199.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb355" type="truck_mwb_truck" depart="1199.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb666" type="veh_mwb_passenger" depart="1200.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1137" type="veh_passenger" depart="1200.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1166" type="veh_passenger" depart="1200.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1667" type="veh_mw_passenger" depart="1201.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1168" type="veh_passenger" depart="1202.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1669" type="veh_mw_passenger" depart="1202.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1169" type="veh_passenger" depart="1203.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1670" type="veh_mw_passenger" depart="1203.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1671" type="veh_mw_passenger" depart="1204.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb630" type="veh_mwb_passenger" depart="1204.49" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313"/>
    </vehicle>
    <vehicle id="veh_mwb669" type="veh_mwb_passenger" depart="1204.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb357" type="truck_mwb_truck" depart="1205.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1673" type="veh_mw_passenger" depart="1205.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1172" type="veh_passenger" depart="1206.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb670" type="veh_mwb_passenger" depart="1206.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1173" type="veh_passenger" depart="1207.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1676" type="veh_mw_passenger" depart="1207.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1118" type="veh_passenger" depart="1208.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb671" type="veh_mwb_passenger" depart="1208.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1677" type="veh_mw_passenger" depart="1208.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1174" type="veh_passenger" depart="1208.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb358" type="truck_mwb_truck" depart="1208.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1678" type="veh_mw_passenger" depart="1209.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1175" type="veh_passenger" depart="1209.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb672" type="veh_mwb_passenger" depart="1209.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1679" type="veh_mw_passenger" depart="1209.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1147" type="veh_passenger" depart="1210.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1680" type="veh_mw_passenger" depart="1210.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb359" type="truck_mwb_truck" depart="1211.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1683" type="veh_mw_passenger" depart="1212.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb674" type="veh_mwb_passenger" depart="1212.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1685" type="veh_mw_passenger" depart="1214.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb675" type="veh_mwb_passenger" depart="1214.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck118" type="truck_truck" depart="1214.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw295" type="truck_mw_truck" depart="1214.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1182" type="veh_passenger" depart="1216.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1689" type="veh_mw_passenger" depart="1216.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1690" type="veh_mw_passenger" depart="1217.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb361" type="truck_mwb_truck" depart="1217.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb677" type="veh_mwb_passenger" depart="1217.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck119" type="truck_truck" depart="1220.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb362" type="truck_mwb_truck" depart="1220.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb679" type="veh_mwb_passenger" depart="1220.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1695" type="veh_mw_passenger" depart="1221.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1696" type="veh_mw_passenger" depart="1221.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw297" type="truck_mw_truck" depart="1222.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1183" type="veh_passenger" depart="1223.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb681" type="veh_mwb_passenger" depart="1224.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1192" type="veh_passenger" depart="1226.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw298" type="truck_mw_truck" depart="1226.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1703" type="veh_mw_passenger" depart="1226.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1704" type="veh_mw_passenger" depart="1227.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1705" type="veh_mw_passenger" depart="1228.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb684" type="veh_mwb_passenger" depart="1228.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1707" type="veh_mw_passenger" depart="1229.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1708" type="veh_mw_passenger" depart="1230.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1196" type="veh_passenger" depart="1230.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1709" type="veh_mw_passenger" depart="1230.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1197" type="veh_passenger" depart="1231.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1710" type="veh_mw_passenger" depart="1231.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb366" type="truck_mwb_truck" depart="1232.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1713" type="veh_mw_passenger" depart="1233.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb687" type="veh_mwb_passenger" depart="1233.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb688" type="veh_mwb_passenger" depart="1235.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1201" type="veh_passenger" depart="1235.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb367" type="truck_mwb_truck" depart="1235.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1717" type="veh_mw_passenger" depart="1236.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1202" type="veh_passenger" depart="1236.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb689" type="veh_mwb_passenger" depart="1236.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1719" type="veh_mw_passenger" depart="1237.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1204" type="veh_passenger" depart="1238.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw301" type="truck_mw_truck" depart="1238.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1205" type="veh_passenger" depart="1239.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1722" type="veh_mw_passenger" depart="1239.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1207" type="veh_passenger" depart="1241.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb692" type="veh_mwb_passenger" depart="1241.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1725" type="veh_mw_passenger" depart="1242.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1179" type="veh_passenger" depart="1242.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1208" type="veh_passenger" depart="1242.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw302" type="truck_mw_truck" depart="1242.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1726" type="veh_mw_passenger" depart="1242.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1728" type="veh_mw_passenger" depart="1244.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb694" type="veh_mwb_passenger" depart="1244.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1731" type="veh_mw_passenger" depart="1246.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw303" type="truck_mw_truck" depart="1246.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb371" type="truck_mwb_truck" depart="1247.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1735" type="veh_mw_passenger" depart="1249.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1736" type="veh_mw_passenger" depart="1249.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb697" type="veh_mwb_passenger" depart="1249.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1737" type="veh_mw_passenger" depart="1250.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1216" type="veh_passenger" depart="1250.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw304" type="truck_mw_truck" depart="1250.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb698" type="veh_mwb_passenger" depart="1251.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1218" type="veh_passenger" depart="1252.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb700" type="veh_mwb_passenger" depart="1254.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck122" type="truck_truck" depart="1254.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1744" type="veh_mw_passenger" depart="1255.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1215" type="veh_passenger" depart="1255.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1222" type="veh_passenger" depart="1256.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1746" type="veh_mw_passenger" depart="1256.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1194" type="veh_passenger" depart="1257.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1223" type="veh_passenger" depart="1257.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw306" type="truck_mw_truck" depart="1258.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb703" type="veh_mwb_passenger" depart="1259.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1750" type="veh_mw_passenger" depart="1259.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb375" type="truck_mwb_truck" depart="1259.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1751" type="veh_mw_passenger" depart="1260.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1752" type="veh_mw_passenger" depart="1260.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb704" type="veh_mwb_passenger" depart="1260.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1228" type="veh_passenger" depart="1262.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb705" type="veh_mwb_passenger" depart="1262.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1229" type="veh_passenger" depart="1263.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1756" type="veh_mw_passenger" depart="1263.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1757" type="veh_mw_passenger" depart="1264.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1758" type="veh_mw_passenger" depart="1265.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1232" type="veh_passenger" depart="1266.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1760" type="veh_mw_passenger" depart="1266.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1762" type="veh_mw_passenger" depart="1267.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1234" type="veh_passenger" depart="1268.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb709" type="veh_mwb_passenger" depart="1268.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1764" type="veh_mw_passenger" depart="1269.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1235" type="veh_passenger" depart="1269.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb710" type="veh_mwb_passenger" depart="1270.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1766" type="veh_mw_passenger" depart="1270.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1237" type="veh_passenger" depart="1271.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb379" type="truck_mwb_truck" depart="1271.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1768" type="veh_mw_passenger" depart="1272.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb711" type="veh_mwb_passenger" depart="1272.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1769" type="veh_mw_passenger" depart="1272.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck121" type="truck_truck" depart="1273.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb712" type="veh_mwb_passenger" depart="1273.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1274" type="veh_passenger" depart="1274.00" departLane="best" departPos="last" departSpeed="max">
        <route edges="264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1236" type="veh_passenger" depart="1274.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1771" type="veh_mw_passenger" depart="1274.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw310" type="truck_mw_truck" depart="1274.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb380" type="truck_mwb_truck" depart="1274.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1772" type="veh_mw_passenger" depart="1274.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1185" type="veh_passenger" depart="1275.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1241" type="veh_passenger" depart="1275.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1773" type="veh_mw_passenger" depart="1275.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1774" type="veh_mw_passenger" depart="1276.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1239" type="veh_passenger" depart="1277.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1777" type="veh_mw_passenger" depart="1278.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw311" type="truck_mw_truck" depart="1278.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1778" type="veh_mw_passenger" depart="1279.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1245" type="veh_passenger" depart="1279.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1246" type="veh_passenger" depart="1280.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1780" type="veh_mw_passenger" depart="1280.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb382" type="truck_mwb_truck" depart="1280.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb678" type="veh_mwb_passenger" depart="1281.29" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374"/>
    </vehicle>
    <vehicle id="veh1247" type="veh_passenger" depart="1281.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1782" type="veh_mw_passenger" depart="1281.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1783" type="veh_mw_passenger" depart="1282.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb718" type="veh_mwb_passenger" depart="1283.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1785" type="veh_mw_passenger" depart="1284.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb719" type="veh_mwb_passenger" depart="1284.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1787" type="veh_mw_passenger" depart="1285.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1251" type="veh_passenger" depart="1285.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb720" type="veh_mwb_passenger" depart="1286.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1789" type="veh_mw_passenger" depart="1286.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb721" type="veh_mwb_passenger" depart="1288.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1225" type="veh_passenger" depart="1288.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1254" type="veh_passenger" depart="1288.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1793" type="veh_mw_passenger" depart="1289.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1794" type="veh_mw_passenger" depart="1290.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1256" type="veh_passenger" depart="1290.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw314" type="truck_mw_truck" depart="1290.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck125" type="truck_truck" depart="1290.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1795" type="veh_mw_passenger" depart="1291.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb723" type="veh_mwb_passenger" depart="1291.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1258" type="veh_passenger" depart="1292.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1252" type="veh_passenger" depart="1292.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb724" type="veh_mwb_passenger" depart="1292.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1798" type="veh_mw_passenger" depart="1293.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1230" type="veh_passenger" depart="1293.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck123" type="truck_truck" depart="1293.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1259" type="veh_passenger" depart="1293.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1800" type="veh_mw_passenger" depart="1294.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb725" type="veh_mwb_passenger" depart="1294.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck126" type="truck_truck" depart="1294.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb387" type="truck_mwb_truck" depart="1295.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb726" type="veh_mwb_passenger" depart="1296.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1803" type="veh_mw_passenger" depart="1296.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1263" type="veh_passenger" depart="1297.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb727" type="veh_mwb_passenger" depart="1297.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1805" type="veh_mw_passenger" depart="1298.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1806" type="veh_mw_passenger" depart="1298.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb728" type="veh_mwb_passenger" depart="1299.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1265" type="veh_passenger" depart="1299.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1808" type="veh_mw_passenger" depart="1300.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1810" type="veh_mw_passenger" depart="1301.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1268" type="veh_passenger" depart="1302.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb730" type="veh_mwb_passenger" depart="1302.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw317" type="truck_mw_truck" depart="1302.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1812" type="veh_mw_passenger" depart="1302.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck124" type="truck_truck" depart="1303.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1813" type="veh_mw_passenger" depart="1303.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1863" type="veh_mw_passenger" depart="1304.10" departLane="free" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1814" type="veh_mw_passenger" depart="1304.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1270" type="veh_passenger" depart="1304.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck127" type="truck_truck" depart="1304.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1816" type="veh_mw_passenger" depart="1305.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb732" type="veh_mwb_passenger" depart="1305.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1817" type="veh_mw_passenger" depart="1306.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb733" type="veh_mwb_passenger" depart="1307.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1819" type="veh_mw_passenger" depart="1307.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb734" type="veh_mwb_passenger" depart="1308.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1821" type="veh_mw_passenger" depart="1309.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1276" type="veh_passenger" depart="1310.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb736" type="veh_mwb_passenger" depart="1312.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1826" type="veh_mw_passenger" depart="1312.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1250" type="veh_passenger" depart="1313.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb737" type="veh_mwb_passenger" depart="1313.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw320" type="truck_mw_truck" depart="1314.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1829" type="veh_mw_passenger" depart="1314.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb738" type="veh_mwb_passenger" depart="1315.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1831" type="veh_mw_passenger" depart="1316.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1283" type="veh_passenger" depart="1317.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1834" type="veh_mw_passenger" depart="1318.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1284" type="veh_passenger" depart="1318.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1835" type="veh_mw_passenger" depart="1319.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb395" type="truck_mwb_truck" depart="1319.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1839" type="veh_mw_passenger" depart="1321.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw322" type="truck_mw_truck" depart="1322.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb743" type="veh_mwb_passenger" depart="1323.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1842" type="veh_mw_passenger" depart="1323.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1290" type="veh_passenger" depart="1324.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1843" type="veh_mw_passenger" depart="1324.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1844" type="veh_mw_passenger" depart="1325.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb397" type="truck_mwb_truck" depart="1325.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb745" type="veh_mwb_passenger" depart="1326.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw323" type="truck_mw_truck" depart="1326.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1846" type="veh_mw_passenger" depart="1326.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1847" type="veh_mw_passenger" depart="1327.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb398" type="truck_mwb_truck" depart="1328.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1850" type="veh_mw_passenger" depart="1329.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb747" type="veh_mwb_passenger" depart="1329.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1267" type="veh_passenger" depart="1330.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1851" type="veh_mw_passenger" depart="1330.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb769" type="veh_mwb_passenger" depart="1330.40" departLane="free" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1852" type="veh_mw_passenger" depart="1330.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1297" type="veh_passenger" depart="1331.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1853" type="veh_mw_passenger" depart="1331.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb749" type="veh_mwb_passenger" depart="1332.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1856" type="veh_mw_passenger" depart="1333.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1271" type="veh_passenger" depart="1334.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb750" type="veh_mwb_passenger" depart="1334.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1858" type="veh_mw_passenger" depart="1335.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1301" type="veh_passenger" depart="1335.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1859" type="veh_mw_passenger" depart="1335.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb751" type="veh_mwb_passenger" depart="1336.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1302" type="veh_passenger" depart="1336.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1860" type="veh_mw_passenger" depart="1336.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1861" type="veh_mw_passenger" depart="1337.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1303" type="veh_passenger" depart="1337.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1862" type="veh_mw_passenger" depart="1337.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1304" type="veh_passenger" depart="1338.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw326" type="truck_mw_truck" depart="1338.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1864" type="veh_mw_passenger" depart="1339.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1865" type="veh_mw_passenger" depart="1340.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212"/>
    </vehicle>
    <vehicle id="veh_mw1866" type="veh_mw_passenger" depart="1340.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1867" type="veh_mw_passenger" depart="1341.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1868" type="veh_mw_passenger" depart="1342.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb755" type="veh_mwb_passenger" depart="1342.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw327" type="truck_mw_truck" depart="1342.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1309" type="veh_passenger" depart="1343.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1870" type="veh_mw_passenger" depart="1343.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb403" type="truck_mwb_truck" depart="1343.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1871" type="veh_mw_passenger" depart="1344.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1873" type="veh_mw_passenger" depart="1345.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb757" type="veh_mwb_passenger" depart="1345.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1312" type="veh_passenger" depart="1346.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw328" type="truck_mw_truck" depart="1346.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb758" type="veh_mwb_passenger" depart="1347.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1876" type="veh_mw_passenger" depart="1347.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1314" type="veh_passenger" depart="1348.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb759" type="veh_mwb_passenger" depart="1348.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1311" type="veh_passenger" depart="1349.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1878" type="veh_mw_passenger" depart="1349.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1879" type="veh_mw_passenger" depart="1349.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1316" type="veh_passenger" depart="1350.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1880" type="veh_mw_passenger" depart="1350.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb760" type="veh_mwb_passenger" depart="1350.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw329" type="truck_mw_truck" depart="1350.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1882" type="veh_mw_passenger" depart="1351.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1289" type="veh_passenger" depart="1352.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1318" type="veh_passenger" depart="1352.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb406" type="truck_mwb_truck" depart="1352.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1883" type="veh_mw_passenger" depart="1352.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1319" type="veh_passenger" depart="1353.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1885" type="veh_mw_passenger" depart="1354.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck132" type="truck_truck" depart="1354.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw330" type="truck_mw_truck" depart="1354.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb763" type="veh_mwb_passenger" depart="1355.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1888" type="veh_mw_passenger" depart="1356.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1889" type="veh_mw_passenger" depart="1356.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1294" type="veh_passenger" depart="1357.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb765" type="veh_mwb_passenger" depart="1358.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw331" type="truck_mw_truck" depart="1358.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1892" type="veh_mw_passenger" depart="1358.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb767" type="veh_mwb_passenger" depart="1361.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw332" type="truck_mw_truck" depart="1362.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1329" type="veh_passenger" depart="1363.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1900" type="veh_mw_passenger" depart="1364.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb410" type="truck_mwb_truck" depart="1364.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1901" type="veh_mw_passenger" depart="1365.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb770" type="veh_mwb_passenger" depart="1366.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1904" type="veh_mw_passenger" depart="1367.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb411" type="truck_mwb_truck" depart="1367.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1334" type="veh_passenger" depart="1368.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1906" type="veh_mw_passenger" depart="1368.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1335" type="veh_passenger" depart="1369.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb772" type="veh_mwb_passenger" depart="1369.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1336" type="veh_passenger" depart="1370.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw334" type="truck_mw_truck" depart="1370.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb412" type="truck_mwb_truck" depart="1370.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1909" type="veh_mw_passenger" depart="1370.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb773" type="veh_mwb_passenger" depart="1371.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1337" type="veh_passenger" depart="1371.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1338" type="veh_passenger" depart="1372.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw1912" type="veh_mw_passenger" depart="1372.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb413" type="truck_mwb_truck" depart="1373.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1340" type="veh_passenger" depart="1374.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb775" type="veh_mwb_passenger" depart="1374.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck134" type="truck_truck" depart="1374.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1341" type="veh_passenger" depart="1375.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1916" type="veh_mw_passenger" depart="1375.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb776" type="veh_mwb_passenger" depart="1376.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1918" type="veh_mw_passenger" depart="1377.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1343" type="veh_passenger" depart="1377.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1920" type="veh_mw_passenger" depart="1378.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1345" type="veh_passenger" depart="1379.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb415" type="truck_mwb_truck" depart="1379.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1317" type="veh_passenger" depart="1380.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1350" type="veh_passenger" depart="1380.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1923" type="veh_mw_passenger" depart="1380.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb780" type="veh_mwb_passenger" depart="1382.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw337" type="truck_mw_truck" depart="1382.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1928" type="veh_mw_passenger" depart="1384.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb781" type="veh_mwb_passenger" depart="1384.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1929" type="veh_mw_passenger" depart="1384.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb417" type="truck_mwb_truck" depart="1385.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw338" type="truck_mw_truck" depart="1386.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1353" type="veh_passenger" depart="1387.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck135" type="truck_truck" depart="1388.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1354" type="veh_passenger" depart="1388.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb418" type="truck_mwb_truck" depart="1388.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1935" type="veh_mw_passenger" depart="1389.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1326" type="veh_passenger" depart="1389.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1355" type="veh_passenger" depart="1389.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1349" type="veh_passenger" depart="1389.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1937" type="veh_mw_passenger" depart="1390.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw339" type="truck_mw_truck" depart="1390.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1938" type="veh_mw_passenger" depart="1391.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1939" type="veh_mw_passenger" depart="1391.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb786" type="veh_mwb_passenger" depart="1392.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1940" type="veh_mw_passenger" depart="1392.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1359" type="veh_passenger" depart="1393.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1942" type="veh_mw_passenger" depart="1393.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb420" type="truck_mwb_truck" depart="1394.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1943" type="veh_mw_passenger" depart="1394.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb788" type="veh_mwb_passenger" depart="1395.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1946" type="veh_mw_passenger" depart="1396.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1947" type="veh_mw_passenger" depart="1397.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb421" type="truck_mwb_truck" depart="1397.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1948" type="veh_mw_passenger" depart="1398.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb790" type="veh_mwb_passenger" depart="1398.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1950" type="veh_mw_passenger" depart="1399.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb791" type="veh_mwb_passenger" depart="1400.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1366" type="veh_passenger" depart="1400.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb422" type="truck_mwb_truck" depart="1400.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1953" type="veh_mw_passenger" depart="1401.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb792" type="veh_mwb_passenger" depart="1401.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1955" type="veh_mw_passenger" depart="1403.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb793" type="veh_mwb_passenger" depart="1403.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1957" type="veh_mw_passenger" depart="1404.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1364" type="veh_passenger" depart="1404.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1372" type="veh_passenger" depart="1406.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1960" type="veh_mw_passenger" depart="1406.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1961" type="veh_mw_passenger" depart="1407.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1374" type="veh_passenger" depart="1408.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1963" type="veh_mw_passenger" depart="1408.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1370" type="veh_passenger" depart="1410.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1968" type="veh_mw_passenger" depart="1412.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1378" type="veh_passenger" depart="1412.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1379" type="veh_passenger" depart="1413.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1351" type="veh_passenger" depart="1414.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1971" type="veh_mw_passenger" depart="1414.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1380" type="veh_passenger" depart="1414.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb800" type="veh_mwb_passenger" depart="1414.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb427" type="truck_mwb_truck" depart="1415.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1375" type="veh_passenger" depart="1415.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1973" type="veh_mw_passenger" depart="1415.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1974" type="veh_mw_passenger" depart="1416.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1975" type="veh_mw_passenger" depart="1417.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1383" type="veh_passenger" depart="1417.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb802" type="veh_mwb_passenger" depart="1417.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1977" type="veh_mw_passenger" depart="1418.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1978" type="veh_mw_passenger" depart="1419.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1357" type="veh_passenger" depart="1420.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1386" type="veh_passenger" depart="1420.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb804" type="veh_mwb_passenger" depart="1420.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1391" type="veh_passenger" depart="1421.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1387" type="veh_passenger" depart="1421.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1982" type="veh_mw_passenger" depart="1421.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb805" type="veh_mwb_passenger" depart="1422.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw347" type="truck_mw_truck" depart="1422.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1382" type="veh_passenger" depart="1422.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb806" type="veh_mwb_passenger" depart="1424.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1390" type="veh_passenger" depart="1424.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb424" type="truck_mwb_truck" depart="1425.39" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1385" type="veh_passenger" depart="1425.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw348" type="truck_mw_truck" depart="1426.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1989" type="veh_mw_passenger" depart="1426.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1393" type="veh_passenger" depart="1427.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb431" type="truck_mwb_truck" depart="1427.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1388" type="veh_passenger" depart="1428.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1992" type="veh_mw_passenger" depart="1428.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1395" type="veh_passenger" depart="1429.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1396" type="veh_passenger" depart="1430.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb810" type="veh_mwb_passenger" depart="1430.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw349" type="truck_mw_truck" depart="1430.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1342" type="veh_passenger" depart="1432.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb433" type="truck_mwb_truck" depart="1433.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb812" type="veh_mwb_passenger" depart="1433.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw1999" type="veh_mw_passenger" depart="1433.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck140" type="truck_truck" depart="1434.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb813" type="veh_mwb_passenger" depart="1435.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1401" type="veh_passenger" depart="1435.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1402" type="veh_passenger" depart="1436.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb434" type="truck_mwb_truck" depart="1436.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2003" type="veh_mw_passenger" depart="1436.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2004" type="veh_mw_passenger" depart="1437.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2005" type="veh_mw_passenger" depart="1438.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb815" type="veh_mwb_passenger" depart="1438.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1405" type="veh_passenger" depart="1439.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb435" type="truck_mwb_truck" depart="1439.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2009" type="veh_mw_passenger" depart="1440.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb817" type="veh_mwb_passenger" depart="1441.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2011" type="veh_mw_passenger" depart="1442.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb436" type="truck_mwb_truck" depart="1442.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2012" type="veh_mw_passenger" depart="1442.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb818" type="veh_mwb_passenger" depart="1443.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2014" type="veh_mw_passenger" depart="1444.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb819" type="veh_mwb_passenger" depart="1444.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2015" type="veh_mw_passenger" depart="1445.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1411" type="veh_passenger" depart="1445.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2016" type="veh_mw_passenger" depart="1445.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb820" type="veh_mwb_passenger" depart="1446.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2018" type="veh_mw_passenger" depart="1447.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1413" type="veh_passenger" depart="1447.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb821" type="veh_mwb_passenger" depart="1448.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1415" type="veh_passenger" depart="1449.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1409" type="veh_passenger" depart="1449.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb822" type="veh_mwb_passenger" depart="1449.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2022" type="veh_mw_passenger" depart="1449.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw354" type="truck_mw_truck" depart="1450.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2023" type="veh_mw_passenger" depart="1450.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb439" type="truck_mwb_truck" depart="1451.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2025" type="veh_mw_passenger" depart="1452.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2026" type="veh_mw_passenger" depart="1452.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb824" type="veh_mwb_passenger" depart="1452.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2028" type="veh_mw_passenger" depart="1454.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck142" type="truck_truck" depart="1454.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw355" type="truck_mw_truck" depart="1454.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2029" type="veh_mw_passenger" depart="1454.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1421" type="veh_passenger" depart="1455.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2031" type="veh_mw_passenger" depart="1456.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb441" type="truck_mwb_truck" depart="1457.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2033" type="veh_mw_passenger" depart="1457.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb828" type="veh_mwb_passenger" depart="1459.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2036" type="veh_mw_passenger" depart="1459.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2039" type="veh_mw_passenger" depart="1461.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1428" type="veh_passenger" depart="1462.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2040" type="veh_mw_passenger" depart="1462.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw357" type="truck_mw_truck" depart="1462.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2041" type="veh_mw_passenger" depart="1463.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb443" type="truck_mwb_truck" depart="1463.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2042" type="veh_mw_passenger" depart="1463.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2043" type="veh_mw_passenger" depart="1464.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2044" type="veh_mw_passenger" depart="1465.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb832" type="veh_mwb_passenger" depart="1465.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1432" type="veh_passenger" depart="1466.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw358" type="truck_mw_truck" depart="1466.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2046" type="veh_mw_passenger" depart="1466.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb833" type="veh_mwb_passenger" depart="1467.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2047" type="veh_mw_passenger" depart="1467.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2051" type="veh_mw_passenger" depart="1470.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw359" type="truck_mw_truck" depart="1470.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck143" type="truck_truck" depart="1470.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2052" type="veh_mw_passenger" depart="1470.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1408" type="veh_passenger" depart="1471.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2053" type="veh_mw_passenger" depart="1471.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb836" type="veh_mwb_passenger" depart="1472.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2054" type="veh_mw_passenger" depart="1472.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2056" type="veh_mw_passenger" depart="1473.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb837" type="veh_mwb_passenger" depart="1473.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2057" type="veh_mw_passenger" depart="1474.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck144" type="truck_truck" depart="1474.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2058" type="veh_mw_passenger" depart="1475.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb447" type="truck_mwb_truck" depart="1475.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2059" type="veh_mw_passenger" depart="1475.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1443" type="veh_passenger" depart="1477.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2062" type="veh_mw_passenger" depart="1477.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb840" type="veh_mwb_passenger" depart="1478.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw361" type="truck_mw_truck" depart="1478.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb448" type="truck_mwb_truck" depart="1478.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2063" type="veh_mw_passenger" depart="1478.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1447" type="veh_passenger" depart="1481.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb449" type="truck_mwb_truck" depart="1481.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb842" type="veh_mwb_passenger" depart="1481.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1448" type="veh_passenger" depart="1482.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw362" type="truck_mw_truck" depart="1482.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2071" type="veh_mw_passenger" depart="1484.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1450" type="veh_passenger" depart="1484.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck145" type="truck_truck" depart="1484.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb844" type="veh_mwb_passenger" depart="1484.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2074" type="veh_mw_passenger" depart="1486.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb845" type="veh_mwb_passenger" depart="1486.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb451" type="truck_mwb_truck" depart="1487.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2077" type="veh_mw_passenger" depart="1488.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1426" type="veh_passenger" depart="1489.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2079" type="veh_mw_passenger" depart="1489.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1427" type="veh_passenger" depart="1490.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb452" type="truck_mwb_truck" depart="1490.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2082" type="veh_mw_passenger" depart="1491.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1458" type="veh_passenger" depart="1492.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2083" type="veh_mw_passenger" depart="1492.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2085" type="veh_mw_passenger" depart="1494.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1433" type="veh_passenger" depart="1496.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1462" type="veh_passenger" depart="1496.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb454" type="truck_mwb_truck" depart="1496.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2089" type="veh_mw_passenger" depart="1496.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1434" type="veh_passenger" depart="1497.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1463" type="veh_passenger" depart="1497.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2090" type="veh_mw_passenger" depart="1497.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2091" type="veh_mw_passenger" depart="1498.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1464" type="veh_passenger" depart="1498.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw366" type="truck_mw_truck" depart="1498.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2093" type="veh_mw_passenger" depart="1499.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2095" type="veh_mw_passenger" depart="1501.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2145" type="veh_mw_passenger" depart="1501.50" departLane="free" departPos="last" departSpeed="max">
        <route edges="151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2096" type="veh_mw_passenger" depart="1501.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1439" type="veh_passenger" depart="1502.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb855" type="veh_mwb_passenger" depart="1502.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw367" type="truck_mw_truck" depart="1502.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2098" type="veh_mw_passenger" depart="1503.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2100" type="veh_mw_passenger" depart="1504.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck147" type="truck_truck" depart="1504.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb457" type="truck_mwb_truck" depart="1505.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb857" type="veh_mwb_passenger" depart="1505.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2103" type="veh_mw_passenger" depart="1506.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb858" type="veh_mwb_passenger" depart="1507.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1445" type="veh_passenger" depart="1508.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb458" type="truck_mwb_truck" depart="1508.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2106" type="veh_mw_passenger" depart="1508.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb859" type="veh_mwb_passenger" depart="1508.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2107" type="veh_mw_passenger" depart="1509.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1475" type="veh_passenger" depart="1509.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2108" type="veh_mw_passenger" depart="1510.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2109" type="veh_mw_passenger" depart="1510.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2110" type="veh_mw_passenger" depart="1511.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb459" type="truck_mwb_truck" depart="1511.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2111" type="veh_mw_passenger" depart="1512.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2112" type="veh_mw_passenger" depart="1512.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2113" type="veh_mw_passenger" depart="1513.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2114" type="veh_mw_passenger" depart="1514.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2115" type="veh_mw_passenger" depart="1515.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1481" type="veh_passenger" depart="1515.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2116" type="veh_mw_passenger" depart="1515.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2117" type="veh_mw_passenger" depart="1516.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb864" type="veh_mwb_passenger" depart="1516.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1483" type="veh_passenger" depart="1517.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1455" type="veh_passenger" depart="1518.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1484" type="veh_passenger" depart="1518.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb865" type="veh_mwb_passenger" depart="1518.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw371" type="truck_mw_truck" depart="1518.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2121" type="veh_mw_passenger" depart="1519.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1485" type="veh_passenger" depart="1519.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1486" type="veh_passenger" depart="1520.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2124" type="veh_mw_passenger" depart="1521.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2125" type="veh_mw_passenger" depart="1522.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb868" type="veh_mwb_passenger" depart="1523.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2127" type="veh_mw_passenger" depart="1523.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb463" type="truck_mwb_truck" depart="1523.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1490" type="veh_passenger" depart="1524.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2102" type="veh_mw_passenger" depart="1524.79" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb869" type="veh_mwb_passenger" depart="1524.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2130" type="veh_mw_passenger" depart="1525.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2131" type="veh_mw_passenger" depart="1526.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb870" type="veh_mwb_passenger" depart="1526.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2132" type="veh_mw_passenger" depart="1526.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb871" type="veh_mwb_passenger" depart="1528.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2134" type="veh_mw_passenger" depart="1528.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1498" type="veh_passenger" depart="1528.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2135" type="veh_mw_passenger" depart="1529.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb465" type="truck_mwb_truck" depart="1529.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2136" type="veh_mw_passenger" depart="1529.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb873" type="veh_mwb_passenger" depart="1531.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1497" type="veh_passenger" depart="1531.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2140" type="veh_mw_passenger" depart="1532.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1499" type="veh_passenger" depart="1533.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2142" type="veh_mw_passenger" depart="1533.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb875" type="veh_mwb_passenger" depart="1534.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck150" type="truck_truck" depart="1534.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw375" type="truck_mw_truck" depart="1534.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb876" type="veh_mwb_passenger" depart="1536.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2147" type="veh_mw_passenger" depart="1537.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb877" type="veh_mwb_passenger" depart="1537.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2148" type="veh_mw_passenger" depart="1538.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1504" type="veh_passenger" depart="1538.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb878" type="veh_mwb_passenger" depart="1539.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1506" type="veh_passenger" depart="1540.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb879" type="veh_mwb_passenger" depart="1540.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb469" type="truck_mwb_truck" depart="1541.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1479" type="veh_passenger" depart="1542.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2154" type="veh_mw_passenger" depart="1542.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1508" type="veh_passenger" depart="1542.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb880" type="veh_mwb_passenger" depart="1542.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1509" type="veh_passenger" depart="1543.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2156" type="veh_mw_passenger" depart="1543.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2157" type="veh_mw_passenger" depart="1544.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2158" type="veh_mw_passenger" depart="1545.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1511" type="veh_passenger" depart="1545.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2159" type="veh_mw_passenger" depart="1545.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2160" type="veh_mw_passenger" depart="1546.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb883" type="veh_mwb_passenger" depart="1547.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb471" type="truck_mwb_truck" depart="1547.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb884" type="veh_mwb_passenger" depart="1548.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2165" type="veh_mw_passenger" depart="1550.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1516" type="veh_passenger" depart="1550.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb885" type="veh_mwb_passenger" depart="1550.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw379" type="truck_mw_truck" depart="1550.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb472" type="truck_mwb_truck" depart="1550.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck151" type="truck_truck" depart="1550.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2166" type="veh_mw_passenger" depart="1550.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb886" type="veh_mwb_passenger" depart="1552.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1524" type="veh_passenger" depart="1554.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1520" type="veh_passenger" depart="1554.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw380" type="truck_mw_truck" depart="1554.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2172" type="veh_mw_passenger" depart="1554.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2173" type="veh_mw_passenger" depart="1555.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1493" type="veh_passenger" depart="1556.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb889" type="veh_mwb_passenger" depart="1556.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2176" type="veh_mw_passenger" depart="1557.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2178" type="veh_mw_passenger" depart="1559.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb475" type="truck_mwb_truck" depart="1559.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb891" type="veh_mwb_passenger" depart="1560.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2180" type="veh_mw_passenger" depart="1560.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1527" type="veh_passenger" depart="1561.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2182" type="veh_mw_passenger" depart="1561.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1528" type="veh_passenger" depart="1562.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw382" type="truck_mw_truck" depart="1562.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2184" type="veh_mw_passenger" depart="1563.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb893" type="veh_mwb_passenger" depart="1563.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2185" type="veh_mw_passenger" depart="1564.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb894" type="veh_mwb_passenger" depart="1564.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2187" type="veh_mw_passenger" depart="1565.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb477" type="truck_mwb_truck" depart="1565.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2188" type="veh_mw_passenger" depart="1566.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1532" type="veh_passenger" depart="1566.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1533" type="veh_passenger" depart="1567.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2190" type="veh_mw_passenger" depart="1567.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2191" type="veh_mw_passenger" depart="1568.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1534" type="veh_passenger" depart="1568.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2192" type="veh_mw_passenger" depart="1568.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1535" type="veh_passenger" depart="1569.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1536" type="veh_passenger" depart="1570.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2195" type="veh_mw_passenger" depart="1571.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1538" type="veh_passenger" depart="1572.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb899" type="veh_mwb_passenger" depart="1572.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2198" type="veh_mw_passenger" depart="1573.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2199" type="veh_mw_passenger" depart="1573.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1540" type="veh_passenger" depart="1574.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb901" type="veh_mwb_passenger" depart="1576.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2203" type="veh_mw_passenger" depart="1576.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2204" type="veh_mw_passenger" depart="1577.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb481" type="truck_mwb_truck" depart="1577.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1544" type="veh_passenger" depart="1578.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb903" type="veh_mwb_passenger" depart="1579.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2209" type="veh_mw_passenger" depart="1580.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb904" type="veh_mwb_passenger" depart="1580.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2210" type="veh_mw_passenger" depart="1581.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1548" type="veh_passenger" depart="1582.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb905" type="veh_mwb_passenger" depart="1582.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw387" type="truck_mw_truck" depart="1582.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2212" type="veh_mw_passenger" depart="1582.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2214" type="veh_mw_passenger" depart="1584.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb907" type="veh_mwb_passenger" depart="1585.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb484" type="truck_mwb_truck" depart="1586.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2218" type="veh_mw_passenger" depart="1587.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb908" type="veh_mwb_passenger" depart="1587.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2219" type="veh_mw_passenger" depart="1587.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb909" type="veh_mwb_passenger" depart="1588.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb485" type="truck_mwb_truck" depart="1589.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2224" type="veh_mw_passenger" depart="1591.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1557" type="veh_passenger" depart="1591.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2225" type="veh_mw_passenger" depart="1592.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb911" type="veh_mwb_passenger" depart="1592.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1555" type="veh_passenger" depart="1593.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2227" type="veh_mw_passenger" depart="1593.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb912" type="veh_mwb_passenger" depart="1593.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2228" type="veh_mw_passenger" depart="1594.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck156" type="truck_truck" depart="1594.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb913" type="veh_mwb_passenger" depart="1595.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2230" type="veh_mw_passenger" depart="1595.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2232" type="veh_mw_passenger" depart="1596.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb914" type="veh_mwb_passenger" depart="1596.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2233" type="veh_mw_passenger" depart="1597.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2234" type="veh_mw_passenger" depart="1598.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb915" type="veh_mwb_passenger" depart="1598.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb488" type="truck_mwb_truck" depart="1598.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2235" type="veh_mw_passenger" depart="1599.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2236" type="veh_mw_passenger" depart="1599.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1566" type="veh_passenger" depart="1600.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2238" type="veh_mw_passenger" depart="1601.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb489" type="truck_mwb_truck" depart="1601.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2240" type="veh_mw_passenger" depart="1602.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1569" type="veh_passenger" depart="1603.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2242" type="veh_mw_passenger" depart="1603.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1541" type="veh_passenger" depart="1604.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1570" type="veh_passenger" depart="1604.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2243" type="veh_mw_passenger" depart="1604.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1571" type="veh_passenger" depart="1605.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2245" type="veh_mw_passenger" depart="1606.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb920" type="veh_mwb_passenger" depart="1606.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040"/>
    </vehicle>
    <vehicle id="veh_mw2246" type="veh_mw_passenger" depart="1606.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2247" type="veh_mw_passenger" depart="1607.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1573" type="veh_passenger" depart="1607.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mwb491" type="truck_mwb_truck" depart="1607.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2248" type="veh_mw_passenger" depart="1608.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1574" type="veh_passenger" depart="1608.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2249" type="veh_mw_passenger" depart="1608.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb922" type="veh_mwb_passenger" depart="1609.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2251" type="veh_mw_passenger" depart="1610.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1576" type="veh_passenger" depart="1610.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb492" type="truck_mwb_truck" depart="1610.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2252" type="veh_mw_passenger" depart="1610.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb923" type="veh_mwb_passenger" depart="1611.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1577" type="veh_passenger" depart="1611.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2253" type="veh_mw_passenger" depart="1611.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2255" type="veh_mw_passenger" depart="1613.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1580" type="veh_passenger" depart="1614.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb925" type="veh_mwb_passenger" depart="1614.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck158" type="truck_truck" depart="1614.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw395" type="truck_mw_truck" depart="1614.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2258" type="veh_mw_passenger" depart="1615.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1581" type="veh_passenger" depart="1615.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2259" type="veh_mw_passenger" depart="1615.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb926" type="veh_mwb_passenger" depart="1616.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb494" type="truck_mwb_truck" depart="1616.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2262" type="veh_mw_passenger" depart="1617.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2263" type="veh_mw_passenger" depart="1618.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2264" type="veh_mw_passenger" depart="1619.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb928" type="veh_mwb_passenger" depart="1619.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1586" type="veh_passenger" depart="1620.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2267" type="veh_mw_passenger" depart="1621.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1587" type="veh_passenger" depart="1621.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2268" type="veh_mw_passenger" depart="1622.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1588" type="veh_passenger" depart="1622.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb930" type="veh_mwb_passenger" depart="1622.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw397" type="truck_mw_truck" depart="1622.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1589" type="veh_passenger" depart="1623.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2270" type="veh_mw_passenger" depart="1623.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1583" type="veh_passenger" depart="1623.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb931" type="veh_mwb_passenger" depart="1624.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2271" type="veh_mw_passenger" depart="1624.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck159" type="truck_truck" depart="1624.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2272" type="veh_mw_passenger" depart="1624.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb497" type="truck_mwb_truck" depart="1625.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2273" type="veh_mw_passenger" depart="1625.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb932" type="veh_mwb_passenger" depart="1625.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1563" type="veh_passenger" depart="1626.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2274" type="veh_mw_passenger" depart="1626.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw398" type="truck_mw_truck" depart="1626.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2275" type="veh_mw_passenger" depart="1627.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1594" type="veh_passenger" depart="1628.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb498" type="truck_mwb_truck" depart="1628.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb934" type="veh_mwb_passenger" depart="1628.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1595" type="veh_passenger" depart="1629.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2279" type="veh_mw_passenger" depart="1629.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1597" type="veh_passenger" depart="1631.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2282" type="veh_mw_passenger" depart="1631.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb936" type="veh_mwb_passenger" depart="1632.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1598" type="veh_passenger" depart="1632.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb937" type="veh_mwb_passenger" depart="1633.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1600" type="veh_passenger" depart="1634.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2286" type="veh_mw_passenger" depart="1634.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2287" type="veh_mw_passenger" depart="1635.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2288" type="veh_mw_passenger" depart="1636.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2289" type="veh_mw_passenger" depart="1636.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb939" type="veh_mwb_passenger" depart="1636.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2290" type="veh_mw_passenger" depart="1637.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb940" type="veh_mwb_passenger" depart="1638.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2292" type="veh_mw_passenger" depart="1638.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2293" type="veh_mw_passenger" depart="1639.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb941" type="veh_mwb_passenger" depart="1640.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2295" type="veh_mw_passenger" depart="1641.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2298" type="veh_mw_passenger" depart="1643.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb943" type="veh_mwb_passenger" depart="1643.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb503" type="truck_mwb_truck" depart="1643.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2299" type="veh_mw_passenger" depart="1643.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1610" type="veh_passenger" depart="1644.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2300" type="veh_mw_passenger" depart="1644.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb944" type="veh_mwb_passenger" depart="1644.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1605" type="veh_passenger" depart="1645.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2302" type="veh_mw_passenger" depart="1645.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1616" type="veh_passenger" depart="1646.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb945" type="veh_mwb_passenger" depart="1646.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw403" type="truck_mw_truck" depart="1646.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2304" type="veh_mw_passenger" depart="1647.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1614" type="veh_passenger" depart="1648.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2306" type="veh_mw_passenger" depart="1648.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb947" type="veh_mwb_passenger" depart="1649.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2308" type="veh_mw_passenger" depart="1650.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2310" type="veh_mw_passenger" depart="1651.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1618" type="veh_passenger" depart="1652.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb506" type="truck_mwb_truck" depart="1652.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb949" type="veh_mwb_passenger" depart="1652.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2313" type="veh_mw_passenger" depart="1653.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2314" type="veh_mw_passenger" depart="1654.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck162" type="truck_truck" depart="1654.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2315" type="veh_mw_passenger" depart="1655.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1621" type="veh_passenger" depart="1655.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2316" type="veh_mw_passenger" depart="1655.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb951" type="veh_mwb_passenger" depart="1656.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2317" type="veh_mw_passenger" depart="1656.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb952" type="veh_mwb_passenger" depart="1657.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw406" type="truck_mw_truck" depart="1658.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb508" type="truck_mwb_truck" depart="1658.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1625" type="veh_passenger" depart="1659.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2322" type="veh_mw_passenger" depart="1659.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1626" type="veh_passenger" depart="1660.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2323" type="veh_mw_passenger" depart="1660.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1628" type="veh_passenger" depart="1662.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2327" type="veh_mw_passenger" depart="1663.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2328" type="veh_mw_passenger" depart="1664.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1630" type="veh_passenger" depart="1664.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck163" type="truck_truck" depart="1664.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2329" type="veh_mw_passenger" depart="1664.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1631" type="veh_passenger" depart="1665.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2330" type="veh_mw_passenger" depart="1665.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb957" type="veh_mwb_passenger" depart="1665.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2331" type="veh_mw_passenger" depart="1666.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1633" type="veh_passenger" depart="1667.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2333" type="veh_mw_passenger" depart="1667.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2334" type="veh_mw_passenger" depart="1668.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb959" type="veh_mwb_passenger" depart="1668.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2335" type="veh_mw_passenger" depart="1669.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2336" type="veh_mw_passenger" depart="1669.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb960" type="veh_mwb_passenger" depart="1670.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb512" type="truck_mwb_truck" depart="1670.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2338" type="veh_mw_passenger" depart="1671.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2340" type="veh_mw_passenger" depart="1672.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2341" type="veh_mw_passenger" depart="1673.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb513" type="truck_mwb_truck" depart="1673.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb962" type="veh_mwb_passenger" depart="1673.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2342" type="veh_mw_passenger" depart="1673.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1640" type="veh_passenger" depart="1674.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw410" type="truck_mw_truck" depart="1674.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2343" type="veh_mw_passenger" depart="1674.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1641" type="veh_passenger" depart="1675.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb514" type="truck_mwb_truck" depart="1676.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2346" type="veh_mw_passenger" depart="1676.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb964" type="veh_mwb_passenger" depart="1676.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2347" type="veh_mw_passenger" depart="1677.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw411" type="truck_mw_truck" depart="1678.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1638" type="veh_passenger" depart="1678.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2349" type="veh_mw_passenger" depart="1678.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1645" type="veh_passenger" depart="1679.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2350" type="veh_mw_passenger" depart="1679.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2351" type="veh_mw_passenger" depart="1680.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck164" type="truck_truck" depart="1680.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2352" type="veh_mw_passenger" depart="1680.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb967" type="veh_mwb_passenger" depart="1681.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw412" type="truck_mw_truck" depart="1682.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2357" type="veh_mw_passenger" depart="1684.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1650" type="veh_passenger" depart="1684.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck165" type="truck_truck" depart="1684.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2358" type="veh_mw_passenger" depart="1685.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2359" type="veh_mw_passenger" depart="1685.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2360" type="veh_mw_passenger" depart="1686.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw413" type="truck_mw_truck" depart="1686.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1653" type="veh_passenger" depart="1687.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2362" type="veh_mw_passenger" depart="1687.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb971" type="veh_mwb_passenger" depart="1688.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1599" type="veh_passenger" depart="1689.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb972" type="veh_mwb_passenger" depart="1689.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1656" type="veh_passenger" depart="1690.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1658" type="veh_passenger" depart="1692.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1652" type="veh_passenger" depart="1692.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2370" type="veh_mw_passenger" depart="1693.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1660" type="veh_passenger" depart="1694.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw415" type="truck_mw_truck" depart="1694.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb520" type="truck_mwb_truck" depart="1694.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1661" type="veh_passenger" depart="1695.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2373" type="veh_mw_passenger" depart="1695.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2375" type="veh_mw_passenger" depart="1697.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb977" type="veh_mwb_passenger" depart="1697.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2378" type="veh_mw_passenger" depart="1699.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb978" type="veh_mwb_passenger" depart="1699.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2379" type="veh_mw_passenger" depart="1699.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1667" type="veh_passenger" depart="1701.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2382" type="veh_mw_passenger" depart="1701.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb980" type="veh_mwb_passenger" depart="1702.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw417" type="truck_mw_truck" depart="1702.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2384" type="veh_mw_passenger" depart="1703.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1669" type="veh_passenger" depart="1703.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck167" type="truck_truck" depart="1704.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2387" type="veh_mw_passenger" depart="1705.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb982" type="veh_mwb_passenger" depart="1705.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw418" type="truck_mw_truck" depart="1706.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2389" type="veh_mw_passenger" depart="1706.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2391" type="veh_mw_passenger" depart="1708.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb984" type="veh_mwb_passenger" depart="1708.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb525" type="truck_mwb_truck" depart="1709.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2393" type="veh_mw_passenger" depart="1709.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2394" type="veh_mw_passenger" depart="1710.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb985" type="veh_mwb_passenger" depart="1710.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2396" type="veh_mw_passenger" depart="1711.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb986" type="veh_mwb_passenger" depart="1712.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2397" type="veh_mw_passenger" depart="1712.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1679" type="veh_passenger" depart="1713.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2399" type="veh_mw_passenger" depart="1713.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1680" type="veh_passenger" depart="1714.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw420" type="truck_mw_truck" depart="1714.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1674" type="veh_passenger" depart="1714.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2401" type="veh_mw_passenger" depart="1715.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2402" type="veh_mw_passenger" depart="1715.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1682" type="veh_passenger" depart="1716.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1683" type="veh_passenger" depart="1717.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb990" type="veh_mwb_passenger" depart="1718.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw421" type="truck_mw_truck" depart="1718.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb528" type="truck_mwb_truck" depart="1718.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2406" type="veh_mw_passenger" depart="1718.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2408" type="veh_mw_passenger" depart="1720.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1659" type="veh_passenger" depart="1722.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2411" type="veh_mw_passenger" depart="1722.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw422" type="truck_mw_truck" depart="1722.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2412" type="veh_mw_passenger" depart="1722.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb993" type="veh_mwb_passenger" depart="1723.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2413" type="veh_mw_passenger" depart="1723.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2414" type="veh_mw_passenger" depart="1724.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1691" type="veh_passenger" depart="1725.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2416" type="veh_mw_passenger" depart="1725.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2417" type="veh_mw_passenger" depart="1726.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb995" type="veh_mwb_passenger" depart="1726.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1693" type="veh_passenger" depart="1727.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb531" type="truck_mwb_truck" depart="1727.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb996" type="veh_mwb_passenger" depart="1728.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1698" type="veh_passenger" depart="1728.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1666" type="veh_passenger" depart="1729.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2421" type="veh_mw_passenger" depart="1729.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2422" type="veh_mw_passenger" depart="1729.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1696" type="veh_passenger" depart="1730.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2424" type="veh_mw_passenger" depart="1731.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1701" type="veh_passenger" depart="1731.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2425" type="veh_mw_passenger" depart="1732.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2426" type="veh_mw_passenger" depart="1732.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2427" type="veh_mw_passenger" depart="1733.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1699" type="veh_passenger" depart="1733.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2428" type="veh_mw_passenger" depart="1734.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2429" type="veh_mw_passenger" depart="1734.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1672" type="veh_passenger" depart="1735.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2430" type="veh_mw_passenger" depart="1735.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2431" type="veh_mw_passenger" depart="1736.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb534" type="truck_mwb_truck" depart="1736.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2432" type="veh_mw_passenger" depart="1736.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1002" type="veh_mwb_passenger" depart="1737.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2435" type="veh_mw_passenger" depart="1739.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb535" type="truck_mwb_truck" depart="1739.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2436" type="veh_mw_passenger" depart="1739.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2438" type="veh_mw_passenger" depart="1741.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2439" type="veh_mw_passenger" depart="1741.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2440" type="veh_mw_passenger" depart="1742.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1005" type="veh_mwb_passenger" depart="1742.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw427" type="truck_mw_truck" depart="1742.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2441" type="veh_mw_passenger" depart="1743.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2442" type="veh_mw_passenger" depart="1743.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1706" type="veh_passenger" depart="1744.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1710" type="veh_passenger" depart="1744.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck171" type="truck_truck" depart="1744.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2443" type="veh_mw_passenger" depart="1744.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2444" type="veh_mw_passenger" depart="1745.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2445" type="veh_mw_passenger" depart="1746.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2449" type="veh_mw_passenger" depart="1748.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1009" type="veh_mwb_passenger" depart="1748.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw424" type="truck_mw_truck" depart="1749.39" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2451" type="veh_mw_passenger" depart="1750.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1716" type="veh_passenger" depart="1750.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1010" type="veh_mwb_passenger" depart="1750.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2452" type="veh_mw_passenger" depart="1750.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1717" type="veh_passenger" depart="1751.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1711" type="veh_passenger" depart="1751.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1011" type="veh_mwb_passenger" depart="1752.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2454" type="veh_mw_passenger" depart="1752.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1719" type="veh_passenger" depart="1753.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2456" type="veh_mw_passenger" depart="1753.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1012" type="veh_mwb_passenger" depart="1753.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2458" type="veh_mw_passenger" depart="1755.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1013" type="veh_mwb_passenger" depart="1755.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1721" type="veh_passenger" depart="1755.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1718" type="veh_passenger" depart="1756.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1722" type="veh_passenger" depart="1756.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2460" type="veh_mw_passenger" depart="1756.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1014" type="veh_mwb_passenger" depart="1756.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1723" type="veh_passenger" depart="1757.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1015" type="veh_mwb_passenger" depart="1758.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw431" type="truck_mw_truck" depart="1758.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2463" type="veh_mw_passenger" depart="1758.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1725" type="veh_passenger" depart="1759.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2465" type="veh_mw_passenger" depart="1760.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1016" type="veh_mwb_passenger" depart="1760.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1727" type="veh_passenger" depart="1761.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb1017" type="veh_mwb_passenger" depart="1761.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2468" type="veh_mw_passenger" depart="1762.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1728" type="veh_passenger" depart="1762.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2470" type="veh_mw_passenger" depart="1763.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1019" type="veh_mwb_passenger" depart="1764.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1731" type="veh_passenger" depart="1765.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mw2473" type="veh_mw_passenger" depart="1765.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw433" type="truck_mw_truck" depart="1766.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2475" type="veh_mw_passenger" depart="1767.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2476" type="veh_mw_passenger" depart="1767.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2477" type="veh_mw_passenger" depart="1768.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1736" type="veh_passenger" depart="1770.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2480" type="veh_mw_passenger" depart="1770.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw434" type="truck_mw_truck" depart="1770.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1023" type="veh_mwb_passenger" depart="1771.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1737" type="veh_passenger" depart="1771.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2482" type="veh_mw_passenger" depart="1771.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2483" type="veh_mw_passenger" depart="1772.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1739" type="veh_passenger" depart="1773.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="truck_mw435" type="truck_mw_truck" depart="1774.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2486" type="veh_mw_passenger" depart="1774.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb547" type="truck_mwb_truck" depart="1775.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2488" type="veh_mw_passenger" depart="1776.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1026" type="veh_mwb_passenger" depart="1776.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2490" type="veh_mw_passenger" depart="1777.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1027" type="veh_mwb_passenger" depart="1777.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2491" type="veh_mw_passenger" depart="1778.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw436" type="truck_mw_truck" depart="1778.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1028" type="veh_mwb_passenger" depart="1779.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2493" type="veh_mw_passenger" depart="1779.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2494" type="veh_mw_passenger" depart="1780.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1029" type="veh_mwb_passenger" depart="1780.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2495" type="veh_mw_passenger" depart="1781.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb549" type="truck_mwb_truck" depart="1781.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1744" type="veh_passenger" depart="1782.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2497" type="veh_mw_passenger" depart="1782.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2498" type="veh_mw_passenger" depart="1783.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2499" type="veh_mw_passenger" depart="1783.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212"/>
    </vehicle>
    <vehicle id="veh1750" type="veh_passenger" depart="1784.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb1033" type="veh_mwb_passenger" depart="1787.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb551" type="truck_mwb_truck" depart="1787.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2505" type="veh_mw_passenger" depart="1788.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1754" type="veh_passenger" depart="1788.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2507" type="veh_mw_passenger" depart="1789.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2508" type="veh_mw_passenger" depart="1790.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw439" type="truck_mw_truck" depart="1790.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb552" type="truck_mwb_truck" depart="1790.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1757" type="veh_passenger" depart="1791.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2510" type="veh_mw_passenger" depart="1791.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2512" type="veh_mw_passenger" depart="1792.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1760" type="veh_passenger" depart="1794.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2515" type="veh_mw_passenger" depart="1795.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1761" type="veh_passenger" depart="1795.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2516" type="veh_mw_passenger" depart="1795.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1762" type="veh_passenger" depart="1796.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1039" type="veh_mwb_passenger" depart="1796.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2518" type="veh_mw_passenger" depart="1797.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1763" type="veh_passenger" depart="1797.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw441" type="truck_mw_truck" depart="1798.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2521" type="veh_mw_passenger" depart="1799.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1765" type="veh_passenger" depart="1799.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1041" type="veh_mwb_passenger" depart="1800.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1770" type="veh_passenger" depart="1800.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2524" type="veh_mw_passenger" depart="1801.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1042" type="veh_mwb_passenger" depart="1801.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1043" type="veh_mwb_passenger" depart="1803.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2528" type="veh_mw_passenger" depart="1804.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck177" type="truck_truck" depart="1804.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh_mwb1045" type="veh_mwb_passenger" depart="1806.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw443" type="truck_mw_truck" depart="1806.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2532" type="veh_mw_passenger" depart="1806.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1773" type="veh_passenger" depart="1807.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495018"/>
    </vehicle>
    <vehicle id="veh1778" type="veh_passenger" depart="1808.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1774" type="veh_passenger" depart="1808.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1775" type="veh_passenger" depart="1809.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2536" type="veh_mw_passenger" depart="1809.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1047" type="veh_mwb_passenger" depart="1809.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2537" type="veh_mw_passenger" depart="1810.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2541" type="veh_mw_passenger" depart="1813.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1779" type="veh_passenger" depart="1813.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2542" type="veh_mw_passenger" depart="1813.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1780" type="veh_passenger" depart="1814.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1050" type="veh_mwb_passenger" depart="1814.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb560" type="truck_mwb_truck" depart="1814.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2544" type="veh_mw_passenger" depart="1815.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1781" type="veh_passenger" depart="1815.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1051" type="veh_mwb_passenger" depart="1816.14" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2546" type="veh_mw_passenger" depart="1816.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2547" type="veh_mw_passenger" depart="1817.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1777" type="veh_passenger" depart="1817.55" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1052" type="veh_mwb_passenger" depart="1817.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1784" type="veh_passenger" depart="1818.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2551" type="veh_mw_passenger" depart="1820.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1786" type="veh_passenger" depart="1820.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2552" type="veh_mw_passenger" depart="1820.94" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2553" type="veh_mw_passenger" depart="1821.64" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2554" type="veh_mw_passenger" depart="1822.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1788" type="veh_passenger" depart="1822.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw447" type="truck_mw_truck" depart="1822.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2557" type="veh_mw_passenger" depart="1824.44" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1057" type="veh_mwb_passenger" depart="1825.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2559" type="veh_mw_passenger" depart="1825.84" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1792" type="veh_passenger" depart="1826.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2560" type="veh_mw_passenger" depart="1826.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw448" type="truck_mw_truck" depart="1826.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1764" type="veh_passenger" depart="1827.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2561" type="veh_mw_passenger" depart="1827.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1058" type="veh_mwb_passenger" depart="1827.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1793" type="veh_passenger" depart="1827.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck179" type="truck_truck" depart="1828.11" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2564" type="veh_mw_passenger" depart="1829.34" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1799" type="veh_passenger" depart="1829.35" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mwb565" type="truck_mwb_truck" depart="1829.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1767" type="veh_passenger" depart="1830.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="truck_mw449" type="truck_mw_truck" depart="1830.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2566" type="veh_mw_passenger" depart="1830.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1769" type="veh_passenger" depart="1832.23" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1798" type="veh_passenger" depart="1832.54" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh1743" type="veh_passenger" depart="1833.04" departLane="best" departPos="last" departSpeed="max">
        <route edges="151495020 308396220 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mwb1062" type="veh_mwb_passenger" depart="1833.74" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
    <vehicle id="veh_mw2571" type="veh_mw_passenger" depart="1834.24" departLane="best" departPos="last" departSpeed="max">
        <route edges="240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
</routes>
