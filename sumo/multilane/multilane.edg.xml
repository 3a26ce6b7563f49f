<?xml version="1.0" encoding="UTF-8"?>
<!-- The arterial: three 3.2 m lanes per direction at 50 km/h. Side streets: one 3.0 m lane per
     direction at 30 km/h. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="WJ1" from="W" to="J1" numLanes="3" width="3.2" speed="13.89" priority="3"/>
    <edge id="J1J2" from="J1" to="J2" numLanes="3" width="3.2" speed="13.89" priority="3"/>
    <edge id="J2E" from="J2" to="E" numLanes="3" width="3.2" speed="13.89" priority="3"/>
    <edge id="EJ2" from="E" to="J2" numLanes="3" width="3.2" speed="13.89" priority="3"/>
    <edge id="J2J1" from="J2" to="J1" numLanes="3" width="3.2" speed="13.89" priority="3"/>
    <edge id="J1W" from="J1" to="W" numLanes="3" width="3.2" speed="13.89" priority="3"/>
    <edge id="N1J1" from="N1" to="J1" numLanes="1" width="3.0" speed="8.33" priority="1"/>
    <edge id="J1N1" from="J1" to="N1" numLanes="1" width="3.0" speed="8.33" priority="1"/>
    <edge id="S1J1" from="S1" to="J1" numLanes="1" width="3.0" speed="8.33" priority="1"/>
    <edge id="J1S1" from="J1" to="S1" numLanes="1" width="3.0" speed="8.33" priority="1"/>
    <edge id="N2J2" from="N2" to="J2" numLanes="1" width="3.0" speed="8.33" priority="1"/>
    <edge id="J2N2" from="J2" to="N2" numLanes="1" width="3.0" speed="8.33" priority="1"/>
    <edge id="S2J2" from="S2" to="J2" numLanes="1" width="3.0" speed="8.33" priority="1"/>
    <edge id="J2S2" from="J2" to="S2" numLanes="1" width="3.0" speed="8.33" priority="1"/>
</edges>
