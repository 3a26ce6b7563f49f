<?xml version="1.0" encoding="UTF-8"?>
<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.00">
        <vehicle id="v0" x="1.00" y="-1.60" angle="90.00" type="DEFAULT_VEHTYPE" speed="10.00" pos="5.10" lane="e_0" slope="0.00"/>
    </timestep>
    <timestep time="0.10">
        <vehicle id="v0" x="2.00" y="-1.60" angle="90.00" type="DEFAULT_VEHTYPE" speed="10.00" pos="6.10" lane="e_0" slope="0.00"/>
