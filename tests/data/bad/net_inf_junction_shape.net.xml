<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,10.00" origBoundary="0,0,100,10" projParameter="!"/>
    <edge id="e" from="a" to="b">
        <lane id="e_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
    <junction id="b" type="dead_end" x="100.00" y="0.00" incLanes="e_0" intLanes=""
              shape="100.00,0.00 inf,-3.20"/>
</net>
