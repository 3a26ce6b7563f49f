<?xml version="1.0" encoding="UTF-8"?>

<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
        <timestep time="30.00">
        <vehicle id="0" x="198.40" y="414.09" angle="180.00" type="car" speed="9.01" pos="175.51" lane="B3B2_1" slope="0.00"/>
    <timestep time="30.10">
        <vehicle id="0" x="198.40" y="413.23" angle="180.00" type="car" speed="8.56" pos="176.37" lane="B3B2_1" slope="0.00"/>
</fcd-export>
