<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T03:35:23.690246+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="/work/main/.venv/lib/python3.11/site-packages/sumo/tools/game/A10KW/osm.net.xml"/>
    </input>

    <output>
        <output-file value="networks/a10kw_west/a10kw_west.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <edge_removal>
        <keep-edges.explicit value="-256366919,151495034,24498409,256366918,264306385,264308375,264308376,264308383,4054057"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.limit-turn-speed value="-1.00"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-402990.32,-5794389.48" convBoundary="330.80,2104.44,2815.31,3159.89" origBoundary="13.576712,52.291597,13.630952,52.319872" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="13" numLanes="2" speed="44.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="12" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":21432413_0" function="internal">
        <lane id=":21432413_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.25" shape="1669.86,2393.01 1670.72,2392.57 1671.29,2392.24 1671.84,2391.88 1672.62,2391.31"/>
    </edge>
    <edge id=":21432413_1" function="internal">
        <lane id=":21432413_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.24" shape="1671.89,2395.81 1674.51,2393.90"/>
        <lane id=":21432413_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.24" shape="1673.78,2398.39 1676.39,2396.49"/>
        <lane id=":21432413_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.24" shape="1675.66,2400.98 1678.27,2399.07"/>
    </edge>
    <edge id=":21432419_0" function="internal">
        <lane id=":21432419_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.83" length="0.54" shape="1544.24,2335.67 1544.19,2335.83 1544.17,2335.93 1544.16,2336.04 1544.17,2336.20"/>
    </edge>
    <edge id=":21432419_1" function="internal">
        <lane id=":21432419_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="1.44" shape="1544.24,2335.67 1543.12,2336.59"/>
    </edge>
    <edge id=":21432419_3" function="internal">
        <lane id=":21432419_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="3.23" shape="1543.12,2336.59 1542.24,2336.74 1541.59,2336.13 1541.17,2334.75"/>
    </edge>
    <edge id=":21432419_2" function="internal">
        <lane id=":21432419_2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.66" length="1.62" shape="1540.92,2336.34 1540.94,2335.86 1540.97,2335.53 1541.04,2335.21 1541.17,2334.75"/>
    </edge>
    <edge id=":2314229789_0" function="internal">
        <lane id=":2314229789_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="7.96" shape="1836.88,2289.85 1844.01,2286.16"/>
        <lane id=":2314229789_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="7.96" shape="1838.38,2292.67 1845.45,2289.02"/>
        <lane id=":2314229789_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="7.96" shape="1839.88,2295.50 1846.88,2291.88"/>
    </edge>
    <edge id=":2620251425_0" function="internal">
        <lane id=":2620251425_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="4.67" shape="1643.29,2228.58 1644.73,2228.43 1645.55,2228.78 1645.75,2229.65 1645.35,2231.04"/>
    </edge>
    <edge id=":2699976596_0" function="internal">
        <lane id=":2699976596_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.20" shape="1368.62,2615.75 1370.31,2613.88 1370.91,2612.08 1371.52,2610.28 1373.23,2608.44"/>
        <lane id=":2699976596_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.20" shape="1368.62,2615.75 1375.10,2611.03"/>
        <lane id=":2699976596_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.20" shape="1370.51,2618.33 1376.97,2613.63"/>
        <lane id=":2699976596_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="8.20" shape="1372.40,2620.90 1378.84,2616.22"/>
    </edge>
    <edge id=":34160979_0" function="internal">
        <lane id=":34160979_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="3.16" shape="1484.65,2528.06 1485.41,2527.51 1485.92,2527.12 1486.41,2526.70 1487.11,2526.08"/>
    </edge>
    <edge id=":34160979_1" function="internal">
        <lane id=":34160979_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.20" shape="1486.52,2530.65 1489.10,2528.78"/>
        <lane id=":34160979_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.20" shape="1488.39,2533.25 1490.98,2531.37"/>
        <lane id=":34160979_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.20" shape="1490.26,2535.84 1492.86,2533.96"/>
    </edge>

    <edge id="-256366919" from="21432419" to="2620251425" priority="12" type="highway.motorway_link" shape="1542.55,2335.72 1546.82,2321.59 1551.97,2310.52 1559.61,2300.43 1569.05,2290.54 1579.26,2281.75 1620.16,2250.05 1644.32,2229.81">
        <lane id="-256366919_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="150.43" shape="1541.17,2334.75 1545.32,2321.02 1550.59,2309.69 1558.39,2299.39 1567.95,2289.38 1578.25,2280.51 1619.16,2248.80 1643.29,2228.58">
            <param key="origId" value="256366919 256366918"/>
        </lane>
    </edge>
    <edge id="151495034" from="34160979" to="21432419" priority="12" type="highway.motorway_link" spreadType="center" shape="1485.92,2527.14 1530.32,2487.67 1537.47,2477.20 1541.40,2469.17 1544.34,2461.13 1546.60,2454.96 1548.30,2448.80 1549.78,2442.39 1550.42,2435.94 1551.00,2427.12 1550.58,2418.47 1545.42,2384.91 1542.41,2368.19 1540.14,2353.89 1540.96,2335.51">
        <lane id="151495034_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="13.89" length="214.51" shape="1487.11,2526.08 1530.32,2487.67 1537.47,2477.20 1541.40,2469.17 1544.34,2461.13 1546.60,2454.96 1548.30,2448.80 1549.78,2442.39 1550.42,2435.94 1551.00,2427.12 1550.58,2418.47 1545.42,2384.91 1542.41,2368.19 1540.14,2353.89 1540.92,2336.34">
            <param key="origId" value="151495034"/>
        </lane>
    </edge>
    <edge id="24498409" from="21432419" to="21432413" priority="12" type="highway.motorway_link" spreadType="center" shape="1544.14,2335.52 1544.93,2354.42 1548.46,2369.69 1556.66,2386.69 1568.63,2399.65 1583.86,2409.03 1599.12,2413.93 1615.44,2415.42 1629.73,2413.57 1671.33,2392.26">
        <lane id="24498409_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="180.23" shape="1544.17,2336.20 1544.93,2354.42 1548.46,2369.69 1556.66,2386.69 1568.63,2399.65 1583.86,2409.03 1599.12,2413.93 1615.44,2415.42 1629.73,2413.57 1669.86,2393.01">
            <param key="origId" value="24498409"/>
        </lane>
    </edge>
    <edge id="256366918" from="2620251425" to="21432419" priority="12" type="highway.motorway_link" shape="1644.32,2229.81 1620.16,2250.05 1579.26,2281.75 1569.05,2290.54 1559.61,2300.43 1551.97,2310.52 1546.82,2321.59 1542.55,2335.72">
        <lane id="256366918_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="148.57" shape="1645.35,2231.04 1621.16,2251.30 1580.27,2282.99 1570.15,2291.70 1560.83,2301.47 1553.35,2311.35 1548.32,2322.16 1544.24,2335.67">
            <param key="origId" value="256366918 256366919"/>
        </lane>
    </edge>
    <edge id="264306385" from="2699953807" to="2699976596" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="330.80,3159.89 335.00,3159.72 381.30,3156.61 427.96,3151.81 475.41,3145.11 525.91,3135.70 602.95,3114.58 663.41,3093.54 703.62,3076.24 765.51,3047.13 802.62,3026.72 826.71,3012.52 860.92,2989.85 1109.39,2808.47 1270.39,2691.12 1304.18,2667.05 1373.73,2615.96">
        <lane id="264306385_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1194.87" shape="330.67,3156.69 334.83,3156.52 381.03,3153.42 427.57,3148.63 474.89,3141.95 525.19,3132.58 602.00,3111.52 662.25,3090.56 702.31,3073.32 764.06,3044.28 801.04,3023.94 825.01,3009.81 859.09,2987.22 1107.50,2805.88 1268.52,2688.52 1302.30,2664.46 1368.62,2615.75">
            <param key="origId" value="264306385"/>
        </lane>
        <lane id="264306385_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1194.87" shape="330.80,3159.89 335.00,3159.72 381.30,3156.61 427.96,3151.81 475.41,3145.11 525.91,3135.70 602.95,3114.58 663.41,3093.54 703.62,3076.24 765.51,3047.13 802.62,3026.72 826.71,3012.52 860.92,2989.85 1109.39,2808.47 1270.39,2691.12 1304.18,2667.05 1370.51,2618.33">
            <param key="origId" value="264306385"/>
        </lane>
        <lane id="264306385_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="1194.87" shape="330.93,3163.09 335.17,3162.92 381.57,3159.80 428.35,3154.99 475.93,3148.27 526.63,3138.82 603.90,3117.64 664.57,3096.52 704.93,3079.16 766.96,3049.98 804.20,3029.50 828.41,3015.23 862.75,2992.48 1111.28,2811.06 1272.26,2693.72 1306.06,2669.64 1372.40,2620.90">
            <param key="origId" value="264306385"/>
        </lane>
    </edge>
    <edge id="264308375" from="2699976596" to="34160979" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1372.79,2614.67 1488.73,2531.03">
        <lane id="264308375_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="137.39" shape="1373.23,2608.44 1484.65,2528.06">
            <param key="origId" value="264308375"/>
        </lane>
        <lane id="264308375_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="137.39" shape="1375.10,2611.03 1486.52,2530.65">
            <param key="origId" value="264308375"/>
        </lane>
        <lane id="264308375_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="137.39" shape="1376.97,2613.63 1488.39,2533.25">
            <param key="origId" value="264308375"/>
        </lane>
        <lane id="264308375_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="137.39" shape="1378.84,2616.22 1490.26,2535.84">
            <param key="origId" value="264308375"/>
        </lane>
    </edge>
    <edge id="264308376" from="2314229789" to="gneJ0" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1841.90,2290.80 1871.83,2275.75 1915.29,2255.83 1969.28,2234.93 2021.11,2216.43 2075.92,2203.77 2137.72,2191.83 2228.46,2178.83 2321.16,2166.96 2573.76,2135.12 2645.68,2126.55 2717.73,2116.82 2815.31,2104.44">
        <lane id="264308376_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="992.68" shape="1844.01,2286.16 1870.44,2272.87 1914.04,2252.88 1968.16,2231.93 2020.21,2213.35 2075.26,2200.64 2137.19,2188.67 2228.03,2175.66 2320.76,2163.79 2573.37,2131.94 2645.28,2123.38 2717.31,2113.65 2814.91,2101.27">
            <param key="origId" value="264308376"/>
        </lane>
        <lane id="264308376_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="992.68" shape="1845.45,2289.02 1871.83,2275.75 1915.29,2255.83 1969.28,2234.93 2021.11,2216.43 2075.92,2203.77 2137.72,2191.83 2228.46,2178.83 2321.16,2166.96 2573.76,2135.12 2645.68,2126.55 2717.73,2116.82 2815.31,2104.44">
            <param key="origId" value="264308376"/>
        </lane>
        <lane id="264308376_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="992.68" shape="1846.88,2291.88 1873.22,2278.63 1916.54,2258.78 1970.40,2237.93 2022.01,2219.51 2076.58,2206.90 2138.25,2194.99 2228.89,2182.00 2321.56,2170.13 2574.15,2138.30 2646.08,2129.72 2718.15,2119.99 2815.71,2107.61">
            <param key="origId" value="264308376"/>
        </lane>
    </edge>
    <edge id="264308383" from="34160979" to="21432413" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1489.66,2532.33 1541.36,2494.80 1675.10,2397.43">
        <lane id="264308383_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="226.05" shape="1489.10,2528.78 1539.48,2492.21 1671.89,2395.81">
            <param key="origId" value="264308383"/>
        </lane>
        <lane id="264308383_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="226.05" shape="1490.98,2531.37 1541.36,2494.80 1673.78,2398.39">
            <param key="origId" value="264308383"/>
        </lane>
        <lane id="264308383_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="226.05" shape="1492.86,2533.96 1543.24,2497.39 1675.66,2400.98">
            <param key="origId" value="264308383"/>
        </lane>
    </edge>
    <edge id="4054057" from="21432413" to="2314229789" name="Südlicher Berliner Ring" priority="13" type="highway.motorway" spreadType="center" shape="1674.15,2396.14 1721.60,2361.59 1786.40,2319.03 1811.92,2304.90 1841.15,2289.39">
        <lane id="4054057_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="192.89" acceleration="1" shape="1672.62,2391.31 1718.87,2357.64 1783.92,2314.92 1809.63,2300.68 1835.38,2287.02">
            <param key="origId" value="4054057"/>
        </lane>
        <lane id="4054057_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="192.89" shape="1674.51,2393.90 1720.69,2360.27 1785.57,2317.66 1811.16,2303.49 1836.88,2289.85">
            <param key="origId" value="4054057"/>
        </lane>
        <lane id="4054057_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="192.89" shape="1676.39,2396.49 1722.51,2362.91 1787.23,2320.40 1812.68,2306.31 1838.38,2292.67">
            <param key="origId" value="4054057"/>
        </lane>
        <lane id="4054057_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="192.89" shape="1678.27,2399.07 1724.33,2365.54 1788.88,2323.14 1814.21,2309.12 1839.88,2295.50">
            <param key="origId" value="4054057"/>
        </lane>
    </edge>

    <junction id="21432413" type="priority" x="1675.10" y="2397.43" incLanes="24498409_0 264308383_0 264308383_1 264308383_2" intLanes=":21432413_0_0 :21432413_1_0 :21432413_1_1 :21432413_1_2" shape="1679.22,2400.37 1671.68,2390.02 1670.78,2390.67 1670.45,2390.88 1670.12,2391.07 1669.70,2391.30 1669.13,2391.59 1670.59,2394.44 1670.95,2394.51 1676.60,2402.28">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="21432419" type="priority" x="1542.55" y="2335.72" incLanes="256366918_0 151495034_0" intLanes=":21432419_0_0 :21432419_3_0 :21432419_2_0" shape="1539.32,2336.40 1545.77,2336.14 1539.64,2334.28 1539.43,2335.05 1539.38,2335.33 1539.35,2335.61 1539.34,2335.95">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="000" foes="010" cont="0"/>
    </junction>
    <junction id="2314229789" type="priority" x="1841.90" y="2290.80" incLanes="4054057_0 4054057_1 4054057_2 4054057_3" intLanes=":2314229789_0_0 :2314229789_0_1 :2314229789_0_2" shape="1847.60,2293.31 1843.29,2284.73 1840.17,2285.37 1838.94,2285.14 1837.72,2284.91 1836.33,2284.97 1834.63,2285.61 1840.63,2296.91">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="2620251425" type="priority" x="1644.32" y="2229.81" incLanes="-256366919_0" intLanes=":2620251425_0_0" shape="1644.32,2229.81 1642.27,2227.36 1644.32,2229.81">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2699953807" type="dead_end" x="330.80" y="3159.89" incLanes="" intLanes="" shape="330.99,3164.69 330.61,3155.09"/>
    <junction id="2699976596" type="priority" x="1373.73" y="2615.96" incLanes="264306385_0 264306385_1 264306385_2" intLanes=":2699976596_0_0 :2699976596_0_1 :2699976596_0_2 :2699976596_0_3" shape="1379.78,2617.52 1372.29,2607.14 1370.31,2609.59 1369.97,2610.79 1369.64,2611.98 1368.98,2613.20 1367.67,2614.46 1373.35,2622.19">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="34160979" type="priority" x="1489.66" y="2532.33" incLanes="264308375_0 264308375_1 264308375_2 264308375_3" intLanes=":34160979_0_0 :34160979_1_0 :34160979_1_1 :34160979_1_2" shape="1493.80,2535.26 1488.16,2527.49 1488.17,2527.28 1486.05,2524.89 1485.21,2525.62 1484.91,2525.87 1484.61,2526.11 1484.23,2526.39 1483.71,2526.76 1491.20,2537.14">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ0" type="dead_end" x="2815.31" y="2104.44" incLanes="264308376_0 264308376_1 264308376_2" intLanes="" shape="2814.71,2099.68 2815.91,2109.20"/>

    <junction id=":21432419_3_0" type="internal" x="1543.12" y="2336.59" incLanes=":21432419_1_0 151495034_0" intLanes=":21432419_2_0"/>

    <connection from="-256366919" to="256366918" fromLane="0" toLane="0" via=":2620251425_0_0" dir="t" state="M"/>
    <connection from="151495034" to="-256366919" fromLane="0" toLane="0" via=":21432419_2_0" dir="s" state="M"/>
    <connection from="24498409" to="4054057" fromLane="0" toLane="0" pass="1" via=":21432413_0_0" dir="s" state="M"/>
    <connection from="256366918" to="24498409" fromLane="0" toLane="0" via=":21432419_0_0" dir="s" state="M"/>
    <connection from="256366918" to="-256366919" fromLane="0" toLane="0" via=":21432419_1_0" dir="t" state="m"/>
    <connection from="264306385" to="264308375" fromLane="0" toLane="0" via=":2699976596_0_0" dir="s" state="M"/>
    <connection from="264306385" to="264308375" fromLane="0" toLane="1" via=":2699976596_0_1" dir="s" state="M"/>
    <connection from="264306385" to="264308375" fromLane="1" toLane="2" via=":2699976596_0_2" dir="s" state="M"/>
    <connection from="264306385" to="264308375" fromLane="2" toLane="3" via=":2699976596_0_3" dir="s" state="M"/>
    <connection from="264308375" to="151495034" fromLane="0" toLane="0" via=":34160979_0_0" dir="s" state="M"/>
    <connection from="264308375" to="264308383" fromLane="1" toLane="0" via=":34160979_1_0" dir="s" state="M"/>
    <connection from="264308375" to="264308383" fromLane="2" toLane="1" via=":34160979_1_1" dir="s" state="M"/>
    <connection from="264308375" to="264308383" fromLane="3" toLane="2" via=":34160979_1_2" dir="s" state="M"/>
    <connection from="264308383" to="4054057" fromLane="0" toLane="1" pass="1" via=":21432413_1_0" dir="s" state="M"/>
    <connection from="264308383" to="4054057" fromLane="1" toLane="2" pass="1" via=":21432413_1_1" dir="s" state="M"/>
    <connection from="264308383" to="4054057" fromLane="2" toLane="3" pass="1" via=":21432413_1_2" dir="s" state="M"/>
    <connection from="4054057" to="264308376" fromLane="1" toLane="0" via=":2314229789_0_0" dir="s" state="M"/>
    <connection from="4054057" to="264308376" fromLane="2" toLane="1" via=":2314229789_0_1" dir="s" state="M"/>
    <connection from="4054057" to="264308376" fromLane="3" toLane="2" via=":2314229789_0_2" dir="s" state="M"/>

    <connection from=":21432413_0" to="4054057" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21432413_1" to="4054057" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":21432413_1" to="4054057" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":21432413_1" to="4054057" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":21432419_0" to="24498409" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21432419_1" to="-256366919" fromLane="0" toLane="0" via=":21432419_3_0" dir="t" state="m"/>
    <connection from=":21432419_3" to="-256366919" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":21432419_2" to="-256366919" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2314229789_0" to="264308376" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2314229789_0" to="264308376" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2314229789_0" to="264308376" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2620251425_0" to="256366918" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2699976596_0" to="264308375" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2699976596_0" to="264308375" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2699976596_0" to="264308375" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2699976596_0" to="264308375" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":34160979_0" to="151495034" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34160979_1" to="264308383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34160979_1" to="264308383" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":34160979_1" to="264308383" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
