<?xml version="1.0" encoding="UTF-8"?>
<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.00">
        <vehicle id="a" x="5.00" y="-1.60" angle="90.00" type="car" speed="10.00" pos="5.00" lane="e_0" slope="0.00"/>
    </timestep>
    <timestep time="0.10">
        <vehicle id="a" x="6.00" y="-1.60" angle="90.00" type="car" speed="10.00" pos="6.00" lane="e_0" slope="0.00"/>
    </timestep>
    <timestep time="0.05">
        <vehicle id="a" x="7.00" y="-1.60" angle="90.00" type="car" speed="10.00" pos="7.00" lane="e_0" slope="0.00"/>
    </timestep>
</fcd-export>
