<?xml version="1.0" encoding="UTF-8"?>
<!-- Two 3.5 m lanes per direction everywhere, 50 km/h; the east-west road has priority. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="WA" from="W" to="A" numLanes="2" width="3.5" speed="13.89" priority="2"/>
    <edge id="AB" from="A" to="B" numLanes="2" width="3.5" speed="13.89" priority="2"/>
    <edge id="BE" from="B" to="E" numLanes="2" width="3.5" speed="13.89" priority="2"/>
    <edge id="EB" from="E" to="B" numLanes="2" width="3.5" speed="13.89" priority="2"/>
    <edge id="BA" from="B" to="A" numLanes="2" width="3.5" speed="13.89" priority="2"/>
    <edge id="AW" from="A" to="W" numLanes="2" width="3.5" speed="13.89" priority="2"/>
    <edge id="ASA" from="AS" to="A" numLanes="2" width="3.5" speed="13.89" priority="1"/>
    <edge id="AAN" from="A" to="AN" numLanes="2" width="3.5" speed="13.89" priority="1"/>
    <edge id="ANA" from="AN" to="A" numLanes="2" width="3.5" speed="13.89" priority="1"/>
    <edge id="AAS" from="A" to="AS" numLanes="2" width="3.5" speed="13.89" priority="1"/>
    <edge id="BSB" from="BS" to="B" numLanes="2" width="3.5" speed="13.89" priority="1"/>
    <edge id="BBN" from="B" to="BN" numLanes="2" width="3.5" speed="13.89" priority="1"/>
    <edge id="BNB" from="BN" to="B" numLanes="2" width="3.5" speed="13.89" priority="1"/>
    <edge id="BBS" from="B" to="BS" numLanes="2" width="3.5" speed="13.89" priority="1"/>
</edges>
