<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 12:37:53.105673 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/tmp/.tmpwDf5DA/grid.net.xml"/>
    <output-trip-file value="/tmp/.tmpwDf5DA/trips.xml"/>
    <seed value="5"/>
    <end value="60.0"/>
    <period value="2.0"/>
</configuration>
-->

<!-- generated on 2026-12-13T12:37:53.057574+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/tmp/.tmpwDf5DA/grid.net.xml"/>
        <route-files value="/tmp/.tmpwDf5DA/trips.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="0" depart="0.00">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1" depart="2.00">
        <route edges="C1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="2" depart="4.00">
        <route edges="C0B0 B0B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="3" depart="6.00">
        <route edges="A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="4" depart="8.00">
        <route edges="C2B2 B2B1"/>
    </vehicle>
    <vehicle id="5" depart="10.00">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="6" depart="12.00">
        <route edges="B1B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="7" depart="14.00">
        <route edges="B1C1"/>
    </vehicle>
    <vehicle id="8" depart="16.00">
        <route edges="A0A1 A1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="9" depart="18.00">
        <route edges="A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="10" depart="20.00">
        <route edges="C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="11" depart="22.00">
        <route edges="C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="12" depart="24.00">
        <route edges="B2A2 A2A1 A1A2"/>
    </vehicle>
    <vehicle id="13" depart="26.00">
        <route edges="A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="14" depart="28.00">
        <route edges="A2A1"/>
    </vehicle>
    <vehicle id="15" depart="30.00">
        <route edges="C2C1 C1C0"/>
    </vehicle>
    <vehicle id="16" depart="32.00">
        <route edges="A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="17" depart="34.00">
        <route edges="B1B2 B2C2"/>
    </vehicle>
    <vehicle id="18" depart="36.00">
        <route edges="A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="19" depart="38.00">
        <route edges="B2C2 C2C1"/>
    </vehicle>
    <vehicle id="20" depart="40.00">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="21" depart="42.00">
        <route edges="B0B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="22" depart="44.00">
        <route edges="A1A2 A2B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="23" depart="46.00">
        <route edges="B0A0 A0A1 A1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="24" depart="48.00">
        <route edges="A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="25" depart="50.00">
        <route edges="B0B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="26" depart="52.00">
        <route edges="C1B1 B1B0"/>
    </vehicle>
    <vehicle id="27" depart="54.00">
        <route edges="B0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="28" depart="56.00">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="29" depart="58.00">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
</routes>
