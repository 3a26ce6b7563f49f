<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-400.00,-350.00,404.45,350.00" origBoundary="-400.00,-350.00,404.45,350.00" projParameter="!"/>

        <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="13.89" length="27.13" width="3.00" shape="4.25,4.43 -0.29,2.80 -6.94,1.81 -14.68,1.15 -22.46,0.54"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="13.89" length="29.38" width="4.00" shape="4.25,4.43 -20.50,-11.40"/>
    </edge>
    <edge id=":B_2" function="internal">
        <lane id=":B_2_0" index="0" speed="4.01" length="6.36" width="3.75" shape="4.25,4.43 7.72,-0.91"/>
    </edge>
    <edge id=":B_3" function="internal">
        <lane id=":B_3_0" index="0" speed="13.89" length="29.39" width="3.00" shape="-18.32,-14.76 5.88,1.92"/>
    </edge>
    <junction id="A" type="dead_end" x="-400.00" y="-120.00" incLanes="BA_0 BA_1" intLanes="" shape="-400.00,-120.00 -400.12,-113.25 -400.00,-120.00"/>
</net>
