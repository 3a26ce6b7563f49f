<?xml version="1.0" encoding="UTF-8"?>

<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
        <timestep time="10.00">
        <vehicle id="v00" x="-261.64" y="-93.19" angle="67.70" type="car" speed="13.80" pos="142.81" lane="AB_0" slope="0.00"/>
    <timestep time="10.10">
        <vehicle id="v00" x="-260.36" y="-92.66" angle="67.70" type="car" speed="13.81" pos="144.19" lane="AB_0" slope="0.00"/>
    <timestep time="10.20">
        <vehicle id="v00" x="-259.08" y="-92.14" angle="67.70" type="car" speed="13.88" pos="145.58" lane="AB_0" slope="0.00"/>
</fcd-export>
