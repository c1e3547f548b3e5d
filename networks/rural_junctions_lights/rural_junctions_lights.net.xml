<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T04:21:40.999448+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="rural_junctions_lights.nod.xml"/>
        <edge-files value="rural_junctions_lights.edg.xml"/>
        <type-files value="rural_junctions_lights.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/rural_junctions_lights/rural_junctions_lights.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-6.00,-8.99,565.00,397.87" origBoundary="-16.00,-10.00,575.00,405.00" projParameter="!"/>

    <type id="main" priority="4" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="0.00"/>
    <type id="rural" priority="2" numLanes="1" speed="13.89" width="3.00" sidewalkWidth="0.00"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" disallow="pedestrian" speed="10.03" length="18.85" width="3.00" shape="-1.50,9.70 -0.83,4.74 1.18,0.83 4.54,-2.03 9.24,-3.83"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" disallow="pedestrian" speed="8.90" length="14.69" width="3.00" shape="9.82,-0.89 6.18,0.52 3.58,2.75 2.02,5.81 1.50,9.70"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.76" width="3.00" shape="0.10,134.98 -0.43,130.52 -0.95,125.16 -1.34,119.79 -1.50,115.30"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" disallow="pedestrian" speed="8.64" length="4.86" width="3.00" shape="0.10,134.98 0.12,130.12"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" disallow="pedestrian" speed="8.64" length="12.93" width="3.00" shape="0.12,130.12 0.12,129.95 1.71,126.27 4.87,123.94 9.59,122.95"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" disallow="pedestrian" speed="7.35" length="12.57" width="3.00" shape="9.81,125.95 6.45,126.64 4.20,128.28 3.07,130.86 3.05,134.39"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" disallow="pedestrian" speed="8.74" length="17.95" width="3.00" shape="9.81,125.95 4.86,125.52 1.33,123.60 -0.79,120.20 -1.50,115.30"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" disallow="pedestrian" speed="7.48" length="12.87" width="3.00" shape="1.50,115.30 2.01,118.82 3.52,121.27 6.05,122.65 9.59,122.95"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.17" width="3.00" shape="1.50,115.30 1.65,119.69 2.03,124.86 2.53,130.02 3.05,134.39"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.73" width="3.00" shape="-7.08,254.79 -7.00,250.30 -6.52,244.95 -5.79,239.62 -4.93,235.21"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" disallow="pedestrian" speed="8.70" length="17.98" width="3.20" shape="-7.08,254.79 -6.59,249.80 -4.62,246.30 -1.18,244.26 3.74,243.69"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" disallow="pedestrian" speed="6.38" length="9.13" width="3.00" shape="2.42,250.05 -0.50,250.26 -2.56,251.10 -3.76,252.55 -4.09,254.62"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" disallow="pedestrian" speed="8.23" length="17.41" width="3.00" shape="3.63,246.89 -1.13,246.03 -4.15,243.80 -5.41,240.19 -4.93,235.21"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" disallow="pedestrian" speed="5.73" length="7.90" width="3.20" shape="-2.01,235.87 -2.10,237.81 -1.34,239.23 0.28,240.11 2.76,240.46"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.90" width="3.00" shape="-2.01,235.87 -2.85,240.15 -3.56,245.20 -4.01,250.27 -4.09,254.62"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" disallow="pedestrian" speed="9.11" length="18.17" width="3.00" shape="9.70,386.50 4.80,385.80 1.23,383.72 -1.01,380.24 -1.91,375.38"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" disallow="pedestrian" speed="7.92" length="13.51" width="3.00" shape="1.08,375.21 1.75,378.84 3.41,381.43 6.06,382.98 9.70,383.50"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" disallow="pedestrian" speed="9.20" length="15.00" width="3.00" shape="134.00,9.80 133.28,5.87 131.57,2.78 128.87,0.53 125.18,-0.89"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" disallow="pedestrian" speed="8.34" length="17.70" width="3.00" shape="134.00,9.80 134.47,4.88 136.45,1.57 139.95,-0.12 144.96,-0.19"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" disallow="pedestrian" speed="6.98" length="12.07" width="3.00" shape="144.45,2.77 141.04,2.82 138.66,3.98 137.31,6.24 136.99,9.60"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.62" width="3.00" shape="144.45,2.77 140.03,2.10 134.78,1.14 129.54,0.08 125.18,-0.89"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.55" width="3.00" shape="125.76,-3.83 130.12,-2.86 135.33,-1.81 140.55,-0.86 144.96,-0.19"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" disallow="pedestrian" speed="10.29" length="4.22" width="3.00" shape="125.76,-3.83 129.71,-2.33"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" disallow="pedestrian" speed="10.29" length="14.73" width="3.00" shape="129.71,-2.33 130.47,-2.04 133.91,0.80 136.08,4.68 136.99,9.60"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.71" width="3.00" shape="142.00,107.20 142.10,111.68 142.05,117.05 141.85,122.42 141.53,126.89"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" disallow="pedestrian" speed="8.97" length="4.97" width="3.00" shape="142.00,107.20 141.55,112.14"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" disallow="pedestrian" speed="8.97" length="13.14" width="3.00" shape="141.55,112.14 139.64,115.77 136.26,118.07 131.41,119.05"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" disallow="pedestrian" speed="7.76" length="13.29" width="3.00" shape="131.19,116.05 134.77,115.34 137.26,113.66 138.67,111.01 139.01,107.40"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" disallow="pedestrian" speed="8.42" length="17.77" width="3.00" shape="131.19,116.05 136.14,116.49 139.51,118.44 141.31,121.91 141.53,126.89"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" disallow="pedestrian" speed="7.08" length="12.26" width="3.00" shape="138.56,126.51 138.40,123.08 137.16,120.69 134.83,119.34 131.41,119.05"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.14" width="3.00" shape="138.56,126.51 138.87,122.13 139.06,116.96 139.11,111.79 139.01,107.40"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" disallow="pedestrian" speed="7.13" length="10.42" width="3.20" shape="127.00,258.80 126.42,256.58 124.93,254.97 122.54,253.95 119.24,253.54"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.71" width="3.00" shape="127.00,258.80 126.90,254.32 126.95,248.95 127.15,243.58 127.47,239.11"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" disallow="pedestrian" speed="8.88" length="5.01" width="3.20" shape="127.00,258.80 127.45,253.81"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" disallow="pedestrian" speed="8.88" length="13.09" width="3.20" shape="127.45,253.81 129.37,250.21 132.76,247.98 137.63,247.14"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" disallow="pedestrian" speed="6.62" length="9.56" width="3.00" shape="136.75,253.56 133.70,253.95 131.56,254.92 130.32,256.47 130.00,258.60"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.49" width="3.20" shape="136.75,253.56 119.24,253.54"/>
        <lane id=":J12_4_1" index="1" disallow="pedestrian" speed="13.89" length="18.49" width="3.20" shape="137.73,250.34 118.26,250.31"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" disallow="pedestrian" speed="8.55" length="4.95" width="3.00" shape="137.73,250.34 132.82,249.75"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" disallow="pedestrian" speed="8.55" length="12.94" width="3.00" shape="132.82,249.75 129.47,247.68 127.68,244.14 127.47,239.11"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" disallow="pedestrian" speed="6.13" length="8.71" width="3.20" shape="130.44,239.49 130.65,241.51 131.71,242.94 133.64,243.75 136.44,243.97"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.14" width="3.00" shape="130.44,239.49 130.13,243.87 129.94,249.04 129.89,254.21 130.00,258.60"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" disallow="pedestrian" speed="9.24" length="3.67" width="3.20" shape="130.44,239.49 129.58,243.06"/>
    </edge>
    <edge id=":J12_16" function="internal">
        <lane id=":J12_16_0" index="0" disallow="pedestrian" speed="9.24" length="14.64" width="3.20" shape="129.58,243.06 129.27,244.35 126.85,247.77 123.18,249.76 118.26,250.31"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" disallow="pedestrian" speed="7.08" length="10.31" width="3.00" shape="119.58,243.95 122.84,243.73 125.25,242.85 126.79,241.31 127.47,239.11"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.06" width="3.20" shape="119.58,243.95 136.44,243.97"/>
        <lane id=":J12_11_1" index="1" disallow="pedestrian" speed="13.89" length="18.06" width="3.20" shape="118.37,247.11 137.63,247.14"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" disallow="pedestrian" speed="9.30" length="4.21" width="3.00" shape="118.37,247.11 122.52,247.83"/>
    </edge>
    <edge id=":J12_17" function="internal">
        <lane id=":J12_17_0" index="0" disallow="pedestrian" speed="9.30" length="14.12" width="3.00" shape="122.52,247.83 123.24,247.95 126.80,250.15 129.05,253.70 130.00,258.60"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.29" width="3.00" shape="144.58,387.13 125.30,386.50"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" disallow="pedestrian" speed="9.42" length="3.58" width="3.00" shape="144.58,387.13 141.08,386.41"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" disallow="pedestrian" speed="9.42" length="14.77" width="3.00" shape="141.08,386.41 139.73,386.13 136.18,383.84 133.94,380.26 133.00,375.40"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" disallow="pedestrian" speed="8.29" length="13.99" width="3.00" shape="136.00,375.20 136.71,378.90 138.42,381.63 141.13,383.38 144.83,384.14"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" disallow="pedestrian" speed="8.76" length="17.96" width="3.00" shape="136.00,375.20 135.55,380.14 133.61,383.67 130.20,385.79 125.30,386.50"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" disallow="pedestrian" speed="7.50" length="12.91" width="3.00" shape="125.30,383.50 128.83,382.99 131.29,381.47 132.68,378.94 133.00,375.40"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.54" width="3.00" shape="125.30,383.50 144.83,384.14"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" disallow="pedestrian" speed="8.69" length="14.53" width="3.00" shape="284.70,1.50 280.83,2.02 277.84,3.60 275.72,6.22 274.49,9.90"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.20" width="3.00" shape="284.70,1.50 280.30,1.61 275.11,1.90 269.93,2.31 265.55,2.77"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.72" width="3.00" shape="265.04,-0.19 269.50,-0.66 274.85,-1.08 280.22,-1.38 284.70,-1.50"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" disallow="pedestrian" speed="7.91" length="4.81" width="3.00" shape="265.04,-0.19 269.84,-0.12"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" disallow="pedestrian" speed="7.91" length="12.44" width="3.00" shape="269.84,-0.12 270.00,-0.12 273.23,1.59 274.72,4.93 274.49,9.90"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" disallow="pedestrian" speed="6.45" length="11.07" width="3.00" shape="271.54,9.31 271.70,6.10 270.76,3.93 268.71,2.82 265.55,2.77"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" disallow="pedestrian" speed="9.80" length="18.72" width="3.00" shape="271.54,9.31 273.14,4.58 275.86,1.20 279.72,-0.82 284.70,-1.50"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.52" width="3.00" shape="264.35,139.87 263.01,120.39"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" disallow="pedestrian" speed="8.56" length="4.81" width="3.00" shape="264.35,139.87 264.62,135.07"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" disallow="pedestrian" speed="8.56" length="13.03" width="3.00" shape="264.62,135.07 264.63,134.90 266.46,131.38 269.83,129.33 274.75,128.74"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" disallow="pedestrian" speed="7.25" length="12.53" width="3.00" shape="274.65,131.74 271.19,132.15 268.82,133.59 267.53,136.05 267.33,139.54"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" disallow="pedestrian" speed="9.20" length="18.30" width="3.00" shape="274.65,131.74 269.71,130.93 266.12,128.76 263.89,125.25 263.01,120.39"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" disallow="pedestrian" speed="8.05" length="13.76" width="3.00" shape="266.01,120.20 266.66,123.86 268.34,126.50 271.04,128.13 274.75,128.74"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.38" width="3.00" shape="266.01,120.20 267.33,139.54"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" disallow="pedestrian" speed="6.98" length="10.17" width="3.20" shape="274.28,254.86 273.65,252.67 272.15,251.14 269.79,250.26 266.56,250.03"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.46" width="3.00" shape="274.28,254.86 272.67,235.46"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" disallow="pedestrian" speed="8.82" length="4.25" width="3.20" shape="274.28,254.86 274.54,250.61"/>
    </edge>
    <edge id=":J22_14" function="internal">
        <lane id=":J22_14_0" index="0" disallow="pedestrian" speed="8.82" length="13.82" width="3.20" shape="274.54,250.61 274.59,249.84 276.41,246.20 279.75,243.93 284.61,243.02"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" disallow="pedestrian" speed="6.55" length="9.45" width="3.00" shape="283.82,249.46 280.81,249.88 278.71,250.87 277.53,252.42 277.27,254.55"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.33" width="3.20" shape="283.82,249.46 266.56,250.03"/>
        <lane id=":J22_4_1" index="1" disallow="pedestrian" speed="13.89" length="18.33" width="3.20" shape="284.76,246.22 265.37,246.86"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" disallow="pedestrian" speed="9.17" length="4.95" width="3.00" shape="284.76,246.22 279.83,245.71"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" disallow="pedestrian" speed="9.17" length="13.31" width="3.00" shape="279.83,245.71 276.17,243.75 273.79,240.33 272.67,235.46"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" disallow="pedestrian" speed="6.95" length="10.14" width="3.20" shape="275.65,235.13 276.29,237.31 277.80,238.83 280.15,239.68 283.37,239.87"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.49" width="3.00" shape="275.65,235.13 277.27,254.55"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" disallow="pedestrian" speed="8.75" length="4.45" width="3.20" shape="275.65,235.13 275.41,239.58"/>
    </edge>
    <edge id=":J22_16" function="internal">
        <lane id=":J22_16_0" index="0" disallow="pedestrian" speed="8.75" length="13.58" width="3.20" shape="275.41,239.58 275.38,240.15 273.57,243.78 270.24,246.01 265.37,246.86"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" disallow="pedestrian" speed="6.46" length="9.29" width="3.00" shape="266.25,240.44 269.21,240.06 271.27,239.10 272.42,237.57 272.67,235.46"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.24" width="3.20" shape="266.25,240.44 283.37,239.87"/>
        <lane id=":J22_11_1" index="1" disallow="pedestrian" speed="13.89" length="18.24" width="3.20" shape="265.27,243.66 284.61,243.02"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" disallow="pedestrian" speed="9.19" length="4.78" width="3.00" shape="265.27,243.66 270.02,244.21"/>
    </edge>
    <edge id=":J22_17" function="internal">
        <lane id=":J22_17_0" index="0" disallow="pedestrian" speed="9.19" length="13.49" width="3.00" shape="270.02,244.21 270.18,244.23 273.82,246.23 276.18,249.67 277.27,254.55"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.39" width="3.00" shape="296.48,397.62 277.17,395.86"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" disallow="pedestrian" speed="9.76" length="3.98" width="3.00" shape="296.48,397.62 292.62,396.66"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" disallow="pedestrian" speed="9.76" length="14.61" width="3.00" shape="292.62,396.66 291.67,396.42 288.11,393.99 285.80,390.34 284.73,385.45"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" disallow="pedestrian" speed="8.69" length="14.56" width="3.00" shape="287.72,385.14 288.55,388.96 290.36,391.82 293.16,393.71 296.93,394.65"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" disallow="pedestrian" speed="8.45" length="17.78" width="3.00" shape="287.72,385.14 287.40,390.11 285.54,393.56 282.13,395.47 277.17,395.86"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" disallow="pedestrian" speed="7.12" length="12.31" width="3.00" shape="277.42,392.87 280.86,392.60 283.22,391.27 284.51,388.89 284.73,385.45"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.59" width="3.00" shape="277.42,392.87 296.93,394.65"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" disallow="pedestrian" speed="7.86" length="13.42" width="3.00" shape="418.79,9.76 418.17,6.15 416.54,3.57 413.92,2.02 410.30,1.50"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" disallow="pedestrian" speed="8.84" length="18.00" width="3.00" shape="418.79,9.76 419.35,4.83 421.35,1.32 424.80,-0.80 429.70,-1.50"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" disallow="pedestrian" speed="7.60" length="13.04" width="3.00" shape="429.70,1.50 426.15,2.01 423.65,3.54 422.19,6.08 421.79,9.65"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.00" shape="429.70,1.50 410.30,1.50"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.00" shape="410.30,-1.50 429.70,-1.50"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" disallow="pedestrian" speed="9.06" length="4.33" width="3.00" shape="410.30,-1.50 414.58,-0.89"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" disallow="pedestrian" speed="9.06" length="13.81" width="3.00" shape="414.58,-0.89 415.20,-0.80 418.75,1.29 420.95,4.77 421.79,9.65"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" disallow="pedestrian" speed="8.02" length="13.64" width="3.00" shape="422.87,143.78 422.21,140.13 420.56,137.49 417.90,135.87 414.25,135.26"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.43" width="3.00" shape="422.87,143.78 422.21,124.35"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" disallow="pedestrian" speed="9.05" length="4.46" width="3.00" shape="422.87,143.78 423.33,139.34"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" disallow="pedestrian" speed="9.05" length="13.69" width="3.00" shape="423.33,139.34 423.38,138.84 425.34,135.21 428.74,132.90 433.58,131.89"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" disallow="pedestrian" speed="7.85" length="13.42" width="3.00" shape="433.83,134.88 430.23,135.62 427.70,137.33 426.25,140.00 425.87,143.63"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.58" width="3.00" shape="433.83,134.88 429.37,135.09 424.04,135.23 418.72,135.29 414.25,135.26"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" disallow="pedestrian" speed="8.83" length="4.80" width="3.00" shape="433.83,134.88 429.04,134.50"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" disallow="pedestrian" speed="8.83" length="13.21" width="3.00" shape="429.04,134.50 428.87,134.49 425.28,132.61 423.06,129.23 422.21,124.35"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" disallow="pedestrian" speed="7.58" length="13.03" width="3.00" shape="425.21,124.24 425.82,127.78 427.42,130.23 430.01,131.60 433.58,131.89"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.40" width="3.00" shape="425.21,124.24 425.87,143.63"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" disallow="pedestrian" speed="8.75" length="4.17" width="3.00" shape="425.21,124.24 424.74,128.38"/>
    </edge>
    <edge id=":J31_14" function="internal">
        <lane id=":J31_14_0" index="0" disallow="pedestrian" speed="8.75" length="13.78" width="3.00" shape="424.74,128.38 424.65,129.17 422.64,132.64 419.17,134.67 414.25,135.26"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" disallow="pedestrian" speed="7.49" length="12.88" width="3.00" shape="414.35,132.26 417.88,131.84 420.37,130.38 421.81,127.89 422.21,124.35"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" disallow="pedestrian" speed="13.89" length="19.24" width="3.00" shape="414.35,132.26 418.76,132.30 423.97,132.24 429.17,132.10 433.58,131.89"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" disallow="pedestrian" speed="9.19" length="3.91" width="3.00" shape="414.35,132.26 418.20,132.90"/>
    </edge>
    <edge id=":J31_15" function="internal">
        <lane id=":J31_15_0" index="0" disallow="pedestrian" speed="9.19" length="14.31" width="3.00" shape="418.20,132.90 419.23,133.07 422.78,135.24 424.99,138.76 425.87,143.63"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" disallow="pedestrian" speed="6.77" length="9.80" width="3.00" shape="436.32,244.20 433.21,244.36 430.94,245.18 429.53,246.67 428.96,248.81"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.95" width="3.20" shape="436.32,244.20 419.63,244.13"/>
        <lane id=":J32_1_1" index="1" disallow="pedestrian" speed="13.89" length="17.95" width="3.20" shape="437.59,241.05 418.39,240.98"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" disallow="pedestrian" speed="9.32" length="3.88" width="3.00" shape="437.59,241.05 433.78,240.33"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" disallow="pedestrian" speed="9.32" length="14.45" width="3.00" shape="433.78,240.33 432.74,240.13 429.21,237.87 427.01,234.29 426.13,229.37"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" disallow="pedestrian" speed="7.15" length="10.46" width="3.20" shape="429.13,229.22 429.68,231.45 431.16,233.09 433.55,234.14 436.87,234.61"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.59" width="3.00" shape="429.13,229.22 429.22,233.69 429.22,239.02 429.13,244.34 428.96,248.81"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" disallow="pedestrian" speed="8.97" length="4.86" width="3.20" shape="429.13,229.22 428.63,234.06"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" disallow="pedestrian" speed="8.97" length="13.29" width="3.20" shape="428.63,234.06 428.62,234.20 426.66,237.82 423.25,240.08 418.39,240.98"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" disallow="pedestrian" speed="6.75" length="9.78" width="3.00" shape="419.18,234.54 422.29,234.11 424.49,233.11 425.77,231.53 426.13,229.37"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" disallow="pedestrian" speed="13.89" length="18.61" width="3.20" shape="419.18,234.54 436.87,234.61"/>
        <lane id=":J32_8_1" index="1" disallow="pedestrian" speed="13.89" length="18.61" width="3.20" shape="418.24,237.78 437.77,237.86"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" disallow="pedestrian" speed="8.64" length="5.19" width="3.00" shape="418.24,237.78 423.17,238.30 423.38,238.42"/>
    </edge>
    <edge id=":J32_16" function="internal">
        <lane id=":J32_16_0" index="0" disallow="pedestrian" speed="8.64" length="12.75" width="3.00" shape="423.38,238.42 426.60,240.32 428.53,243.82 428.96,248.81"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" disallow="pedestrian" speed="6.26" length="8.95" width="3.20" shape="425.97,248.60 425.67,246.55 424.52,245.12 422.50,244.31 419.63,244.13"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" disallow="pedestrian" speed="13.89" length="19.23" width="3.00" shape="425.97,248.60 426.14,244.19 426.23,238.99 426.23,233.78 426.13,229.37"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" disallow="pedestrian" speed="8.99" length="3.88" width="3.20" shape="425.97,248.60 426.73,244.79"/>
    </edge>
    <edge id=":J32_17" function="internal">
        <lane id=":J32_17_0" index="0" disallow="pedestrian" speed="8.99" length="14.28" width="3.20" shape="426.73,244.79 426.94,243.70 429.23,240.28 432.84,238.33 437.77,237.86"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.53" width="3.00" shape="429.97,384.87 425.59,385.67 420.40,386.77 415.23,387.96 410.91,389.05"/>
    </edge>
    <edge id=":J33_1" function="internal">
        <lane id=":J33_1_0" index="0" disallow="pedestrian" speed="8.24" length="3.74" width="3.00" shape="429.97,384.87 426.23,384.93"/>
    </edge>
    <edge id=":J33_6" function="internal">
        <lane id=":J33_6_0" index="0" disallow="pedestrian" speed="8.24" length="13.87" width="3.00" shape="426.23,384.93 424.95,384.95 421.45,383.37 419.48,380.11 419.04,375.19"/>
    </edge>
    <edge id=":J33_2" function="internal">
        <lane id=":J33_2_0" index="0" disallow="pedestrian" speed="6.86" length="11.86" width="3.00" shape="422.03,375.40 422.33,378.72 423.66,380.91 426.01,381.98 429.39,381.93"/>
    </edge>
    <edge id=":J33_3" function="internal">
        <lane id=":J33_3_0" index="0" disallow="pedestrian" speed="10.44" length="18.97" width="3.00" shape="422.03,375.40 421.11,380.32 418.95,384.24 415.55,387.15 410.91,389.05"/>
    </edge>
    <edge id=":J33_4" function="internal">
        <lane id=":J33_4_0" index="0" disallow="pedestrian" speed="9.37" length="15.13" width="3.00" shape="410.22,386.13 413.90,384.61 416.59,382.29 418.31,379.15 419.04,375.19"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.63" width="3.00" shape="410.22,386.13 414.56,385.04 419.77,383.84 424.99,382.73 429.39,381.93"/>
    </edge>
    <edge id=":J40_0" function="internal">
        <lane id=":J40_0_0" index="0" disallow="pedestrian" speed="8.49" length="17.67" width="3.00" shape="545.30,-1.50 550.07,-0.78 553.27,1.37 554.91,4.97 554.99,10.00"/>
    </edge>
    <edge id=":J40_1" function="internal">
        <lane id=":J40_1_0" index="0" disallow="pedestrian" speed="7.12" length="12.28" width="3.00" shape="552.04,9.41 552.04,5.95 550.92,3.48 548.67,1.99 545.30,1.50"/>
    </edge>
    <edge id=":J41_0" function="internal">
        <lane id=":J41_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.76" width="3.00" shape="563.46,115.31 564.49,119.68 565.28,125.01 565.72,130.38 565.68,134.86"/>
    </edge>
    <edge id=":J41_1" function="internal">
        <lane id=":J41_1_0" index="0" disallow="pedestrian" speed="8.12" length="5.31" width="3.00" shape="563.46,115.31 564.25,120.20 564.15,120.54"/>
    </edge>
    <edge id=":J41_6" function="internal">
        <lane id=":J41_6_0" index="0" disallow="pedestrian" speed="8.12" length="12.05" width="3.00" shape="564.15,120.54 563.17,123.80 560.23,126.10 555.42,127.11"/>
    </edge>
    <edge id=":J41_2" function="internal">
        <lane id=":J41_2_0" index="0" disallow="pedestrian" speed="6.76" length="11.71" width="3.00" shape="555.17,124.12 558.41,123.44 560.39,121.88 561.12,119.46 560.58,116.15"/>
    </edge>
    <edge id=":J41_3" function="internal">
        <lane id=":J41_3_0" index="0" disallow="pedestrian" speed="8.44" length="17.78" width="3.00" shape="555.17,124.12 560.13,124.52 563.53,126.44 565.38,129.89 565.68,134.86"/>
    </edge>
    <edge id=":J41_4" function="internal">
        <lane id=":J41_4_0" index="0" disallow="pedestrian" speed="7.11" length="12.30" width="3.00" shape="562.70,134.54 562.49,131.10 561.21,128.72 558.85,127.39 555.42,127.11"/>
    </edge>
    <edge id=":J41_5" function="internal">
        <lane id=":J41_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.58" width="3.00" shape="562.70,134.54 562.75,130.24 562.35,125.27 561.60,120.34 560.58,116.15"/>
    </edge>
    <edge id=":J42_0" function="internal">
        <lane id=":J42_0_0" index="0" disallow="pedestrian" speed="6.96" length="10.15" width="3.20" shape="553.50,254.70 553.04,252.51 551.66,250.89 549.36,249.85 546.13,249.39"/>
    </edge>
    <edge id=":J42_1" function="internal">
        <lane id=":J42_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.58" width="3.00" shape="553.50,254.70 554.32,235.14"/>
    </edge>
    <edge id=":J42_2" function="internal">
        <lane id=":J42_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.26" width="3.00" shape="557.30,235.46 556.50,254.70"/>
    </edge>
    <edge id=":J42_3" function="internal">
        <lane id=":J42_3_0" index="0" disallow="pedestrian" speed="9.11" length="18.24" width="3.20" shape="557.30,235.46 556.20,240.33 553.81,243.73 550.16,245.67 545.23,246.14"/>
    </edge>
    <edge id=":J42_4" function="internal">
        <lane id=":J42_4_0" index="0" disallow="pedestrian" speed="6.91" length="10.04" width="3.00" shape="546.68,239.80 549.86,239.64 552.20,238.81 553.68,237.30 554.32,235.14"/>
    </edge>
    <edge id=":J42_5" function="internal">
        <lane id=":J42_5_0" index="0" disallow="pedestrian" speed="9.16" length="18.25" width="3.00" shape="545.41,242.95 550.26,243.88 553.73,246.15 555.81,249.76 556.50,254.70"/>
    </edge>
    <edge id=":J43_0" function="internal">
        <lane id=":J43_0_0" index="0" disallow="pedestrian" speed="8.41" length="17.73" width="3.00" shape="556.50,375.30 555.78,380.17 553.63,383.39 550.05,384.95 545.03,384.87"/>
    </edge>
    <edge id=":J43_1" function="internal">
        <lane id=":J43_1_0" index="0" disallow="pedestrian" speed="7.07" length="12.23" width="3.00" shape="545.61,381.93 549.06,381.98 551.53,380.89 553.01,378.67 553.50,375.30"/>
    </edge>

    <edge id="-J00_J01" from="J01" to="J00" priority="2" type="rural">
        <lane id="-J00_J01_0" index="0" disallow="pedestrian" speed="13.89" length="105.60" width="3.00" shape="-1.50,115.30 -1.50,9.70"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J00_J10" from="J10" to="J00" priority="2" type="rural" shape="135.00,0.00 130.00,-1.28 125.00,-2.47 120.00,-3.56 115.00,-4.54 110.00,-5.43 105.00,-6.22 100.00,-6.91 95.00,-7.51 90.00,-8.00 85.00,-8.40 80.00,-8.69 75.00,-8.89 70.00,-8.99 65.00,-8.99 60.00,-8.89 55.00,-8.69 50.00,-8.40 45.00,-8.00 40.00,-7.51 35.00,-6.91 30.00,-6.22 25.00,-5.43 20.00,-4.54 15.00,-3.56 10.00,-2.47 5.00,-1.28 0.00,0.00">
        <lane id="-J00_J10_0" index="0" disallow="pedestrian" speed="13.89" length="116.35" width="3.00" shape="125.18,-0.89 124.67,-1.01 119.70,-2.09 114.72,-3.07 109.75,-3.95 104.78,-4.74 99.81,-5.42 94.84,-6.02 89.87,-6.51 84.90,-6.90 79.93,-7.19 74.96,-7.39 69.99,-7.49 65.01,-7.49 60.04,-7.39 55.07,-7.19 50.10,-6.90 45.13,-6.51 40.16,-6.02 35.19,-5.42 30.22,-4.74 25.25,-3.95 20.28,-3.07 15.30,-2.09 10.33,-1.01 9.82,-0.89"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J01_J02" from="J02" to="J01" priority="2" type="rural" shape="-6.00,245.00 -4.69,240.25 -3.46,235.50 -2.33,230.75 -1.28,225.99 -0.33,221.22 0.54,216.46 1.32,211.68 2.01,206.90 2.60,202.12 3.11,197.34 3.53,192.54 3.86,187.75 4.10,182.95 4.25,178.14 4.31,173.34 4.28,168.52 4.17,163.70 3.96,158.88 3.66,154.06 3.27,149.22 2.80,144.39 2.23,139.55 1.58,134.70 0.83,129.85 0.00,125.00">
        <lane id="-J01_J02_0" index="0" disallow="pedestrian" speed="13.89" length="100.99" width="3.00" shape="-4.93,235.21 -3.79,230.41 -2.75,225.68 -1.80,220.94 -0.94,216.20 -0.16,211.45 0.52,206.70 1.11,201.95 1.62,197.20 2.03,192.42 2.36,187.66 2.60,182.89 2.75,178.11 2.81,173.34 2.78,168.54 2.67,163.75 2.46,158.96 2.16,154.17 1.78,149.35 1.31,144.55 0.74,139.74 0.10,134.98"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J01_J11" from="J11" to="J01" priority="2" type="rural">
        <lane id="-J01_J11_0" index="0" disallow="pedestrian" speed="13.89" length="121.79" width="3.00" shape="131.41,119.05 9.81,125.95"/>
    </edge>
    <edge id="-J02_J03" from="J03" to="J02" priority="2" type="rural">
        <lane id="-J02_J03_0" index="0" disallow="pedestrian" speed="13.89" length="120.71" width="3.00" shape="-1.91,375.38 -7.08,254.79"/>
    </edge>
    <edge id="-J02_J12" from="J12" to="J02" priority="4" type="main">
        <lane id="-J02_J12_0" index="0" disallow="pedestrian" speed="13.89" length="115.78" width="3.20" shape="119.24,253.54 2.42,250.05"/>
        <lane id="-J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="115.78" width="3.20" shape="118.26,250.31 3.63,246.89"/>
    </edge>
    <edge id="-J03_J13" from="J13" to="J03" priority="2" type="rural">
        <lane id="-J03_J13_0" index="0" disallow="pedestrian" speed="13.89" length="115.60" width="3.00" shape="125.30,386.50 9.70,386.50"/>
    </edge>
    <edge id="-J10_J11" from="J11" to="J10" priority="2" type="rural">
        <lane id="-J10_J11_0" index="0" disallow="pedestrian" speed="13.89" length="97.72" width="3.00" shape="139.01,107.40 134.00,9.80"/>
    </edge>
    <edge id="-J10_J20" from="J20" to="J10" priority="2" type="rural" shape="275.00,0.00 270.00,0.69 265.00,1.33 260.00,1.91 255.00,2.45 250.00,2.93 245.00,3.37 240.00,3.75 235.00,4.08 230.00,4.36 225.00,4.59 220.00,4.77 215.00,4.90 210.00,4.97 205.00,5.00 200.00,4.97 195.00,4.90 190.00,4.77 185.00,4.59 180.00,4.36 175.00,4.08 170.00,3.75 165.00,3.37 160.00,2.93 155.00,2.45 150.00,1.91 145.00,1.33 140.00,0.69 135.00,0.00">
        <lane id="-J10_J20_0" index="0" disallow="pedestrian" speed="13.89" length="121.40" width="3.00" shape="265.55,2.77 265.18,2.82 260.17,3.40 255.15,3.94 250.14,4.42 245.12,4.86 240.11,5.25 235.09,5.58 230.08,5.86 225.06,6.09 220.05,6.27 215.03,6.40 210.01,6.47 205.00,6.50 199.99,6.47 194.97,6.40 189.95,6.27 184.94,6.09 179.92,5.86 174.91,5.58 169.89,5.25 164.88,4.86 159.86,4.42 154.85,3.94 149.83,3.40 144.82,2.82 144.45,2.77"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J11_J12" from="J12" to="J11" priority="2" type="rural">
        <lane id="-J11_J12_0" index="0" disallow="pedestrian" speed="13.89" length="113.14" width="3.00" shape="127.47,239.11 138.56,126.51"/>
    </edge>
    <edge id="-J12_J13" from="J13" to="J12" priority="2" type="rural">
        <lane id="-J12_J13_0" index="0" disallow="pedestrian" speed="13.89" length="116.75" width="3.00" shape="133.00,375.40 127.00,258.80"/>
    </edge>
    <edge id="-J12_J22" from="J22" to="J12" priority="4" type="main">
        <lane id="-J12_J22_0" index="0" disallow="pedestrian" speed="13.89" length="128.77" width="3.20" shape="266.56,250.03 136.75,253.56"/>
        <lane id="-J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="128.77" width="3.20" shape="265.37,246.86 137.73,250.34"/>
    </edge>
    <edge id="-J13_J23" from="J23" to="J13" priority="2" type="rural">
        <lane id="-J13_J23_0" index="0" disallow="pedestrian" speed="13.89" length="132.88" width="3.00" shape="277.17,395.86 144.58,387.13"/>
    </edge>
    <edge id="-J20_J21" from="J21" to="J20" priority="2" type="rural" shape="265.00,130.00 264.73,125.14 264.51,120.28 264.34,115.42 264.22,110.57 264.14,105.72 264.12,100.87 264.15,96.03 264.22,91.19 264.35,86.36 264.52,81.53 264.74,76.70 265.01,71.88 265.33,67.06 265.70,62.25 266.12,57.44 266.59,52.63 267.11,47.83 267.68,43.03 268.30,38.23 268.96,33.44 269.68,28.65 270.44,23.87 271.25,19.09 272.12,14.31 273.03,9.53 273.99,4.77 275.00,0.00">
        <lane id="-J20_J21_0" index="0" disallow="pedestrian" speed="13.89" length="111.66" width="3.00" shape="263.01,120.39 262.84,115.46 262.72,110.60 262.64,105.74 262.62,100.87 262.65,96.01 262.72,91.16 262.85,86.31 263.02,81.47 263.24,76.62 263.51,71.79 263.83,66.95 264.21,62.13 264.63,57.30 265.10,52.48 265.62,47.66 266.19,42.85 266.81,38.03 267.48,33.23 268.20,28.42 268.96,23.63 269.77,18.83 270.65,14.04 271.54,9.31"/>
    </edge>
    <edge id="-J20_J30" from="J30" to="J20" priority="2" type="rural">
        <lane id="-J20_J30_0" index="0" disallow="pedestrian" speed="13.89" length="125.60" width="3.00" shape="410.30,1.50 284.70,1.50"/>
    </edge>
    <edge id="-J21_J22" from="J22" to="J21" priority="2" type="rural">
        <lane id="-J21_J22_0" index="0" disallow="pedestrian" speed="13.89" length="95.95" width="3.00" shape="272.67,235.46 264.35,139.87"/>
    </edge>
    <edge id="-J21_J31" from="J31" to="J21" priority="2" type="rural">
        <lane id="-J21_J31_0" index="0" disallow="pedestrian" speed="13.89" length="139.64" width="3.00" shape="414.25,135.26 274.65,131.74"/>
    </edge>
    <edge id="-J22_J23" from="J23" to="J22" priority="2" type="rural">
        <lane id="-J22_J23_0" index="0" disallow="pedestrian" speed="13.89" length="131.01" width="3.00" shape="284.73,385.45 274.28,254.86"/>
    </edge>
    <edge id="-J22_J32" from="J32" to="J22" priority="4" type="main">
        <lane id="-J22_J32_0" index="0" disallow="pedestrian" speed="13.89" length="134.83" width="3.20" shape="419.63,244.13 283.82,249.46"/>
        <lane id="-J22_J32_1" index="1" disallow="pedestrian" speed="13.89" length="134.83" width="3.20" shape="418.39,240.98 284.76,246.22"/>
    </edge>
    <edge id="-J23_J33" from="J33" to="J23" priority="2" type="rural" shape="420.00,385.00 415.15,386.37 410.29,387.66 405.43,388.87 400.56,390.01 395.69,391.06 390.81,392.05 385.92,392.95 381.03,393.78 376.13,394.54 371.23,395.21 366.32,395.81 361.41,396.34 356.49,396.79 351.56,397.16 346.63,397.45 341.69,397.67 336.75,397.81 331.80,397.87 326.85,397.86 321.88,397.77 316.92,397.60 311.95,397.36 306.97,397.04 301.99,396.65 297.00,396.17 292.00,395.63 287.00,395.00">
        <lane id="-J23_J33_0" index="0" disallow="pedestrian" speed="13.89" length="115.36" width="3.00" shape="410.91,389.05 410.66,389.11 405.78,390.33 400.89,391.47 396.00,392.53 391.09,393.52 386.18,394.43 381.27,395.26 376.35,396.02 371.42,396.70 366.49,397.30 361.56,397.83 356.61,398.28 351.66,398.66 346.71,398.95 341.74,399.17 336.78,399.31 331.81,399.37 326.83,399.36 321.84,399.27 316.86,399.10 311.87,398.86 306.86,398.54 301.86,398.14 296.85,397.66 296.48,397.62"/>
    </edge>
    <edge id="-J30_J31" from="J31" to="J30" priority="2" type="rural">
        <lane id="-J30_J31_0" index="0" disallow="pedestrian" speed="13.89" length="114.65" width="3.00" shape="422.21,124.35 418.79,9.76"/>
    </edge>
    <edge id="-J30_J40" from="J40" to="J30" priority="2" type="rural">
        <lane id="-J30_J40_0" index="0" disallow="pedestrian" speed="13.89" length="115.60" width="3.00" shape="545.30,1.50 429.70,1.50"/>
    </edge>
    <edge id="-J31_J32" from="J32" to="J31" priority="2" type="rural">
        <lane id="-J31_J32_0" index="0" disallow="pedestrian" speed="13.89" length="85.66" width="3.00" shape="426.13,229.37 422.87,143.78"/>
    </edge>
    <edge id="-J31_J41" from="J41" to="J31" priority="2" type="rural">
        <lane id="-J31_J41_0" index="0" disallow="pedestrian" speed="13.89" length="121.84" width="3.00" shape="555.42,127.11 433.83,134.88"/>
    </edge>
    <edge id="-J32_J33" from="J33" to="J32" priority="2" type="rural">
        <lane id="-J32_J33_0" index="0" disallow="pedestrian" speed="13.89" length="126.78" width="3.00" shape="419.04,375.19 425.97,248.60"/>
    </edge>
    <edge id="-J32_J42" from="J42" to="J32" priority="4" type="main">
        <lane id="-J32_J42_0" index="0" disallow="pedestrian" speed="13.89" length="108.84" width="3.20" shape="546.13,249.39 436.32,244.20"/>
        <lane id="-J32_J42_1" index="1" disallow="pedestrian" speed="13.89" length="108.84" width="3.20" shape="545.23,246.14 437.59,241.05"/>
    </edge>
    <edge id="-J33_J43" from="J43" to="J33" priority="2" type="rural" shape="555.00,385.00 550.00,384.14 545.00,383.35 540.00,382.63 535.00,381.97 530.00,381.38 525.00,380.85 520.00,380.39 515.00,380.00 510.00,379.67 505.00,379.40 500.00,379.21 495.00,379.07 490.00,379.01 485.00,379.01 480.00,379.07 475.00,379.21 470.00,379.40 465.00,379.67 460.00,380.00 455.00,380.39 450.00,380.85 445.00,381.38 440.00,381.97 435.00,382.63 430.00,383.35 425.00,384.14 420.00,385.00">
        <lane id="-J33_J43_0" index="0" disallow="pedestrian" speed="13.89" length="115.49" width="3.00" shape="545.03,384.87 544.78,384.83 539.79,384.12 534.81,383.46 529.83,382.87 524.85,382.34 519.87,381.88 514.89,381.50 509.91,381.17 504.93,380.90 499.95,380.71 494.97,380.57 489.99,380.51 485.01,380.51 480.03,380.57 475.05,380.71 470.07,380.90 465.09,381.17 460.11,381.50 455.13,381.88 450.15,382.34 445.17,382.87 440.19,383.46 435.21,384.12 430.22,384.83 429.97,384.87"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J40_J41" from="J41" to="J40" priority="2" type="rural" shape="565.00,125.00 563.44,120.29 561.97,115.57 560.59,110.84 559.31,106.10 558.12,101.36 557.03,96.61 556.03,91.85 555.13,87.08 554.32,82.31 553.60,77.53 552.98,72.74 552.46,67.94 552.03,63.14 551.69,58.33 551.44,53.51 551.30,48.68 551.24,43.85 551.28,39.01 551.42,34.16 551.65,29.30 551.97,24.43 552.39,19.56 552.90,14.68 553.50,9.80 554.20,4.90 555.00,0.00">
        <lane id="-J40_J41_0" index="0" disallow="pedestrian" speed="13.89" length="107.91" width="3.00" shape="560.58,116.15 560.53,116.00 559.15,111.25 557.86,106.48 556.66,101.71 555.56,96.93 554.56,92.14 553.65,87.34 552.84,82.55 552.11,77.74 551.49,72.92 550.97,68.09 550.53,63.26 550.19,58.42 549.94,53.57 549.80,48.71 549.74,43.85 549.78,38.98 549.92,34.10 550.15,29.22 550.47,24.32 550.90,19.42 551.41,14.51 552.01,9.60 552.04,9.41"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="-J41_J42" from="J42" to="J41" priority="2" type="rural">
        <lane id="-J41_J42_0" index="0" disallow="pedestrian" speed="13.89" length="100.94" width="3.00" shape="554.32,235.14 562.70,134.54"/>
    </edge>
    <edge id="-J42_J43" from="J43" to="J42" priority="2" type="rural">
        <lane id="-J42_J43_0" index="0" disallow="pedestrian" speed="13.89" length="120.60" width="3.00" shape="553.50,375.30 553.50,254.70"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="2" type="rural">
        <lane id="J00_J01_0" index="0" disallow="pedestrian" speed="13.89" length="105.60" width="3.00" shape="1.50,9.70 1.50,115.30"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="2" type="rural" shape="0.00,0.00 5.00,-1.28 10.00,-2.47 15.00,-3.56 20.00,-4.54 25.00,-5.43 30.00,-6.22 35.00,-6.91 40.00,-7.51 45.00,-8.00 50.00,-8.40 55.00,-8.69 60.00,-8.89 65.00,-8.99 70.00,-8.99 75.00,-8.89 80.00,-8.69 85.00,-8.40 90.00,-8.00 95.00,-7.51 100.00,-6.91 105.00,-6.22 110.00,-5.43 115.00,-4.54 120.00,-3.56 125.00,-2.47 130.00,-1.28 135.00,0.00">
        <lane id="J00_J10_0" index="0" disallow="pedestrian" speed="13.89" length="117.53" width="3.00" shape="9.24,-3.83 9.67,-3.93 14.70,-5.03 19.72,-6.01 24.75,-6.91 29.78,-7.70 34.81,-8.40 39.84,-9.00 44.87,-9.49 49.90,-9.90 54.93,-10.19 59.96,-10.39 64.99,-10.49 70.01,-10.49 75.04,-10.39 80.07,-10.19 85.10,-9.90 90.13,-9.49 95.16,-9.00 100.19,-8.40 105.22,-7.70 110.25,-6.91 115.28,-6.01 120.30,-5.03 125.33,-3.93 125.76,-3.83"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="2" type="rural" shape="0.00,125.00 0.83,129.85 1.58,134.70 2.23,139.55 2.80,144.39 3.27,149.22 3.66,154.06 3.96,158.88 4.17,163.70 4.28,168.52 4.31,173.34 4.25,178.14 4.10,182.95 3.86,187.75 3.53,192.54 3.11,197.34 2.60,202.12 2.01,206.90 1.32,211.68 0.54,216.46 -0.33,221.22 -1.28,225.99 -2.33,230.75 -3.46,235.50 -4.69,240.25 -6.00,245.00">
        <lane id="J01_J02_0" index="0" disallow="pedestrian" speed="13.89" length="102.25" width="3.00" shape="3.05,134.39 3.72,139.36 4.29,144.23 4.76,149.09 5.16,153.95 5.46,158.80 5.67,163.65 5.78,168.50 5.81,173.34 5.75,178.17 5.60,183.01 5.36,187.84 5.03,192.66 4.60,197.48 4.09,202.29 3.50,207.10 2.80,211.91 2.02,216.72 1.14,221.50 0.19,226.30 -0.87,231.09 -2.01,235.87"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="2" type="rural">
        <lane id="J01_J11_0" index="0" disallow="pedestrian" speed="13.89" length="121.79" width="3.00" shape="9.59,122.95 131.19,116.05"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="2" type="rural">
        <lane id="J02_J03_0" index="0" disallow="pedestrian" speed="13.89" length="120.71" width="3.00" shape="-4.09,254.62 1.08,375.21"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="4" type="main">
        <lane id="J02_J12_0" index="0" disallow="pedestrian" speed="13.89" length="115.78" width="3.20" shape="2.76,240.46 119.58,243.95"/>
        <lane id="J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="115.78" width="3.20" shape="3.74,243.69 118.37,247.11"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="2" type="rural">
        <lane id="J03_J13_0" index="0" disallow="pedestrian" speed="13.89" length="115.60" width="3.00" shape="9.70,383.50 125.30,383.50"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="2" type="rural">
        <lane id="J10_J11_0" index="0" disallow="pedestrian" speed="13.89" length="97.72" width="3.00" shape="136.99,9.60 142.00,107.20"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="2" type="rural" shape="135.00,0.00 140.00,0.69 145.00,1.33 150.00,1.91 155.00,2.45 160.00,2.93 165.00,3.37 170.00,3.75 175.00,4.08 180.00,4.36 185.00,4.59 190.00,4.77 195.00,4.90 200.00,4.97 205.00,5.00 210.00,4.97 215.00,4.90 220.00,4.77 225.00,4.59 230.00,4.36 235.00,4.08 240.00,3.75 245.00,3.37 250.00,2.93 255.00,2.45 260.00,1.91 265.00,1.33 270.00,0.69 275.00,0.00">
        <lane id="J10_J20_0" index="0" disallow="pedestrian" speed="13.89" length="120.37" width="3.00" shape="144.96,-0.19 145.18,-0.16 150.17,0.42 155.15,0.96 160.14,1.44 165.12,1.88 170.11,2.25 175.09,2.58 180.08,2.86 185.06,3.09 190.05,3.27 195.03,3.40 200.01,3.47 205.00,3.50 209.99,3.47 214.97,3.40 219.95,3.27 224.94,3.09 229.92,2.86 234.91,2.58 239.89,2.25 244.88,1.88 249.86,1.44 254.85,0.96 259.83,0.42 264.82,-0.16 265.04,-0.19"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="2" type="rural">
        <lane id="J11_J12_0" index="0" disallow="pedestrian" speed="13.89" length="113.14" width="3.00" shape="141.53,126.89 130.44,239.49"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="2" type="rural">
        <lane id="J12_J13_0" index="0" disallow="pedestrian" speed="13.89" length="116.75" width="3.00" shape="130.00,258.60 136.00,375.20"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="4" type="main">
        <lane id="J12_J22_0" index="0" disallow="pedestrian" speed="13.89" length="128.77" width="3.20" shape="136.44,243.97 266.25,240.44"/>
        <lane id="J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="128.77" width="3.20" shape="137.63,247.14 265.27,243.66"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="2" type="rural">
        <lane id="J13_J23_0" index="0" disallow="pedestrian" speed="13.89" length="132.88" width="3.00" shape="144.83,384.14 277.42,392.87"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2" type="rural" shape="275.00,0.00 273.99,4.77 273.03,9.53 272.12,14.31 271.25,19.09 270.44,23.87 269.68,28.65 268.96,33.44 268.30,38.23 267.68,43.03 267.11,47.83 266.59,52.63 266.12,57.44 265.70,62.25 265.33,67.06 265.01,71.88 264.74,76.70 264.52,81.53 264.35,86.36 264.22,91.19 264.15,96.03 264.12,100.87 264.14,105.72 264.22,110.57 264.34,115.42 264.51,120.28 264.73,125.14 265.00,130.00">
        <lane id="J20_J21_0" index="0" disallow="pedestrian" speed="13.89" length="110.88" width="3.00" shape="274.49,9.90 273.59,14.58 272.73,19.35 271.92,24.11 271.16,28.88 270.44,33.65 269.79,38.43 269.17,43.21 268.60,48.00 268.08,52.78 267.61,57.58 267.19,62.37 266.83,67.17 266.51,71.97 266.24,76.78 266.02,81.59 265.85,86.41 265.72,91.22 265.65,96.05 265.62,100.87 265.64,105.70 265.72,110.54 265.84,115.38 266.01,120.20"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="2" type="rural">
        <lane id="J20_J30_0" index="0" disallow="pedestrian" speed="13.89" length="125.60" width="3.00" shape="284.70,-1.50 410.30,-1.50"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2" type="rural">
        <lane id="J21_J22_0" index="0" disallow="pedestrian" speed="13.89" length="95.95" width="3.00" shape="267.33,139.54 275.65,235.13"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="2" type="rural">
        <lane id="J21_J31_0" index="0" disallow="pedestrian" speed="13.89" length="139.64" width="3.00" shape="274.75,128.74 414.35,132.26"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2" type="rural">
        <lane id="J22_J23_0" index="0" disallow="pedestrian" speed="13.89" length="131.01" width="3.00" shape="277.27,254.55 287.72,385.14"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="4" type="main">
        <lane id="J22_J32_0" index="0" disallow="pedestrian" speed="13.89" length="134.83" width="3.20" shape="283.37,239.87 419.18,234.54"/>
        <lane id="J22_J32_1" index="1" disallow="pedestrian" speed="13.89" length="134.83" width="3.20" shape="284.61,243.02 418.24,237.78"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="2" type="rural" shape="287.00,395.00 292.00,395.63 297.00,396.17 301.99,396.65 306.97,397.04 311.95,397.36 316.92,397.60 321.88,397.77 326.85,397.86 331.80,397.87 336.75,397.81 341.69,397.67 346.63,397.45 351.56,397.16 356.49,396.79 361.41,396.34 366.32,395.81 371.23,395.21 376.13,394.54 381.03,393.78 385.92,392.95 390.81,392.05 395.69,391.06 400.56,390.01 405.43,388.87 410.29,387.66 415.15,386.37 420.00,385.00">
        <lane id="J23_J33_0" index="0" disallow="pedestrian" speed="13.89" length="114.22" width="3.00" shape="296.93,394.65 297.15,394.68 302.12,395.16 307.08,395.54 312.03,395.86 316.98,396.10 321.92,396.27 326.87,396.36 331.79,396.37 336.72,396.31 341.64,396.17 346.55,395.95 351.46,395.66 356.37,395.30 361.26,394.85 366.15,394.32 371.04,393.72 375.91,393.06 380.79,392.30 385.66,391.47 390.53,390.58 395.38,389.59 400.23,388.55 405.08,387.41 409.92,386.21 410.22,386.13"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="2" type="rural">
        <lane id="J30_J31_0" index="0" disallow="pedestrian" speed="13.89" length="114.65" width="3.00" shape="421.79,9.65 425.21,124.24"/>
    </edge>
    <edge id="J30_J40" from="J30" to="J40" priority="2" type="rural">
        <lane id="J30_J40_0" index="0" disallow="pedestrian" speed="13.89" length="115.60" width="3.00" shape="429.70,-1.50 545.30,-1.50"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="2" type="rural">
        <lane id="J31_J32_0" index="0" disallow="pedestrian" speed="13.89" length="85.66" width="3.00" shape="425.87,143.63 429.13,229.22"/>
    </edge>
    <edge id="J31_J41" from="J31" to="J41" priority="2" type="rural">
        <lane id="J31_J41_0" index="0" disallow="pedestrian" speed="13.89" length="121.84" width="3.00" shape="433.58,131.89 555.17,124.12"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="2" type="rural">
        <lane id="J32_J33_0" index="0" disallow="pedestrian" speed="13.89" length="126.78" width="3.00" shape="428.96,248.81 422.03,375.40"/>
    </edge>
    <edge id="J32_J42" from="J32" to="J42" priority="4" type="main">
        <lane id="J32_J42_0" index="0" disallow="pedestrian" speed="13.89" length="108.84" width="3.20" shape="436.87,234.61 546.68,239.80"/>
        <lane id="J32_J42_1" index="1" disallow="pedestrian" speed="13.89" length="108.84" width="3.20" shape="437.77,237.86 545.41,242.95"/>
    </edge>
    <edge id="J33_J43" from="J33" to="J43" priority="2" type="rural" shape="420.00,385.00 425.00,384.14 430.00,383.35 435.00,382.63 440.00,381.97 445.00,381.38 450.00,380.85 455.00,380.39 460.00,380.00 465.00,379.67 470.00,379.40 475.00,379.21 480.00,379.07 485.00,379.01 490.00,379.01 495.00,379.07 500.00,379.21 505.00,379.40 510.00,379.67 515.00,380.00 520.00,380.39 525.00,380.85 530.00,381.38 535.00,381.97 540.00,382.63 545.00,383.35 550.00,384.14 555.00,385.00">
        <lane id="J33_J43_0" index="0" disallow="pedestrian" speed="13.89" length="116.67" width="3.00" shape="429.39,381.93 429.78,381.87 434.79,381.14 439.81,380.48 444.83,379.89 449.85,379.36 454.87,378.90 459.89,378.50 464.91,378.17 469.93,377.90 474.95,377.71 479.97,377.57 484.99,377.51 490.01,377.51 495.03,377.57 500.05,377.71 505.07,377.90 510.09,378.17 515.11,378.50 520.13,378.90 525.15,379.36 530.17,379.89 535.19,380.48 540.21,381.14 545.22,381.87 545.61,381.93"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J40_J41" from="J40" to="J41" priority="2" type="rural" shape="555.00,0.00 554.20,4.90 553.50,9.80 552.90,14.68 552.39,19.56 551.97,24.43 551.65,29.30 551.42,34.16 551.28,39.01 551.24,43.85 551.30,48.68 551.44,53.51 551.69,58.33 552.03,63.14 552.46,67.94 552.98,72.74 553.60,77.53 554.32,82.31 555.13,87.08 556.03,91.85 557.03,96.61 558.12,101.36 559.31,106.10 560.59,110.84 561.97,115.57 563.44,120.29 565.00,125.00">
        <lane id="J40_J41_0" index="0" disallow="pedestrian" speed="13.89" length="106.47" width="3.00" shape="554.99,10.00 554.39,14.85 553.88,19.70 553.47,24.54 553.15,29.38 552.92,34.22 552.78,39.04 552.74,43.85 552.80,48.65 552.94,53.45 553.19,58.24 553.53,63.02 553.95,67.79 554.47,72.56 555.09,77.32 555.80,82.07 556.61,86.82 557.50,91.56 558.50,96.29 559.58,101.01 560.76,105.72 562.03,110.43 563.41,115.14 563.46,115.31"/>
        <param key="markings" value="none"/>
    </edge>
    <edge id="J41_J42" from="J41" to="J42" priority="2" type="rural">
        <lane id="J41_J42_0" index="0" disallow="pedestrian" speed="13.89" length="100.94" width="3.00" shape="565.68,134.86 557.30,235.46"/>
    </edge>
    <edge id="J42_J43" from="J42" to="J43" priority="2" type="rural">
        <lane id="J42_J43_0" index="0" disallow="pedestrian" speed="13.89" length="120.60" width="3.00" shape="556.50,254.70 556.50,375.30"/>
    </edge>

    <tlLogic id="J12" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="J22" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="J31" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="J32" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
    </tlLogic>

    <junction id="J00" type="priority" x="0.00" y="0.00" incLanes="-J00_J01_0 -J00_J10_0" intLanes=":J00_0_0 :J00_1_0" shape="10.00,0.00 9.24,3.83 7.07,7.07 3.83,9.24 0.00,10.00 -3.83,9.24 -7.07,7.07 -9.24,3.83 -10.00,0.00 -9.24,-3.83 -7.07,-7.07 -3.83,-9.24 0.00,-10.00 3.83,-9.24 7.07,-7.07 9.24,-3.83" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J01" type="priority" x="0.00" y="125.00" incLanes="-J01_J02_0 -J01_J11_0 J00_J01_0" intLanes=":J01_0_0 :J01_6_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_5_0" shape="10.00,125.00 9.24,128.83 7.07,132.07 3.83,134.24 0.00,135.00 -3.83,134.24 -7.07,132.07 -9.24,128.83 -10.00,125.00 -9.24,121.17 -7.07,117.93 -3.83,115.76 0.00,115.00 3.83,115.76 7.07,117.93 9.24,121.17" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J02" type="priority" x="-6.00" y="245.00" incLanes="-J02_J03_0 -J02_J12_0 -J02_J12_1 J01_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_5_0" shape="4.00,245.00 3.24,248.83 1.07,252.07 -2.17,254.24 -6.00,255.00 -9.83,254.24 -13.07,252.07 -15.24,248.83 -16.00,245.00 -15.24,241.17 -13.07,237.93 -9.83,235.76 -6.00,235.00 -2.17,235.76 1.07,237.93 3.24,241.17" customShape="1">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="J03" type="priority" x="0.00" y="385.00" incLanes="-J03_J13_0 J02_J03_0" intLanes=":J03_0_0 :J03_1_0" shape="10.00,385.00 9.24,388.83 7.07,392.07 3.83,394.24 0.00,395.00 -3.83,394.24 -7.07,392.07 -9.24,388.83 -10.00,385.00 -9.24,381.17 -7.07,377.93 -3.83,375.76 0.00,375.00 3.83,375.76 7.07,377.93 9.24,381.17" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J10" type="priority" x="135.00" y="0.00" incLanes="-J10_J11_0 -J10_J20_0 J00_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_6_0" shape="145.00,0.00 144.24,3.83 142.07,7.07 138.83,9.24 135.00,10.00 131.17,9.24 127.93,7.07 125.76,3.83 125.00,0.00 125.76,-3.83 127.93,-7.07 131.17,-9.24 135.00,-10.00 138.83,-9.24 142.07,-7.07 144.24,-3.83" customShape="1">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="J11" type="priority" x="141.00" y="117.00" incLanes="J10_J11_0 J01_J11_0 -J11_J12_0" intLanes=":J11_0_0 :J11_6_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0" shape="151.00,117.00 150.24,120.83 148.07,124.07 144.83,126.24 141.00,127.00 137.17,126.24 133.93,124.07 131.76,120.83 131.00,117.00 131.76,113.17 133.93,109.93 137.17,107.76 141.00,107.00 144.83,107.76 148.07,109.93 150.24,113.17" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J12" type="traffic_light" x="128.00" y="249.00" incLanes="-J12_J13_0 -J12_J22_0 -J12_J22_1 J11_J12_0 J02_J12_0 J02_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_14_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_15_0 :J12_7_0 :J12_8_0 :J12_16_0 :J12_10_0 :J12_11_0 :J12_11_1 :J12_17_0" shape="138.00,249.00 137.24,252.83 135.07,256.07 131.83,258.24 128.00,259.00 124.17,258.24 120.93,256.07 118.76,252.83 118.00,249.00 118.76,245.17 120.93,241.93 124.17,239.76 128.00,239.00 131.83,239.76 135.07,241.93 137.24,245.17" customShape="1">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J13" type="priority" x="135.00" y="385.00" incLanes="-J13_J23_0 J12_J13_0 J03_J13_0" intLanes=":J13_0_0 :J13_6_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_5_0" shape="145.00,385.00 144.24,388.83 142.07,392.07 138.83,394.24 135.00,395.00 131.17,394.24 127.93,392.07 125.76,388.83 125.00,385.00 125.76,381.17 127.93,377.93 131.17,375.76 135.00,375.00 138.83,375.76 142.07,377.93 144.24,381.17" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J20" type="priority" x="275.00" y="0.00" incLanes="-J20_J30_0 J10_J20_0 -J20_J21_0" intLanes=":J20_0_0 :J20_1_0 :J20_2_0 :J20_6_0 :J20_4_0 :J20_5_0" shape="285.00,0.00 284.24,3.83 282.07,7.07 278.83,9.24 275.00,10.00 271.17,9.24 267.93,7.07 265.76,3.83 265.00,0.00 265.76,-3.83 267.93,-7.07 271.17,-9.24 275.00,-10.00 278.83,-9.24 282.07,-7.07 284.24,-3.83" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="J21" type="priority" x="265.00" y="130.00" incLanes="-J21_J22_0 -J21_J31_0 J20_J21_0" intLanes=":J21_0_0 :J21_6_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_5_0" shape="275.00,130.00 274.24,133.83 272.07,137.07 268.83,139.24 265.00,140.00 261.17,139.24 257.93,137.07 255.76,133.83 255.00,130.00 255.76,126.17 257.93,122.93 261.17,120.76 265.00,120.00 268.83,120.76 272.07,122.93 274.24,126.17" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J22" type="traffic_light" x="275.00" y="245.00" incLanes="-J22_J23_0 -J22_J32_0 -J22_J32_1 J21_J22_0 J12_J22_0 J12_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_14_0 :J22_3_0 :J22_4_0 :J22_4_1 :J22_15_0 :J22_7_0 :J22_8_0 :J22_16_0 :J22_10_0 :J22_11_0 :J22_11_1 :J22_17_0" shape="285.00,245.00 284.24,248.83 282.07,252.07 278.83,254.24 275.00,255.00 271.17,254.24 267.93,252.07 265.76,248.83 265.00,245.00 265.76,241.17 267.93,237.93 271.17,235.76 275.00,235.00 278.83,235.76 282.07,237.93 284.24,241.17" customShape="1">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J23" type="priority" x="287.00" y="395.00" incLanes="-J23_J33_0 J22_J23_0 J13_J23_0" intLanes=":J23_0_0 :J23_6_0 :J23_2_0 :J23_3_0 :J23_4_0 :J23_5_0" shape="297.00,395.00 296.24,398.83 294.07,402.07 290.83,404.24 287.00,405.00 283.17,404.24 279.93,402.07 277.76,398.83 277.00,395.00 277.76,391.17 279.93,387.93 283.17,385.76 287.00,385.00 290.83,385.76 294.07,387.93 296.24,391.17" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J30" type="priority" x="420.00" y="0.00" incLanes="-J30_J31_0 -J30_J40_0 J20_J30_0" intLanes=":J30_0_0 :J30_1_0 :J30_2_0 :J30_3_0 :J30_4_0 :J30_6_0" shape="430.00,0.00 429.24,3.83 427.07,7.07 423.83,9.24 420.00,10.00 416.17,9.24 412.93,7.07 410.76,3.83 410.00,0.00 410.76,-3.83 412.93,-7.07 416.17,-9.24 420.00,-10.00 423.83,-9.24 427.07,-7.07 429.24,-3.83" customShape="1">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="J31" type="traffic_light" x="424.00" y="134.00" incLanes="-J31_J32_0 -J31_J41_0 J30_J31_0 J21_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_12_0 :J31_3_0 :J31_4_0 :J31_13_0 :J31_6_0 :J31_7_0 :J31_14_0 :J31_9_0 :J31_10_0 :J31_15_0" shape="434.00,134.00 433.24,137.83 431.07,141.07 427.83,143.24 424.00,144.00 420.17,143.24 416.93,141.07 414.76,137.83 414.00,134.00 414.76,130.17 416.93,126.93 420.17,124.76 424.00,124.00 427.83,124.76 431.07,126.93 433.24,130.17" customShape="1">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="J32" type="traffic_light" x="428.00" y="239.00" incLanes="-J32_J42_0 -J32_J42_1 J31_J32_0 J22_J32_0 J22_J32_1 -J32_J33_0" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_14_0 :J32_4_0 :J32_5_0 :J32_15_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_16_0 :J32_11_0 :J32_12_0 :J32_17_0" shape="438.00,239.00 437.24,242.83 435.07,246.07 431.83,248.24 428.00,249.00 424.17,248.24 420.93,246.07 418.76,242.83 418.00,239.00 418.76,235.17 420.93,231.93 424.17,229.76 428.00,229.00 431.83,229.76 435.07,231.93 437.24,235.17" customShape="1">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="J33" type="priority" x="420.00" y="385.00" incLanes="-J33_J43_0 J32_J33_0 J23_J33_0" intLanes=":J33_0_0 :J33_6_0 :J33_2_0 :J33_3_0 :J33_4_0 :J33_5_0" shape="430.00,385.00 429.24,388.83 427.07,392.07 423.83,394.24 420.00,395.00 416.17,394.24 412.93,392.07 410.76,388.83 410.00,385.00 410.76,381.17 412.93,377.93 416.17,375.76 420.00,375.00 423.83,375.76 427.07,377.93 429.24,381.17" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J40" type="priority" x="555.00" y="0.00" incLanes="J30_J40_0 -J40_J41_0" intLanes=":J40_0_0 :J40_1_0" shape="565.00,0.00 564.24,3.83 562.07,7.07 558.83,9.24 555.00,10.00 551.17,9.24 547.93,7.07 545.76,3.83 545.00,0.00 545.76,-3.83 547.93,-7.07 551.17,-9.24 555.00,-10.00 558.83,-9.24 562.07,-7.07 564.24,-3.83" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J41" type="priority" x="565.00" y="125.00" incLanes="J40_J41_0 J31_J41_0 -J41_J42_0" intLanes=":J41_0_0 :J41_6_0 :J41_2_0 :J41_3_0 :J41_4_0 :J41_5_0" shape="575.00,125.00 574.24,128.83 572.07,132.07 568.83,134.24 565.00,135.00 561.17,134.24 557.93,132.07 555.76,128.83 555.00,125.00 555.76,121.17 557.93,117.93 561.17,115.76 565.00,115.00 568.83,115.76 572.07,117.93 574.24,121.17" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J42" type="priority" x="555.00" y="245.00" incLanes="-J42_J43_0 J41_J42_0 J32_J42_0 J32_J42_1" intLanes=":J42_0_0 :J42_1_0 :J42_2_0 :J42_3_0 :J42_4_0 :J42_5_0" shape="565.00,245.00 564.24,248.83 562.07,252.07 558.83,254.24 555.00,255.00 551.17,254.24 547.93,252.07 545.76,248.83 545.00,245.00 545.76,241.17 547.93,237.93 551.17,235.76 555.00,235.00 558.83,235.76 562.07,237.93 564.24,241.17" customShape="1">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="J43" type="priority" x="555.00" y="385.00" incLanes="J42_J43_0 J33_J43_0" intLanes=":J43_0_0 :J43_1_0" shape="565.00,385.00 564.24,388.83 562.07,392.07 558.83,394.24 555.00,395.00 551.17,394.24 547.93,392.07 545.76,388.83 545.00,385.00 545.76,381.17 547.93,377.93 551.17,375.76 555.00,375.00 558.83,375.76 562.07,377.93 564.24,381.17" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":J01_6_0" type="internal" x="0.12" y="130.12" incLanes=":J01_1_0 J00_J01_0" intLanes=":J01_3_0 :J01_4_0 :J01_5_0"/>
    <junction id=":J10_6_0" type="internal" x="129.71" y="-2.33" incLanes=":J10_5_0 -J10_J20_0" intLanes=":J10_1_0 :J10_2_0 :J10_3_0"/>
    <junction id=":J11_6_0" type="internal" x="141.55" y="112.14" incLanes=":J11_1_0 -J11_J12_0" intLanes=":J11_3_0 :J11_4_0 :J11_5_0"/>
    <junction id=":J12_14_0" type="internal" x="127.45" y="253.81" incLanes=":J12_2_0 J11_J12_0" intLanes=":J12_4_0 :J12_4_1 :J12_6_0 :J12_7_0 :J12_8_0 :J12_11_0 :J12_11_1 :J12_13_0"/>
    <junction id=":J12_15_0" type="internal" x="132.82" y="249.75" incLanes=":J12_6_0 J02_J12_0 J02_J12_1" intLanes=":J12_1_0 :J12_2_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_11_0 :J12_11_1"/>
    <junction id=":J12_16_0" type="internal" x="129.58" y="243.06" incLanes=":J12_9_0 -J12_J13_0" intLanes=":J12_0_0 :J12_1_0 :J12_4_0 :J12_4_1 :J12_6_0 :J12_11_0 :J12_11_1 :J12_13_0"/>
    <junction id=":J12_17_0" type="internal" x="122.52" y="247.83" incLanes=":J12_13_0 -J12_J22_0 -J12_J22_1" intLanes=":J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_8_0 :J12_9_0"/>
    <junction id=":J13_6_0" type="internal" x="141.08" y="386.41" incLanes=":J13_1_0 J03_J13_0" intLanes=":J13_3_0 :J13_4_0 :J13_5_0"/>
    <junction id=":J20_6_0" type="internal" x="269.84" y="-0.12" incLanes=":J20_3_0 -J20_J30_0" intLanes=":J20_0_0 :J20_1_0 :J20_5_0"/>
    <junction id=":J21_6_0" type="internal" x="264.62" y="135.07" incLanes=":J21_1_0 J20_J21_0" intLanes=":J21_3_0 :J21_4_0 :J21_5_0"/>
    <junction id=":J22_14_0" type="internal" x="274.54" y="250.61" incLanes=":J22_2_0 J21_J22_0" intLanes=":J22_4_0 :J22_4_1 :J22_6_0 :J22_7_0 :J22_8_0 :J22_11_0 :J22_11_1 :J22_13_0"/>
    <junction id=":J22_15_0" type="internal" x="279.83" y="245.71" incLanes=":J22_6_0 J12_J22_0 J12_J22_1" intLanes=":J22_1_0 :J22_2_0 :J22_8_0 :J22_9_0 :J22_10_0 :J22_11_0 :J22_11_1"/>
    <junction id=":J22_16_0" type="internal" x="275.41" y="239.58" incLanes=":J22_9_0 -J22_J23_0" intLanes=":J22_0_0 :J22_1_0 :J22_4_0 :J22_4_1 :J22_6_0 :J22_11_0 :J22_11_1 :J22_13_0"/>
    <junction id=":J22_17_0" type="internal" x="270.02" y="244.21" incLanes=":J22_13_0 -J22_J32_0 -J22_J32_1" intLanes=":J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_4_1 :J22_8_0 :J22_9_0"/>
    <junction id=":J23_6_0" type="internal" x="292.62" y="396.66" incLanes=":J23_1_0 J13_J23_0" intLanes=":J23_3_0 :J23_4_0 :J23_5_0"/>
    <junction id=":J30_6_0" type="internal" x="414.58" y="-0.89" incLanes=":J30_5_0 -J30_J40_0" intLanes=":J30_1_0 :J30_2_0 :J30_3_0"/>
    <junction id=":J31_12_0" type="internal" x="423.33" y="139.34" incLanes=":J31_2_0 J30_J31_0" intLanes=":J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_10_0 :J31_11_0"/>
    <junction id=":J31_13_0" type="internal" x="429.04" y="134.50" incLanes=":J31_5_0 J21_J31_0" intLanes=":J31_1_0 :J31_2_0 :J31_7_0 :J31_8_0 :J31_9_0 :J31_10_0"/>
    <junction id=":J31_14_0" type="internal" x="424.74" y="128.38" incLanes=":J31_8_0 -J31_J32_0" intLanes=":J31_0_0 :J31_1_0 :J31_4_0 :J31_5_0 :J31_10_0 :J31_11_0"/>
    <junction id=":J31_15_0" type="internal" x="418.20" y="132.90" incLanes=":J31_11_0 -J31_J41_0" intLanes=":J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_7_0 :J31_8_0"/>
    <junction id=":J32_14_0" type="internal" x="433.78" y="240.33" incLanes=":J32_3_0 J22_J32_0 J22_J32_1" intLanes=":J32_5_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_12_0 :J32_13_0"/>
    <junction id=":J32_15_0" type="internal" x="428.63" y="234.06" incLanes=":J32_6_0 -J32_J33_0" intLanes=":J32_1_0 :J32_1_1 :J32_3_0 :J32_8_0 :J32_8_1 :J32_10_0 :J32_11_0 :J32_12_0"/>
    <junction id=":J32_16_0" type="internal" x="423.38" y="238.42" incLanes=":J32_10_0 -J32_J42_0 -J32_J42_1" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_5_0 :J32_6_0 :J32_12_0 :J32_13_0"/>
    <junction id=":J32_17_0" type="internal" x="426.73" y="244.79" incLanes=":J32_13_0 J31_J32_0" intLanes=":J32_1_0 :J32_1_1 :J32_3_0 :J32_4_0 :J32_5_0 :J32_8_0 :J32_8_1 :J32_10_0"/>
    <junction id=":J33_6_0" type="internal" x="426.23" y="384.93" incLanes=":J33_1_0 J23_J33_0" intLanes=":J33_3_0 :J33_4_0 :J33_5_0"/>
    <junction id=":J41_6_0" type="internal" x="564.15" y="120.54" incLanes=":J41_1_0 -J41_J42_0" intLanes=":J41_3_0 :J41_4_0 :J41_5_0"/>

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
    <connection from="-J12_J13" to="-J02_J12" fromLane="0" toLane="0" via=":J12_0_0" tl="J12" linkIndex="0" dir="r" state="o"/>
    <connection from="-J12_J13" to="-J11_J12" fromLane="0" toLane="0" via=":J12_1_0" tl="J12" linkIndex="1" dir="s" state="o"/>
    <connection from="-J12_J13" to="J12_J22" fromLane="0" toLane="1" via=":J12_2_0" tl="J12" linkIndex="2" dir="l" state="o"/>
    <connection from="-J12_J22" to="J12_J13" fromLane="0" toLane="0" via=":J12_3_0" tl="J12" linkIndex="3" dir="r" state="O"/>
    <connection from="-J12_J22" to="-J02_J12" fromLane="0" toLane="0" via=":J12_4_0" tl="J12" linkIndex="4" dir="s" state="O"/>
    <connection from="-J12_J22" to="-J02_J12" fromLane="1" toLane="1" via=":J12_4_1" tl="J12" linkIndex="5" dir="s" state="O"/>
    <connection from="-J12_J22" to="-J11_J12" fromLane="1" toLane="0" via=":J12_6_0" tl="J12" linkIndex="6" dir="l" state="o"/>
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
    <connection from="-J22_J23" to="-J12_J22" fromLane="0" toLane="0" via=":J22_0_0" tl="J22" linkIndex="0" dir="r" state="o"/>
    <connection from="-J22_J23" to="-J21_J22" fromLane="0" toLane="0" via=":J22_1_0" tl="J22" linkIndex="1" dir="s" state="o"/>
    <connection from="-J22_J23" to="J22_J32" fromLane="0" toLane="1" via=":J22_2_0" tl="J22" linkIndex="2" dir="l" state="o"/>
    <connection from="-J22_J32" to="J22_J23" fromLane="0" toLane="0" via=":J22_3_0" tl="J22" linkIndex="3" dir="r" state="O"/>
    <connection from="-J22_J32" to="-J12_J22" fromLane="0" toLane="0" via=":J22_4_0" tl="J22" linkIndex="4" dir="s" state="O"/>
    <connection from="-J22_J32" to="-J12_J22" fromLane="1" toLane="1" via=":J22_4_1" tl="J22" linkIndex="5" dir="s" state="O"/>
    <connection from="-J22_J32" to="-J21_J22" fromLane="1" toLane="0" via=":J22_6_0" tl="J22" linkIndex="6" dir="l" state="o"/>
    <connection from="-J23_J33" to="-J13_J23" fromLane="0" toLane="0" via=":J23_0_0" dir="s" state="M"/>
    <connection from="-J23_J33" to="-J22_J23" fromLane="0" toLane="0" via=":J23_1_0" dir="l" state="m"/>
    <connection from="-J30_J31" to="-J20_J30" fromLane="0" toLane="0" via=":J30_0_0" dir="r" state="m"/>
    <connection from="-J30_J31" to="J30_J40" fromLane="0" toLane="0" via=":J30_1_0" dir="l" state="m"/>
    <connection from="-J30_J40" to="J30_J31" fromLane="0" toLane="0" via=":J30_2_0" dir="r" state="M"/>
    <connection from="-J30_J40" to="-J20_J30" fromLane="0" toLane="0" via=":J30_3_0" dir="s" state="M"/>
    <connection from="-J31_J32" to="-J21_J31" fromLane="0" toLane="0" via=":J31_0_0" tl="J31" linkIndex="0" dir="r" state="O"/>
    <connection from="-J31_J32" to="-J30_J31" fromLane="0" toLane="0" via=":J31_1_0" tl="J31" linkIndex="1" dir="s" state="O"/>
    <connection from="-J31_J32" to="J31_J41" fromLane="0" toLane="0" via=":J31_2_0" tl="J31" linkIndex="2" dir="l" state="o"/>
    <connection from="-J31_J41" to="J31_J32" fromLane="0" toLane="0" via=":J31_3_0" tl="J31" linkIndex="3" dir="r" state="o"/>
    <connection from="-J31_J41" to="-J21_J31" fromLane="0" toLane="0" via=":J31_4_0" tl="J31" linkIndex="4" dir="s" state="o"/>
    <connection from="-J31_J41" to="-J30_J31" fromLane="0" toLane="0" via=":J31_5_0" tl="J31" linkIndex="5" dir="l" state="o"/>
    <connection from="-J32_J33" to="-J22_J32" fromLane="0" toLane="0" via=":J32_11_0" tl="J32" linkIndex="11" dir="r" state="o"/>
    <connection from="-J32_J33" to="-J31_J32" fromLane="0" toLane="0" via=":J32_12_0" tl="J32" linkIndex="12" dir="s" state="o"/>
    <connection from="-J32_J33" to="J32_J42" fromLane="0" toLane="1" via=":J32_13_0" tl="J32" linkIndex="13" dir="l" state="o"/>
    <connection from="-J32_J42" to="J32_J33" fromLane="0" toLane="0" via=":J32_0_0" tl="J32" linkIndex="0" dir="r" state="O"/>
    <connection from="-J32_J42" to="-J22_J32" fromLane="0" toLane="0" via=":J32_1_0" tl="J32" linkIndex="1" dir="s" state="O"/>
    <connection from="-J32_J42" to="-J22_J32" fromLane="1" toLane="1" via=":J32_1_1" tl="J32" linkIndex="2" dir="s" state="O"/>
    <connection from="-J32_J42" to="-J31_J32" fromLane="1" toLane="0" via=":J32_3_0" tl="J32" linkIndex="3" dir="l" state="o"/>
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
    <connection from="J02_J12" to="-J11_J12" fromLane="0" toLane="0" via=":J12_10_0" tl="J12" linkIndex="10" dir="r" state="O"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_11_0" tl="J12" linkIndex="11" dir="s" state="O"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_11_1" tl="J12" linkIndex="12" dir="s" state="O"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="0" via=":J12_13_0" tl="J12" linkIndex="13" dir="l" state="o"/>
    <connection from="J03_J13" to="-J12_J13" fromLane="0" toLane="0" via=":J13_4_0" dir="r" state="M"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_5_0" dir="s" state="M"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_0_0" dir="s" state="M"/>
    <connection from="J10_J11" to="-J01_J11" fromLane="0" toLane="0" via=":J11_1_0" dir="l" state="m"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_2_0" dir="s" state="M"/>
    <connection from="J10_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_3_0" dir="l" state="m"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_7_0" tl="J12" linkIndex="7" dir="r" state="o"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_8_0" tl="J12" linkIndex="8" dir="s" state="o"/>
    <connection from="J11_J12" to="-J02_J12" fromLane="0" toLane="1" via=":J12_9_0" tl="J12" linkIndex="9" dir="l" state="o"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_2_0" dir="r" state="m"/>
    <connection from="J12_J13" to="-J03_J13" fromLane="0" toLane="0" via=":J13_3_0" dir="l" state="m"/>
    <connection from="J12_J22" to="-J21_J22" fromLane="0" toLane="0" via=":J22_10_0" tl="J22" linkIndex="10" dir="r" state="O"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_11_0" tl="J22" linkIndex="11" dir="s" state="O"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_11_1" tl="J22" linkIndex="12" dir="s" state="O"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="0" via=":J22_13_0" tl="J22" linkIndex="13" dir="l" state="o"/>
    <connection from="J13_J23" to="-J22_J23" fromLane="0" toLane="0" via=":J23_4_0" dir="r" state="M"/>
    <connection from="J13_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_5_0" dir="s" state="M"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_4_0" dir="r" state="M"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_5_0" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_J40" fromLane="0" toLane="0" via=":J30_4_0" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_5_0" dir="l" state="m"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_7_0" tl="J22" linkIndex="7" dir="r" state="o"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_8_0" tl="J22" linkIndex="8" dir="s" state="o"/>
    <connection from="J21_J22" to="-J12_J22" fromLane="0" toLane="1" via=":J22_9_0" tl="J22" linkIndex="9" dir="l" state="o"/>
    <connection from="J21_J31" to="-J30_J31" fromLane="0" toLane="0" via=":J31_9_0" tl="J31" linkIndex="9" dir="r" state="o"/>
    <connection from="J21_J31" to="J31_J41" fromLane="0" toLane="0" via=":J31_10_0" tl="J31" linkIndex="10" dir="s" state="o"/>
    <connection from="J21_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_11_0" tl="J31" linkIndex="11" dir="l" state="o"/>
    <connection from="J22_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_2_0" dir="r" state="m"/>
    <connection from="J22_J23" to="-J13_J23" fromLane="0" toLane="0" via=":J23_3_0" dir="l" state="m"/>
    <connection from="J22_J32" to="-J31_J32" fromLane="0" toLane="0" via=":J32_7_0" tl="J32" linkIndex="7" dir="r" state="O"/>
    <connection from="J22_J32" to="J32_J42" fromLane="0" toLane="0" via=":J32_8_0" tl="J32" linkIndex="8" dir="s" state="O"/>
    <connection from="J22_J32" to="J32_J42" fromLane="1" toLane="1" via=":J32_8_1" tl="J32" linkIndex="9" dir="s" state="O"/>
    <connection from="J22_J32" to="J32_J33" fromLane="1" toLane="0" via=":J32_10_0" tl="J32" linkIndex="10" dir="l" state="o"/>
    <connection from="J23_J33" to="-J32_J33" fromLane="0" toLane="0" via=":J33_4_0" dir="r" state="M"/>
    <connection from="J23_J33" to="J33_J43" fromLane="0" toLane="0" via=":J33_5_0" dir="s" state="M"/>
    <connection from="J30_J31" to="J31_J41" fromLane="0" toLane="0" via=":J31_6_0" tl="J31" linkIndex="6" dir="r" state="O"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_7_0" tl="J31" linkIndex="7" dir="s" state="O"/>
    <connection from="J30_J31" to="-J21_J31" fromLane="0" toLane="0" via=":J31_8_0" tl="J31" linkIndex="8" dir="l" state="o"/>
    <connection from="J30_J40" to="J40_J41" fromLane="0" toLane="0" via=":J40_0_0" dir="l" state="M"/>
    <connection from="J31_J32" to="J32_J42" fromLane="0" toLane="0" via=":J32_4_0" tl="J32" linkIndex="4" dir="r" state="o"/>
    <connection from="J31_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_5_0" tl="J32" linkIndex="5" dir="s" state="o"/>
    <connection from="J31_J32" to="-J22_J32" fromLane="0" toLane="1" via=":J32_6_0" tl="J32" linkIndex="6" dir="l" state="o"/>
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
    <connection from=":J12_2" to="J12_J22" fromLane="0" toLane="1" via=":J12_14_0" dir="l" state="m"/>
    <connection from=":J12_14" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_4" to="-J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_4" to="-J02_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_6" to="-J11_J12" fromLane="0" toLane="0" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="-J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_9" to="-J02_J12" fromLane="0" toLane="1" via=":J12_16_0" dir="l" state="m"/>
    <connection from=":J12_16" to="-J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_10" to="-J11_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J13" fromLane="0" toLane="0" via=":J12_17_0" dir="l" state="m"/>
    <connection from=":J12_17" to="J12_J13" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":J22_2" to="J22_J32" fromLane="0" toLane="1" via=":J22_14_0" dir="l" state="m"/>
    <connection from=":J22_14" to="J22_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_3" to="J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_4" to="-J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_4" to="-J12_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_6" to="-J21_J22" fromLane="0" toLane="0" via=":J22_15_0" dir="l" state="m"/>
    <connection from=":J22_15" to="-J21_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_7" to="J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_8" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_9" to="-J12_J22" fromLane="0" toLane="1" via=":J22_16_0" dir="l" state="m"/>
    <connection from=":J22_16" to="-J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_10" to="-J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_11" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_13" to="J22_J23" fromLane="0" toLane="0" via=":J22_17_0" dir="l" state="m"/>
    <connection from=":J22_17" to="J22_J23" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":J31_5" to="-J30_J31" fromLane="0" toLane="0" via=":J31_13_0" dir="l" state="m"/>
    <connection from=":J31_13" to="-J30_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_6" to="J31_J41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_7" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_8" to="-J21_J31" fromLane="0" toLane="0" via=":J31_14_0" dir="l" state="m"/>
    <connection from=":J31_14" to="-J21_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_9" to="-J30_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_10" to="J31_J41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_11" to="J31_J32" fromLane="0" toLane="0" via=":J31_15_0" dir="l" state="m"/>
    <connection from=":J31_15" to="J31_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_0" to="J32_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_1" to="-J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_1" to="-J22_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_3" to="-J31_J32" fromLane="0" toLane="0" via=":J32_14_0" dir="l" state="m"/>
    <connection from=":J32_14" to="-J31_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_4" to="J32_J42" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_5" to="J32_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_6" to="-J22_J32" fromLane="0" toLane="1" via=":J32_15_0" dir="l" state="m"/>
    <connection from=":J32_15" to="-J22_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_7" to="-J31_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_8" to="J32_J42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_8" to="J32_J42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_10" to="J32_J33" fromLane="0" toLane="0" via=":J32_16_0" dir="l" state="m"/>
    <connection from=":J32_16" to="J32_J33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_11" to="-J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_12" to="-J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_13" to="J32_J42" fromLane="0" toLane="1" via=":J32_17_0" dir="l" state="m"/>
    <connection from=":J32_17" to="J32_J42" fromLane="0" toLane="1" dir="l" state="M"/>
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
