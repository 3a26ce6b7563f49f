<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,0.00" origBoundary="0.00,0.00,100.00,0.00" projParameter="!"/>
    <edge id="e" from="a" to="b" priority="1">
        <lane id="e_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="f" from="b" to="c" priority="1">
        <lane id="f_0" index="0" speed="13.89" length="100.00" shape="100.00,-1.60 200.00,-1.60"/>
