<?xml version="1.0" encoding="UTF-8"?>
<!-- No background demand: only the vehicles a scenario adds. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <route id="bg_main" edges="main_in merge taper main_out"/>
    <route id="bg_ramp" edges="ramp merge taper main_out"/>
</routes>
