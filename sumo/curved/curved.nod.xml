<?xml version="1.0" encoding="UTF-8"?>
<!-- Nodes of the curved scenario: B is a four-arm priority junction where no two arms meet at
     a right angle; E is a bend joining two curved roads; A, C and D are road ends. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A" x="-400.00" y="-120.00" type="priority"/>
    <node id="B" x="0.00" y="0.00" type="priority"/>
    <node id="C" x="400.00" y="0.00" type="priority"/>
    <node id="D" x="-150.00" y="-350.00" type="priority"/>
    <node id="E" x="150.00" y="350.00" type="priority"/>
</nodes>
