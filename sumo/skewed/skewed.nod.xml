<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight east-west road with two priority junctions 450 m apart: at A a road crosses it at
     45 degrees, at B one crosses at 75 degrees (350 m arms). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="W" x="-600.0" y="0.0" type="priority"/>
    <node id="A" x="-200.0" y="0.0" type="priority"/>
    <node id="B" x="250.0" y="0.0" type="priority"/>
    <node id="E" x="650.0" y="0.0" type="priority"/>
    <node id="AS" x="-447.49" y="-247.49" type="priority"/>
    <node id="AN" x="47.49" y="247.49" type="priority"/>
    <node id="BS" x="159.41" y="-338.07" type="priority"/>
    <node id="BN" x="340.59" y="338.07" type="priority"/>
</nodes>
