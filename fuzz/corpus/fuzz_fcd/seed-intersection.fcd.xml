<?xml version="1.0" encoding="UTF-8"?>

<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
        <timestep time="0.00">
        <vehicle id="east" x="-400.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="0.00" lane="WC_0" slope="0.00"/>
    <timestep time="0.10">
        <vehicle id="east" x="-399.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="1.00" lane="WC_0" slope="0.00"/>
    <timestep time="0.20">
        <vehicle id="east" x="-398.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="2.00" lane="WC_0" slope="0.00"/>
    <timestep time="0.30">
        <vehicle id="east" x="-397.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="3.00" lane="WC_0" slope="0.00"/>
</fcd-export>
