<?xml version="1.0" encoding="UTF-8"?>
<!-- Arterial traffic in both directions plus turning traffic from and into the side streets.
     Drivers with SUMO's default imperfection (sigma 0.5) and a 10 % speed factor spread, so
     they queue at the red lights, change lanes to overtake or to reach a turning lane, and
     start again: stop-and-go. Random choices come from the run's fixed seed. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedFactor="1" speedDev="0.1" lcSpeedGain="2.0"/>
    <flow id="eb" type="car" begin="0" end="90" period="9" departLane="random" departSpeed="max" departPos="base" from="WJ1" to="J2E"/>
    <flow id="wb" type="car" begin="2" end="90" period="9" departLane="random" departSpeed="max" departPos="base" from="EJ2" to="J1W"/>
    <flow id="ebl" type="car" begin="5" end="90" period="30" departLane="0" departSpeed="max" departPos="base" from="WJ1" to="J2N2"/>
    <flow id="wbr" type="car" begin="8" end="90" period="30" departLane="2" departSpeed="max" departPos="base" from="EJ2" to="J1N1"/>
    <flow id="sn" type="car" begin="10" end="90" period="35" departLane="0" departSpeed="max" departPos="base" from="S1J1" to="J2E"/>
    <flow id="ns" type="car" begin="14" end="90" period="35" departLane="0" departSpeed="max" departPos="base" from="N2J2" to="J1W"/>
</routes>
