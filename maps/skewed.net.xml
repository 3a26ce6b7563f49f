<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T22:45:38.721980+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="skewed.nod.xml"/>
        <edge-files value="skewed.edg.xml"/>
    </input>

    <output>
        <output-file value="skewed.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-600.00,-338.07,650.00,338.07" origBoundary="-600.00,-338.07,650.00,338.07" projParameter="!"/>

    <edge id=":A_0" function="internal">
        <lane id=":A_0_0" index="0" speed="13.89" length="35.51" width="3.50" shape="-188.93,18.49 -195.90,12.70 -203.55,8.56 -211.88,6.08 -220.90,5.25"/>
    </edge>
    <edge id=":A_1" function="internal">
        <lane id=":A_1_0" index="0" speed="13.89" length="41.80" width="3.50" shape="-188.93,18.49 -218.49,-11.07"/>
        <lane id=":A_1_1" index="1" speed="13.89" length="41.80" width="3.50" shape="-186.46,16.02 -216.02,-13.54"/>
    </edge>
    <edge id=":A_3" function="internal">
        <lane id=":A_3_0" index="0" speed="8.46" length="25.40" width="3.50" shape="-186.46,16.02 -190.00,10.05 -189.62,4.30 -185.82,-0.04 -179.10,-1.75"/>
    </edge>
    <edge id=":A_4" function="internal">
        <lane id=":A_4_0" index="0" speed="5.62" length="10.19" width="3.50" shape="-179.10,5.25 -182.34,5.61 -183.82,6.70 -183.54,8.52 -181.51,11.07"/>
    </edge>
    <edge id=":A_5" function="internal">
        <lane id=":A_5_0" index="0" speed="13.89" length="41.80" width="3.50" shape="-179.10,5.25 -220.90,5.25"/>
        <lane id=":A_5_1" index="1" speed="13.89" length="41.80" width="3.50" shape="-179.10,1.75 -220.90,1.75"/>
    </edge>
    <edge id=":A_7" function="internal">
        <lane id=":A_7_0" index="0" speed="13.89" length="9.34" width="3.50" shape="-179.10,1.75 -188.41,0.90"/>
    </edge>
    <edge id=":A_16" function="internal">
        <lane id=":A_16_0" index="0" speed="13.89" length="31.66" width="3.50" shape="-188.41,0.90 -189.52,0.79 -199.14,-2.07 -207.97,-6.85 -216.02,-13.54"/>
    </edge>
    <edge id=":A_8" function="internal">
        <lane id=":A_8_0" index="0" speed="13.89" length="35.51" width="3.50" shape="-211.07,-18.49 -204.10,-12.70 -196.45,-8.56 -188.12,-6.08 -179.10,-5.25"/>
    </edge>
    <edge id=":A_9" function="internal">
        <lane id=":A_9_0" index="0" speed="13.89" length="41.80" width="3.50" shape="-211.07,-18.49 -181.51,11.07"/>
        <lane id=":A_9_1" index="1" speed="13.89" length="41.80" width="3.50" shape="-213.54,-16.02 -183.98,13.54"/>
    </edge>
    <edge id=":A_11" function="internal">
        <lane id=":A_11_0" index="0" speed="8.46" length="25.40" width="3.50" shape="-213.54,-16.02 -210.00,-10.05 -210.38,-4.30 -214.18,0.04 -220.90,1.75"/>
    </edge>
    <edge id=":A_12" function="internal">
        <lane id=":A_12_0" index="0" speed="5.62" length="10.19" width="3.50" shape="-220.90,-5.25 -217.66,-5.61 -216.18,-6.70 -216.46,-8.52 -218.49,-11.07"/>
    </edge>
    <edge id=":A_13" function="internal">
        <lane id=":A_13_0" index="0" speed="13.89" length="41.80" width="3.50" shape="-220.90,-5.25 -179.10,-5.25"/>
        <lane id=":A_13_1" index="1" speed="13.89" length="41.80" width="3.50" shape="-220.90,-1.75 -179.10,-1.75"/>
    </edge>
    <edge id=":A_15" function="internal">
        <lane id=":A_15_0" index="0" speed="13.89" length="9.34" width="3.50" shape="-220.90,-1.75 -211.59,-0.90"/>
    </edge>
    <edge id=":A_17" function="internal">
        <lane id=":A_17_0" index="0" speed="13.89" length="31.66" width="3.50" shape="-211.59,-0.90 -210.48,-0.79 -200.86,2.07 -192.03,6.85 -183.98,13.54"/>
    </edge>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="9.33" length="15.67" width="3.50" shape="248.33,14.03 246.73,10.19 244.29,7.45 241.00,5.80 236.88,5.25"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="13.89" length="26.25" width="3.50" shape="248.33,14.03 241.53,-11.32"/>
        <lane id=":B_1_1" index="1" speed="13.89" length="26.25" width="3.50" shape="251.71,13.13 244.91,-12.22"/>
    </edge>
    <edge id=":B_3" function="internal">
        <lane id=":B_3_0" index="0" speed="9.23" length="22.97" width="3.50" shape="251.71,13.13 250.92,6.62 252.57,1.97 256.63,-0.82 263.12,-1.75"/>
    </edge>
    <edge id=":B_4" function="internal">
        <lane id=":B_4_0" index="0" speed="6.13" length="9.37" width="3.50" shape="263.12,5.25 260.48,5.63 258.82,6.77 258.15,8.66 258.47,11.32"/>
    </edge>
    <edge id=":B_5" function="internal">
        <lane id=":B_5_0" index="0" speed="13.89" length="26.25" width="3.50" shape="263.12,5.25 236.88,5.25"/>
        <lane id=":B_5_1" index="1" speed="13.89" length="26.25" width="3.50" shape="263.12,1.75 236.88,1.75"/>
    </edge>
    <edge id=":B_7" function="internal">
        <lane id=":B_7_0" index="0" speed="11.65" length="6.48" width="3.50" shape="263.12,1.75 256.70,0.90"/>
    </edge>
    <edge id=":B_16" function="internal">
        <lane id=":B_16_0" index="0" speed="11.65" length="18.45" width="3.50" shape="256.70,0.90 256.56,0.88 251.34,-1.74 247.46,-6.11 244.91,-12.22"/>
    </edge>
    <edge id=":B_8" function="internal">
        <lane id=":B_8_0" index="0" speed="9.33" length="15.67" width="3.50" shape="251.67,-14.03 253.27,-10.19 255.71,-7.45 259.00,-5.80 263.12,-5.25"/>
    </edge>
    <edge id=":B_9" function="internal">
        <lane id=":B_9_0" index="0" speed="13.89" length="26.25" width="3.50" shape="251.67,-14.03 258.47,11.32"/>
        <lane id=":B_9_1" index="1" speed="13.89" length="26.25" width="3.50" shape="248.29,-13.13 255.09,12.22"/>
    </edge>
    <edge id=":B_11" function="internal">
        <lane id=":B_11_0" index="0" speed="9.23" length="22.97" width="3.50" shape="248.29,-13.13 249.08,-6.62 247.43,-1.97 243.37,0.82 236.88,1.75"/>
    </edge>
    <edge id=":B_12" function="internal">
        <lane id=":B_12_0" index="0" speed="6.13" length="9.37" width="3.50" shape="236.88,-5.25 239.52,-5.63 241.18,-6.77 241.85,-8.66 241.53,-11.32"/>
    </edge>
    <edge id=":B_13" function="internal">
        <lane id=":B_13_0" index="0" speed="13.89" length="26.25" width="3.50" shape="236.88,-5.25 263.12,-5.25"/>
        <lane id=":B_13_1" index="1" speed="13.89" length="26.25" width="3.50" shape="236.88,-1.75 263.12,-1.75"/>
    </edge>
    <edge id=":B_15" function="internal">
        <lane id=":B_15_0" index="0" speed="11.65" length="6.48" width="3.50" shape="236.88,-1.75 243.30,-0.90"/>
    </edge>
    <edge id=":B_17" function="internal">
        <lane id=":B_17_0" index="0" speed="11.65" length="18.45" width="3.50" shape="243.30,-0.90 243.44,-0.88 248.66,1.74 252.54,6.11 255.09,12.22"/>
    </edge>

    <edge id="AAN" from="A" to="AN" priority="1">
        <lane id="AAN_0" index="0" speed="13.89" length="329.10" width="3.50" shape="-181.51,11.07 51.20,243.78"/>
        <lane id="AAN_1" index="1" speed="13.89" length="329.10" width="3.50" shape="-183.98,13.54 48.73,246.25"/>
    </edge>
    <edge id="AAS" from="A" to="AS" priority="1">
        <lane id="AAS_0" index="0" speed="13.89" length="329.10" width="3.50" shape="-218.49,-11.07 -451.20,-243.78"/>
        <lane id="AAS_1" index="1" speed="13.89" length="329.10" width="3.50" shape="-216.02,-13.54 -448.73,-246.25"/>
    </edge>
    <edge id="AB" from="A" to="B" priority="2">
        <lane id="AB_0" index="0" speed="13.89" length="415.98" width="3.50" shape="-179.10,-5.25 236.88,-5.25"/>
        <lane id="AB_1" index="1" speed="13.89" length="415.98" width="3.50" shape="-179.10,-1.75 236.88,-1.75"/>
    </edge>
    <edge id="ANA" from="AN" to="A" priority="1">
        <lane id="ANA_0" index="0" speed="13.89" length="329.10" width="3.50" shape="43.78,251.20 -188.93,18.49"/>
        <lane id="ANA_1" index="1" speed="13.89" length="329.10" width="3.50" shape="46.25,248.73 -186.46,16.02"/>
    </edge>
    <edge id="ASA" from="AS" to="A" priority="1">
        <lane id="ASA_0" index="0" speed="13.89" length="329.10" width="3.50" shape="-443.78,-251.20 -211.07,-18.49"/>
        <lane id="ASA_1" index="1" speed="13.89" length="329.10" width="3.50" shape="-446.25,-248.73 -213.54,-16.02"/>
    </edge>
    <edge id="AW" from="A" to="W" priority="2">
        <lane id="AW_0" index="0" speed="13.89" length="379.10" width="3.50" shape="-220.90,5.25 -600.00,5.25"/>
        <lane id="AW_1" index="1" speed="13.89" length="379.10" width="3.50" shape="-220.90,1.75 -600.00,1.75"/>
    </edge>
    <edge id="BA" from="B" to="A" priority="2">
        <lane id="BA_0" index="0" speed="13.89" length="415.98" width="3.50" shape="236.88,5.25 -179.10,5.25"/>
        <lane id="BA_1" index="1" speed="13.89" length="415.98" width="3.50" shape="236.88,1.75 -179.10,1.75"/>
    </edge>
    <edge id="BBN" from="B" to="BN" priority="1">
        <lane id="BBN_0" index="0" speed="13.89" length="336.87" width="3.50" shape="258.47,11.32 345.66,336.71"/>
        <lane id="BBN_1" index="1" speed="13.89" length="336.87" width="3.50" shape="255.09,12.22 342.28,337.62"/>
    </edge>
    <edge id="BBS" from="B" to="BS" priority="1">
        <lane id="BBS_0" index="0" speed="13.89" length="336.87" width="3.50" shape="241.53,-11.32 154.34,-336.71"/>
        <lane id="BBS_1" index="1" speed="13.89" length="336.87" width="3.50" shape="244.91,-12.22 157.72,-337.62"/>
    </edge>
    <edge id="BE" from="B" to="E" priority="2">
        <lane id="BE_0" index="0" speed="13.89" length="386.88" width="3.50" shape="263.12,-5.25 650.00,-5.25"/>
        <lane id="BE_1" index="1" speed="13.89" length="386.88" width="3.50" shape="263.12,-1.75 650.00,-1.75"/>
    </edge>
    <edge id="BNB" from="BN" to="B" priority="1">
        <lane id="BNB_0" index="0" speed="13.89" length="336.87" width="3.50" shape="335.52,339.43 248.33,14.03"/>
        <lane id="BNB_1" index="1" speed="13.89" length="336.87" width="3.50" shape="338.90,338.52 251.71,13.13"/>
    </edge>
    <edge id="BSB" from="BS" to="B" priority="1">
        <lane id="BSB_0" index="0" speed="13.89" length="336.87" width="3.50" shape="164.48,-339.43 251.67,-14.03"/>
        <lane id="BSB_1" index="1" speed="13.89" length="336.87" width="3.50" shape="161.10,-338.52 248.29,-13.13"/>
    </edge>
    <edge id="EB" from="E" to="B" priority="2">
        <lane id="EB_0" index="0" speed="13.89" length="386.88" width="3.50" shape="650.00,5.25 263.12,5.25"/>
        <lane id="EB_1" index="1" speed="13.89" length="386.88" width="3.50" shape="650.00,1.75 263.12,1.75"/>
    </edge>
    <edge id="WA" from="W" to="A" priority="2">
        <lane id="WA_0" index="0" speed="13.89" length="379.10" width="3.50" shape="-600.00,-5.25 -220.90,-5.25"/>
        <lane id="WA_1" index="1" speed="13.89" length="379.10" width="3.50" shape="-600.00,-1.75 -220.90,-1.75"/>
    </edge>

    <junction id="A" type="priority" x="-200.00" y="0.00" incLanes="ANA_0 ANA_1 BA_0 BA_1 ASA_0 ASA_1 WA_0 WA_1" intLanes=":A_0_0 :A_1_0 :A_1_1 :A_3_0 :A_4_0 :A_5_0 :A_5_1 :A_16_0 :A_8_0 :A_9_0 :A_9_1 :A_11_0 :A_12_0 :A_13_0 :A_13_1 :A_17_0" shape="-190.17,19.73 -180.27,9.83 -181.40,8.26 -181.39,7.71 -181.01,7.31 -180.24,7.08 -179.10,7.00 -179.10,-7.00 -184.95,-7.35 -190.51,-8.41 -195.78,-10.18 -200.76,-12.66 -205.44,-15.84 -209.83,-19.73 -219.73,-9.83 -218.60,-8.26 -218.61,-7.71 -218.99,-7.31 -219.76,-7.08 -220.90,-7.00 -220.90,7.00 -213.67,7.13 -208.16,7.69 -203.71,8.95 -199.67,11.20 -195.38,14.70">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="AN" type="dead_end" x="47.49" y="247.49" incLanes="AAN_0 AAN_1" intLanes="" shape="47.49,247.49 52.44,242.54 47.49,247.49"/>
    <junction id="AS" type="dead_end" x="-447.49" y="-247.49" incLanes="AAS_0 AAS_1" intLanes="" shape="-447.49,-247.49 -452.44,-242.54 -447.49,-247.49"/>
    <junction id="B" type="priority" x="250.00" y="0.00" incLanes="BNB_0 BNB_1 EB_0 EB_1 BSB_0 BSB_1 AB_0 AB_1" intLanes=":B_0_0 :B_1_0 :B_1_1 :B_3_0 :B_4_0 :B_5_0 :B_5_1 :B_16_0 :B_8_0 :B_9_0 :B_9_1 :B_11_0 :B_12_0 :B_13_0 :B_13_1 :B_17_0" shape="246.64,14.49 260.16,10.86 260.03,8.72 260.38,7.97 261.02,7.43 261.93,7.11 263.12,7.00 263.12,-7.00 260.70,-7.21 258.59,-7.83 256.81,-8.87 255.34,-10.33 254.19,-12.20 253.36,-14.49 239.84,-10.86 239.97,-8.72 239.62,-7.97 238.98,-7.43 238.07,-7.11 236.88,-7.00 236.88,7.00 239.30,7.21 241.41,7.83 243.19,8.87 244.66,10.33 245.81,12.20">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="BN" type="dead_end" x="340.59" y="338.07" incLanes="BBN_0 BBN_1" intLanes="" shape="340.59,338.07 347.35,336.26 340.59,338.07"/>
    <junction id="BS" type="dead_end" x="159.41" y="-338.07" incLanes="BBS_0 BBS_1" intLanes="" shape="159.41,-338.07 152.65,-336.26 159.41,-338.07"/>
    <junction id="E" type="dead_end" x="650.00" y="0.00" incLanes="BE_0 BE_1" intLanes="" shape="650.00,0.00 650.00,-7.00 650.00,0.00"/>
    <junction id="W" type="dead_end" x="-600.00" y="0.00" incLanes="AW_0 AW_1" intLanes="" shape="-600.00,0.00 -600.00,7.00 -600.00,0.00"/>

    <junction id=":A_16_0" type="internal" x="-188.41" y="0.90" incLanes=":A_7_0 WA_0 WA_1" intLanes=":A_1_0 :A_1_1 :A_3_0 :A_9_0 :A_9_1 :A_11_0 :A_12_0 :A_13_0 :A_13_1"/>
    <junction id=":A_17_0" type="internal" x="-211.59" y="-0.90" incLanes=":A_15_0 BA_0 BA_1" intLanes=":A_1_0 :A_1_1 :A_3_0 :A_4_0 :A_5_0 :A_5_1 :A_9_0 :A_9_1 :A_11_0"/>
    <junction id=":B_16_0" type="internal" x="256.70" y="0.90" incLanes=":B_7_0 AB_0 AB_1" intLanes=":B_1_0 :B_1_1 :B_3_0 :B_9_0 :B_9_1 :B_11_0 :B_12_0 :B_13_0 :B_13_1"/>
    <junction id=":B_17_0" type="internal" x="243.30" y="-0.90" incLanes=":B_15_0 EB_0 EB_1" intLanes=":B_1_0 :B_1_1 :B_3_0 :B_4_0 :B_5_0 :B_5_1 :B_9_0 :B_9_1 :B_11_0"/>

    <connection from="AB" to="BBS" fromLane="0" toLane="0" via=":B_12_0" dir="r" state="M"/>
    <connection from="AB" to="BE" fromLane="0" toLane="0" via=":B_13_0" dir="s" state="M"/>
    <connection from="AB" to="BE" fromLane="1" toLane="1" via=":B_13_1" dir="s" state="M"/>
    <connection from="AB" to="BBN" fromLane="1" toLane="1" via=":B_15_0" dir="l" state="m"/>
    <connection from="ANA" to="AW" fromLane="0" toLane="0" via=":A_0_0" dir="r" state="m"/>
    <connection from="ANA" to="AAS" fromLane="0" toLane="0" via=":A_1_0" dir="s" state="m"/>
    <connection from="ANA" to="AAS" fromLane="1" toLane="1" via=":A_1_1" dir="s" state="m"/>
    <connection from="ANA" to="AB" fromLane="1" toLane="1" via=":A_3_0" dir="l" state="m"/>
    <connection from="ASA" to="AB" fromLane="0" toLane="0" via=":A_8_0" dir="r" state="m"/>
    <connection from="ASA" to="AAN" fromLane="0" toLane="0" via=":A_9_0" dir="s" state="m"/>
    <connection from="ASA" to="AAN" fromLane="1" toLane="1" via=":A_9_1" dir="s" state="m"/>
    <connection from="ASA" to="AW" fromLane="1" toLane="1" via=":A_11_0" dir="l" state="m"/>
    <connection from="BA" to="AAN" fromLane="0" toLane="0" via=":A_4_0" dir="r" state="M"/>
    <connection from="BA" to="AW" fromLane="0" toLane="0" via=":A_5_0" dir="s" state="M"/>
    <connection from="BA" to="AW" fromLane="1" toLane="1" via=":A_5_1" dir="s" state="M"/>
    <connection from="BA" to="AAS" fromLane="1" toLane="1" via=":A_7_0" dir="l" state="m"/>
    <connection from="BNB" to="BA" fromLane="0" toLane="0" via=":B_0_0" dir="r" state="m"/>
    <connection from="BNB" to="BBS" fromLane="0" toLane="0" via=":B_1_0" dir="s" state="m"/>
    <connection from="BNB" to="BBS" fromLane="1" toLane="1" via=":B_1_1" dir="s" state="m"/>
    <connection from="BNB" to="BE" fromLane="1" toLane="1" via=":B_3_0" dir="l" state="m"/>
    <connection from="BSB" to="BE" fromLane="0" toLane="0" via=":B_8_0" dir="r" state="m"/>
    <connection from="BSB" to="BBN" fromLane="0" toLane="0" via=":B_9_0" dir="s" state="m"/>
    <connection from="BSB" to="BBN" fromLane="1" toLane="1" via=":B_9_1" dir="s" state="m"/>
    <connection from="BSB" to="BA" fromLane="1" toLane="1" via=":B_11_0" dir="l" state="m"/>
    <connection from="EB" to="BBN" fromLane="0" toLane="0" via=":B_4_0" dir="r" state="M"/>
    <connection from="EB" to="BA" fromLane="0" toLane="0" via=":B_5_0" dir="s" state="M"/>
    <connection from="EB" to="BA" fromLane="1" toLane="1" via=":B_5_1" dir="s" state="M"/>
    <connection from="EB" to="BBS" fromLane="1" toLane="1" via=":B_7_0" dir="l" state="m"/>
    <connection from="WA" to="AAS" fromLane="0" toLane="0" via=":A_12_0" dir="r" state="M"/>
    <connection from="WA" to="AB" fromLane="0" toLane="0" via=":A_13_0" dir="s" state="M"/>
    <connection from="WA" to="AB" fromLane="1" toLane="1" via=":A_13_1" dir="s" state="M"/>
    <connection from="WA" to="AAN" fromLane="1" toLane="1" via=":A_15_0" dir="l" state="m"/>

    <connection from=":A_0" to="AW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_1" to="AAS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_1" to="AAS" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_3" to="AB" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A_4" to="AAN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_5" to="AW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_5" to="AW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_7" to="AAS" fromLane="0" toLane="1" via=":A_16_0" dir="l" state="m"/>
    <connection from=":A_16" to="AAS" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A_8" to="AB" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_9" to="AAN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_9" to="AAN" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_11" to="AW" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A_12" to="AAS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A_13" to="AB" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A_13" to="AB" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A_15" to="AAN" fromLane="0" toLane="1" via=":A_17_0" dir="l" state="m"/>
    <connection from=":A_17" to="AAN" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B_0" to="BA" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_1" to="BBS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_1" to="BBS" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_3" to="BE" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B_4" to="BBN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_5" to="BA" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_5" to="BA" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_7" to="BBS" fromLane="0" toLane="1" via=":B_16_0" dir="l" state="m"/>
    <connection from=":B_16" to="BBS" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B_8" to="BE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_9" to="BBN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_9" to="BBN" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_11" to="BA" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B_12" to="BBS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B_13" to="BE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_13" to="BE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_15" to="BBN" fromLane="0" toLane="1" via=":B_17_0" dir="l" state="m"/>
    <connection from=":B_17" to="BBN" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
