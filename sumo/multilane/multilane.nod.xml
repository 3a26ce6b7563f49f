<?xml version="1.0" encoding="UTF-8"?>
<!-- An arterial with two signalised junctions 300 m apart (J1, J2), side streets north and south. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="W" x="-550.0" y="0.0" type="priority"/>
    <node id="J1" x="-150.0" y="0.0" type="traffic_light"/>
    <node id="J2" x="150.0" y="0.0" type="traffic_light"/>
    <node id="E" x="550.0" y="0.0" type="priority"/>
    <node id="N1" x="-150.0" y="300.0" type="priority"/>
    <node id="S1" x="-150.0" y="-300.0" type="priority"/>
    <node id="N2" x="150.0" y="300.0" type="priority"/>
    <node id="S2" x="150.0" y="-300.0" type="priority"/>
</nodes>
