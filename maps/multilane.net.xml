<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T22:45:35.271225+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="multilane.nod.xml"/>
        <edge-files value="multilane.edg.xml"/>
    </input>

    <output>
        <output-file value="multilane.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-550.00,-300.00,550.00,300.00" origBoundary="-550.00,-300.00,550.00,300.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.46" length="8.95" width="3.20" shape="-151.50,13.60 -151.84,11.15 -152.88,9.40 -154.59,8.35 -157.00,8.00"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="8.33" length="27.20" width="3.00" shape="-151.50,13.60 -151.50,-13.60"/>
    </edge>
    <edge id=":J1_2" function="internal">
        <lane id=":J1_2_0" index="0" speed="9.26" length="6.81" width="3.20" shape="-151.50,13.60 -150.97,6.95 -150.92,6.82"/>
    </edge>
    <edge id=":J1_16" function="internal">
        <lane id=":J1_16_0" index="0" speed="9.26" length="12.60" width="3.20" shape="-150.92,6.82 -149.38,2.20 -146.72,-0.65 -143.00,-1.60"/>
    </edge>
    <edge id=":J1_3" function="internal">
        <lane id=":J1_3_0" index="0" speed="6.48" length="8.95" width="3.00" shape="-143.00,8.00 -145.41,8.35 -147.12,9.40 -148.16,11.15 -148.50,13.60"/>
    </edge>
    <edge id=":J1_4" function="internal">
        <lane id=":J1_4_0" index="0" speed="13.89" length="14.00" width="3.20" shape="-143.00,8.00 -157.00,8.00"/>
        <lane id=":J1_4_1" index="1" speed="13.89" length="14.00" width="3.20" shape="-143.00,4.80 -157.00,4.80"/>
        <lane id=":J1_4_2" index="2" speed="13.89" length="14.00" width="3.20" shape="-143.00,1.60 -157.00,1.60"/>
    </edge>
    <edge id=":J1_7" function="internal">
        <lane id=":J1_7_0" index="0" speed="9.27" length="2.94" width="3.00" shape="-143.00,1.60 -145.85,0.87"/>
    </edge>
    <edge id=":J1_17" function="internal">
        <lane id=":J1_17_0" index="0" speed="9.27" length="16.47" width="3.00" shape="-145.85,0.87 -146.72,0.65 -149.38,-2.20 -150.97,-6.95 -151.50,-13.60"/>
    </edge>
    <edge id=":J1_8" function="internal">
        <lane id=":J1_8_0" index="0" speed="6.46" length="8.95" width="3.20" shape="-148.50,-13.60 -148.16,-11.15 -147.12,-9.40 -145.41,-8.35 -143.00,-8.00"/>
    </edge>
    <edge id=":J1_9" function="internal">
        <lane id=":J1_9_0" index="0" speed="8.33" length="27.20" width="3.00" shape="-148.50,-13.60 -148.50,13.60"/>
    </edge>
    <edge id=":J1_10" function="internal">
        <lane id=":J1_10_0" index="0" speed="9.26" length="6.81" width="3.20" shape="-148.50,-13.60 -149.03,-6.95 -149.08,-6.82"/>
    </edge>
    <edge id=":J1_18" function="internal">
        <lane id=":J1_18_0" index="0" speed="9.26" length="12.60" width="3.20" shape="-149.08,-6.82 -150.62,-2.20 -153.28,0.65 -157.00,1.60"/>
    </edge>
    <edge id=":J1_11" function="internal">
        <lane id=":J1_11_0" index="0" speed="6.48" length="8.95" width="3.00" shape="-157.00,-8.00 -154.59,-8.35 -152.88,-9.40 -151.84,-11.15 -151.50,-13.60"/>
    </edge>
    <edge id=":J1_12" function="internal">
        <lane id=":J1_12_0" index="0" speed="13.89" length="14.00" width="3.20" shape="-157.00,-8.00 -143.00,-8.00"/>
        <lane id=":J1_12_1" index="1" speed="13.89" length="14.00" width="3.20" shape="-157.00,-4.80 -143.00,-4.80"/>
        <lane id=":J1_12_2" index="2" speed="13.89" length="14.00" width="3.20" shape="-157.00,-1.60 -143.00,-1.60"/>
    </edge>
    <edge id=":J1_15" function="internal">
        <lane id=":J1_15_0" index="0" speed="9.27" length="2.94" width="3.00" shape="-157.00,-1.60 -154.15,-0.87"/>
    </edge>
    <edge id=":J1_19" function="internal">
        <lane id=":J1_19_0" index="0" speed="9.27" length="16.47" width="3.00" shape="-154.15,-0.87 -153.28,-0.65 -150.62,2.20 -149.03,6.95 -148.50,13.60"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" speed="6.46" length="8.95" width="3.20" shape="148.50,13.60 148.16,11.15 147.12,9.40 145.41,8.35 143.00,8.00"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" speed="8.33" length="27.20" width="3.00" shape="148.50,13.60 148.50,-13.60"/>
    </edge>
    <edge id=":J2_2" function="internal">
        <lane id=":J2_2_0" index="0" speed="9.26" length="6.81" width="3.20" shape="148.50,13.60 149.03,6.95 149.08,6.82"/>
    </edge>
    <edge id=":J2_16" function="internal">
        <lane id=":J2_16_0" index="0" speed="9.26" length="12.60" width="3.20" shape="149.08,6.82 150.62,2.20 153.28,-0.65 157.00,-1.60"/>
    </edge>
    <edge id=":J2_3" function="internal">
        <lane id=":J2_3_0" index="0" speed="6.48" length="8.95" width="3.00" shape="157.00,8.00 154.59,8.35 152.88,9.40 151.84,11.15 151.50,13.60"/>
    </edge>
    <edge id=":J2_4" function="internal">
        <lane id=":J2_4_0" index="0" speed="13.89" length="14.00" width="3.20" shape="157.00,8.00 143.00,8.00"/>
        <lane id=":J2_4_1" index="1" speed="13.89" length="14.00" width="3.20" shape="157.00,4.80 143.00,4.80"/>
        <lane id=":J2_4_2" index="2" speed="13.89" length="14.00" width="3.20" shape="157.00,1.60 143.00,1.60"/>
    </edge>
    <edge id=":J2_7" function="internal">
        <lane id=":J2_7_0" index="0" speed="9.27" length="2.94" width="3.00" shape="157.00,1.60 154.15,0.87"/>
    </edge>
    <edge id=":J2_17" function="internal">
        <lane id=":J2_17_0" index="0" speed="9.27" length="16.47" width="3.00" shape="154.15,0.87 153.28,0.65 150.62,-2.20 149.03,-6.95 148.50,-13.60"/>
    </edge>
    <edge id=":J2_8" function="internal">
        <lane id=":J2_8_0" index="0" speed="6.46" length="8.95" width="3.20" shape="151.50,-13.60 151.84,-11.15 152.88,-9.40 154.59,-8.35 157.00,-8.00"/>
    </edge>
    <edge id=":J2_9" function="internal">
        <lane id=":J2_9_0" index="0" speed="8.33" length="27.20" width="3.00" shape="151.50,-13.60 151.50,13.60"/>
    </edge>
    <edge id=":J2_10" function="internal">
        <lane id=":J2_10_0" index="0" speed="9.26" length="6.81" width="3.20" shape="151.50,-13.60 150.97,-6.95 150.92,-6.82"/>
    </edge>
    <edge id=":J2_18" function="internal">
        <lane id=":J2_18_0" index="0" speed="9.26" length="12.60" width="3.20" shape="150.92,-6.82 149.38,-2.20 146.72,0.65 143.00,1.60"/>
    </edge>
    <edge id=":J2_11" function="internal">
        <lane id=":J2_11_0" index="0" speed="6.48" length="8.95" width="3.00" shape="143.00,-8.00 145.41,-8.35 147.12,-9.40 148.16,-11.15 148.50,-13.60"/>
    </edge>
    <edge id=":J2_12" function="internal">
        <lane id=":J2_12_0" index="0" speed="13.89" length="14.00" width="3.20" shape="143.00,-8.00 157.00,-8.00"/>
        <lane id=":J2_12_1" index="1" speed="13.89" length="14.00" width="3.20" shape="143.00,-4.80 157.00,-4.80"/>
        <lane id=":J2_12_2" index="2" speed="13.89" length="14.00" width="3.20" shape="143.00,-1.60 157.00,-1.60"/>
    </edge>
    <edge id=":J2_15" function="internal">
        <lane id=":J2_15_0" index="0" speed="9.27" length="2.94" width="3.00" shape="143.00,-1.60 145.85,-0.87"/>
    </edge>
    <edge id=":J2_19" function="internal">
        <lane id=":J2_19_0" index="0" speed="9.27" length="16.47" width="3.00" shape="145.85,-0.87 146.72,-0.65 149.38,2.20 150.97,6.95 151.50,13.60"/>
    </edge>

    <edge id="EJ2" from="E" to="J2" priority="3">
        <lane id="EJ2_0" index="0" speed="13.89" length="393.00" width="3.20" shape="550.00,8.00 157.00,8.00"/>
        <lane id="EJ2_1" index="1" speed="13.89" length="393.00" width="3.20" shape="550.00,4.80 157.00,4.80"/>
        <lane id="EJ2_2" index="2" speed="13.89" length="393.00" width="3.20" shape="550.00,1.60 157.00,1.60"/>
    </edge>
    <edge id="J1J2" from="J1" to="J2" priority="3">
        <lane id="J1J2_0" index="0" speed="13.89" length="286.00" width="3.20" shape="-143.00,-8.00 143.00,-8.00"/>
        <lane id="J1J2_1" index="1" speed="13.89" length="286.00" width="3.20" shape="-143.00,-4.80 143.00,-4.80"/>
        <lane id="J1J2_2" index="2" speed="13.89" length="286.00" width="3.20" shape="-143.00,-1.60 143.00,-1.60"/>
    </edge>
    <edge id="J1N1" from="J1" to="N1" priority="1">
        <lane id="J1N1_0" index="0" speed="8.33" length="286.40" width="3.00" shape="-148.50,13.60 -148.50,300.00"/>
    </edge>
    <edge id="J1S1" from="J1" to="S1" priority="1">
        <lane id="J1S1_0" index="0" speed="8.33" length="286.40" width="3.00" shape="-151.50,-13.60 -151.50,-300.00"/>
    </edge>
    <edge id="J1W" from="J1" to="W" priority="3">
        <lane id="J1W_0" index="0" speed="13.89" length="393.00" width="3.20" shape="-157.00,8.00 -550.00,8.00"/>
        <lane id="J1W_1" index="1" speed="13.89" length="393.00" width="3.20" shape="-157.00,4.80 -550.00,4.80"/>
        <lane id="J1W_2" index="2" speed="13.89" length="393.00" width="3.20" shape="-157.00,1.60 -550.00,1.60"/>
    </edge>
    <edge id="J2E" from="J2" to="E" priority="3">
        <lane id="J2E_0" index="0" speed="13.89" length="393.00" width="3.20" shape="157.00,-8.00 550.00,-8.00"/>
        <lane id="J2E_1" index="1" speed="13.89" length="393.00" width="3.20" shape="157.00,-4.80 550.00,-4.80"/>
        <lane id="J2E_2" index="2" speed="13.89" length="393.00" width="3.20" shape="157.00,-1.60 550.00,-1.60"/>
    </edge>
    <edge id="J2J1" from="J2" to="J1" priority="3">
        <lane id="J2J1_0" index="0" speed="13.89" length="286.00" width="3.20" shape="143.00,8.00 -143.00,8.00"/>
        <lane id="J2J1_1" index="1" speed="13.89" length="286.00" width="3.20" shape="143.00,4.80 -143.00,4.80"/>
        <lane id="J2J1_2" index="2" speed="13.89" length="286.00" width="3.20" shape="143.00,1.60 -143.00,1.60"/>
    </edge>
    <edge id="J2N2" from="J2" to="N2" priority="1">
        <lane id="J2N2_0" index="0" speed="8.33" length="286.40" width="3.00" shape="151.50,13.60 151.50,300.00"/>
    </edge>
    <edge id="J2S2" from="J2" to="S2" priority="1">
        <lane id="J2S2_0" index="0" speed="8.33" length="286.40" width="3.00" shape="148.50,-13.60 148.50,-300.00"/>
    </edge>
    <edge id="N1J1" from="N1" to="J1" priority="1">
        <lane id="N1J1_0" index="0" speed="8.33" length="286.40" width="3.00" shape="-151.50,300.00 -151.50,13.60"/>
    </edge>
    <edge id="N2J2" from="N2" to="J2" priority="1">
        <lane id="N2J2_0" index="0" speed="8.33" length="286.40" width="3.00" shape="148.50,300.00 148.50,13.60"/>
    </edge>
    <edge id="S1J1" from="S1" to="J1" priority="1">
        <lane id="S1J1_0" index="0" speed="8.33" length="286.40" width="3.00" shape="-148.50,-300.00 -148.50,-13.60"/>
    </edge>
    <edge id="S2J2" from="S2" to="J2" priority="1">
        <lane id="S2J2_0" index="0" speed="8.33" length="286.40" width="3.00" shape="151.50,-300.00 151.50,-13.60"/>
    </edge>
    <edge id="WJ1" from="W" to="J1" priority="3">
        <lane id="WJ1_0" index="0" speed="13.89" length="393.00" width="3.20" shape="-550.00,-8.00 -157.00,-8.00"/>
        <lane id="WJ1_1" index="1" speed="13.89" length="393.00" width="3.20" shape="-550.00,-4.80 -157.00,-4.80"/>
        <lane id="WJ1_2" index="2" speed="13.89" length="393.00" width="3.20" shape="-550.00,-1.60 -157.00,-1.60"/>
    </edge>

    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGgrrrGGGGg"/>
        <phase duration="3"  state="rrryyyyyrrryyyyy"/>
        <phase duration="41" state="GGgrrrrrGGgrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGgrrrGGGGg"/>
        <phase duration="3"  state="rrryyyyyrrryyyyy"/>
        <phase duration="41" state="GGgrrrrrGGgrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="550.00" y="0.00" incLanes="J2E_0 J2E_1 J2E_2" intLanes="" shape="550.00,0.00 550.00,-9.60 550.00,0.00"/>
    <junction id="J1" type="traffic_light" x="-150.00" y="0.00" incLanes="N1J1_0 J2J1_0 J2J1_1 J2J1_2 S1J1_0 WJ1_0 WJ1_1 WJ1_2" intLanes=":J1_0_0 :J1_1_0 :J1_16_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_4_2 :J1_17_0 :J1_8_0 :J1_9_0 :J1_18_0 :J1_11_0 :J1_12_0 :J1_12_1 :J1_12_2 :J1_19_0" shape="-153.00,13.60 -147.00,13.60 -146.56,11.38 -146.00,10.60 -145.22,10.04 -144.22,9.71 -143.00,9.60 -143.00,-9.60 -145.22,-10.04 -146.00,-10.60 -146.56,-11.38 -146.89,-12.38 -147.00,-13.60 -153.00,-13.60 -153.44,-11.38 -154.00,-10.60 -154.78,-10.04 -155.78,-9.71 -157.00,-9.60 -157.00,9.60 -154.78,10.04 -154.00,10.60 -153.44,11.38 -153.11,12.38">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111100011110000" foes="1111110011110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="1"/>
        <request index="3"  response="0000000000000000" foes="1000001000000000" cont="0"/>
        <request index="4"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000010000000100" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111110000000100" foes="0111111000000110" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="1111000011111000" foes="1111000011111100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000000010000010" cont="0"/>
        <request index="12" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000010000000100" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000010001111100" foes="0000011001111110" cont="1"/>
    </junction>
    <junction id="J2" type="traffic_light" x="150.00" y="0.00" incLanes="N2J2_0 EJ2_0 EJ2_1 EJ2_2 S2J2_0 J1J2_0 J1J2_1 J1J2_2" intLanes=":J2_0_0 :J2_1_0 :J2_16_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_4_2 :J2_17_0 :J2_8_0 :J2_9_0 :J2_18_0 :J2_11_0 :J2_12_0 :J2_12_1 :J2_12_2 :J2_19_0" shape="147.00,13.60 153.00,13.60 153.44,11.38 154.00,10.60 154.78,10.04 155.78,9.71 157.00,9.60 157.00,-9.60 154.78,-10.04 154.00,-10.60 153.44,-11.38 153.11,-12.38 153.00,-13.60 147.00,-13.60 146.56,-11.38 146.00,-10.60 145.22,-10.04 144.22,-9.71 143.00,-9.60 143.00,9.60 145.22,10.04 146.00,10.60 146.56,11.38 146.89,12.38">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111100011110000" foes="1111110011110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="1"/>
        <request index="3"  response="0000000000000000" foes="1000001000000000" cont="0"/>
        <request index="4"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000000000000100" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000010000000100" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111110000000100" foes="0111111000000110" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="1111000011111000" foes="1111000011111100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000000010000010" cont="0"/>
        <request index="12" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000010000000000" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000010000000100" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000010001111100" foes="0000011001111110" cont="1"/>
    </junction>
    <junction id="N1" type="dead_end" x="-150.00" y="300.00" incLanes="J1N1_0" intLanes="" shape="-150.00,300.00 -147.00,300.00 -150.00,300.00"/>
    <junction id="N2" type="dead_end" x="150.00" y="300.00" incLanes="J2N2_0" intLanes="" shape="150.00,300.00 153.00,300.00 150.00,300.00"/>
    <junction id="S1" type="dead_end" x="-150.00" y="-300.00" incLanes="J1S1_0" intLanes="" shape="-150.00,-300.00 -153.00,-300.00 -150.00,-300.00"/>
    <junction id="S2" type="dead_end" x="150.00" y="-300.00" incLanes="J2S2_0" intLanes="" shape="150.00,-300.00 147.00,-300.00 150.00,-300.00"/>
    <junction id="W" type="dead_end" x="-550.00" y="0.00" incLanes="J1W_0 J1W_1 J1W_2" intLanes="" shape="-550.00,0.00 -550.00,9.60 -550.00,0.00"/>

    <junction id=":J1_16_0" type="internal" x="-150.92" y="6.82" incLanes=":J1_2_0 S1J1_0" intLanes=":J1_4_0 :J1_4_1 :J1_4_2 :J1_7_0 :J1_8_0 :J1_9_0 :J1_12_0 :J1_12_1 :J1_12_2 :J1_15_0"/>
    <junction id=":J1_17_0" type="internal" x="-145.85" y="0.87" incLanes=":J1_7_0 WJ1_0 WJ1_1 WJ1_2" intLanes=":J1_1_0 :J1_2_0 :J1_9_0 :J1_10_0 :J1_11_0 :J1_12_0 :J1_12_1 :J1_12_2"/>
    <junction id=":J1_18_0" type="internal" x="-149.08" y="-6.82" incLanes=":J1_10_0 N1J1_0" intLanes=":J1_0_0 :J1_1_0 :J1_4_0 :J1_4_1 :J1_4_2 :J1_7_0 :J1_12_0 :J1_12_1 :J1_12_2 :J1_15_0"/>
    <junction id=":J1_19_0" type="internal" x="-154.15" y="-0.87" incLanes=":J1_15_0 J2J1_0 J2J1_1 J2J1_2" intLanes=":J1_1_0 :J1_2_0 :J1_3_0 :J1_4_0 :J1_4_1 :J1_4_2 :J1_9_0 :J1_10_0"/>
    <junction id=":J2_16_0" type="internal" x="149.08" y="6.82" incLanes=":J2_2_0 S2J2_0" intLanes=":J2_4_0 :J2_4_1 :J2_4_2 :J2_7_0 :J2_8_0 :J2_9_0 :J2_12_0 :J2_12_1 :J2_12_2 :J2_15_0"/>
    <junction id=":J2_17_0" type="internal" x="154.15" y="0.87" incLanes=":J2_7_0 J1J2_0 J1J2_1 J1J2_2" intLanes=":J2_1_0 :J2_2_0 :J2_9_0 :J2_10_0 :J2_11_0 :J2_12_0 :J2_12_1 :J2_12_2"/>
    <junction id=":J2_18_0" type="internal" x="150.92" y="-6.82" incLanes=":J2_10_0 N2J2_0" intLanes=":J2_0_0 :J2_1_0 :J2_4_0 :J2_4_1 :J2_4_2 :J2_7_0 :J2_12_0 :J2_12_1 :J2_12_2 :J2_15_0"/>
    <junction id=":J2_19_0" type="internal" x="145.85" y="-0.87" incLanes=":J2_15_0 EJ2_0 EJ2_1 EJ2_2" intLanes=":J2_1_0 :J2_2_0 :J2_3_0 :J2_4_0 :J2_4_1 :J2_4_2 :J2_9_0 :J2_10_0"/>

    <connection from="EJ2" to="J2N2" fromLane="0" toLane="0" via=":J2_3_0" tl="J2" linkIndex="3" dir="r" state="O"/>
    <connection from="EJ2" to="J2J1" fromLane="0" toLane="0" via=":J2_4_0" tl="J2" linkIndex="4" dir="s" state="O"/>
    <connection from="EJ2" to="J2J1" fromLane="1" toLane="1" via=":J2_4_1" tl="J2" linkIndex="5" dir="s" state="O"/>
    <connection from="EJ2" to="J2J1" fromLane="2" toLane="2" via=":J2_4_2" tl="J2" linkIndex="6" dir="s" state="O"/>
    <connection from="EJ2" to="J2S2" fromLane="2" toLane="0" via=":J2_7_0" tl="J2" linkIndex="7" dir="l" state="o"/>
    <connection from="J1J2" to="J2S2" fromLane="0" toLane="0" via=":J2_11_0" tl="J2" linkIndex="11" dir="r" state="O"/>
    <connection from="J1J2" to="J2E" fromLane="0" toLane="0" via=":J2_12_0" tl="J2" linkIndex="12" dir="s" state="O"/>
    <connection from="J1J2" to="J2E" fromLane="1" toLane="1" via=":J2_12_1" tl="J2" linkIndex="13" dir="s" state="O"/>
    <connection from="J1J2" to="J2E" fromLane="2" toLane="2" via=":J2_12_2" tl="J2" linkIndex="14" dir="s" state="O"/>
    <connection from="J1J2" to="J2N2" fromLane="2" toLane="0" via=":J2_15_0" tl="J2" linkIndex="15" dir="l" state="o"/>
    <connection from="J2J1" to="J1N1" fromLane="0" toLane="0" via=":J1_3_0" tl="J1" linkIndex="3" dir="r" state="O"/>
    <connection from="J2J1" to="J1W" fromLane="0" toLane="0" via=":J1_4_0" tl="J1" linkIndex="4" dir="s" state="O"/>
    <connection from="J2J1" to="J1W" fromLane="1" toLane="1" via=":J1_4_1" tl="J1" linkIndex="5" dir="s" state="O"/>
    <connection from="J2J1" to="J1W" fromLane="2" toLane="2" via=":J1_4_2" tl="J1" linkIndex="6" dir="s" state="O"/>
    <connection from="J2J1" to="J1S1" fromLane="2" toLane="0" via=":J1_7_0" tl="J1" linkIndex="7" dir="l" state="o"/>
    <connection from="N1J1" to="J1W" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="r" state="o"/>
    <connection from="N1J1" to="J1S1" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="o"/>
    <connection from="N1J1" to="J1J2" fromLane="0" toLane="2" via=":J1_2_0" tl="J1" linkIndex="2" dir="l" state="o"/>
    <connection from="N2J2" to="J2J1" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="r" state="o"/>
    <connection from="N2J2" to="J2S2" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="o"/>
    <connection from="N2J2" to="J2E" fromLane="0" toLane="2" via=":J2_2_0" tl="J2" linkIndex="2" dir="l" state="o"/>
    <connection from="S1J1" to="J1J2" fromLane="0" toLane="0" via=":J1_8_0" tl="J1" linkIndex="8" dir="r" state="o"/>
    <connection from="S1J1" to="J1N1" fromLane="0" toLane="0" via=":J1_9_0" tl="J1" linkIndex="9" dir="s" state="o"/>
    <connection from="S1J1" to="J1W" fromLane="0" toLane="2" via=":J1_10_0" tl="J1" linkIndex="10" dir="l" state="o"/>
    <connection from="S2J2" to="J2E" fromLane="0" toLane="0" via=":J2_8_0" tl="J2" linkIndex="8" dir="r" state="o"/>
    <connection from="S2J2" to="J2N2" fromLane="0" toLane="0" via=":J2_9_0" tl="J2" linkIndex="9" dir="s" state="o"/>
    <connection from="S2J2" to="J2J1" fromLane="0" toLane="2" via=":J2_10_0" tl="J2" linkIndex="10" dir="l" state="o"/>
    <connection from="WJ1" to="J1S1" fromLane="0" toLane="0" via=":J1_11_0" tl="J1" linkIndex="11" dir="r" state="O"/>
    <connection from="WJ1" to="J1J2" fromLane="0" toLane="0" via=":J1_12_0" tl="J1" linkIndex="12" dir="s" state="O"/>
    <connection from="WJ1" to="J1J2" fromLane="1" toLane="1" via=":J1_12_1" tl="J1" linkIndex="13" dir="s" state="O"/>
    <connection from="WJ1" to="J1J2" fromLane="2" toLane="2" via=":J1_12_2" tl="J1" linkIndex="14" dir="s" state="O"/>
    <connection from="WJ1" to="J1N1" fromLane="2" toLane="0" via=":J1_15_0" tl="J1" linkIndex="15" dir="l" state="o"/>

    <connection from=":J1_0" to="J1W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_1" to="J1S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_2" to="J1J2" fromLane="0" toLane="2" via=":J1_16_0" dir="l" state="m"/>
    <connection from=":J1_16" to="J1J2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_3" to="J1N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_4" to="J1W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_4" to="J1W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_4" to="J1W" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J1_7" to="J1S1" fromLane="0" toLane="0" via=":J1_17_0" dir="l" state="m"/>
    <connection from=":J1_17" to="J1S1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J1_8" to="J1J2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_9" to="J1N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_10" to="J1W" fromLane="0" toLane="2" via=":J1_18_0" dir="l" state="m"/>
    <connection from=":J1_18" to="J1W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J1_11" to="J1S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J1_12" to="J1J2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_12" to="J1J2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J1_12" to="J1J2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J1_15" to="J1N1" fromLane="0" toLane="0" via=":J1_19_0" dir="l" state="m"/>
    <connection from=":J1_19" to="J1N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_0" to="J2J1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_1" to="J2S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_2" to="J2E" fromLane="0" toLane="2" via=":J2_16_0" dir="l" state="m"/>
    <connection from=":J2_16" to="J2E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J2_3" to="J2N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_4" to="J2J1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_4" to="J2J1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_4" to="J2J1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J2_7" to="J2S2" fromLane="0" toLane="0" via=":J2_17_0" dir="l" state="m"/>
    <connection from=":J2_17" to="J2S2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J2_8" to="J2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_9" to="J2N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_10" to="J2J1" fromLane="0" toLane="2" via=":J2_18_0" dir="l" state="m"/>
    <connection from=":J2_18" to="J2J1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J2_11" to="J2S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J2_12" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_12" to="J2E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J2_12" to="J2E" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J2_15" to="J2N2" fromLane="0" toLane="0" via=":J2_19_0" dir="l" state="m"/>
    <connection from=":J2_19" to="J2N2" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
