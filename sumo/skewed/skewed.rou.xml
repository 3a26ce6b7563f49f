<?xml version="1.0" encoding="UTF-8"?>
<!-- Through traffic on the main road in both directions and on both crossing roads, and some
     turning at each junction. Passenger cars with SUMO's default driver imperfection (sigma 0.5)
     and a 10 % speed factor spread; random choices come from the run's fixed seed. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedFactor="1" speedDev="0.1"/>
    <flow id="eb" type="car" begin="0" end="100" period="15" departLane="random" departSpeed="max" departPos="base" from="WA" to="BE"/>
    <flow id="a_ne" type="car" begin="1" end="100" period="20" departLane="random" departSpeed="max" departPos="base" from="ASA" to="AAN"/>
    <flow id="b_n" type="car" begin="2" end="100" period="20" departLane="random" departSpeed="max" departPos="base" from="BSB" to="BBN"/>
    <flow id="wb" type="car" begin="3" end="100" period="15" departLane="random" departSpeed="max" departPos="base" from="EB" to="AW"/>
    <flow id="turn_a" type="car" begin="4" end="100" period="25" departLane="0" departSpeed="max" departPos="base" from="ASA" to="BE"/>
    <flow id="a_sw" type="car" begin="6" end="100" period="20" departLane="random" departSpeed="max" departPos="base" from="ANA" to="AAS"/>
    <flow id="turn_b" type="car" begin="7" end="100" period="25" departLane="1" departSpeed="max" departPos="base" from="EB" to="BBS"/>
    <flow id="b_s" type="car" begin="9" end="100" period="20" departLane="random" departSpeed="max" departPos="base" from="BNB" to="BBS"/>
</routes>
