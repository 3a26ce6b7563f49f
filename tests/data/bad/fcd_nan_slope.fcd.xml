<?xml version="1.0" encoding="UTF-8"?>
<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.00">
        <vehicle id="a" x="10.00" y="-1.60" angle="90.00" type="car" speed="10.00" pos="10.00" lane="e_0" slope="NaN"/>
    </timestep>
</fcd-export>
