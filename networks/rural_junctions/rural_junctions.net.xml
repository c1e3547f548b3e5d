<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T23:09:58.230621+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="rural_junctions.nod.xml"/>
        <edge-files value="rural_junctions.edg.xml"/>
        <type-files value="rural_junctions.typ.xml"/>
    </input>

    <output>
        <output-file value="rural_junctions.net.xml"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.guess value="false"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.join value="false"/>
        <junctions.corner-detail value="5"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-6.00,-8.99,565.00,397.87" origBoundary="-6.00,-8.99,565.00,397.87" projParameter="!"/>

    <type id="main" priority="4" numLanes="2" speed="13.89" width="3.25" sidewalkWidth="0.00"/>
    <type id="rural" priority="2" numLanes="1" speed="13.89" width="3.00" sidewalkWidth="0.00"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" disallow="pedestrian" speed="5.94" length="6.00" width="3.00" shape="-1.50,2.33 -1.29,0.75 -0.65,-0.51 0.40,-1.43 1.88,-2.03"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" disallow="pedestrian" speed="3.81" length="2.00" width="3.00" shape="2.63,0.88 2.13,1.07 1.78,1.38 1.57,1.80 1.50,2.33"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.75" width="3.00" shape="-0.28,132.51 -0.79,128.84 -1.17,125.19 -1.42,121.53 -1.50,117.82"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" disallow="pedestrian" speed="7.70" length="3.93" width="3.00" shape="-0.28,132.51 -0.32,128.58"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" disallow="pedestrian" speed="7.70" length="10.15" width="3.00" shape="-0.32,128.58 0.92,125.70 3.45,123.86 7.26,123.09"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" disallow="pedestrian" speed="6.23" length="8.87" width="3.00" shape="7.43,126.08 5.03,126.57 3.44,127.72 2.65,129.53 2.68,132.01"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" disallow="pedestrian" speed="7.79" length="14.05" width="3.00" shape="7.43,126.08 3.52,125.75 0.73,124.27 -0.94,121.63 -1.50,117.82"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" disallow="pedestrian" speed="6.36" length="9.02" width="3.00" shape="1.50,117.82 1.86,120.25 2.94,121.93 4.74,122.88 7.26,123.09"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.25" width="3.00" shape="1.50,117.82 1.58,121.46 1.80,124.94 2.17,128.41 2.68,132.01"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.00" shape="-7.04,255.79 -6.90,250.89 -6.30,244.63 -5.45,238.39 -4.54,233.56"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" disallow="pedestrian" speed="8.70" length="17.99" width="3.25" shape="-7.04,255.79 -6.63,250.36 -4.88,246.52 -1.77,244.28 2.68,243.63"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.90" width="3.00" shape="2.48,250.13 -0.46,250.40 -2.53,251.41 -3.73,253.17 -4.04,255.66"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" disallow="pedestrian" speed="8.36" length="18.01" width="3.00" shape="2.58,246.88 -1.70,245.94 -4.31,243.40 -5.26,239.28 -4.54,233.56"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" disallow="pedestrian" speed="6.07" length="8.99" width="3.25" shape="-1.65,234.36 -1.89,236.93 -1.24,238.79 0.32,239.94 2.78,240.38"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.47" width="3.00" shape="-1.65,234.36 -2.54,239.04 -3.36,244.96 -3.92,250.91 -4.04,255.66"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" disallow="pedestrian" speed="5.89" length="7.03" width="3.00" shape="2.87,386.50 0.98,386.23 -0.41,385.42 -1.27,384.08 -1.62,382.19"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" disallow="pedestrian" speed="3.78" length="2.34" width="3.00" shape="1.38,382.06 1.49,382.69 1.78,383.14 2.24,383.41 2.87,383.50"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" disallow="pedestrian" speed="7.65" length="10.13" width="3.00" shape="133.89,7.69 133.44,4.74 132.40,2.46 130.79,0.86 128.61,-0.07"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" disallow="pedestrian" speed="7.57" length="14.39" width="3.00" shape="133.89,7.69 134.27,3.67 135.87,0.97 138.70,-0.41 142.76,-0.47"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" disallow="pedestrian" speed="6.08" length="8.87" width="3.00" shape="142.35,2.50 139.85,2.54 138.11,3.39 137.12,5.06 136.89,7.54"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" disallow="pedestrian" speed="13.89" length="13.99" width="3.00" shape="142.35,2.50 138.80,2.00 135.45,1.41 132.11,0.73 128.61,-0.07"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" disallow="pedestrian" speed="13.89" length="13.65" width="3.00" shape="129.35,-2.98 132.80,-2.18 136.02,-1.53 139.26,-0.97 142.76,-0.47"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" disallow="pedestrian" speed="8.90" length="3.38" width="3.00" shape="129.35,-2.98 132.48,-1.69"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" disallow="pedestrian" speed="8.90" length="10.60" width="3.00" shape="132.48,-1.69 134.78,0.50 136.25,3.57 136.89,7.54"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.69" width="3.00" shape="142.14,109.95 142.26,113.65 142.23,117.29 142.06,120.93 141.76,124.62"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" disallow="pedestrian" speed="7.98" length="3.75" width="3.00" shape="142.14,109.95 141.77,113.68"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" disallow="pedestrian" speed="7.98" length="10.36" width="3.00" shape="141.77,113.68 140.22,116.42 137.49,118.17 133.59,118.92"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" disallow="pedestrian" speed="6.58" length="9.29" width="3.00" shape="133.42,115.93 136.03,115.44 137.85,114.30 138.89,112.52 139.14,110.10"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" disallow="pedestrian" speed="7.60" length="14.27" width="3.00" shape="133.42,115.93 137.41,116.27 140.13,117.84 141.58,120.62 141.76,124.62"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" disallow="pedestrian" speed="6.12" length="8.87" width="3.00" shape="138.77,124.32 138.66,121.84 137.76,120.11 136.07,119.14 133.59,118.92"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.24" width="3.00" shape="138.77,124.32 139.07,120.70 139.24,117.22 139.26,113.73 139.14,110.10"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" disallow="pedestrian" speed="6.76" length="9.28" width="3.25" shape="127.05,259.64 126.57,257.09 125.46,255.25 123.70,254.11 121.30,253.68"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.68" width="3.00" shape="127.05,259.64 126.95,254.85 127.03,248.80 127.25,242.76 127.58,237.98"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" disallow="pedestrian" speed="8.71" length="17.38" width="3.25" shape="127.05,259.64 127.36,254.28 128.92,250.41 131.73,248.04 135.80,247.16"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" disallow="pedestrian" speed="6.62" length="9.52" width="3.00" shape="135.97,253.66 133.27,254.09 131.38,255.20 130.30,257.00 130.04,259.48"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.58" width="3.25" shape="135.97,253.66 121.30,253.68"/>
        <lane id=":J12_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.58" width="3.25" shape="135.88,250.41 121.39,250.43"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" disallow="pedestrian" speed="8.45" length="4.06" width="3.00" shape="135.88,250.41 131.88,249.75"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" disallow="pedestrian" speed="8.45" length="13.39" width="3.00" shape="131.88,249.75 131.78,249.73 129.03,247.43 127.63,243.51 127.58,237.98"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" disallow="pedestrian" speed="6.21" length="8.98" width="3.25" shape="130.56,238.27 130.67,240.80 131.56,242.58 133.24,243.62 135.71,243.91"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.23" width="3.00" shape="130.56,238.27 130.24,242.98 130.02,248.87 129.95,254.76 130.04,259.48"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" disallow="pedestrian" speed="8.89" length="16.91" width="3.25" shape="130.56,238.27 129.53,243.68 127.66,247.51 124.95,249.76 121.39,250.43"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" disallow="pedestrian" speed="6.82" length="9.48" width="3.00" shape="121.59,243.93 123.98,243.62 125.78,242.52 126.98,240.64 127.58,237.98"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.21" width="3.25" shape="121.59,243.93 135.71,243.91"/>
        <lane id=":J12_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.21" width="3.25" shape="121.49,247.18 135.80,247.16"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" disallow="pedestrian" speed="8.88" length="3.14" width="3.00" shape="121.49,247.18 124.54,247.93"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" disallow="pedestrian" speed="8.88" length="13.48" width="3.00" shape="124.54,247.93 125.00,248.04 127.59,250.37 129.27,254.19 130.04,259.48"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.72" width="3.00" shape="141.55,386.93 127.84,386.50"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" disallow="pedestrian" speed="8.21" length="3.41" width="3.00" shape="141.55,386.93 138.22,386.22"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" disallow="pedestrian" speed="8.21" length="10.32" width="3.00" shape="138.22,386.22 138.03,386.17 135.46,384.42 133.82,381.67 133.13,377.93"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" disallow="pedestrian" speed="6.85" length="9.29" width="3.00" shape="136.13,377.77 136.59,380.34 137.69,382.22 139.40,383.42 141.75,383.94"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" disallow="pedestrian" speed="7.76" length="13.89" width="3.00" shape="136.13,377.77 135.78,381.59 134.28,384.32 131.64,385.95 127.84,386.50"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" disallow="pedestrian" speed="6.32" length="8.87" width="3.00" shape="127.84,383.50 130.26,383.15 131.95,382.11 132.91,380.37 133.13,377.93"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" disallow="pedestrian" speed="13.89" length="13.92" width="3.00" shape="127.84,383.50 141.75,383.94"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" disallow="pedestrian" speed="7.48" length="10.47" width="3.00" shape="281.43,1.50 279.05,1.93 277.14,3.23 275.72,5.39 274.79,8.41"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.47" width="3.00" shape="281.43,1.50 277.77,1.58 274.20,1.80 270.65,2.15 267.01,2.59"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.88" width="3.00" shape="266.60,-0.39 270.31,-0.83 274.00,-1.18 277.70,-1.42 281.43,-1.50"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" disallow="pedestrian" speed="7.40" length="4.35" width="3.00" shape="266.60,-0.39 270.95,-0.33"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" disallow="pedestrian" speed="7.40" length="10.71" width="3.00" shape="270.95,-0.33 273.76,1.16 275.04,4.07 274.79,8.41"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" disallow="pedestrian" speed="5.84" length="8.90" width="3.00" shape="271.85,7.79 272.00,5.22 271.24,3.50 269.58,2.62 267.01,2.59"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" disallow="pedestrian" speed="8.75" length="14.61" width="3.00" shape="271.85,7.79 273.15,3.72 275.18,0.82 277.94,-0.92 281.43,-1.50"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.17" width="3.00" shape="264.14,137.46 263.15,123.33"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" disallow="pedestrian" speed="7.66" length="3.93" width="3.00" shape="264.14,137.46 264.36,133.53"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" disallow="pedestrian" speed="7.66" length="10.18" width="3.00" shape="264.36,133.53 265.81,130.77 268.49,129.15 272.39,128.69"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" disallow="pedestrian" speed="6.20" length="8.87" width="3.00" shape="272.32,131.68 269.86,131.98 268.18,132.99 267.27,134.73 267.13,137.20"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" disallow="pedestrian" speed="8.12" length="13.93" width="3.00" shape="272.32,131.68 268.44,131.08 265.62,129.48 263.86,126.90 263.15,123.33"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" disallow="pedestrian" speed="6.76" length="9.37" width="3.00" shape="266.14,123.16 266.62,125.52 267.83,127.23 269.75,128.28 272.39,128.69"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.07" width="3.00" shape="266.14,123.16 267.13,137.20"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" disallow="pedestrian" speed="6.86" length="9.79" width="3.25" shape="274.35,255.71 273.76,253.18 272.47,251.40 270.46,250.36 267.74,250.07"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.31" width="3.00" shape="274.35,255.71 272.58,234.48"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" disallow="pedestrian" speed="8.56" length="16.96" width="3.25" shape="274.35,255.71 274.47,250.32 275.82,246.42 278.40,244.01 282.20,243.09"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" disallow="pedestrian" speed="6.41" length="8.97" width="3.00" shape="282.45,249.59 280.05,250.04 278.39,251.17 277.49,252.98 277.34,255.47"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.70" width="3.25" shape="282.45,249.59 267.74,250.07"/>
        <lane id=":J22_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.70" width="3.25" shape="282.32,246.34 267.65,246.83"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" disallow="pedestrian" speed="8.91" length="3.76" width="3.00" shape="282.32,246.34 278.61,245.75"/>
    </edge>
    <edge id=":J22_14" function="internal">
        <lane id=":J22_14_0" index="0" disallow="pedestrian" speed="8.91" length="13.43" width="3.00" shape="278.61,245.75 278.46,245.73 275.55,243.54 273.59,239.80 272.58,234.48"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" disallow="pedestrian" speed="6.81" length="9.70" width="3.25" shape="275.57,234.22 276.17,236.77 277.45,238.56 279.42,239.58 282.07,239.84"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.33" width="3.00" shape="275.57,234.22 277.34,255.47"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" disallow="pedestrian" speed="8.53" length="17.06" width="3.25" shape="275.57,234.22 275.48,239.64 274.13,243.55 271.52,245.95 267.65,246.83"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" disallow="pedestrian" speed="6.37" length="8.97" width="3.00" shape="267.48,240.33 269.90,239.91 271.55,238.79 272.45,236.98 272.58,234.48"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.62" width="3.25" shape="267.48,240.33 282.07,239.84"/>
        <lane id=":J22_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.62" width="3.25" shape="267.57,243.58 282.20,243.09"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" disallow="pedestrian" speed="8.94" length="3.75" width="3.00" shape="267.57,243.58 271.27,244.20"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" disallow="pedestrian" speed="8.94" length="13.49" width="3.00" shape="271.27,244.20 271.48,244.23 274.41,246.43 276.37,250.18 277.34,255.47"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.82" width="3.00" shape="293.20,397.27 279.45,396.01"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" disallow="pedestrian" speed="8.51" length="3.49" width="3.00" shape="293.20,397.27 289.84,396.36"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" disallow="pedestrian" speed="8.51" length="10.44" width="3.00" shape="289.84,396.36 287.33,394.46 285.69,391.56 284.91,387.67"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" disallow="pedestrian" speed="7.21" length="9.77" width="3.00" shape="287.90,387.43 288.44,390.22 289.57,392.30 291.28,393.65 293.58,394.29"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" disallow="pedestrian" speed="7.61" length="14.24" width="3.00" shape="287.90,387.43 287.65,391.41 286.15,394.17 283.42,395.70 279.45,396.01"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" disallow="pedestrian" speed="6.14" length="8.87" width="3.00" shape="279.64,393.01 282.12,392.82 283.82,391.87 284.75,390.15 284.91,387.67"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.00" shape="279.64,393.01 293.58,394.29"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" disallow="pedestrian" speed="6.55" length="9.02" width="3.00" shape="418.71,7.13 418.30,4.67 417.22,2.91 415.49,1.85 413.09,1.50"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" disallow="pedestrian" speed="7.80" length="13.81" width="3.00" shape="418.71,7.13 419.14,3.36 420.68,0.66 423.33,-0.96 427.09,-1.50"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" disallow="pedestrian" speed="6.37" length="8.87" width="3.00" shape="427.09,1.50 424.68,1.85 422.97,2.89 421.99,4.62 421.71,7.04"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.00" shape="427.09,1.50 413.09,1.50"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.00" shape="413.09,-1.50 427.09,-1.50"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" disallow="pedestrian" speed="7.95" length="3.72" width="3.00" shape="413.09,-1.50 416.77,-0.97"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" disallow="pedestrian" speed="7.95" length="10.04" width="3.00" shape="416.77,-0.97 419.43,0.64 421.08,3.31 421.71,7.04"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" disallow="pedestrian" speed="6.71" length="9.25" width="3.00" shape="422.76,140.98 422.31,138.56 421.17,136.81 419.33,135.73 416.79,135.32"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.11" width="3.00" shape="422.76,140.98 422.29,126.88"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" disallow="pedestrian" speed="7.94" length="3.72" width="3.00" shape="422.76,140.98 423.16,137.28"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" disallow="pedestrian" speed="7.94" length="10.04" width="3.00" shape="423.16,137.28 424.66,134.55 427.27,132.81 430.99,132.05"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" disallow="pedestrian" speed="6.54" length="9.02" width="3.00" shape="431.18,135.04 428.73,135.54 427.01,136.68 426.02,138.45 425.76,140.86"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.00" shape="431.18,135.04 427.53,135.24 423.99,135.35 420.45,135.37 416.79,135.32"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" disallow="pedestrian" speed="7.81" length="13.88" width="3.00" shape="431.18,135.04 427.39,134.74 424.64,133.28 422.94,130.66 422.29,126.88"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" disallow="pedestrian" speed="6.38" length="8.92" width="3.00" shape="425.29,126.79 425.71,129.22 426.80,130.91 428.56,131.85 430.99,132.05"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.08" width="3.00" shape="425.29,126.79 425.76,140.86"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" disallow="pedestrian" speed="7.76" length="3.84" width="3.00" shape="425.29,126.79 424.85,130.60"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" disallow="pedestrian" speed="7.76" length="10.06" width="3.00" shape="424.85,130.60 423.29,133.30 420.61,134.87 416.79,135.32"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" disallow="pedestrian" speed="6.32" length="8.87" width="3.00" shape="416.87,132.32 419.30,132.03 421.02,131.03 422.01,129.31 422.29,126.88"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.13" width="3.00" shape="416.87,132.32 420.48,132.38 423.94,132.35 427.38,132.24 430.99,132.05"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" disallow="pedestrian" speed="8.08" length="13.87" width="3.00" shape="416.87,132.32 420.64,132.93 423.38,134.56 425.09,137.21 425.76,140.86"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" disallow="pedestrian" speed="6.60" length="9.24" width="3.00" shape="434.71,244.20 432.29,244.46 430.52,245.49 429.39,247.30 428.91,249.88"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.28" width="3.25" shape="434.71,244.20 420.57,244.17"/>
        <lane id=":J32_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.28" width="3.25" shape="434.87,240.95 420.44,240.92"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" disallow="pedestrian" speed="8.96" length="3.09" width="3.00" shape="434.87,240.95 431.87,240.20"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" disallow="pedestrian" speed="8.96" length="13.76" width="3.00" shape="431.87,240.20 431.20,240.03 428.52,237.66 426.82,233.84 426.10,228.57"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" disallow="pedestrian" speed="6.86" length="9.57" width="3.25" shape="429.10,228.45 429.56,230.98 430.73,232.82 432.60,233.98 435.17,234.46"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.43" width="3.00" shape="429.10,228.45 429.19,233.21 429.18,239.17 429.08,245.13 428.91,249.88"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" disallow="pedestrian" speed="8.74" length="17.20" width="3.25" shape="429.10,228.45 428.73,233.77 427.17,237.63 424.40,240.01 420.44,240.92"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" disallow="pedestrian" speed="6.66" length="9.48" width="3.00" shape="420.19,234.43 422.86,233.97 424.73,232.84 425.81,231.04 426.10,228.57"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.84" width="3.25" shape="420.19,234.43 435.17,234.46"/>
        <lane id=":J32_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.84" width="3.25" shape="420.32,237.68 435.02,237.70"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" disallow="pedestrian" speed="8.49" length="4.06" width="3.00" shape="420.32,237.68 424.33,238.30"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" disallow="pedestrian" speed="8.49" length="13.20" width="3.00" shape="424.33,238.30 427.10,240.54 428.63,244.40 428.91,249.88"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" disallow="pedestrian" speed="6.27" length="8.98" width="3.25" shape="425.91,249.71 425.70,247.20 424.73,245.44 423.03,244.43 420.57,244.17"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.15" width="3.00" shape="425.91,249.71 426.08,245.01 426.18,239.14 426.19,233.28 426.10,228.57"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" disallow="pedestrian" speed="8.71" length="16.98" width="3.25" shape="425.91,249.71 426.73,244.31 428.53,240.51 431.29,238.31 435.02,237.70"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.74" width="3.00" shape="427.91,385.20 424.41,385.80 421.16,386.46 417.93,387.21 414.49,388.10"/>
    </edge>
    <edge id=":J33_1" function="internal">
        <lane id=":J33_1_0" index="0" disallow="pedestrian" speed="7.53" length="3.90" width="3.00" shape="427.91,385.20 424.01,385.26"/>
    </edge>
    <edge id=":J33_6" function="internal">
        <lane id=":J33_6_0" index="0" disallow="pedestrian" speed="7.53" length="10.63" width="3.00" shape="424.01,385.26 423.79,385.26 420.91,383.94 419.29,381.24 418.93,377.17"/>
    </edge>
    <edge id=":J33_2" function="internal">
        <lane id=":J33_2_0" index="0" disallow="pedestrian" speed="6.02" length="8.87" width="3.00" shape="421.92,377.33 422.15,379.82 423.13,381.47 424.89,382.28 427.40,382.24"/>
    </edge>
    <edge id=":J33_3" function="internal">
        <lane id=":J33_3_0" index="0" disallow="pedestrian" speed="9.05" length="14.07" width="3.00" shape="421.92,377.33 421.27,381.35 419.82,384.48 417.56,386.73 414.49,388.10"/>
    </edge>
    <edge id=":J33_4" function="internal">
        <lane id=":J33_4_0" index="0" disallow="pedestrian" speed="7.82" length="10.32" width="3.00" shape="413.68,385.21 415.83,384.22 417.43,382.55 418.46,380.20 418.93,377.17"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.05" width="3.00" shape="413.68,385.21 417.16,384.31 420.50,383.54 423.85,382.85 427.40,382.24"/>
    </edge>
    <edge id=":J40_0" function="internal">
        <lane id=":J40_0_0" index="0" disallow="pedestrian" speed="5.88" length="8.15" width="3.00" shape="551.47,-1.50 553.73,-1.17 555.23,-0.19 555.95,1.44 555.91,3.73"/>
    </edge>
    <edge id=":J40_1" function="internal">
        <lane id=":J40_1_0" index="0" disallow="pedestrian" speed="3.78" length="2.72" width="3.00" shape="552.95,3.24 552.97,2.48 552.72,1.94 552.22,1.61 551.47,1.50"/>
    </edge>
    <edge id=":J41_0" function="internal">
        <lane id=":J41_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.75" width="3.00" shape="563.99,117.03 564.97,120.77 565.65,124.72 565.96,128.71 565.87,132.58"/>
    </edge>
    <edge id=":J41_1" function="internal">
        <lane id=":J41_1_0" index="0" disallow="pedestrian" speed="7.50" length="4.40" width="3.00" shape="563.99,117.03 564.66,121.16 564.60,121.36"/>
    </edge>
    <edge id=":J41_6" function="internal">
        <lane id=":J41_6_0" index="0" disallow="pedestrian" speed="7.50" length="10.25" width="3.00" shape="564.60,121.36 563.76,124.20 561.28,126.14 557.22,127.00"/>
    </edge>
    <edge id=":J41_2" function="internal">
        <lane id=":J41_2_0" index="0" disallow="pedestrian" speed="5.97" length="8.88" width="3.00" shape="557.03,124.01 559.49,123.49 561.00,122.31 561.55,120.47 561.15,117.97"/>
    </edge>
    <edge id=":J41_3" function="internal">
        <lane id=":J41_3_0" index="0" disallow="pedestrian" speed="7.69" length="14.56" width="3.00" shape="557.03,124.01 561.19,124.31 564.05,125.84 565.61,128.60 565.87,132.58"/>
    </edge>
    <edge id=":J41_4" function="internal">
        <lane id=":J41_4_0" index="0" disallow="pedestrian" speed="6.23" length="9.19" width="3.00" shape="562.88,132.33 562.71,129.85 561.71,128.14 559.88,127.19 557.22,127.00"/>
    </edge>
    <edge id=":J41_5" function="internal">
        <lane id=":J41_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.55" width="3.00" shape="562.88,132.33 563.00,128.65 562.73,125.07 562.10,121.53 561.15,117.97"/>
    </edge>
    <edge id=":J42_0" function="internal">
        <lane id=":J42_0_0" index="0" disallow="pedestrian" speed="6.52" length="8.80" width="3.25" shape="553.50,255.22 553.17,252.84 552.16,251.10 550.49,250.01 548.15,249.56"/>
    </edge>
    <edge id=":J42_1" function="internal">
        <lane id=":J42_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.59" width="3.00" shape="553.50,255.22 554.36,234.66"/>
    </edge>
    <edge id=":J42_2" function="internal">
        <lane id=":J42_2_0" index="0" disallow="pedestrian" speed="13.89" length="20.34" width="3.00" shape="557.35,234.90 556.50,255.22"/>
    </edge>
    <edge id=":J42_3" function="internal">
        <lane id=":J42_3_0" index="0" disallow="pedestrian" speed="8.64" length="16.31" width="3.25" shape="557.35,234.90 556.41,240.04 554.59,243.65 551.89,245.74 548.30,246.31"/>
    </edge>
    <edge id=":J42_4" function="internal">
        <lane id=":J42_4_0" index="0" disallow="pedestrian" speed="6.50" length="8.74" width="3.00" shape="548.61,239.82 550.96,239.59 552.69,238.65 553.83,237.01 554.36,234.66"/>
    </edge>
    <edge id=":J42_5" function="internal">
        <lane id=":J42_5_0" index="0" disallow="pedestrian" speed="8.69" length="16.30" width="3.00" shape="548.46,243.06 551.98,243.97 554.49,246.29 556.00,250.05 556.50,255.22"/>
    </edge>
    <edge id=":J43_0" function="internal">
        <lane id=":J43_0_0" index="0" disallow="pedestrian" speed="5.88" length="8.20" width="3.00" shape="556.50,381.44 556.17,383.72 555.18,385.22 553.54,385.94 551.24,385.87"/>
    </edge>
    <edge id=":J43_1" function="internal">
        <lane id=":J43_1_0" index="0" disallow="pedestrian" speed="3.78" length="2.73" width="3.00" shape="551.75,382.92 552.51,382.94 553.06,382.70 553.39,382.20 553.50,381.44"/>
    </edge>

    <edge id="-J00_J01" from="J01" to="J00" priority="2" type="rural">
        <lane id="-J00_J01_0" index="0" disallow="pedestrian" speed="13.89" length="115.50" width="3.00" shape="-1.50,117.82 -1.50,2.33"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J00_J10" from="J10" to="J00" priority="2" type="rural" shape="135.00,0.00 130.00,-1.28 125.00,-2.47 120.00,-3.56 115.00,-4.54 110.00,-5.43 105.00,-6.22 100.00,-6.91 95.00,-7.51 90.00,-8.00 85.00,-8.40 80.00,-8.69 75.00,-8.89 70.00,-8.99 65.00,-8.99 60.00,-8.89 55.00,-8.69 50.00,-8.40 45.00,-8.00 40.00,-7.51 35.00,-6.91 30.00,-6.22 25.00,-5.43 20.00,-4.54 15.00,-3.56 10.00,-2.47 5.00,-1.28 0.00,0.00">
        <lane id="-J00_J10_0" index="0" disallow="pedestrian" speed="13.89" length="127.29" width="3.00" shape="128.61,-0.07 124.67,-1.01 119.70,-2.09 114.72,-3.07 109.75,-3.95 104.78,-4.74 99.81,-5.42 94.84,-6.02 89.87,-6.51 84.90,-6.90 79.93,-7.19 74.96,-7.39 69.99,-7.49 65.01,-7.49 60.04,-7.39 55.07,-7.19 50.10,-6.90 45.13,-6.51 40.16,-6.02 35.19,-5.42 30.22,-4.74 25.25,-3.95 20.28,-3.07 15.30,-2.09 10.33,-1.01 5.36,0.18 2.63,0.88"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J01_J02" from="J02" to="J01" priority="2" type="rural" shape="-6.00,245.00 -4.69,240.25 -3.46,235.50 -2.33,230.75 -1.28,225.99 -0.33,221.22 0.54,216.46 1.32,211.68 2.01,206.90 2.60,202.12 3.11,197.34 3.53,192.54 3.86,187.75 4.10,182.95 4.25,178.14 4.31,173.34 4.28,168.52 4.17,163.70 3.96,158.88 3.66,154.06 3.27,149.22 2.80,144.39 2.23,139.55 1.58,134.70 0.83,129.85 0.00,125.00">
        <lane id="-J01_J02_0" index="0" disallow="pedestrian" speed="13.89" length="101.80" width="3.00" shape="-4.54,233.56 -3.79,230.41 -2.75,225.68 -1.80,220.94 -0.94,216.20 -0.16,211.45 0.52,206.70 1.11,201.95 1.62,197.20 2.03,192.42 2.36,187.66 2.60,182.89 2.75,178.11 2.81,173.34 2.78,168.54 2.67,163.75 2.46,158.96 2.16,154.17 1.78,149.35 1.31,144.55 0.74,139.74 0.10,134.91 -0.28,132.51"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J01_J11" from="J11" to="J01" priority="2" type="rural">
        <lane id="-J01_J11_0" index="0" disallow="pedestrian" speed="13.89" length="126.36" width="3.00" shape="133.59,118.92 7.43,126.08"/>
    </edge>
    <edge id="-J02_J03" from="J03" to="J02" priority="2" type="rural">
        <lane id="-J02_J03_0" index="0" disallow="pedestrian" speed="13.89" length="126.52" width="3.00" shape="-1.62,382.19 -7.04,255.79"/>
    </edge>
    <edge id="-J02_J12" from="J12" to="J02" priority="4" type="main">
        <lane id="-J02_J12_0" index="0" disallow="pedestrian" speed="13.89" length="118.86" width="3.25" shape="121.30,253.68 2.48,250.13"/>
        <lane id="-J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="118.86" width="3.25" shape="121.39,250.43 2.58,246.88"/>
    </edge>
    <edge id="-J03_J13" from="J13" to="J03" priority="2" type="rural">
        <lane id="-J03_J13_0" index="0" disallow="pedestrian" speed="13.89" length="124.97" width="3.00" shape="127.84,386.50 2.87,386.50"/>
    </edge>
    <edge id="-J10_J11" from="J11" to="J10" priority="2" type="rural">
        <lane id="-J10_J11_0" index="0" disallow="pedestrian" speed="13.89" length="102.54" width="3.00" shape="139.14,110.10 133.89,7.69"/>
    </edge>
    <edge id="-J10_J20" from="J20" to="J10" priority="2" type="rural" shape="275.00,0.00 270.00,0.69 265.00,1.33 260.00,1.91 255.00,2.45 250.00,2.93 245.00,3.37 240.00,3.75 235.00,4.08 230.00,4.36 225.00,4.59 220.00,4.77 215.00,4.90 210.00,4.97 205.00,5.00 200.00,4.97 195.00,4.90 190.00,4.77 185.00,4.59 180.00,4.36 175.00,4.08 170.00,3.75 165.00,3.37 160.00,2.93 155.00,2.45 150.00,1.91 145.00,1.33 140.00,0.69 135.00,0.00">
        <lane id="-J10_J20_0" index="0" disallow="pedestrian" speed="13.89" length="124.99" width="3.00" shape="267.01,2.59 265.18,2.82 260.17,3.40 255.15,3.94 250.14,4.42 245.12,4.86 240.11,5.25 235.09,5.58 230.08,5.86 225.06,6.09 220.05,6.27 215.03,6.40 210.01,6.47 205.00,6.50 199.99,6.47 194.97,6.40 189.95,6.27 184.94,6.09 179.92,5.86 174.91,5.58 169.89,5.25 164.88,4.86 159.86,4.42 154.85,3.94 149.83,3.40 144.82,2.82 142.35,2.50"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J11_J12" from="J12" to="J11" priority="2" type="rural">
        <lane id="-J11_J12_0" index="0" disallow="pedestrian" speed="13.89" length="114.20" width="3.00" shape="127.58,237.98 138.77,124.32"/>
    </edge>
    <edge id="-J12_J13" from="J13" to="J12" priority="2" type="rural">
        <lane id="-J12_J13_0" index="0" disallow="pedestrian" speed="13.89" length="118.45" width="3.00" shape="133.13,377.93 127.05,259.64"/>
    </edge>
    <edge id="-J12_J22" from="J22" to="J12" priority="4" type="main">
        <lane id="-J12_J22_0" index="0" disallow="pedestrian" speed="13.89" length="131.82" width="3.25" shape="267.74,250.07 135.97,253.66"/>
        <lane id="-J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="131.82" width="3.25" shape="267.65,246.83 135.88,250.41"/>
    </edge>
    <edge id="-J13_J23" from="J23" to="J13" priority="2" type="rural">
        <lane id="-J13_J23_0" index="0" disallow="pedestrian" speed="13.89" length="138.19" width="3.00" shape="279.45,396.01 141.55,386.93"/>
    </edge>
    <edge id="-J20_J21" from="J21" to="J20" priority="2" type="rural" shape="265.00,130.00 264.73,125.14 264.51,120.28 264.34,115.42 264.22,110.57 264.14,105.72 264.12,100.87 264.15,96.03 264.22,91.19 264.35,86.36 264.52,81.53 264.74,76.70 265.01,71.88 265.33,67.06 265.70,62.25 266.12,57.44 266.59,52.63 267.11,47.83 267.68,43.03 268.30,38.23 268.96,33.44 269.68,28.65 270.44,23.87 271.25,19.09 272.12,14.31 273.03,9.53 273.99,4.77 275.00,0.00">
        <lane id="-J20_J21_0" index="0" disallow="pedestrian" speed="13.89" length="116.16" width="3.00" shape="263.15,123.33 263.01,120.34 262.84,115.46 262.72,110.60 262.64,105.74 262.62,100.87 262.65,96.01 262.72,91.16 262.85,86.31 263.02,81.47 263.24,76.62 263.51,71.79 263.83,66.95 264.21,62.13 264.63,57.30 265.10,52.48 265.62,47.66 266.19,42.85 266.81,38.03 267.48,33.23 268.20,28.42 268.96,23.63 269.77,18.83 270.65,14.04 271.56,9.24 271.85,7.79"/>
    </edge>
    <edge id="-J20_J30" from="J30" to="J20" priority="2" type="rural">
        <lane id="-J20_J30_0" index="0" disallow="pedestrian" speed="13.89" length="131.66" width="3.00" shape="413.09,1.50 281.43,1.50"/>
    </edge>
    <edge id="-J21_J22" from="J22" to="J21" priority="2" type="rural">
        <lane id="-J21_J22_0" index="0" disallow="pedestrian" speed="13.89" length="97.39" width="3.00" shape="272.58,234.48 264.14,137.46"/>
    </edge>
    <edge id="-J21_J31" from="J31" to="J21" priority="2" type="rural">
        <lane id="-J21_J31_0" index="0" disallow="pedestrian" speed="13.89" length="144.52" width="3.00" shape="416.79,135.32 272.32,131.68"/>
    </edge>
    <edge id="-J22_J23" from="J23" to="J22" priority="2" type="rural">
        <lane id="-J22_J23_0" index="0" disallow="pedestrian" speed="13.89" length="132.38" width="3.00" shape="284.91,387.67 274.35,255.71"/>
    </edge>
    <edge id="-J22_J32" from="J32" to="J22" priority="4" type="main">
        <lane id="-J22_J32_0" index="0" disallow="pedestrian" speed="13.89" length="138.23" width="3.25" shape="420.57,244.17 282.45,249.59"/>
        <lane id="-J22_J32_1" index="1" disallow="pedestrian" speed="13.89" length="138.23" width="3.25" shape="420.44,240.92 282.32,246.34"/>
    </edge>
    <edge id="-J23_J33" from="J33" to="J23" priority="2" type="rural" shape="420.00,385.00 415.15,386.37 410.29,387.66 405.43,388.87 400.56,390.01 395.69,391.06 390.81,392.05 385.92,392.95 381.03,393.78 376.13,394.54 371.23,395.21 366.32,395.81 361.41,396.34 356.49,396.79 351.56,397.16 346.63,397.45 341.69,397.67 336.75,397.81 331.80,397.87 326.85,397.86 321.88,397.77 316.92,397.60 311.95,397.36 306.97,397.04 301.99,396.65 297.00,396.17 292.00,395.63 287.00,395.00">
        <lane id="-J23_J33_0" index="0" disallow="pedestrian" speed="13.89" length="122.37" width="3.00" shape="414.49,388.10 410.66,389.11 405.78,390.33 400.89,391.47 396.00,392.53 391.09,393.52 386.18,394.43 381.27,395.26 376.35,396.02 371.42,396.70 366.49,397.30 361.56,397.83 356.61,398.28 351.66,398.66 346.71,398.95 341.74,399.17 336.78,399.31 331.81,399.37 326.83,399.36 321.84,399.27 316.86,399.10 311.87,398.86 306.86,398.54 301.86,398.14 296.85,397.66 293.20,397.27"/>
    </edge>
    <edge id="-J30_J31" from="J31" to="J30" priority="2" type="rural">
        <lane id="-J30_J31_0" index="0" disallow="pedestrian" speed="13.89" length="119.80" width="3.00" shape="422.29,126.88 418.71,7.13"/>
    </edge>
    <edge id="-J30_J40" from="J40" to="J30" priority="2" type="rural">
        <lane id="-J30_J40_0" index="0" disallow="pedestrian" speed="13.89" length="124.38" width="3.00" shape="551.47,1.50 427.09,1.50"/>
    </edge>
    <edge id="-J31_J32" from="J32" to="J31" priority="2" type="rural">
        <lane id="-J31_J32_0" index="0" disallow="pedestrian" speed="13.89" length="87.66" width="3.00" shape="426.10,228.57 422.76,140.98"/>
    </edge>
    <edge id="-J31_J41" from="J41" to="J31" priority="2" type="rural">
        <lane id="-J31_J41_0" index="0" disallow="pedestrian" speed="13.89" length="126.30" width="3.00" shape="557.22,127.00 431.18,135.04"/>
    </edge>
    <edge id="-J32_J33" from="J33" to="J32" priority="2" type="rural">
        <lane id="-J32_J33_0" index="0" disallow="pedestrian" speed="13.89" length="127.64" width="3.00" shape="418.93,377.17 425.91,249.71"/>
    </edge>
    <edge id="-J32_J42" from="J42" to="J32" priority="4" type="main">
        <lane id="-J32_J42_0" index="0" disallow="pedestrian" speed="13.89" length="113.56" width="3.25" shape="548.15,249.56 434.71,244.20"/>
        <lane id="-J32_J42_1" index="1" disallow="pedestrian" speed="13.89" length="113.56" width="3.25" shape="548.30,246.31 434.87,240.95"/>
    </edge>
    <edge id="-J33_J43" from="J43" to="J33" priority="2" type="rural" shape="555.00,385.00 550.00,384.14 545.00,383.35 540.00,382.63 535.00,381.97 530.00,381.38 525.00,380.85 520.00,380.39 515.00,380.00 510.00,379.67 505.00,379.40 500.00,379.21 495.00,379.07 490.00,379.01 485.00,379.01 480.00,379.07 475.00,379.21 470.00,379.40 465.00,379.67 460.00,380.00 455.00,380.39 450.00,380.85 445.00,381.38 440.00,381.97 435.00,382.63 430.00,383.35 425.00,384.14 420.00,385.00">
        <lane id="-J33_J43_0" index="0" disallow="pedestrian" speed="13.89" length="123.87" width="3.00" shape="551.24,385.87 549.76,385.62 544.78,384.83 539.79,384.12 534.81,383.46 529.83,382.87 524.85,382.34 519.87,381.88 514.89,381.50 509.91,381.17 504.93,380.90 499.95,380.71 494.97,380.57 489.99,380.51 485.01,380.51 480.03,380.57 475.05,380.71 470.07,380.90 465.09,381.17 460.11,381.50 455.13,381.88 450.15,382.34 445.17,382.87 440.19,383.46 435.21,384.12 430.22,384.83 427.91,385.20"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J40_J41" from="J41" to="J40" priority="2" type="rural" shape="565.00,125.00 563.44,120.29 561.97,115.57 560.59,110.84 559.31,106.10 558.12,101.36 557.03,96.61 556.03,91.85 555.13,87.08 554.32,82.31 553.60,77.53 552.98,72.74 552.46,67.94 552.03,63.14 551.69,58.33 551.44,53.51 551.30,48.68 551.24,43.85 551.28,39.01 551.42,34.16 551.65,29.30 551.97,24.43 552.39,19.56 552.90,14.68 553.50,9.80 554.20,4.90 555.00,0.00">
        <lane id="-J40_J41_0" index="0" disallow="pedestrian" speed="13.89" length="116.05" width="3.00" shape="561.15,117.97 560.53,116.00 559.15,111.25 557.86,106.48 556.66,101.71 555.56,96.93 554.56,92.14 553.65,87.34 552.84,82.55 552.11,77.74 551.49,72.92 550.97,68.09 550.53,63.26 550.19,58.42 549.94,53.57 549.80,48.71 549.74,43.85 549.78,38.98 549.92,34.10 550.15,29.22 550.47,24.32 550.90,19.42 551.41,14.51 552.01,9.60 552.72,4.67 552.95,3.24"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J41_J42" from="J42" to="J41" priority="2" type="rural">
        <lane id="-J41_J42_0" index="0" disallow="pedestrian" speed="13.89" length="102.68" width="3.00" shape="554.36,234.66 562.88,132.33"/>
    </edge>
    <edge id="-J42_J43" from="J43" to="J42" priority="2" type="rural">
        <lane id="-J42_J43_0" index="0" disallow="pedestrian" speed="13.89" length="126.22" width="3.00" shape="553.50,381.44 553.50,255.22"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="2" type="rural">
        <lane id="J00_J01_0" index="0" disallow="pedestrian" speed="13.89" length="115.50" width="3.00" shape="1.50,2.33 1.50,117.82"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="2" type="rural" shape="0.00,0.00 5.00,-1.28 10.00,-2.47 15.00,-3.56 20.00,-4.54 25.00,-5.43 30.00,-6.22 35.00,-6.91 40.00,-7.51 45.00,-8.00 50.00,-8.40 55.00,-8.69 60.00,-8.89 65.00,-8.99 70.00,-8.99 75.00,-8.89 80.00,-8.69 85.00,-8.40 90.00,-8.00 95.00,-7.51 100.00,-6.91 105.00,-6.22 110.00,-5.43 115.00,-4.54 120.00,-3.56 125.00,-2.47 130.00,-1.28 135.00,0.00">
        <lane id="J00_J10_0" index="0" disallow="pedestrian" speed="13.89" length="128.80" width="3.00" shape="1.88,-2.03 4.64,-2.74 9.67,-3.93 14.70,-5.03 19.72,-6.01 24.75,-6.91 29.78,-7.70 34.81,-8.40 39.84,-9.00 44.87,-9.49 49.90,-9.90 54.93,-10.19 59.96,-10.39 64.99,-10.49 70.01,-10.49 75.04,-10.39 80.07,-10.19 85.10,-9.90 90.13,-9.49 95.16,-9.00 100.19,-8.40 105.22,-7.70 110.25,-6.91 115.28,-6.01 120.30,-5.03 125.33,-3.93 129.35,-2.98"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="2" type="rural" shape="0.00,125.00 0.83,129.85 1.58,134.70 2.23,139.55 2.80,144.39 3.27,149.22 3.66,154.06 3.96,158.88 4.17,163.70 4.28,168.52 4.31,173.34 4.25,178.14 4.10,182.95 3.86,187.75 3.53,192.54 3.11,197.34 2.60,202.12 2.01,206.90 1.32,211.68 0.54,216.46 -0.33,221.22 -1.28,225.99 -2.33,230.75 -3.46,235.50 -4.69,240.25 -6.00,245.00">
        <lane id="J01_J02_0" index="0" disallow="pedestrian" speed="13.89" length="103.11" width="3.00" shape="2.68,132.01 3.06,134.49 3.72,139.36 4.29,144.23 4.76,149.09 5.16,153.95 5.46,158.80 5.67,163.65 5.78,168.50 5.81,173.34 5.75,178.17 5.60,183.01 5.36,187.84 5.03,192.66 4.60,197.48 4.09,202.29 3.50,207.10 2.80,211.91 2.02,216.72 1.14,221.50 0.19,226.30 -0.87,231.09 -1.65,234.36"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="2" type="rural">
        <lane id="J01_J11_0" index="0" disallow="pedestrian" speed="13.89" length="126.36" width="3.00" shape="7.26,123.09 133.42,115.93"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="2" type="rural">
        <lane id="J02_J03_0" index="0" disallow="pedestrian" speed="13.89" length="126.52" width="3.00" shape="-4.04,255.66 1.38,382.06"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="4" type="main">
        <lane id="J02_J12_0" index="0" disallow="pedestrian" speed="13.89" length="118.86" width="3.25" shape="2.78,240.38 121.59,243.93"/>
        <lane id="J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="118.86" width="3.25" shape="2.68,243.63 121.49,247.18"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="2" type="rural">
        <lane id="J03_J13_0" index="0" disallow="pedestrian" speed="13.89" length="124.97" width="3.00" shape="2.87,383.50 127.84,383.50"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="2" type="rural">
        <lane id="J10_J11_0" index="0" disallow="pedestrian" speed="13.89" length="102.54" width="3.00" shape="136.89,7.54 142.14,109.95"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="2" type="rural" shape="135.00,0.00 140.00,0.69 145.00,1.33 150.00,1.91 155.00,2.45 160.00,2.93 165.00,3.37 170.00,3.75 175.00,4.08 180.00,4.36 185.00,4.59 190.00,4.77 195.00,4.90 200.00,4.97 205.00,5.00 210.00,4.97 215.00,4.90 220.00,4.77 225.00,4.59 230.00,4.36 235.00,4.08 240.00,3.75 245.00,3.37 250.00,2.93 255.00,2.45 260.00,1.91 265.00,1.33 270.00,0.69 275.00,0.00">
        <lane id="J10_J20_0" index="0" disallow="pedestrian" speed="13.89" length="124.17" width="3.00" shape="142.76,-0.47 145.18,-0.16 150.17,0.42 155.15,0.96 160.14,1.44 165.12,1.88 170.11,2.25 175.09,2.58 180.08,2.86 185.06,3.09 190.05,3.27 195.03,3.40 200.01,3.47 205.00,3.50 209.99,3.47 214.97,3.40 219.95,3.27 224.94,3.09 229.92,2.86 234.91,2.58 239.89,2.25 244.88,1.88 249.86,1.44 254.85,0.96 259.83,0.42 264.82,-0.16 266.60,-0.39"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="2" type="rural">
        <lane id="J11_J12_0" index="0" disallow="pedestrian" speed="13.89" length="114.20" width="3.00" shape="141.76,124.62 130.56,238.27"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="2" type="rural">
        <lane id="J12_J13_0" index="0" disallow="pedestrian" speed="13.89" length="118.45" width="3.00" shape="130.04,259.48 136.13,377.77"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="4" type="main">
        <lane id="J12_J22_0" index="0" disallow="pedestrian" speed="13.89" length="131.82" width="3.25" shape="135.71,243.91 267.48,240.33"/>
        <lane id="J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="131.82" width="3.25" shape="135.80,247.16 267.57,243.58"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="2" type="rural">
        <lane id="J13_J23_0" index="0" disallow="pedestrian" speed="13.89" length="138.19" width="3.00" shape="141.75,383.94 279.64,393.01"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2" type="rural" shape="275.00,0.00 273.99,4.77 273.03,9.53 272.12,14.31 271.25,19.09 270.44,23.87 269.68,28.65 268.96,33.44 268.30,38.23 267.68,43.03 267.11,47.83 266.59,52.63 266.12,57.44 265.70,62.25 265.33,67.06 265.01,71.88 264.74,76.70 264.52,81.53 264.35,86.36 264.22,91.19 264.15,96.03 264.12,100.87 264.14,105.72 264.22,110.57 264.34,115.42 264.51,120.28 264.73,125.14 265.00,130.00">
        <lane id="J20_J21_0" index="0" disallow="pedestrian" speed="13.89" length="115.36" width="3.00" shape="274.79,8.41 274.50,9.82 273.59,14.58 272.73,19.35 271.92,24.11 271.16,28.88 270.44,33.65 269.79,38.43 269.17,43.21 268.60,48.00 268.08,52.78 267.61,57.58 267.19,62.37 266.83,67.17 266.51,71.97 266.24,76.78 266.02,81.59 265.85,86.41 265.72,91.22 265.65,96.05 265.62,100.87 265.64,105.70 265.72,110.54 265.84,115.38 266.01,120.22 266.14,123.16"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="2" type="rural">
        <lane id="J20_J30_0" index="0" disallow="pedestrian" speed="13.89" length="131.66" width="3.00" shape="281.43,-1.50 413.09,-1.50"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2" type="rural">
        <lane id="J21_J22_0" index="0" disallow="pedestrian" speed="13.89" length="97.39" width="3.00" shape="267.13,137.20 275.57,234.22"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="2" type="rural">
        <lane id="J21_J31_0" index="0" disallow="pedestrian" speed="13.89" length="144.52" width="3.00" shape="272.39,128.69 416.87,132.32"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2" type="rural">
        <lane id="J22_J23_0" index="0" disallow="pedestrian" speed="13.89" length="132.38" width="3.00" shape="277.34,255.47 287.90,387.43"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="4" type="main">
        <lane id="J22_J32_0" index="0" disallow="pedestrian" speed="13.89" length="138.23" width="3.25" shape="282.07,239.84 420.19,234.43"/>
        <lane id="J22_J32_1" index="1" disallow="pedestrian" speed="13.89" length="138.23" width="3.25" shape="282.20,243.09 420.32,237.68"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="2" type="rural" shape="287.00,395.00 292.00,395.63 297.00,396.17 301.99,396.65 306.97,397.04 311.95,397.36 316.92,397.60 321.88,397.77 326.85,397.86 331.80,397.87 336.75,397.81 341.69,397.67 346.63,397.45 351.56,397.16 356.49,396.79 361.41,396.34 366.32,395.81 371.23,395.21 376.13,394.54 381.03,393.78 385.92,392.95 390.81,392.05 395.69,391.06 400.56,390.01 405.43,388.87 410.29,387.66 415.15,386.37 420.00,385.00">
        <lane id="J23_J33_0" index="0" disallow="pedestrian" speed="13.89" length="121.16" width="3.00" shape="293.58,394.29 297.15,394.68 302.12,395.16 307.08,395.54 312.03,395.86 316.98,396.10 321.92,396.27 326.87,396.36 331.79,396.37 336.72,396.31 341.64,396.17 346.55,395.95 351.46,395.66 356.37,395.30 361.26,394.85 366.15,394.32 371.04,393.72 375.91,393.06 380.79,392.30 385.66,391.47 390.53,390.58 395.38,389.59 400.23,388.55 405.08,387.41 409.92,386.21 413.68,385.21"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="2" type="rural">
        <lane id="J30_J31_0" index="0" disallow="pedestrian" speed="13.89" length="119.80" width="3.00" shape="421.71,7.04 425.29,126.79"/>
    </edge>
    <edge id="J30_J40" from="J30" to="J40" priority="2" type="rural">
        <lane id="J30_J40_0" index="0" disallow="pedestrian" speed="13.89" length="124.38" width="3.00" shape="427.09,-1.50 551.47,-1.50"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="2" type="rural">
        <lane id="J31_J32_0" index="0" disallow="pedestrian" speed="13.89" length="87.66" width="3.00" shape="425.76,140.86 429.10,228.45"/>
    </edge>
    <edge id="J31_J41" from="J31" to="J41" priority="2" type="rural">
        <lane id="J31_J41_0" index="0" disallow="pedestrian" speed="13.89" length="126.30" width="3.00" shape="430.99,132.05 557.03,124.01"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="2" type="rural">
        <lane id="J32_J33_0" index="0" disallow="pedestrian" speed="13.89" length="127.64" width="3.00" shape="428.91,249.88 421.92,377.33"/>
    </edge>
    <edge id="J32_J42" from="J32" to="J42" priority="4" type="main">
        <lane id="J32_J42_0" index="0" disallow="pedestrian" speed="13.89" length="113.56" width="3.25" shape="435.17,234.46 548.61,239.82"/>
        <lane id="J32_J42_1" index="1" disallow="pedestrian" speed="13.89" length="113.56" width="3.25" shape="435.02,237.70 548.46,243.06"/>
    </edge>
    <edge id="J33_J43" from="J33" to="J43" priority="2" type="rural" shape="420.00,385.00 425.00,384.14 430.00,383.35 435.00,382.63 440.00,381.97 445.00,381.38 450.00,380.85 455.00,380.39 460.00,380.00 465.00,379.67 470.00,379.40 475.00,379.21 480.00,379.07 485.00,379.01 490.00,379.01 495.00,379.07 500.00,379.21 505.00,379.40 510.00,379.67 515.00,380.00 520.00,380.39 525.00,380.85 530.00,381.38 535.00,381.97 540.00,382.63 545.00,383.35 550.00,384.14 555.00,385.00">
        <lane id="J33_J43_0" index="0" disallow="pedestrian" speed="13.89" length="124.89" width="3.00" shape="427.40,382.24 429.78,381.87 434.79,381.14 439.81,380.48 444.83,379.89 449.85,379.36 454.87,378.90 459.89,378.50 464.91,378.17 469.93,377.90 474.95,377.71 479.97,377.57 484.99,377.51 490.01,377.51 495.03,377.57 500.05,377.71 505.07,377.90 510.09,378.17 515.11,378.50 520.13,378.90 525.15,379.36 530.17,379.89 535.19,380.48 540.21,381.14 545.22,381.87 550.24,382.66 551.75,382.92"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J40_J41" from="J40" to="J41" priority="2" type="rural" shape="555.00,0.00 554.20,4.90 553.50,9.80 552.90,14.68 552.39,19.56 551.97,24.43 551.65,29.30 551.42,34.16 551.28,39.01 551.24,43.85 551.30,48.68 551.44,53.51 551.69,58.33 552.03,63.14 552.46,67.94 552.98,72.74 553.60,77.53 554.32,82.31 555.13,87.08 556.03,91.85 557.03,96.61 558.12,101.36 559.31,106.10 560.59,110.84 561.97,115.57 563.44,120.29 565.00,125.00">
        <lane id="J40_J41_0" index="0" disallow="pedestrian" speed="13.89" length="114.61" width="3.00" shape="555.91,3.73 555.68,5.13 554.99,10.00 554.39,14.85 553.88,19.70 553.47,24.54 553.15,29.38 552.92,34.22 552.78,39.04 552.74,43.85 552.80,48.65 552.94,53.45 553.19,58.24 553.53,63.02 553.95,67.79 554.47,72.56 555.09,77.32 555.80,82.07 556.61,86.82 557.50,91.56 558.50,96.29 559.58,101.01 560.76,105.72 562.03,110.43 563.41,115.14 563.99,117.03"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J41_J42" from="J41" to="J42" priority="2" type="rural">
        <lane id="J41_J42_0" index="0" disallow="pedestrian" speed="13.89" length="102.68" width="3.00" shape="565.87,132.58 557.35,234.90"/>
    </edge>
    <edge id="J42_J43" from="J42" to="J43" priority="2" type="rural">
        <lane id="J42_J43_0" index="0" disallow="pedestrian" speed="13.89" length="126.22" width="3.00" shape="556.50,255.22 556.50,381.44"/>
    </edge>

    <junction id="J00" type="priority" x="0.00" y="0.00" incLanes="-J00_J01_0 -J00_J10_0" intLanes=":J00_0_0 :J00_1_0" shape="-3.00,2.33 3.00,2.33 1.51,-3.48 -0.99,-2.32 -1.87,-1.45 -2.50,-0.39 -2.87,0.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J01" type="priority" x="0.00" y="125.00" incLanes="-J01_J02_0 -J01_J11_0 J00_J01_0" intLanes=":J01_0_0 :J01_6_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_5_0" shape="-1.75,132.77 4.16,131.75 4.26,129.53 4.69,128.73 5.38,128.14 6.32,127.76 7.52,127.58 7.18,121.59 4.86,121.28 4.04,120.77 3.46,120.02 3.12,119.04 3.00,117.82 -3.00,117.82 -2.99,121.02 -2.93,123.38 -2.81,125.33 -2.59,127.27 -2.24,129.61">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J02" type="priority" x="-6.00" y="245.00" incLanes="-J02_J03_0 -J02_J12_0 -J02_J12_1 J01_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_5_0" shape="-8.54,255.85 -2.54,255.60 -2.07,253.39 -1.38,252.64 -0.41,252.11 0.87,251.82 2.44,251.75 2.82,238.76 0.73,238.26 0.09,237.70 -0.28,236.93 -0.37,235.95 -0.20,234.76 -5.99,233.17 -7.13,237.91 -7.93,241.45 -8.44,244.40 -8.68,247.37 -8.70,250.98">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="J03" type="priority" x="0.00" y="385.00" incLanes="-J03_J13_0 J02_J03_0" intLanes=":J03_0_0 :J03_1_0" shape="2.87,388.00 2.87,382.00 -3.12,382.26 -2.34,385.45 -1.50,386.56 -0.35,387.36 1.11,387.84">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J10" type="priority" x="135.00" y="0.00" incLanes="-J10_J11_0 -J10_J20_0 J00_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_6_0" shape="132.39,7.77 138.39,7.46 138.71,5.31 139.22,4.60 139.97,4.15 140.94,3.94 142.15,3.99 142.97,-1.95 140.12,-2.33 138.02,-2.63 136.30,-2.93 134.59,-3.28 132.52,-3.76 129.73,-4.43 128.24,1.38 130.42,2.50 131.22,3.44 131.81,4.63 132.20,6.07">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="J11" type="priority" x="141.00" y="117.00" incLanes="J10_J11_0 J01_J11_0 -J11_J12_0" intLanes=":J11_0_0 :J11_6_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0" shape="143.64,109.87 137.65,110.18 137.26,112.43 136.67,113.24 135.82,113.84 134.71,114.24 133.34,114.43 133.68,120.42 135.85,120.74 136.57,121.25 137.05,121.99 137.29,122.96 137.28,124.17 143.25,124.76 143.56,121.60 143.76,119.26 143.86,117.33 143.87,115.39 143.79,113.04">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J12" type="priority" x="128.00" y="249.00" incLanes="-J12_J13_0 -J12_J22_0 -J12_J22_1 J11_J12_0 J02_J12_0 J02_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_14_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_11_0 :J12_11_1 :J12_15_0" shape="125.55,259.71 131.54,259.41 131.95,257.17 132.56,256.38 133.44,255.80 134.59,255.43 136.02,255.28 135.66,242.29 133.49,241.91 132.76,241.38 132.28,240.62 132.05,239.63 132.06,238.42 126.09,237.83 125.39,240.37 124.75,241.25 123.91,241.86 122.87,242.22 121.63,242.31 121.25,255.30 123.54,255.85 124.36,256.47 124.97,257.32 125.37,258.40">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J13" type="priority" x="135.00" y="385.00" incLanes="-J13_J23_0 J12_J13_0 J03_J13_0" intLanes=":J13_0_0 :J13_6_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_5_0" shape="141.46,388.43 141.85,382.44 139.61,381.80 138.80,381.13 138.20,380.22 137.81,379.07 137.63,377.70 131.64,378.01 131.31,380.22 130.79,381.00 130.04,381.56 129.06,381.89 127.84,382.00 127.84,388.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J20" type="priority" x="275.00" y="0.00" incLanes="-J20_J30_0 J10_J20_0 -J20_J21_0" intLanes=":J20_0_0 :J20_1_0 :J20_2_0 :J20_6_0 :J20_4_0 :J20_5_0" shape="281.43,3.00 281.43,-3.00 278.22,-2.98 275.84,-2.92 273.89,-2.80 271.94,-2.59 269.58,-2.29 266.39,-1.87 267.21,4.07 269.33,4.22 269.99,4.67 270.38,5.36 270.52,6.29 270.38,7.48 276.25,8.72 277.34,5.54 278.13,4.43 279.07,3.64 280.17,3.16">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J21" type="priority" x="265.00" y="130.00" incLanes="-J21_J22_0 -J21_J31_0 J20_J21_0" intLanes=":J21_0_0 :J21_6_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_5_0" shape="262.65,137.59 268.63,137.07 268.88,134.87 269.37,134.10 270.10,133.57 271.07,133.26 272.28,133.18 272.43,127.19 269.85,126.68 268.93,126.10 268.25,125.31 267.82,124.30 267.64,123.08 261.65,123.41">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J22" type="priority" x="275.00" y="245.00" incLanes="-J22_J23_0 -J22_J32_0 -J22_J32_1 J21_J22_0 J12_J22_0 J12_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_4_1 :J22_14_0 :J22_7_0 :J22_8_0 :J22_9_0 :J22_10_0 :J22_11_0 :J22_11_1 :J22_15_0" shape="272.86,255.83 278.84,255.35 279.10,253.12 279.60,252.32 280.33,251.74 281.30,251.37 282.52,251.21 282.01,238.22 279.43,237.84 278.49,237.28 277.78,236.46 277.30,235.40 277.06,234.09 271.09,234.61 270.83,236.84 270.35,237.63 269.62,238.20 268.65,238.56 267.43,238.70 267.79,251.70 270.45,252.10 271.42,252.67 272.14,253.48 272.62,254.53">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J23" type="priority" x="287.00" y="395.00" incLanes="-J23_J33_0 J22_J23_0 J13_J23_0" intLanes=":J23_0_0 :J23_6_0 :J23_2_0 :J23_3_0 :J23_4_0 :J23_5_0" shape="293.02,398.76 293.77,392.80 291.52,392.00 290.69,391.22 290.06,390.17 289.63,388.87 289.39,387.31 283.41,387.79 283.15,389.98 282.66,390.72 281.92,391.22 280.95,391.49 279.74,391.52 279.35,397.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J30" type="priority" x="420.00" y="0.00" incLanes="-J30_J31_0 -J30_J40_0 J20_J30_0" intLanes=":J30_0_0 :J30_1_0 :J30_2_0 :J30_3_0 :J30_4_0 :J30_6_0" shape="417.21,7.18 423.21,7.00 423.59,4.78 424.12,4.00 424.88,3.44 425.87,3.11 427.09,3.00 427.09,-3.00 413.09,-3.00 413.09,3.00 415.32,3.46 416.12,4.04 416.70,4.86 417.06,5.90">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="J31" type="priority" x="424.00" y="134.00" incLanes="-J31_J32_0 -J31_J41_0 J30_J31_0 J21_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_12_0 :J31_3_0 :J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_13_0 :J31_9_0 :J31_10_0 :J31_11_0" shape="421.27,141.03 427.26,140.80 427.64,138.55 428.19,137.74 428.98,137.13 430.01,136.73 431.28,136.54 430.90,130.55 428.67,130.24 427.87,129.73 427.30,128.97 426.93,127.98 426.78,126.74 420.79,126.92 420.41,129.13 419.88,129.90 419.12,130.43 418.13,130.74 416.91,130.82 416.76,136.82 419.19,137.34 420.06,137.93 420.70,138.74 421.10,139.78">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J32" type="priority" x="428.00" y="239.00" incLanes="-J32_J42_0 -J32_J42_1 J31_J32_0 J22_J32_0 J22_J32_1 -J32_J33_0" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_14_0 :J32_4_0 :J32_5_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_15_0 :J32_11_0 :J32_12_0 :J32_13_0" shape="434.64,245.82 435.25,232.84 432.74,232.25 431.84,231.62 431.19,230.77 430.77,229.69 430.60,228.40 424.60,228.63 424.17,230.87 423.56,231.67 422.68,232.26 421.54,232.64 420.13,232.80 420.63,245.79 422.83,246.15 423.58,246.67 424.09,247.43 424.37,248.42 424.41,249.63 430.40,249.96 430.98,247.58 431.58,246.76 432.39,246.20 433.41,245.88">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="00001110000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="10" response="00000000000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="J33" type="priority" x="420.00" y="385.00" incLanes="-J33_J43_0 J32_J33_0 J23_J33_0" intLanes=":J33_0_0 :J33_6_0 :J33_2_0 :J33_3_0 :J33_4_0 :J33_5_0" shape="428.17,386.68 427.15,380.76 424.98,380.67 424.24,380.24 423.74,379.55 423.46,378.61 423.42,377.41 417.43,377.08 416.83,380.34 416.23,381.58 415.44,382.57 414.45,383.30 413.27,383.77 414.90,389.54 417.69,388.80 419.76,388.26 421.48,387.85 423.21,387.50 425.31,387.14">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J40" type="priority" x="555.00" y="0.00" incLanes="J30_J40_0 -J40_J41_0" intLanes=":J40_0_0 :J40_1_0" shape="551.47,-3.00 551.47,3.00 557.39,3.97 557.54,1.84 557.24,0.10 556.48,-1.26 555.27,-2.23 553.60,-2.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J41" type="priority" x="565.00" y="125.00" incLanes="J40_J41_0 J31_J41_0 -J41_J42_0" intLanes=":J41_0_0 :J41_6_0 :J41_2_0 :J41_3_0 :J41_4_0 :J41_5_0" shape="565.42,116.55 559.72,118.44 559.94,120.59 559.62,121.36 559.01,121.94 558.12,122.33 556.94,122.51 557.32,128.50 559.73,128.78 560.54,129.28 561.09,130.02 561.37,130.99 561.39,132.20 567.37,132.70 567.63,129.23 567.70,126.64 567.55,124.50 567.15,122.39 566.45,119.88">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J42" type="priority" x="555.00" y="245.00" incLanes="-J42_J43_0 J41_J42_0 J32_J42_0 J32_J42_1" intLanes=":J42_0_0 :J42_1_0 :J42_2_0 :J42_3_0 :J42_4_0 :J42_5_0" shape="552.00,255.22 558.00,255.22 558.84,235.03 552.86,234.53 552.26,236.65 551.66,237.37 550.86,237.87 549.87,238.14 548.69,238.19 548.07,251.18 550.25,251.71 551.02,252.28 551.56,253.06 551.89,254.04">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J43" type="priority" x="555.00" y="385.00" incLanes="J42_J43_0 J33_J43_0" intLanes=":J43_0_0 :J43_1_0" shape="558.00,381.44 552.00,381.44 550.98,387.35 553.13,387.52 554.88,387.23 556.25,386.48 557.22,385.26 557.81,383.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":J01_6_0" type="internal" x="-0.32" y="128.58" incLanes=":J01_1_0 J00_J01_0" intLanes=":J01_3_0 :J01_4_0 :J01_5_0"/>
    <junction id=":J10_6_0" type="internal" x="132.48" y="-1.69" incLanes=":J10_5_0 -J10_J20_0" intLanes=":J10_1_0 :J10_2_0 :J10_3_0"/>
    <junction id=":J11_6_0" type="internal" x="141.77" y="113.68" incLanes=":J11_1_0 -J11_J12_0" intLanes=":J11_3_0 :J11_4_0 :J11_5_0"/>
    <junction id=":J12_14_0" type="internal" x="131.88" y="249.75" incLanes=":J12_6_0 J02_J12_0 J02_J12_1" intLanes=":J12_1_0 :J12_2_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_11_0 :J12_11_1"/>
    <junction id=":J12_15_0" type="internal" x="124.54" y="247.93" incLanes=":J12_13_0 -J12_J22_0 -J12_J22_1" intLanes=":J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_8_0 :J12_9_0"/>
    <junction id=":J13_6_0" type="internal" x="138.22" y="386.22" incLanes=":J13_1_0 J03_J13_0" intLanes=":J13_3_0 :J13_4_0 :J13_5_0"/>
    <junction id=":J20_6_0" type="internal" x="270.95" y="-0.33" incLanes=":J20_3_0 -J20_J30_0" intLanes=":J20_0_0 :J20_1_0 :J20_5_0"/>
    <junction id=":J21_6_0" type="internal" x="264.36" y="133.53" incLanes=":J21_1_0 J20_J21_0" intLanes=":J21_3_0 :J21_4_0 :J21_5_0"/>
    <junction id=":J22_14_0" type="internal" x="278.61" y="245.75" incLanes=":J22_6_0 J12_J22_0 J12_J22_1" intLanes=":J22_1_0 :J22_2_0 :J22_8_0 :J22_9_0 :J22_10_0 :J22_11_0 :J22_11_1"/>
    <junction id=":J22_15_0" type="internal" x="271.27" y="244.20" incLanes=":J22_13_0 -J22_J32_0 -J22_J32_1" intLanes=":J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_4_1 :J22_8_0 :J22_9_0"/>
    <junction id=":J23_6_0" type="internal" x="289.84" y="396.36" incLanes=":J23_1_0 J13_J23_0" intLanes=":J23_3_0 :J23_4_0 :J23_5_0"/>
    <junction id=":J30_6_0" type="internal" x="416.77" y="-0.97" incLanes=":J30_5_0 -J30_J40_0" intLanes=":J30_1_0 :J30_2_0 :J30_3_0"/>
    <junction id=":J31_12_0" type="internal" x="423.16" y="137.28" incLanes=":J31_2_0 J30_J31_0" intLanes=":J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_10_0 :J31_11_0"/>
    <junction id=":J31_13_0" type="internal" x="424.85" y="130.60" incLanes=":J31_8_0 -J31_J32_0" intLanes=":J31_0_0 :J31_1_0 :J31_4_0 :J31_5_0 :J31_10_0 :J31_11_0"/>
    <junction id=":J32_14_0" type="internal" x="431.87" y="240.20" incLanes=":J32_3_0 J22_J32_0 J22_J32_1" intLanes=":J32_5_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_12_0 :J32_13_0"/>
    <junction id=":J32_15_0" type="internal" x="424.33" y="238.30" incLanes=":J32_10_0 -J32_J42_0 -J32_J42_1" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_5_0 :J32_6_0 :J32_12_0 :J32_13_0"/>
    <junction id=":J33_6_0" type="internal" x="424.01" y="385.26" incLanes=":J33_1_0 J23_J33_0" intLanes=":J33_3_0 :J33_4_0 :J33_5_0"/>
    <junction id=":J41_6_0" type="internal" x="564.60" y="121.36" incLanes=":J41_1_0 -J41_J42_0" intLanes=":J41_3_0 :J41_4_0 :J41_5_0"/>

    <connection from="-J00_J01" to="J00_J10" fromLane="0" toLane="0" via=":J00_0_0" dir="l" state="M"/>
    <connection from="-J00_J10" to="J00_J01" fromLane="0" toLane="0" via=":J00_1_0" dir="r" state="M"/>
    <connection from="-J01_J02" to="-J00_J01" fromLane="0" toLane="0" via=":J01_0_0" dir="s" state="M"/>
    <connection from="-J01_J02" to="J01_J11" fromLane="0" toLane="0" via=":J01_1_0" dir="l" state="m"/>
    <connection from="-J01_J11" to="J01_J02" fromLane="0" toLane="0" via=":J01_2_0" dir="r" state="m"/>
    <connection from="-J01_J11" to="-J00_J01" fromLane="0" toLane="0" via=":J01_3_0" dir="l" state="m"/>
    <connection from="-J02_J03" to="-J01_J02" fromLane="0" toLane="0" via=":J02_0_0" dir="s" state="m"/>
    <connection from="-J02_J03" to="J02_J12" fromLane="0" toLane="1" via=":J02_1_0" dir="l" state="m"/>
    <connection from="-J02_J12" to="J02_J03" fromLane="0" toLane="0" via=":J02_2_0" dir="r" state="M"/>
    <connection from="-J02_J12" to="-J01_J02" fromLane="1" toLane="0" via=":J02_3_0" dir="l" state="M"/>
    <connection from="-J03_J13" to="-J02_J03" fromLane="0" toLane="0" via=":J03_0_0" dir="l" state="M"/>
    <connection from="-J10_J11" to="-J00_J10" fromLane="0" toLane="0" via=":J10_0_0" dir="r" state="m"/>
    <connection from="-J10_J11" to="J10_J20" fromLane="0" toLane="0" via=":J10_1_0" dir="l" state="m"/>
    <connection from="-J10_J20" to="J10_J11" fromLane="0" toLane="0" via=":J10_2_0" dir="r" state="M"/>
    <connection from="-J10_J20" to="-J00_J10" fromLane="0" toLane="0" via=":J10_3_0" dir="s" state="M"/>
    <connection from="-J11_J12" to="-J01_J11" fromLane="0" toLane="0" via=":J11_4_0" dir="r" state="M"/>
    <connection from="-J11_J12" to="-J10_J11" fromLane="0" toLane="0" via=":J11_5_0" dir="s" state="M"/>
    <connection from="-J12_J13" to="-J02_J12" fromLane="0" toLane="0" via=":J12_0_0" dir="r" state="m"/>
    <connection from="-J12_J13" to="-J11_J12" fromLane="0" toLane="0" via=":J12_1_0" dir="s" state="m"/>
    <connection from="-J12_J13" to="J12_J22" fromLane="0" toLane="1" via=":J12_2_0" dir="l" state="m"/>
    <connection from="-J12_J22" to="J12_J13" fromLane="0" toLane="0" via=":J12_3_0" dir="r" state="M"/>
    <connection from="-J12_J22" to="-J02_J12" fromLane="0" toLane="0" via=":J12_4_0" dir="s" state="M"/>
    <connection from="-J12_J22" to="-J02_J12" fromLane="1" toLane="1" via=":J12_4_1" dir="s" state="M"/>
    <connection from="-J12_J22" to="-J11_J12" fromLane="1" toLane="0" via=":J12_6_0" dir="l" state="m"/>
    <connection from="-J13_J23" to="-J03_J13" fromLane="0" toLane="0" via=":J13_0_0" dir="s" state="M"/>
    <connection from="-J13_J23" to="-J12_J13" fromLane="0" toLane="0" via=":J13_1_0" dir="l" state="m"/>
    <connection from="-J20_J21" to="-J10_J20" fromLane="0" toLane="0" via=":J20_4_0" dir="r" state="m"/>
    <connection from="-J20_J21" to="J20_J30" fromLane="0" toLane="0" via=":J20_5_0" dir="l" state="m"/>
    <connection from="-J20_J30" to="J20_J21" fromLane="0" toLane="0" via=":J20_0_0" dir="r" state="M"/>
    <connection from="-J20_J30" to="-J10_J20" fromLane="0" toLane="0" via=":J20_1_0" dir="s" state="M"/>
    <connection from="-J21_J22" to="-J20_J21" fromLane="0" toLane="0" via=":J21_0_0" dir="s" state="M"/>
    <connection from="-J21_J22" to="J21_J31" fromLane="0" toLane="0" via=":J21_1_0" dir="l" state="m"/>
    <connection from="-J21_J31" to="J21_J22" fromLane="0" toLane="0" via=":J21_2_0" dir="r" state="m"/>
    <connection from="-J21_J31" to="-J20_J21" fromLane="0" toLane="0" via=":J21_3_0" dir="l" state="m"/>
    <connection from="-J22_J23" to="-J12_J22" fromLane="0" toLane="0" via=":J22_0_0" dir="r" state="m"/>
    <connection from="-J22_J23" to="-J21_J22" fromLane="0" toLane="0" via=":J22_1_0" dir="s" state="m"/>
    <connection from="-J22_J23" to="J22_J32" fromLane="0" toLane="1" via=":J22_2_0" dir="l" state="m"/>
    <connection from="-J22_J32" to="J22_J23" fromLane="0" toLane="0" via=":J22_3_0" dir="r" state="M"/>
    <connection from="-J22_J32" to="-J12_J22" fromLane="0" toLane="0" via=":J22_4_0" dir="s" state="M"/>
    <connection from="-J22_J32" to="-J12_J22" fromLane="1" toLane="1" via=":J22_4_1" dir="s" state="M"/>
    <connection from="-J22_J32" to="-J21_J22" fromLane="1" toLane="0" via=":J22_6_0" dir="l" state="m"/>
    <connection from="-J23_J33" to="-J13_J23" fromLane="0" toLane="0" via=":J23_0_0" dir="s" state="M"/>
    <connection from="-J23_J33" to="-J22_J23" fromLane="0" toLane="0" via=":J23_1_0" dir="l" state="m"/>
    <connection from="-J30_J31" to="-J20_J30" fromLane="0" toLane="0" via=":J30_0_0" dir="r" state="m"/>
    <connection from="-J30_J31" to="J30_J40" fromLane="0" toLane="0" via=":J30_1_0" dir="l" state="m"/>
    <connection from="-J30_J40" to="J30_J31" fromLane="0" toLane="0" via=":J30_2_0" dir="r" state="M"/>
    <connection from="-J30_J40" to="-J20_J30" fromLane="0" toLane="0" via=":J30_3_0" dir="s" state="M"/>
    <connection from="-J31_J32" to="-J21_J31" fromLane="0" toLane="0" via=":J31_0_0" dir="r" state="M"/>
    <connection from="-J31_J32" to="-J30_J31" fromLane="0" toLane="0" via=":J31_1_0" dir="s" state="M"/>
    <connection from="-J31_J32" to="J31_J41" fromLane="0" toLane="0" via=":J31_2_0" dir="l" state="m"/>
    <connection from="-J31_J41" to="J31_J32" fromLane="0" toLane="0" via=":J31_3_0" dir="r" state="m"/>
    <connection from="-J31_J41" to="-J21_J31" fromLane="0" toLane="0" via=":J31_4_0" dir="s" state="m"/>
    <connection from="-J31_J41" to="-J30_J31" fromLane="0" toLane="0" via=":J31_5_0" dir="l" state="m"/>
    <connection from="-J32_J33" to="-J22_J32" fromLane="0" toLane="0" via=":J32_11_0" dir="r" state="m"/>
    <connection from="-J32_J33" to="-J31_J32" fromLane="0" toLane="0" via=":J32_12_0" dir="s" state="m"/>
    <connection from="-J32_J33" to="J32_J42" fromLane="0" toLane="1" via=":J32_13_0" dir="l" state="m"/>
    <connection from="-J32_J42" to="J32_J33" fromLane="0" toLane="0" via=":J32_0_0" dir="r" state="M"/>
    <connection from="-J32_J42" to="-J22_J32" fromLane="0" toLane="0" via=":J32_1_0" dir="s" state="M"/>
    <connection from="-J32_J42" to="-J22_J32" fromLane="1" toLane="1" via=":J32_1_1" dir="s" state="M"/>
    <connection from="-J32_J42" to="-J31_J32" fromLane="1" toLane="0" via=":J32_3_0" dir="l" state="m"/>
    <connection from="-J33_J43" to="-J23_J33" fromLane="0" toLane="0" via=":J33_0_0" dir="s" state="M"/>
    <connection from="-J33_J43" to="-J32_J33" fromLane="0" toLane="0" via=":J33_1_0" dir="l" state="m"/>
    <connection from="-J40_J41" to="-J30_J40" fromLane="0" toLane="0" via=":J40_1_0" dir="r" state="M"/>
    <connection from="-J41_J42" to="-J31_J41" fromLane="0" toLane="0" via=":J41_4_0" dir="r" state="M"/>
    <connection from="-J41_J42" to="-J40_J41" fromLane="0" toLane="0" via=":J41_5_0" dir="s" state="M"/>
    <connection from="-J42_J43" to="-J32_J42" fromLane="0" toLane="0" via=":J42_0_0" dir="r" state="M"/>
    <connection from="-J42_J43" to="-J41_J42" fromLane="0" toLane="0" via=":J42_1_0" dir="s" state="m"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_4_0" dir="r" state="M"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_5_0" dir="s" state="M"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_4_0" dir="s" state="M"/>
    <connection from="J00_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_5_0" dir="l" state="m"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_4_0" dir="r" state="M"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_5_0" dir="s" state="m"/>
    <connection from="J01_J11" to="-J10_J11" fromLane="0" toLane="0" via=":J11_2_0" dir="r" state="m"/>
    <connection from="J01_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_3_0" dir="l" state="m"/>
    <connection from="J02_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_1_0" dir="r" state="M"/>
    <connection from="J02_J12" to="-J11_J12" fromLane="0" toLane="0" via=":J12_10_0" dir="r" state="M"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_11_0" dir="s" state="M"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_11_1" dir="s" state="M"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="0" via=":J12_13_0" dir="l" state="m"/>
    <connection from="J03_J13" to="-J12_J13" fromLane="0" toLane="0" via=":J13_4_0" dir="r" state="M"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_5_0" dir="s" state="M"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_0_0" dir="s" state="M"/>
    <connection from="J10_J11" to="-J01_J11" fromLane="0" toLane="0" via=":J11_1_0" dir="l" state="m"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_2_0" dir="s" state="M"/>
    <connection from="J10_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_3_0" dir="l" state="m"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_7_0" dir="r" state="m"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_8_0" dir="s" state="m"/>
    <connection from="J11_J12" to="-J02_J12" fromLane="0" toLane="1" via=":J12_9_0" dir="l" state="m"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_2_0" dir="r" state="m"/>
    <connection from="J12_J13" to="-J03_J13" fromLane="0" toLane="0" via=":J13_3_0" dir="l" state="m"/>
    <connection from="J12_J22" to="-J21_J22" fromLane="0" toLane="0" via=":J22_10_0" dir="r" state="M"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_11_0" dir="s" state="M"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_11_1" dir="s" state="M"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="0" via=":J22_13_0" dir="l" state="m"/>
    <connection from="J13_J23" to="-J22_J23" fromLane="0" toLane="0" via=":J23_4_0" dir="r" state="M"/>
    <connection from="J13_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_5_0" dir="s" state="M"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_4_0" dir="r" state="M"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_5_0" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_J40" fromLane="0" toLane="0" via=":J30_4_0" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_5_0" dir="l" state="m"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_7_0" dir="r" state="m"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_8_0" dir="s" state="m"/>
    <connection from="J21_J22" to="-J12_J22" fromLane="0" toLane="1" via=":J22_9_0" dir="l" state="m"/>
    <connection from="J21_J31" to="-J30_J31" fromLane="0" toLane="0" via=":J31_9_0" dir="r" state="m"/>
    <connection from="J21_J31" to="J31_J41" fromLane="0" toLane="0" via=":J31_10_0" dir="s" state="m"/>
    <connection from="J21_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_11_0" dir="l" state="m"/>
    <connection from="J22_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_2_0" dir="r" state="m"/>
    <connection from="J22_J23" to="-J13_J23" fromLane="0" toLane="0" via=":J23_3_0" dir="l" state="m"/>
    <connection from="J22_J32" to="-J31_J32" fromLane="0" toLane="0" via=":J32_7_0" dir="r" state="M"/>
    <connection from="J22_J32" to="J32_J42" fromLane="0" toLane="0" via=":J32_8_0" dir="s" state="M"/>
    <connection from="J22_J32" to="J32_J42" fromLane="1" toLane="1" via=":J32_8_1" dir="s" state="M"/>
    <connection from="J22_J32" to="J32_J33" fromLane="1" toLane="0" via=":J32_10_0" dir="l" state="m"/>
    <connection from="J23_J33" to="-J32_J33" fromLane="0" toLane="0" via=":J33_4_0" dir="r" state="M"/>
    <connection from="J23_J33" to="J33_J43" fromLane="0" toLane="0" via=":J33_5_0" dir="s" state="M"/>
    <connection from="J30_J31" to="J31_J41" fromLane="0" toLane="0" via=":J31_6_0" dir="r" state="M"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_7_0" dir="s" state="M"/>
    <connection from="J30_J31" to="-J21_J31" fromLane="0" toLane="0" via=":J31_8_0" dir="l" state="m"/>
    <connection from="J30_J40" to="J40_J41" fromLane="0" toLane="0" via=":J40_0_0" dir="l" state="M"/>
    <connection from="J31_J32" to="J32_J42" fromLane="0" toLane="0" via=":J32_4_0" dir="r" state="m"/>
    <connection from="J31_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_5_0" dir="s" state="m"/>
    <connection from="J31_J32" to="-J22_J32" fromLane="0" toLane="1" via=":J32_6_0" dir="l" state="m"/>
    <connection from="J31_J41" to="-J40_J41" fromLane="0" toLane="0" via=":J41_2_0" dir="r" state="m"/>
    <connection from="J31_J41" to="J41_J42" fromLane="0" toLane="0" via=":J41_3_0" dir="l" state="m"/>
    <connection from="J32_J33" to="J33_J43" fromLane="0" toLane="0" via=":J33_2_0" dir="r" state="m"/>
    <connection from="J32_J33" to="-J23_J33" fromLane="0" toLane="0" via=":J33_3_0" dir="l" state="m"/>
    <connection from="J32_J42" to="-J41_J42" fromLane="0" toLane="0" via=":J42_4_0" dir="r" state="M"/>
    <connection from="J32_J42" to="J42_J43" fromLane="1" toLane="0" via=":J42_5_0" dir="l" state="M"/>
    <connection from="J33_J43" to="-J42_J43" fromLane="0" toLane="0" via=":J43_1_0" dir="r" state="M"/>
    <connection from="J40_J41" to="J41_J42" fromLane="0" toLane="0" via=":J41_0_0" dir="s" state="M"/>
    <connection from="J40_J41" to="-J31_J41" fromLane="0" toLane="0" via=":J41_1_0" dir="l" state="m"/>
    <connection from="J41_J42" to="J42_J43" fromLane="0" toLane="0" via=":J42_2_0" dir="s" state="m"/>
    <connection from="J41_J42" to="-J32_J42" fromLane="0" toLane="1" via=":J42_3_0" dir="l" state="m"/>
    <connection from="J42_J43" to="-J33_J43" fromLane="0" toLane="0" via=":J43_0_0" dir="l" state="M"/>

    <connection from=":J00_0" to="J00_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_1" to="J00_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_0" to="-J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_1" to="J01_J11" fromLane="0" toLane="0" via=":J01_6_0" dir="l" state="m"/>
    <connection from=":J01_6" to="J01_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_2" to="J01_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_3" to="-J00_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_4" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_5" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_0" to="-J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_1" to="J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_2" to="J02_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_3" to="-J01_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_4" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_5" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_0" to="-J02_J03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_1" to="J03_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_0" to="-J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_2" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_3" to="-J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_4" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_J11" fromLane="0" toLane="0" via=":J10_6_0" dir="l" state="m"/>
    <connection from=":J10_6" to="J10_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_1" to="-J01_J11" fromLane="0" toLane="0" via=":J11_6_0" dir="l" state="m"/>
    <connection from=":J11_6" to="-J01_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_2" to="-J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_3" to="J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_4" to="-J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_5" to="-J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_0" to="-J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_1" to="-J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_4" to="-J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_4" to="-J02_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_6" to="-J11_J12" fromLane="0" toLane="0" via=":J12_14_0" dir="l" state="m"/>
    <connection from=":J12_14" to="-J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_9" to="-J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_10" to="-J11_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J13" fromLane="0" toLane="0" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_0" to="-J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_1" to="-J12_J13" fromLane="0" toLane="0" via=":J13_6_0" dir="l" state="m"/>
    <connection from=":J13_6" to="-J12_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_2" to="J13_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_3" to="-J03_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_4" to="-J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_5" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_0" to="J20_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="-J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_3" to="J20_J21" fromLane="0" toLane="0" via=":J20_6_0" dir="l" state="m"/>
    <connection from=":J20_6" to="J20_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_4" to="-J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_5" to="J20_J30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_0" to="-J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_1" to="J21_J31" fromLane="0" toLane="0" via=":J21_6_0" dir="l" state="m"/>
    <connection from=":J21_6" to="J21_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_2" to="J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_3" to="-J20_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_4" to="J21_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_5" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_0" to="-J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_1" to="-J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_3" to="J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_4" to="-J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_4" to="-J12_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_6" to="-J21_J22" fromLane="0" toLane="0" via=":J22_14_0" dir="l" state="m"/>
    <connection from=":J22_14" to="-J21_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_7" to="J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_8" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_9" to="-J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_10" to="-J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_11" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_13" to="J22_J23" fromLane="0" toLane="0" via=":J22_15_0" dir="l" state="m"/>
    <connection from=":J22_15" to="J22_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_0" to="-J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_1" to="-J22_J23" fromLane="0" toLane="0" via=":J23_6_0" dir="l" state="m"/>
    <connection from=":J23_6" to="-J22_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_2" to="J23_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_3" to="-J13_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_4" to="-J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_5" to="J23_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_0" to="-J20_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_1" to="J30_J40" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_2" to="J30_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_3" to="-J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_4" to="J30_J40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_5" to="J30_J31" fromLane="0" toLane="0" via=":J30_6_0" dir="l" state="m"/>
    <connection from=":J30_6" to="J30_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_0" to="-J21_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_1" to="-J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_2" to="J31_J41" fromLane="0" toLane="0" via=":J31_12_0" dir="l" state="m"/>
    <connection from=":J31_12" to="J31_J41" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_3" to="J31_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_4" to="-J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_5" to="-J30_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_6" to="J31_J41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_7" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_8" to="-J21_J31" fromLane="0" toLane="0" via=":J31_13_0" dir="l" state="m"/>
    <connection from=":J31_13" to="-J21_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_9" to="-J30_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_10" to="J31_J41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_11" to="J31_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_0" to="J32_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_1" to="-J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_1" to="-J22_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_3" to="-J31_J32" fromLane="0" toLane="0" via=":J32_14_0" dir="l" state="m"/>
    <connection from=":J32_14" to="-J31_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_4" to="J32_J42" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_5" to="J32_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_6" to="-J22_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_7" to="-J31_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_8" to="J32_J42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_8" to="J32_J42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_10" to="J32_J33" fromLane="0" toLane="0" via=":J32_15_0" dir="l" state="m"/>
    <connection from=":J32_15" to="J32_J33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_11" to="-J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_12" to="-J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_13" to="J32_J42" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_0" to="-J23_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_1" to="-J32_J33" fromLane="0" toLane="0" via=":J33_6_0" dir="l" state="m"/>
    <connection from=":J33_6" to="-J32_J33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_2" to="J33_J43" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_3" to="-J23_J33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_4" to="-J32_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_5" to="J33_J43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J40_0" to="J40_J41" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J40_1" to="-J30_J40" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J41_0" to="J41_J42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J41_1" to="-J31_J41" fromLane="0" toLane="0" via=":J41_6_0" dir="l" state="m"/>
    <connection from=":J41_6" to="-J31_J41" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J41_2" to="-J40_J41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J41_3" to="J41_J42" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J41_4" to="-J31_J41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J41_5" to="-J40_J41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J42_0" to="-J32_J42" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J42_1" to="-J41_J42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J42_2" to="J42_J43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J42_3" to="-J32_J42" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J42_4" to="-J41_J42" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J42_5" to="J42_J43" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J43_0" to="-J33_J43" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J43_1" to="-J42_J43" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
