<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3.5 m lane per direction. The east-west road has priority (priority 2 > 1): the
     northbound and southbound vehicles yield at the junction. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="WC" from="W" to="C" numLanes="1" width="3.5" speed="10.0" priority="2"/>
    <edge id="CE" from="C" to="E" numLanes="1" width="3.5" speed="10.0" priority="2"/>
    <edge id="EC" from="E" to="C" numLanes="1" width="3.5" speed="10.0" priority="2"/>
    <edge id="CW" from="C" to="W" numLanes="1" width="3.5" speed="10.0" priority="2"/>
    <edge id="SC" from="S" to="C" numLanes="1" width="3.5" speed="10.0" priority="1"/>
    <edge id="CN" from="C" to="N" numLanes="1" width="3.5" speed="10.0" priority="1"/>
    <edge id="NC" from="N" to="C" numLanes="1" width="3.5" speed="10.0" priority="1"/>
    <edge id="CS" from="C" to="S" numLanes="1" width="3.5" speed="10.0" priority="1"/>
</edges>
