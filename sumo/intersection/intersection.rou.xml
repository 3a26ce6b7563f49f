<?xml version="1.0" encoding="UTF-8"?>
<!-- Four vehicles, one on each approach lane, all going straight through the junction.
     Deterministic driving: no speed factor spread (speedDev 0), no driver imperfection (sigma 0). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" maxSpeed="10.0" accel="2.6" decel="4.5" sigma="0" speedFactor="1" speedDev="0"/>
    <vehicle id="east" type="car" depart="0.0" departPos="0" departSpeed="max" departLane="0">
        <route edges="WC CE"/>
    </vehicle>
    <vehicle id="west" type="car" depart="0.0" departPos="0" departSpeed="max" departLane="0">
        <route edges="EC CW"/>
    </vehicle>
    <vehicle id="north" type="car" depart="0.0" departPos="0" departSpeed="max" departLane="0">
        <route edges="SC CN"/>
    </vehicle>
    <vehicle id="south" type="car" depart="0.0" departPos="0" departSpeed="max" departLane="0">
        <route edges="NC CS"/>
    </vehicle>
</routes>
