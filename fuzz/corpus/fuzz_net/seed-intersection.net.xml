<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-400.00,-400.00,400.00,400.00" origBoundary="-400.00,-400.00,400.00,400.00" projParameter="!"/>

        <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-1.75,7.50 -2.11,4.98 -3.19,3.19 -4.98,2.11 -7.50,1.75"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="10.00" length="15.00" width="3.50" shape="-1.75,7.50 -1.75,-7.50"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="8.01" length="14.13" width="3.50" shape="-1.75,7.50 -0.92,4.22 1.24,1.24 4.22,-0.92 7.50,-1.75"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="7.50,1.75 4.98,2.11 3.19,3.19 2.11,4.98 1.75,7.50"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="10.00" length="15.00" width="3.50" shape="7.50,1.75 -7.50,1.75"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="8.01" length="4.50" width="3.50" shape="7.50,1.75 4.22,0.92 3.31,0.26"/>
    </edge>
    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="NC_0 EC_0 SC_0 WC_0" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_12_0 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_13_0" shape="-3.50,7.50 3.50,7.50 3.94,5.28 4.50,4.50 5.28,3.94 6.28,3.61 7.50,3.50 7.50,-3.50 5.28,-3.94 4.50,-4.50 3.94,-5.28 3.61,-6.28 3.50,-7.50 -3.50,-7.50 -3.94,-5.28 -4.50,-4.50 -5.28,-3.94 -6.28,-3.61 -7.50,-3.50 -7.50,3.50 -5.28,3.94 -4.50,4.50 -3.94,5.28 -3.61,6.28">
</net>
