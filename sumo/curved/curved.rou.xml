<?xml version="1.0" encoding="UTF-8"?>
<!-- Twelve vehicles over every arm of the curved network, departing 4 s apart. The driver
     model keeps SUMO's default imperfection (sigma 0.5), drawn from the run's fixed seed. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="16.0" speedFactor="1" speedDev="0"/>
    <vehicle id="v00" type="car" depart="0.0" departLane="best" departSpeed="max"><route edges="AB BC"/></vehicle>
    <vehicle id="v01" type="car" depart="4.0" departLane="best" departSpeed="max"><route edges="CB BA"/></vehicle>
    <vehicle id="v02" type="car" depart="8.0" departLane="best" departSpeed="max"><route edges="DB BE"/></vehicle>
    <vehicle id="v03" type="car" depart="12.0" departLane="best" departSpeed="max"><route edges="EB BD"/></vehicle>
    <vehicle id="v04" type="car" depart="16.0" departLane="best" departSpeed="max"><route edges="AB BE EC"/></vehicle>
    <vehicle id="v05" type="car" depart="20.0" departLane="best" departSpeed="max"><route edges="CE EB BA"/></vehicle>
    <vehicle id="v06" type="car" depart="24.0" departLane="best" departSpeed="max"><route edges="DB BC"/></vehicle>
    <vehicle id="v07" type="car" depart="28.0" departLane="best" departSpeed="max"><route edges="CB BD"/></vehicle>
    <vehicle id="v08" type="car" depart="32.0" departLane="best" departSpeed="max"><route edges="AB BD"/></vehicle>
    <vehicle id="v09" type="car" depart="36.0" departLane="best" departSpeed="max"><route edges="EC CB BA"/></vehicle>
    <vehicle id="v10" type="car" depart="40.0" departLane="best" departSpeed="max"><route edges="DB BA"/></vehicle>
    <vehicle id="v11" type="car" depart="44.0" departLane="best" departSpeed="max"><route edges="EB BC CE"/></vehicle>
</routes>
