<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T03:35:23.407512+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="/work/main/.venv/lib/python3.11/site-packages/sumo/tools/game/A10KW/osm.net.xml"/>
    </input>

    <output>
        <output-file value="networks/a10kw_east/a10kw_east.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <edge_removal>
        <keep-edges.explicit value="151495018,151495020,151495040,240042212,264308373,264308374,308396220,399250313"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.limit-turn-speed value="-1.00"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-402990.32,-5794389.48" convBoundary="334.19,2291.69,1876.53,3173.89" origBoundary="13.576712,52.291597,13.630952,52.319872" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="13" numLanes="2" speed="44.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="12" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":2314188136_0" function="internal">
        <lane id=":2314188136_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.30" shape="1251.70,2730.55 1251.46,2730.72"/>
        <lane id=":2314188136_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.30" shape="1249.81,2727.96 1249.57,2728.14"/>
        <lane id=":2314188136_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="0.30" shape="1247.92,2725.38 1247.67,2725.56"/>
    </edge>
    <edge id=":2699976598_0" function="internal">
        <lane id=":2699976598_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="1391.74,2628.32 1385.29,2633.04"/>
        <lane id=":2699976598_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="1389.86,2625.74 1383.40,2630.46"/>
        <lane id=":2699976598_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.00" shape="1387.97,2623.15 1381.51,2627.87"/>
    </edge>
    <edge id=":32500275_0" function="internal">
        <lane id=":32500275_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.83" length="0.61" shape="1627.59,2527.55 1627.49,2527.40 1627.41,2527.30 1627.31,2527.22 1627.16,2527.12"/>
    </edge>
    <edge id=":32500343_0" function="internal">
        <lane id=":32500343_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.22" shape="1534.18,2528.51 1533.34,2528.96 1532.77,2529.29 1532.23,2529.66 1531.45,2530.22"/>
    </edge>
    <edge id=":32500343_1" function="internal">
        <lane id=":32500343_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.24" shape="1532.19,2525.72 1529.57,2527.64"/>
        <lane id=":32500343_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.24" shape="1530.30,2523.14 1527.68,2525.05"/>
        <lane id=":32500343_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.24" shape="1528.40,2520.56 1525.79,2522.47"/>
    </edge>
    <edge id=":9671124_0" function="internal">
        <lane id=":9671124_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="3.40" shape="1653.76,2440.57 1652.94,2441.16 1652.41,2441.61 1651.93,2442.11 1651.29,2442.88"/>
    </edge>
    <edge id=":9671124_1" function="internal">
        <lane id=":9671124_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.45" shape="1651.89,2437.97 1649.12,2439.98"/>
        <lane id=":9671124_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.45" shape="1650.02,2435.37 1647.23,2437.40"/>
        <lane id=":9671124_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.45" shape="1648.15,2432.78 1645.34,2434.82"/>
    </edge>

    <edge id="151495018" from="9671124" to="32500272" priority="12" type="highway.motorway_link" spreadType="center" shape="1652.37,2441.57 1636.92,2460.32 1631.80,2473.61 1630.31,2487.76 1631.99,2501.17">
        <lane id="151495018_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.89" length="64.58" shape="1651.29,2442.88 1636.92,2460.32 1631.80,2473.61 1630.31,2487.76 1631.99,2501.17">
            <param key="origId" value="151495018"/>
        </lane>
    </edge>
    <edge id="151495020" from="cluster_1643085231_21432440_32500280_32500282" to="32500275" priority="12" type="highway.motorway_link" spreadType="center" shape="1665.60,2583.79 1627.42,2527.29">
        <lane id="151495020_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="71.72" shape="1667.75,2586.97 1627.59,2527.55">
            <param key="origId" value="151495020"/>
        </lane>
    </edge>
    <edge id="151495040" from="9671124" to="32500343" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center">
        <lane id="151495040_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="145.00" shape="1649.12,2439.98 1532.19,2525.72">
            <param key="origId" value="151495040"/>
        </lane>
        <lane id="151495040_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="145.00" shape="1647.23,2437.40 1530.30,2523.14">
            <param key="origId" value="151495040"/>
        </lane>
        <lane id="151495040_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="145.00" shape="1645.34,2434.82 1528.40,2520.56">
            <param key="origId" value="151495040"/>
        </lane>
    </edge>
    <edge id="240042212" from="27474176" to="9671124" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1876.53,2293.10 1813.69,2326.90 1731.30,2378.89 1649.57,2437.67">
        <lane id="240042212_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="267.74" shape="1878.80,2297.33 1816.11,2331.05 1733.98,2382.87 1653.76,2440.57">
            <param key="origId" value="240042212"/>
        </lane>
        <lane id="240042212_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="267.74" shape="1877.29,2294.51 1814.50,2328.28 1732.19,2380.22 1651.89,2437.97">
            <param key="origId" value="240042212"/>
        </lane>
        <lane id="240042212_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="267.74" shape="1875.77,2291.69 1812.88,2325.52 1730.41,2377.56 1650.02,2435.37">
            <param key="origId" value="240042212"/>
        </lane>
        <lane id="240042212_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="267.74" shape="1874.26,2288.87 1811.27,2322.75 1728.62,2374.91 1648.15,2432.78">
            <param key="origId" value="240042212"/>
        </lane>
    </edge>
    <edge id="264308373" from="2314188136" to="1643085474" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1249.69,2728.05 1123.47,2820.83 872.16,3001.04 835.54,3024.70 812.34,3037.90 773.24,3060.48 728.30,3082.73 704.95,3093.58 682.14,3103.55 612.64,3127.64 520.15,3151.82 476.68,3160.49 436.08,3166.10 392.23,3170.95 334.19,3173.89">
        <lane id="264308373_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1038.68" shape="1251.46,2730.72 1125.35,2823.42 873.96,3003.69 837.20,3027.44 813.93,3040.68 774.75,3063.30 729.68,3085.62 706.27,3096.50 683.31,3106.53 613.57,3130.70 520.87,3154.94 477.21,3163.65 436.47,3169.28 392.49,3174.14 334.35,3177.09">
            <param key="origId" value="264308373"/>
        </lane>
        <lane id="264308373_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1038.68" shape="1249.57,2728.14 1123.47,2820.83 872.16,3001.04 835.54,3024.70 812.34,3037.90 773.24,3060.48 728.30,3082.73 704.95,3093.58 682.14,3103.55 612.64,3127.64 520.15,3151.82 476.68,3160.49 436.08,3166.10 392.23,3170.95 334.19,3173.89">
            <param key="origId" value="264308373"/>
        </lane>
        <lane id="264308373_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1038.68" shape="1247.67,2725.56 1121.59,2818.24 870.36,2998.39 833.88,3021.96 810.75,3035.12 771.73,3057.66 726.92,3079.84 703.63,3090.66 680.97,3100.57 611.71,3124.58 519.43,3148.70 476.15,3157.33 435.69,3162.92 391.97,3167.76 334.03,3170.69">
            <param key="origId" value="264308373"/>
        </lane>
    </edge>
    <edge id="264308374" from="32500343" to="2699976598" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1529.89,2525.42 1387.57,2629.39">
        <lane id="264308374_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="170.68" acceleration="1" shape="1531.45,2530.22 1393.63,2630.91">
            <param key="origId" value="264308374"/>
        </lane>
        <lane id="264308374_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="170.68" shape="1529.57,2527.64 1391.74,2628.32">
            <param key="origId" value="264308374"/>
        </lane>
        <lane id="264308374_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="170.68" shape="1527.68,2525.05 1389.86,2625.74">
            <param key="origId" value="264308374"/>
        </lane>
        <lane id="264308374_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="170.68" shape="1525.79,2522.47 1387.97,2623.15">
            <param key="origId" value="264308374"/>
        </lane>
    </edge>
    <edge id="308396220" from="32500275" to="32500343" priority="12" type="highway.motorway_link" spreadType="center" shape="1627.42,2527.29 1614.24,2518.37 1604.78,2513.40 1591.99,2510.36 1578.57,2509.36 1567.70,2510.57 1532.72,2529.29">
        <lane id="308396220_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="101.85" shape="1627.16,2527.12 1614.24,2518.37 1604.78,2513.40 1591.99,2510.36 1578.57,2509.36 1567.70,2510.57 1534.18,2528.51">
            <param key="origId" value="308396220"/>
        </lane>
    </edge>
    <edge id="399250313" from="2699976598" to="2314188136" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center">
        <lane id="399250313_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="165.39" shape="1385.29,2633.04 1251.70,2730.55">
            <param key="origId" value="399250313"/>
        </lane>
        <lane id="399250313_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="165.39" shape="1383.40,2630.46 1249.81,2727.96">
            <param key="origId" value="399250313"/>
        </lane>
        <lane id="399250313_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="165.39" shape="1381.51,2627.87 1247.92,2725.38">
            <param key="origId" value="399250313"/>
        </lane>
    </edge>

    <junction id="1643085474" type="dead_end" x="334.19" y="3173.89" incLanes="264308373_0 264308373_1 264308373_2" intLanes="" shape="334.43,3178.68 333.95,3169.10"/>
    <junction id="2314188136" type="priority" x="1249.69" y="2728.05" incLanes="399250313_0 399250313_1 399250313_2" intLanes=":2314188136_0_0 :2314188136_0_1 :2314188136_0_2" shape="1252.64,2731.84 1246.98,2724.08 1246.73,2724.27 1252.41,2732.01">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2699976598" type="priority" x="1386.63" y="2628.10" incLanes="264308374_0 264308374_1 264308374_2 264308374_3" intLanes=":2699976598_0_0 :2699976598_0_1 :2699976598_0_2" shape="1394.58,2632.20 1387.03,2621.86 1380.57,2626.58 1386.23,2634.34 1389.17,2633.22 1391.64,2633.32 1392.99,2633.06">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="27474176" type="dead_end" x="1875.77" y="2291.69" incLanes="" intLanes="" shape="1873.50,2287.46 1879.56,2298.74"/>
    <junction id="32500272" type="dead_end" x="1631.99" y="2501.17" incLanes="151495018_0" intLanes="" shape="1633.58,2500.97 1630.40,2501.37"/>
    <junction id="32500275" type="priority" x="1627.42" y="2527.29" incLanes="151495020_0" intLanes=":32500275_0_0" shape="1626.27,2528.44 1628.92,2526.65 1628.66,2526.28 1628.55,2526.16 1628.43,2526.05 1628.28,2525.94 1628.06,2525.79">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="32500343" type="priority" x="1528.95" y="2524.13" incLanes="308396220_0 151495040_0 151495040_1 151495040_2" intLanes=":32500343_0_0 :32500343_1_0 :32500343_1_1 :32500343_1_2" shape="1534.93,2529.92 1533.42,2527.10 1533.13,2527.01 1527.46,2519.27 1524.85,2521.18 1532.40,2531.51 1533.30,2530.87 1533.62,2530.65 1533.96,2530.45 1534.37,2530.22">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="9671124" type="priority" x="1648.63" y="2436.37" incLanes="240042212_0 240042212_1 240042212_2 240042212_3" intLanes=":9671124_0_0 :9671124_1_0 :9671124_1_1 :9671124_1_2" shape="1654.69,2441.87 1647.22,2431.48 1644.39,2433.53 1650.07,2441.27 1650.05,2441.87 1652.52,2443.90 1653.24,2443.06 1653.51,2442.78 1653.80,2442.53 1654.18,2442.24">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cluster_1643085231_21432440_32500280_32500282" type="dead_end" x="1673.32" y="2583.21" incLanes="" intLanes="" shape="1669.08,2586.08 1666.43,2587.87"/>

    <connection from="151495020" to="308396220" fromLane="0" toLane="0" via=":32500275_0_0" dir="s" state="M"/>
    <connection from="151495040" to="264308374" fromLane="0" toLane="1" pass="1" via=":32500343_1_0" dir="s" state="M"/>
    <connection from="151495040" to="264308374" fromLane="1" toLane="2" pass="1" via=":32500343_1_1" dir="s" state="M"/>
    <connection from="151495040" to="264308374" fromLane="2" toLane="3" pass="1" via=":32500343_1_2" dir="s" state="M"/>
    <connection from="240042212" to="151495018" fromLane="0" toLane="0" via=":9671124_0_0" dir="R" state="M"/>
    <connection from="240042212" to="151495040" fromLane="1" toLane="0" via=":9671124_1_0" dir="s" state="M"/>
    <connection from="240042212" to="151495040" fromLane="2" toLane="1" via=":9671124_1_1" dir="s" state="M"/>
    <connection from="240042212" to="151495040" fromLane="3" toLane="2" via=":9671124_1_2" dir="s" state="M"/>
    <connection from="264308374" to="399250313" fromLane="1" toLane="0" via=":2699976598_0_0" dir="s" state="M"/>
    <connection from="264308374" to="399250313" fromLane="2" toLane="1" via=":2699976598_0_1" dir="s" state="M"/>
    <connection from="264308374" to="399250313" fromLane="3" toLane="2" via=":2699976598_0_2" dir="s" state="M"/>
    <connection from="308396220" to="264308374" fromLane="0" toLane="0" pass="1" via=":32500343_0_0" dir="s" state="M"/>
    <connection from="399250313" to="264308373" fromLane="0" toLane="0" via=":2314188136_0_0" dir="s" state="M"/>
    <connection from="399250313" to="264308373" fromLane="1" toLane="1" via=":2314188136_0_1" dir="s" state="M"/>
    <connection from="399250313" to="264308373" fromLane="2" toLane="2" via=":2314188136_0_2" dir="s" state="M"/>

    <connection from=":2314188136_0" to="264308373" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2314188136_0" to="264308373" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2314188136_0" to="264308373" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2699976598_0" to="399250313" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2699976598_0" to="399250313" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2699976598_0" to="399250313" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":32500275_0" to="308396220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32500343_0" to="264308374" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32500343_1" to="264308374" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":32500343_1" to="264308374" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":32500343_1" to="264308374" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":9671124_0" to="151495018" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":9671124_1" to="151495040" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9671124_1" to="151495040" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9671124_1" to="151495040" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
