<?xml version="1.0" encoding="UTF-8"?>
<!-- The motorway's one vehicle type: a passenger car driving 15 % above the 100 km/h limit on
     average with a 10 % spread (about 100-130 km/h), SUMO's default driver imperfection
     (sigma 0.5), drawn from the run's fixed seed. -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <vType id="car" vClass="passenger" length="4.5" width="1.8" speedFactor="1.15" speedDev="0.1"/>
</additional>
