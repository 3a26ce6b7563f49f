<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" someFutureAttribute="yes">
    <location netOffset="-5000.00,-2000.00" convBoundary="5000.00,2000.00,5100.00,2010.00" origBoundary="0.00,0.00,100.00,10.00" projParameter="!"/>
    <type id="highway" speed="30"/>
    <edge id=":j_0" function="internal">
        <lane id=":j_0_0" index="0" speed="10.00" length="5.00" shape="5050.00,2000.00,12.00 5055.00,2000.00,12.50"/>
    </edge>
    <edge id="e" from="a" to="j" priority="1" shape="5000.00,2000.00 5050.00,2000.00">
        <futureChild note="unknown element"><deeper/></futureChild>
        <lane id="e_0" index="0" speed="13.89" length="50.00" width="2.75" shape="5000.00,1998.60 5025.00,1998.60,11.00 5050.00,1998.60,12.00">
            <param key="origId" value="42"/>
        </lane>
        <lane id="e_1" index="1" speed="13.89" length="50.00" shape="5000.00,2001.60 5050.00,2001.60"/>
    </edge>
    <junction id="j" type="priority" x="5050.00" y="2000.00" incLanes="e_0 e_1" intLanes=":j_0_0" shape="5050.00,1997.00 5050.00,2003.00"/>
</net>
