<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T12:30:34.140921+00:00 by Eclipse SUMO sumo 1.28.0
<sumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">

    <input>
        <net-file value="intersection.net.xml"/>
        <route-files value="intersection.rou.xml"/>
    </input>

    <output>
        <fcd-output value="intersection.fcd.xml"/>
    </output>

    <time>
        <begin value="0"/>
        <end value="70"/>
        <step-length value="0.1"/>
    </time>

    <processing>
        <lanechange.duration value="3"/>
    </processing>

    <report>
        <no-step-log value="true"/>
    </report>

    <random_number>
        <seed value="42"/>
    </random_number>

</sumoConfiguration>
-->

<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/fcd_file.xsd">
    <timestep time="0.00">
        <vehicle id="east" x="-400.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="0.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-400.00" angle="0.00" type="car" speed="10.00" pos="0.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="400.00" angle="180.00" type="car" speed="10.00" pos="0.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="400.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="0.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.10">
        <vehicle id="east" x="-399.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="1.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-399.00" angle="0.00" type="car" speed="10.00" pos="1.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="399.00" angle="180.00" type="car" speed="10.00" pos="1.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="399.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="1.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.20">
        <vehicle id="east" x="-398.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="2.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-398.00" angle="0.00" type="car" speed="10.00" pos="2.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="398.00" angle="180.00" type="car" speed="10.00" pos="2.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="398.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="2.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.30">
        <vehicle id="east" x="-397.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="3.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-397.00" angle="0.00" type="car" speed="10.00" pos="3.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="397.00" angle="180.00" type="car" speed="10.00" pos="3.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="397.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="3.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.40">
        <vehicle id="east" x="-396.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="4.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-396.00" angle="0.00" type="car" speed="10.00" pos="4.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="396.00" angle="180.00" type="car" speed="10.00" pos="4.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="396.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="4.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.50">
        <vehicle id="east" x="-395.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="5.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-395.00" angle="0.00" type="car" speed="10.00" pos="5.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="395.00" angle="180.00" type="car" speed="10.00" pos="5.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="395.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="5.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.60">
        <vehicle id="east" x="-394.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="6.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-394.00" angle="0.00" type="car" speed="10.00" pos="6.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="394.00" angle="180.00" type="car" speed="10.00" pos="6.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="394.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="6.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.70">
        <vehicle id="east" x="-393.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="7.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-393.00" angle="0.00" type="car" speed="10.00" pos="7.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="393.00" angle="180.00" type="car" speed="10.00" pos="7.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="393.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="7.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.80">
        <vehicle id="east" x="-392.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="8.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-392.00" angle="0.00" type="car" speed="10.00" pos="8.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="392.00" angle="180.00" type="car" speed="10.00" pos="8.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="392.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="8.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="0.90">
        <vehicle id="east" x="-391.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="9.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-391.00" angle="0.00" type="car" speed="10.00" pos="9.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="391.00" angle="180.00" type="car" speed="10.00" pos="9.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="391.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="9.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.00">
        <vehicle id="east" x="-390.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="10.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-390.00" angle="0.00" type="car" speed="10.00" pos="10.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="390.00" angle="180.00" type="car" speed="10.00" pos="10.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="390.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="10.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.10">
        <vehicle id="east" x="-389.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="11.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-389.00" angle="0.00" type="car" speed="10.00" pos="11.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="389.00" angle="180.00" type="car" speed="10.00" pos="11.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="389.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="11.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.20">
        <vehicle id="east" x="-388.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="12.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-388.00" angle="0.00" type="car" speed="10.00" pos="12.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="388.00" angle="180.00" type="car" speed="10.00" pos="12.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="388.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="12.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.30">
        <vehicle id="east" x="-387.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="13.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-387.00" angle="0.00" type="car" speed="10.00" pos="13.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="387.00" angle="180.00" type="car" speed="10.00" pos="13.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="387.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="13.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.40">
        <vehicle id="east" x="-386.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="14.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-386.00" angle="0.00" type="car" speed="10.00" pos="14.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="386.00" angle="180.00" type="car" speed="10.00" pos="14.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="386.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="14.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.50">
        <vehicle id="east" x="-385.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="15.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-385.00" angle="0.00" type="car" speed="10.00" pos="15.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="385.00" angle="180.00" type="car" speed="10.00" pos="15.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="385.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="15.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.60">
        <vehicle id="east" x="-384.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="16.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-384.00" angle="0.00" type="car" speed="10.00" pos="16.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="384.00" angle="180.00" type="car" speed="10.00" pos="16.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="384.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="16.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.70">
        <vehicle id="east" x="-383.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="17.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-383.00" angle="0.00" type="car" speed="10.00" pos="17.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="383.00" angle="180.00" type="car" speed="10.00" pos="17.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="383.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="17.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.80">
        <vehicle id="east" x="-382.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="18.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-382.00" angle="0.00" type="car" speed="10.00" pos="18.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="382.00" angle="180.00" type="car" speed="10.00" pos="18.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="382.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="18.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="1.90">
        <vehicle id="east" x="-381.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="19.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-381.00" angle="0.00" type="car" speed="10.00" pos="19.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="381.00" angle="180.00" type="car" speed="10.00" pos="19.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="381.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="19.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.00">
        <vehicle id="east" x="-380.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="20.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-380.00" angle="0.00" type="car" speed="10.00" pos="20.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="380.00" angle="180.00" type="car" speed="10.00" pos="20.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="380.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="20.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.10">
        <vehicle id="east" x="-379.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="21.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-379.00" angle="0.00" type="car" speed="10.00" pos="21.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="379.00" angle="180.00" type="car" speed="10.00" pos="21.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="379.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="21.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.20">
        <vehicle id="east" x="-378.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="22.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-378.00" angle="0.00" type="car" speed="10.00" pos="22.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="378.00" angle="180.00" type="car" speed="10.00" pos="22.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="378.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="22.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.30">
        <vehicle id="east" x="-377.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="23.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-377.00" angle="0.00" type="car" speed="10.00" pos="23.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="377.00" angle="180.00" type="car" speed="10.00" pos="23.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="377.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="23.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.40">
        <vehicle id="east" x="-376.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="24.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-376.00" angle="0.00" type="car" speed="10.00" pos="24.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="376.00" angle="180.00" type="car" speed="10.00" pos="24.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="376.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="24.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.50">
        <vehicle id="east" x="-375.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="25.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-375.00" angle="0.00" type="car" speed="10.00" pos="25.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="375.00" angle="180.00" type="car" speed="10.00" pos="25.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="375.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="25.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.60">
        <vehicle id="east" x="-374.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="26.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-374.00" angle="0.00" type="car" speed="10.00" pos="26.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="374.00" angle="180.00" type="car" speed="10.00" pos="26.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="374.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="26.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.70">
        <vehicle id="east" x="-373.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="27.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-373.00" angle="0.00" type="car" speed="10.00" pos="27.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="373.00" angle="180.00" type="car" speed="10.00" pos="27.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="373.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="27.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.80">
        <vehicle id="east" x="-372.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="28.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-372.00" angle="0.00" type="car" speed="10.00" pos="28.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="372.00" angle="180.00" type="car" speed="10.00" pos="28.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="372.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="28.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="2.90">
        <vehicle id="east" x="-371.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="29.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-371.00" angle="0.00" type="car" speed="10.00" pos="29.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="371.00" angle="180.00" type="car" speed="10.00" pos="29.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="371.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="29.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.00">
        <vehicle id="east" x="-370.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="30.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-370.00" angle="0.00" type="car" speed="10.00" pos="30.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="370.00" angle="180.00" type="car" speed="10.00" pos="30.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="370.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="30.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.10">
        <vehicle id="east" x="-369.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="31.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-369.00" angle="0.00" type="car" speed="10.00" pos="31.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="369.00" angle="180.00" type="car" speed="10.00" pos="31.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="369.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="31.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.20">
        <vehicle id="east" x="-368.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="32.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-368.00" angle="0.00" type="car" speed="10.00" pos="32.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="368.00" angle="180.00" type="car" speed="10.00" pos="32.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="368.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="32.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.30">
        <vehicle id="east" x="-367.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="33.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-367.00" angle="0.00" type="car" speed="10.00" pos="33.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="367.00" angle="180.00" type="car" speed="10.00" pos="33.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="367.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="33.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.40">
        <vehicle id="east" x="-366.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="34.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-366.00" angle="0.00" type="car" speed="10.00" pos="34.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="366.00" angle="180.00" type="car" speed="10.00" pos="34.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="366.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="34.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.50">
        <vehicle id="east" x="-365.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="35.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-365.00" angle="0.00" type="car" speed="10.00" pos="35.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="365.00" angle="180.00" type="car" speed="10.00" pos="35.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="365.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="35.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.60">
        <vehicle id="east" x="-364.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="36.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-364.00" angle="0.00" type="car" speed="10.00" pos="36.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="364.00" angle="180.00" type="car" speed="10.00" pos="36.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="364.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="36.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.70">
        <vehicle id="east" x="-363.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="37.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-363.00" angle="0.00" type="car" speed="10.00" pos="37.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="363.00" angle="180.00" type="car" speed="10.00" pos="37.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="363.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="37.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.80">
        <vehicle id="east" x="-362.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="38.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-362.00" angle="0.00" type="car" speed="10.00" pos="38.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="362.00" angle="180.00" type="car" speed="10.00" pos="38.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="362.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="38.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="3.90">
        <vehicle id="east" x="-361.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="39.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-361.00" angle="0.00" type="car" speed="10.00" pos="39.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="361.00" angle="180.00" type="car" speed="10.00" pos="39.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="361.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="39.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.00">
        <vehicle id="east" x="-360.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="40.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-360.00" angle="0.00" type="car" speed="10.00" pos="40.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="360.00" angle="180.00" type="car" speed="10.00" pos="40.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="360.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="40.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.10">
        <vehicle id="east" x="-359.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="41.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-359.00" angle="0.00" type="car" speed="10.00" pos="41.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="359.00" angle="180.00" type="car" speed="10.00" pos="41.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="359.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="41.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.20">
        <vehicle id="east" x="-358.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="42.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-358.00" angle="0.00" type="car" speed="10.00" pos="42.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="358.00" angle="180.00" type="car" speed="10.00" pos="42.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="358.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="42.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.30">
        <vehicle id="east" x="-357.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="43.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-357.00" angle="0.00" type="car" speed="10.00" pos="43.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="357.00" angle="180.00" type="car" speed="10.00" pos="43.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="357.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="43.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.40">
        <vehicle id="east" x="-356.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="44.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-356.00" angle="0.00" type="car" speed="10.00" pos="44.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="356.00" angle="180.00" type="car" speed="10.00" pos="44.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="356.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="44.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.50">
        <vehicle id="east" x="-355.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="45.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-355.00" angle="0.00" type="car" speed="10.00" pos="45.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="355.00" angle="180.00" type="car" speed="10.00" pos="45.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="355.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="45.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.60">
        <vehicle id="east" x="-354.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="46.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-354.00" angle="0.00" type="car" speed="10.00" pos="46.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="354.00" angle="180.00" type="car" speed="10.00" pos="46.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="354.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="46.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.70">
        <vehicle id="east" x="-353.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="47.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-353.00" angle="0.00" type="car" speed="10.00" pos="47.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="353.00" angle="180.00" type="car" speed="10.00" pos="47.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="353.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="47.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.80">
        <vehicle id="east" x="-352.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="48.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-352.00" angle="0.00" type="car" speed="10.00" pos="48.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="352.00" angle="180.00" type="car" speed="10.00" pos="48.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="352.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="48.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="4.90">
        <vehicle id="east" x="-351.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="49.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-351.00" angle="0.00" type="car" speed="10.00" pos="49.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="351.00" angle="180.00" type="car" speed="10.00" pos="49.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="351.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="49.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.00">
        <vehicle id="east" x="-350.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="50.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-350.00" angle="0.00" type="car" speed="10.00" pos="50.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="350.00" angle="180.00" type="car" speed="10.00" pos="50.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="350.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="50.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.10">
        <vehicle id="east" x="-349.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="51.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-349.00" angle="0.00" type="car" speed="10.00" pos="51.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="349.00" angle="180.00" type="car" speed="10.00" pos="51.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="349.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="51.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.20">
        <vehicle id="east" x="-348.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="52.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-348.00" angle="0.00" type="car" speed="10.00" pos="52.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="348.00" angle="180.00" type="car" speed="10.00" pos="52.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="348.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="52.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.30">
        <vehicle id="east" x="-347.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="53.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-347.00" angle="0.00" type="car" speed="10.00" pos="53.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="347.00" angle="180.00" type="car" speed="10.00" pos="53.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="347.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="53.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.40">
        <vehicle id="east" x="-346.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="54.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-346.00" angle="0.00" type="car" speed="10.00" pos="54.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="346.00" angle="180.00" type="car" speed="10.00" pos="54.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="346.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="54.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.50">
        <vehicle id="east" x="-345.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="55.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-345.00" angle="0.00" type="car" speed="10.00" pos="55.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="345.00" angle="180.00" type="car" speed="10.00" pos="55.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="345.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="55.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.60">
        <vehicle id="east" x="-344.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="56.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-344.00" angle="0.00" type="car" speed="10.00" pos="56.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="344.00" angle="180.00" type="car" speed="10.00" pos="56.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="344.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="56.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.70">
        <vehicle id="east" x="-343.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="57.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-343.00" angle="0.00" type="car" speed="10.00" pos="57.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="343.00" angle="180.00" type="car" speed="10.00" pos="57.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="343.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="57.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.80">
        <vehicle id="east" x="-342.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="58.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-342.00" angle="0.00" type="car" speed="10.00" pos="58.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="342.00" angle="180.00" type="car" speed="10.00" pos="58.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="342.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="58.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="5.90">
        <vehicle id="east" x="-341.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="59.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-341.00" angle="0.00" type="car" speed="10.00" pos="59.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="341.00" angle="180.00" type="car" speed="10.00" pos="59.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="341.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="59.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.00">
        <vehicle id="east" x="-340.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="60.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-340.00" angle="0.00" type="car" speed="10.00" pos="60.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="340.00" angle="180.00" type="car" speed="10.00" pos="60.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="340.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="60.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.10">
        <vehicle id="east" x="-339.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="61.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-339.00" angle="0.00" type="car" speed="10.00" pos="61.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="339.00" angle="180.00" type="car" speed="10.00" pos="61.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="339.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="61.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.20">
        <vehicle id="east" x="-338.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="62.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-338.00" angle="0.00" type="car" speed="10.00" pos="62.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="338.00" angle="180.00" type="car" speed="10.00" pos="62.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="338.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="62.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.30">
        <vehicle id="east" x="-337.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="63.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-337.00" angle="0.00" type="car" speed="10.00" pos="63.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="337.00" angle="180.00" type="car" speed="10.00" pos="63.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="337.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="63.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.40">
        <vehicle id="east" x="-336.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="64.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-336.00" angle="0.00" type="car" speed="10.00" pos="64.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="336.00" angle="180.00" type="car" speed="10.00" pos="64.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="336.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="64.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.50">
        <vehicle id="east" x="-335.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="65.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-335.00" angle="0.00" type="car" speed="10.00" pos="65.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="335.00" angle="180.00" type="car" speed="10.00" pos="65.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="335.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="65.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.60">
        <vehicle id="east" x="-334.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="66.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-334.00" angle="0.00" type="car" speed="10.00" pos="66.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="334.00" angle="180.00" type="car" speed="10.00" pos="66.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="334.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="66.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.70">
        <vehicle id="east" x="-333.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="67.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-333.00" angle="0.00" type="car" speed="10.00" pos="67.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="333.00" angle="180.00" type="car" speed="10.00" pos="67.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="333.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="67.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.80">
        <vehicle id="east" x="-332.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="68.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-332.00" angle="0.00" type="car" speed="10.00" pos="68.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="332.00" angle="180.00" type="car" speed="10.00" pos="68.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="332.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="68.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="6.90">
        <vehicle id="east" x="-331.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="69.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-331.00" angle="0.00" type="car" speed="10.00" pos="69.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="331.00" angle="180.00" type="car" speed="10.00" pos="69.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="331.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="69.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.00">
        <vehicle id="east" x="-330.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="70.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-330.00" angle="0.00" type="car" speed="10.00" pos="70.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="330.00" angle="180.00" type="car" speed="10.00" pos="70.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="330.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="70.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.10">
        <vehicle id="east" x="-329.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="71.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-329.00" angle="0.00" type="car" speed="10.00" pos="71.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="329.00" angle="180.00" type="car" speed="10.00" pos="71.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="329.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="71.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.20">
        <vehicle id="east" x="-328.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="72.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-328.00" angle="0.00" type="car" speed="10.00" pos="72.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="328.00" angle="180.00" type="car" speed="10.00" pos="72.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="328.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="72.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.30">
        <vehicle id="east" x="-327.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="73.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-327.00" angle="0.00" type="car" speed="10.00" pos="73.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="327.00" angle="180.00" type="car" speed="10.00" pos="73.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="327.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="73.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.40">
        <vehicle id="east" x="-326.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="74.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-326.00" angle="0.00" type="car" speed="10.00" pos="74.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="326.00" angle="180.00" type="car" speed="10.00" pos="74.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="326.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="74.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.50">
        <vehicle id="east" x="-325.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="75.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-325.00" angle="0.00" type="car" speed="10.00" pos="75.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="325.00" angle="180.00" type="car" speed="10.00" pos="75.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="325.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="75.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.60">
        <vehicle id="east" x="-324.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="76.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-324.00" angle="0.00" type="car" speed="10.00" pos="76.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="324.00" angle="180.00" type="car" speed="10.00" pos="76.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="324.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="76.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.70">
        <vehicle id="east" x="-323.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="77.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-323.00" angle="0.00" type="car" speed="10.00" pos="77.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="323.00" angle="180.00" type="car" speed="10.00" pos="77.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="323.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="77.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.80">
        <vehicle id="east" x="-322.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="78.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-322.00" angle="0.00" type="car" speed="10.00" pos="78.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="322.00" angle="180.00" type="car" speed="10.00" pos="78.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="322.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="78.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="7.90">
        <vehicle id="east" x="-321.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="79.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-321.00" angle="0.00" type="car" speed="10.00" pos="79.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="321.00" angle="180.00" type="car" speed="10.00" pos="79.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="321.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="79.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.00">
        <vehicle id="east" x="-320.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="80.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-320.00" angle="0.00" type="car" speed="10.00" pos="80.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="320.00" angle="180.00" type="car" speed="10.00" pos="80.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="320.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="80.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.10">
        <vehicle id="east" x="-319.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="81.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-319.00" angle="0.00" type="car" speed="10.00" pos="81.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="319.00" angle="180.00" type="car" speed="10.00" pos="81.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="319.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="81.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.20">
        <vehicle id="east" x="-318.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="82.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-318.00" angle="0.00" type="car" speed="10.00" pos="82.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="318.00" angle="180.00" type="car" speed="10.00" pos="82.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="318.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="82.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.30">
        <vehicle id="east" x="-317.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="83.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-317.00" angle="0.00" type="car" speed="10.00" pos="83.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="317.00" angle="180.00" type="car" speed="10.00" pos="83.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="317.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="83.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.40">
        <vehicle id="east" x="-316.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="84.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-316.00" angle="0.00" type="car" speed="10.00" pos="84.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="316.00" angle="180.00" type="car" speed="10.00" pos="84.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="316.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="84.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.50">
        <vehicle id="east" x="-315.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="85.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-315.00" angle="0.00" type="car" speed="10.00" pos="85.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="315.00" angle="180.00" type="car" speed="10.00" pos="85.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="315.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="85.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.60">
        <vehicle id="east" x="-314.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="86.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-314.00" angle="0.00" type="car" speed="10.00" pos="86.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="314.00" angle="180.00" type="car" speed="10.00" pos="86.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="314.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="86.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.70">
        <vehicle id="east" x="-313.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="87.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-313.00" angle="0.00" type="car" speed="10.00" pos="87.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="313.00" angle="180.00" type="car" speed="10.00" pos="87.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="313.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="87.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.80">
        <vehicle id="east" x="-312.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="88.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-312.00" angle="0.00" type="car" speed="10.00" pos="88.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="312.00" angle="180.00" type="car" speed="10.00" pos="88.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="312.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="88.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="8.90">
        <vehicle id="east" x="-311.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="89.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-311.00" angle="0.00" type="car" speed="10.00" pos="89.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="311.00" angle="180.00" type="car" speed="10.00" pos="89.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="311.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="89.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.00">
        <vehicle id="east" x="-310.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="90.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-310.00" angle="0.00" type="car" speed="10.00" pos="90.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="310.00" angle="180.00" type="car" speed="10.00" pos="90.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="310.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="90.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.10">
        <vehicle id="east" x="-309.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="91.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-309.00" angle="0.00" type="car" speed="10.00" pos="91.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="309.00" angle="180.00" type="car" speed="10.00" pos="91.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="309.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="91.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.20">
        <vehicle id="east" x="-308.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="92.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-308.00" angle="0.00" type="car" speed="10.00" pos="92.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="308.00" angle="180.00" type="car" speed="10.00" pos="92.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="308.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="92.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.30">
        <vehicle id="east" x="-307.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="93.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-307.00" angle="0.00" type="car" speed="10.00" pos="93.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="307.00" angle="180.00" type="car" speed="10.00" pos="93.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="307.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="93.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.40">
        <vehicle id="east" x="-306.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="94.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-306.00" angle="0.00" type="car" speed="10.00" pos="94.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="306.00" angle="180.00" type="car" speed="10.00" pos="94.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="306.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="94.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.50">
        <vehicle id="east" x="-305.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="95.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-305.00" angle="0.00" type="car" speed="10.00" pos="95.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="305.00" angle="180.00" type="car" speed="10.00" pos="95.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="305.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="95.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.60">
        <vehicle id="east" x="-304.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="96.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-304.00" angle="0.00" type="car" speed="10.00" pos="96.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="304.00" angle="180.00" type="car" speed="10.00" pos="96.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="304.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="96.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.70">
        <vehicle id="east" x="-303.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="97.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-303.00" angle="0.00" type="car" speed="10.00" pos="97.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="303.00" angle="180.00" type="car" speed="10.00" pos="97.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="303.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="97.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.80">
        <vehicle id="east" x="-302.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="98.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-302.00" angle="0.00" type="car" speed="10.00" pos="98.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="302.00" angle="180.00" type="car" speed="10.00" pos="98.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="302.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="98.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="9.90">
        <vehicle id="east" x="-301.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="99.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-301.00" angle="0.00" type="car" speed="10.00" pos="99.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="301.00" angle="180.00" type="car" speed="10.00" pos="99.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="301.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="99.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.00">
        <vehicle id="east" x="-300.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="100.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-300.00" angle="0.00" type="car" speed="10.00" pos="100.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="300.00" angle="180.00" type="car" speed="10.00" pos="100.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="300.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="100.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.10">
        <vehicle id="east" x="-299.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="101.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-299.00" angle="0.00" type="car" speed="10.00" pos="101.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="299.00" angle="180.00" type="car" speed="10.00" pos="101.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="299.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="101.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.20">
        <vehicle id="east" x="-298.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="102.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-298.00" angle="0.00" type="car" speed="10.00" pos="102.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="298.00" angle="180.00" type="car" speed="10.00" pos="102.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="298.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="102.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.30">
        <vehicle id="east" x="-297.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="103.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-297.00" angle="0.00" type="car" speed="10.00" pos="103.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="297.00" angle="180.00" type="car" speed="10.00" pos="103.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="297.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="103.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.40">
        <vehicle id="east" x="-296.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="104.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-296.00" angle="0.00" type="car" speed="10.00" pos="104.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="296.00" angle="180.00" type="car" speed="10.00" pos="104.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="296.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="104.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.50">
        <vehicle id="east" x="-295.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="105.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-295.00" angle="0.00" type="car" speed="10.00" pos="105.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="295.00" angle="180.00" type="car" speed="10.00" pos="105.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="295.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="105.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.60">
        <vehicle id="east" x="-294.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="106.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-294.00" angle="0.00" type="car" speed="10.00" pos="106.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="294.00" angle="180.00" type="car" speed="10.00" pos="106.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="294.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="106.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.70">
        <vehicle id="east" x="-293.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="107.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-293.00" angle="0.00" type="car" speed="10.00" pos="107.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="293.00" angle="180.00" type="car" speed="10.00" pos="107.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="293.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="107.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.80">
        <vehicle id="east" x="-292.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="108.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-292.00" angle="0.00" type="car" speed="10.00" pos="108.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="292.00" angle="180.00" type="car" speed="10.00" pos="108.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="292.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="108.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="10.90">
        <vehicle id="east" x="-291.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="109.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-291.00" angle="0.00" type="car" speed="10.00" pos="109.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="291.00" angle="180.00" type="car" speed="10.00" pos="109.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="291.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="109.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.00">
        <vehicle id="east" x="-290.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="110.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-290.00" angle="0.00" type="car" speed="10.00" pos="110.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="290.00" angle="180.00" type="car" speed="10.00" pos="110.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="290.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="110.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.10">
        <vehicle id="east" x="-289.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="111.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-289.00" angle="0.00" type="car" speed="10.00" pos="111.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="289.00" angle="180.00" type="car" speed="10.00" pos="111.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="289.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="111.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.20">
        <vehicle id="east" x="-288.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="112.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-288.00" angle="0.00" type="car" speed="10.00" pos="112.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="288.00" angle="180.00" type="car" speed="10.00" pos="112.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="288.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="112.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.30">
        <vehicle id="east" x="-287.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="113.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-287.00" angle="0.00" type="car" speed="10.00" pos="113.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="287.00" angle="180.00" type="car" speed="10.00" pos="113.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="287.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="113.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.40">
        <vehicle id="east" x="-286.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="114.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-286.00" angle="0.00" type="car" speed="10.00" pos="114.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="286.00" angle="180.00" type="car" speed="10.00" pos="114.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="286.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="114.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.50">
        <vehicle id="east" x="-285.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="115.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-285.00" angle="0.00" type="car" speed="10.00" pos="115.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="285.00" angle="180.00" type="car" speed="10.00" pos="115.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="285.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="115.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.60">
        <vehicle id="east" x="-284.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="116.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-284.00" angle="0.00" type="car" speed="10.00" pos="116.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="284.00" angle="180.00" type="car" speed="10.00" pos="116.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="284.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="116.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.70">
        <vehicle id="east" x="-283.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="117.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-283.00" angle="0.00" type="car" speed="10.00" pos="117.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="283.00" angle="180.00" type="car" speed="10.00" pos="117.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="283.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="117.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.80">
        <vehicle id="east" x="-282.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="118.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-282.00" angle="0.00" type="car" speed="10.00" pos="118.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="282.00" angle="180.00" type="car" speed="10.00" pos="118.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="282.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="118.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="11.90">
        <vehicle id="east" x="-281.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="119.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-281.00" angle="0.00" type="car" speed="10.00" pos="119.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="281.00" angle="180.00" type="car" speed="10.00" pos="119.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="281.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="119.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.00">
        <vehicle id="east" x="-280.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="120.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-280.00" angle="0.00" type="car" speed="10.00" pos="120.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="280.00" angle="180.00" type="car" speed="10.00" pos="120.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="280.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="120.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.10">
        <vehicle id="east" x="-279.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="121.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-279.00" angle="0.00" type="car" speed="10.00" pos="121.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="279.00" angle="180.00" type="car" speed="10.00" pos="121.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="279.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="121.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.20">
        <vehicle id="east" x="-278.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="122.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-278.00" angle="0.00" type="car" speed="10.00" pos="122.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="278.00" angle="180.00" type="car" speed="10.00" pos="122.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="278.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="122.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.30">
        <vehicle id="east" x="-277.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="123.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-277.00" angle="0.00" type="car" speed="10.00" pos="123.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="277.00" angle="180.00" type="car" speed="10.00" pos="123.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="277.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="123.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.40">
        <vehicle id="east" x="-276.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="124.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-276.00" angle="0.00" type="car" speed="10.00" pos="124.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="276.00" angle="180.00" type="car" speed="10.00" pos="124.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="276.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="124.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.50">
        <vehicle id="east" x="-275.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="125.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-275.00" angle="0.00" type="car" speed="10.00" pos="125.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="275.00" angle="180.00" type="car" speed="10.00" pos="125.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="275.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="125.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.60">
        <vehicle id="east" x="-274.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="126.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-274.00" angle="0.00" type="car" speed="10.00" pos="126.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="274.00" angle="180.00" type="car" speed="10.00" pos="126.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="274.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="126.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.70">
        <vehicle id="east" x="-273.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="127.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-273.00" angle="0.00" type="car" speed="10.00" pos="127.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="273.00" angle="180.00" type="car" speed="10.00" pos="127.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="273.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="127.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.80">
        <vehicle id="east" x="-272.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="128.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-272.00" angle="0.00" type="car" speed="10.00" pos="128.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="272.00" angle="180.00" type="car" speed="10.00" pos="128.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="272.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="128.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="12.90">
        <vehicle id="east" x="-271.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="129.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-271.00" angle="0.00" type="car" speed="10.00" pos="129.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="271.00" angle="180.00" type="car" speed="10.00" pos="129.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="271.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="129.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.00">
        <vehicle id="east" x="-270.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="130.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-270.00" angle="0.00" type="car" speed="10.00" pos="130.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="270.00" angle="180.00" type="car" speed="10.00" pos="130.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="270.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="130.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.10">
        <vehicle id="east" x="-269.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="131.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-269.00" angle="0.00" type="car" speed="10.00" pos="131.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="269.00" angle="180.00" type="car" speed="10.00" pos="131.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="269.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="131.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.20">
        <vehicle id="east" x="-268.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="132.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-268.00" angle="0.00" type="car" speed="10.00" pos="132.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="268.00" angle="180.00" type="car" speed="10.00" pos="132.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="268.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="132.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.30">
        <vehicle id="east" x="-267.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="133.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-267.00" angle="0.00" type="car" speed="10.00" pos="133.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="267.00" angle="180.00" type="car" speed="10.00" pos="133.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="267.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="133.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.40">
        <vehicle id="east" x="-266.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="134.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-266.00" angle="0.00" type="car" speed="10.00" pos="134.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="266.00" angle="180.00" type="car" speed="10.00" pos="134.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="266.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="134.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.50">
        <vehicle id="east" x="-265.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="135.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-265.00" angle="0.00" type="car" speed="10.00" pos="135.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="265.00" angle="180.00" type="car" speed="10.00" pos="135.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="265.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="135.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.60">
        <vehicle id="east" x="-264.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="136.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-264.00" angle="0.00" type="car" speed="10.00" pos="136.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="264.00" angle="180.00" type="car" speed="10.00" pos="136.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="264.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="136.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.70">
        <vehicle id="east" x="-263.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="137.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-263.00" angle="0.00" type="car" speed="10.00" pos="137.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="263.00" angle="180.00" type="car" speed="10.00" pos="137.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="263.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="137.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.80">
        <vehicle id="east" x="-262.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="138.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-262.00" angle="0.00" type="car" speed="10.00" pos="138.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="262.00" angle="180.00" type="car" speed="10.00" pos="138.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="262.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="138.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="13.90">
        <vehicle id="east" x="-261.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="139.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-261.00" angle="0.00" type="car" speed="10.00" pos="139.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="261.00" angle="180.00" type="car" speed="10.00" pos="139.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="261.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="139.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.00">
        <vehicle id="east" x="-260.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="140.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-260.00" angle="0.00" type="car" speed="10.00" pos="140.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="260.00" angle="180.00" type="car" speed="10.00" pos="140.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="260.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="140.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.10">
        <vehicle id="east" x="-259.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="141.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-259.00" angle="0.00" type="car" speed="10.00" pos="141.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="259.00" angle="180.00" type="car" speed="10.00" pos="141.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="259.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="141.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.20">
        <vehicle id="east" x="-258.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="142.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-258.00" angle="0.00" type="car" speed="10.00" pos="142.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="258.00" angle="180.00" type="car" speed="10.00" pos="142.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="258.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="142.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.30">
        <vehicle id="east" x="-257.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="143.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-257.00" angle="0.00" type="car" speed="10.00" pos="143.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="257.00" angle="180.00" type="car" speed="10.00" pos="143.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="257.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="143.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.40">
        <vehicle id="east" x="-256.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="144.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-256.00" angle="0.00" type="car" speed="10.00" pos="144.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="256.00" angle="180.00" type="car" speed="10.00" pos="144.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="256.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="144.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.50">
        <vehicle id="east" x="-255.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="145.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-255.00" angle="0.00" type="car" speed="10.00" pos="145.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="255.00" angle="180.00" type="car" speed="10.00" pos="145.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="255.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="145.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.60">
        <vehicle id="east" x="-254.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="146.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-254.00" angle="0.00" type="car" speed="10.00" pos="146.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="254.00" angle="180.00" type="car" speed="10.00" pos="146.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="254.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="146.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.70">
        <vehicle id="east" x="-253.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="147.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-253.00" angle="0.00" type="car" speed="10.00" pos="147.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="253.00" angle="180.00" type="car" speed="10.00" pos="147.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="253.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="147.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.80">
        <vehicle id="east" x="-252.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="148.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-252.00" angle="0.00" type="car" speed="10.00" pos="148.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="252.00" angle="180.00" type="car" speed="10.00" pos="148.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="252.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="148.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="14.90">
        <vehicle id="east" x="-251.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="149.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-251.00" angle="0.00" type="car" speed="10.00" pos="149.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="251.00" angle="180.00" type="car" speed="10.00" pos="149.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="251.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="149.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.00">
        <vehicle id="east" x="-250.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="150.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-250.00" angle="0.00" type="car" speed="10.00" pos="150.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="250.00" angle="180.00" type="car" speed="10.00" pos="150.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="250.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="150.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.10">
        <vehicle id="east" x="-249.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="151.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-249.00" angle="0.00" type="car" speed="10.00" pos="151.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="249.00" angle="180.00" type="car" speed="10.00" pos="151.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="249.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="151.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.20">
        <vehicle id="east" x="-248.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="152.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-248.00" angle="0.00" type="car" speed="10.00" pos="152.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="248.00" angle="180.00" type="car" speed="10.00" pos="152.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="248.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="152.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.30">
        <vehicle id="east" x="-247.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="153.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-247.00" angle="0.00" type="car" speed="10.00" pos="153.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="247.00" angle="180.00" type="car" speed="10.00" pos="153.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="247.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="153.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.40">
        <vehicle id="east" x="-246.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="154.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-246.00" angle="0.00" type="car" speed="10.00" pos="154.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="246.00" angle="180.00" type="car" speed="10.00" pos="154.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="246.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="154.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.50">
        <vehicle id="east" x="-245.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="155.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-245.00" angle="0.00" type="car" speed="10.00" pos="155.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="245.00" angle="180.00" type="car" speed="10.00" pos="155.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="245.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="155.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.60">
        <vehicle id="east" x="-244.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="156.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-244.00" angle="0.00" type="car" speed="10.00" pos="156.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="244.00" angle="180.00" type="car" speed="10.00" pos="156.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="244.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="156.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.70">
        <vehicle id="east" x="-243.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="157.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-243.00" angle="0.00" type="car" speed="10.00" pos="157.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="243.00" angle="180.00" type="car" speed="10.00" pos="157.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="243.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="157.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.80">
        <vehicle id="east" x="-242.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="158.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-242.00" angle="0.00" type="car" speed="10.00" pos="158.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="242.00" angle="180.00" type="car" speed="10.00" pos="158.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="242.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="158.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="15.90">
        <vehicle id="east" x="-241.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="159.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-241.00" angle="0.00" type="car" speed="10.00" pos="159.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="241.00" angle="180.00" type="car" speed="10.00" pos="159.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="241.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="159.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.00">
        <vehicle id="east" x="-240.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="160.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-240.00" angle="0.00" type="car" speed="10.00" pos="160.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="240.00" angle="180.00" type="car" speed="10.00" pos="160.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="240.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="160.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.10">
        <vehicle id="east" x="-239.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="161.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-239.00" angle="0.00" type="car" speed="10.00" pos="161.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="239.00" angle="180.00" type="car" speed="10.00" pos="161.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="239.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="161.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.20">
        <vehicle id="east" x="-238.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="162.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-238.00" angle="0.00" type="car" speed="10.00" pos="162.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="238.00" angle="180.00" type="car" speed="10.00" pos="162.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="238.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="162.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.30">
        <vehicle id="east" x="-237.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="163.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-237.00" angle="0.00" type="car" speed="10.00" pos="163.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="237.00" angle="180.00" type="car" speed="10.00" pos="163.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="237.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="163.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.40">
        <vehicle id="east" x="-236.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="164.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-236.00" angle="0.00" type="car" speed="10.00" pos="164.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="236.00" angle="180.00" type="car" speed="10.00" pos="164.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="236.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="164.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.50">
        <vehicle id="east" x="-235.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="165.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-235.00" angle="0.00" type="car" speed="10.00" pos="165.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="235.00" angle="180.00" type="car" speed="10.00" pos="165.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="235.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="165.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.60">
        <vehicle id="east" x="-234.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="166.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-234.00" angle="0.00" type="car" speed="10.00" pos="166.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="234.00" angle="180.00" type="car" speed="10.00" pos="166.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="234.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="166.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.70">
        <vehicle id="east" x="-233.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="167.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-233.00" angle="0.00" type="car" speed="10.00" pos="167.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="233.00" angle="180.00" type="car" speed="10.00" pos="167.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="233.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="167.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.80">
        <vehicle id="east" x="-232.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="168.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-232.00" angle="0.00" type="car" speed="10.00" pos="168.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="232.00" angle="180.00" type="car" speed="10.00" pos="168.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="232.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="168.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="16.90">
        <vehicle id="east" x="-231.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="169.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-231.00" angle="0.00" type="car" speed="10.00" pos="169.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="231.00" angle="180.00" type="car" speed="10.00" pos="169.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="231.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="169.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.00">
        <vehicle id="east" x="-230.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="170.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-230.00" angle="0.00" type="car" speed="10.00" pos="170.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="230.00" angle="180.00" type="car" speed="10.00" pos="170.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="230.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="170.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.10">
        <vehicle id="east" x="-229.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="171.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-229.00" angle="0.00" type="car" speed="10.00" pos="171.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="229.00" angle="180.00" type="car" speed="10.00" pos="171.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="229.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="171.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.20">
        <vehicle id="east" x="-228.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="172.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-228.00" angle="0.00" type="car" speed="10.00" pos="172.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="228.00" angle="180.00" type="car" speed="10.00" pos="172.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="228.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="172.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.30">
        <vehicle id="east" x="-227.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="173.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-227.00" angle="0.00" type="car" speed="10.00" pos="173.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="227.00" angle="180.00" type="car" speed="10.00" pos="173.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="227.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="173.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.40">
        <vehicle id="east" x="-226.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="174.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-226.00" angle="0.00" type="car" speed="10.00" pos="174.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="226.00" angle="180.00" type="car" speed="10.00" pos="174.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="226.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="174.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.50">
        <vehicle id="east" x="-225.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="175.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-225.00" angle="0.00" type="car" speed="10.00" pos="175.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="225.00" angle="180.00" type="car" speed="10.00" pos="175.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="225.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="175.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.60">
        <vehicle id="east" x="-224.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="176.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-224.00" angle="0.00" type="car" speed="10.00" pos="176.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="224.00" angle="180.00" type="car" speed="10.00" pos="176.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="224.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="176.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.70">
        <vehicle id="east" x="-223.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="177.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-223.00" angle="0.00" type="car" speed="10.00" pos="177.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="223.00" angle="180.00" type="car" speed="10.00" pos="177.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="223.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="177.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.80">
        <vehicle id="east" x="-222.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="178.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-222.00" angle="0.00" type="car" speed="10.00" pos="178.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="222.00" angle="180.00" type="car" speed="10.00" pos="178.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="222.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="178.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="17.90">
        <vehicle id="east" x="-221.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="179.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-221.00" angle="0.00" type="car" speed="10.00" pos="179.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="221.00" angle="180.00" type="car" speed="10.00" pos="179.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="221.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="179.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.00">
        <vehicle id="east" x="-220.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="180.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-220.00" angle="0.00" type="car" speed="10.00" pos="180.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="220.00" angle="180.00" type="car" speed="10.00" pos="180.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="220.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="180.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.10">
        <vehicle id="east" x="-219.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="181.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-219.00" angle="0.00" type="car" speed="10.00" pos="181.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="219.00" angle="180.00" type="car" speed="10.00" pos="181.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="219.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="181.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.20">
        <vehicle id="east" x="-218.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="182.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-218.00" angle="0.00" type="car" speed="10.00" pos="182.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="218.00" angle="180.00" type="car" speed="10.00" pos="182.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="218.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="182.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.30">
        <vehicle id="east" x="-217.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="183.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-217.00" angle="0.00" type="car" speed="10.00" pos="183.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="217.00" angle="180.00" type="car" speed="10.00" pos="183.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="217.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="183.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.40">
        <vehicle id="east" x="-216.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="184.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-216.00" angle="0.00" type="car" speed="10.00" pos="184.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="216.00" angle="180.00" type="car" speed="10.00" pos="184.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="216.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="184.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.50">
        <vehicle id="east" x="-215.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="185.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-215.00" angle="0.00" type="car" speed="10.00" pos="185.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="215.00" angle="180.00" type="car" speed="10.00" pos="185.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="215.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="185.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.60">
        <vehicle id="east" x="-214.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="186.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-214.00" angle="0.00" type="car" speed="10.00" pos="186.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="214.00" angle="180.00" type="car" speed="10.00" pos="186.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="214.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="186.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.70">
        <vehicle id="east" x="-213.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="187.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-213.00" angle="0.00" type="car" speed="10.00" pos="187.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="213.00" angle="180.00" type="car" speed="10.00" pos="187.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="213.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="187.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.80">
        <vehicle id="east" x="-212.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="188.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-212.00" angle="0.00" type="car" speed="10.00" pos="188.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="212.00" angle="180.00" type="car" speed="10.00" pos="188.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="212.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="188.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="18.90">
        <vehicle id="east" x="-211.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="189.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-211.00" angle="0.00" type="car" speed="10.00" pos="189.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="211.00" angle="180.00" type="car" speed="10.00" pos="189.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="211.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="189.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.00">
        <vehicle id="east" x="-210.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="190.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-210.00" angle="0.00" type="car" speed="10.00" pos="190.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="210.00" angle="180.00" type="car" speed="10.00" pos="190.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="210.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="190.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.10">
        <vehicle id="east" x="-209.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="191.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-209.00" angle="0.00" type="car" speed="10.00" pos="191.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="209.00" angle="180.00" type="car" speed="10.00" pos="191.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="209.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="191.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.20">
        <vehicle id="east" x="-208.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="192.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-208.00" angle="0.00" type="car" speed="10.00" pos="192.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="208.00" angle="180.00" type="car" speed="10.00" pos="192.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="208.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="192.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.30">
        <vehicle id="east" x="-207.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="193.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-207.00" angle="0.00" type="car" speed="10.00" pos="193.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="207.00" angle="180.00" type="car" speed="10.00" pos="193.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="207.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="193.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.40">
        <vehicle id="east" x="-206.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="194.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-206.00" angle="0.00" type="car" speed="10.00" pos="194.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="206.00" angle="180.00" type="car" speed="10.00" pos="194.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="206.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="194.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.50">
        <vehicle id="east" x="-205.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="195.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-205.00" angle="0.00" type="car" speed="10.00" pos="195.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="205.00" angle="180.00" type="car" speed="10.00" pos="195.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="205.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="195.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.60">
        <vehicle id="east" x="-204.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="196.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-204.00" angle="0.00" type="car" speed="10.00" pos="196.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="204.00" angle="180.00" type="car" speed="10.00" pos="196.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="204.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="196.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.70">
        <vehicle id="east" x="-203.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="197.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-203.00" angle="0.00" type="car" speed="10.00" pos="197.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="203.00" angle="180.00" type="car" speed="10.00" pos="197.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="203.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="197.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.80">
        <vehicle id="east" x="-202.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="198.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-202.00" angle="0.00" type="car" speed="10.00" pos="198.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="202.00" angle="180.00" type="car" speed="10.00" pos="198.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="202.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="198.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="19.90">
        <vehicle id="east" x="-201.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="199.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-201.00" angle="0.00" type="car" speed="10.00" pos="199.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="201.00" angle="180.00" type="car" speed="10.00" pos="199.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="201.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="199.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.00">
        <vehicle id="east" x="-200.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="200.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-200.00" angle="0.00" type="car" speed="10.00" pos="200.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="200.00" angle="180.00" type="car" speed="10.00" pos="200.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="200.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="200.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.10">
        <vehicle id="east" x="-199.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="201.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-199.00" angle="0.00" type="car" speed="10.00" pos="201.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="199.00" angle="180.00" type="car" speed="10.00" pos="201.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="199.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="201.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.20">
        <vehicle id="east" x="-198.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="202.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-198.00" angle="0.00" type="car" speed="10.00" pos="202.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="198.00" angle="180.00" type="car" speed="10.00" pos="202.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="198.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="202.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.30">
        <vehicle id="east" x="-197.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="203.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-197.00" angle="0.00" type="car" speed="10.00" pos="203.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="197.00" angle="180.00" type="car" speed="10.00" pos="203.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="197.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="203.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.40">
        <vehicle id="east" x="-196.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="204.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-196.00" angle="0.00" type="car" speed="10.00" pos="204.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="196.00" angle="180.00" type="car" speed="10.00" pos="204.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="196.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="204.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.50">
        <vehicle id="east" x="-195.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="205.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-195.00" angle="0.00" type="car" speed="10.00" pos="205.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="195.00" angle="180.00" type="car" speed="10.00" pos="205.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="195.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="205.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.60">
        <vehicle id="east" x="-194.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="206.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-194.00" angle="0.00" type="car" speed="10.00" pos="206.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="194.00" angle="180.00" type="car" speed="10.00" pos="206.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="194.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="206.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.70">
        <vehicle id="east" x="-193.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="207.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-193.00" angle="0.00" type="car" speed="10.00" pos="207.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="193.00" angle="180.00" type="car" speed="10.00" pos="207.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="193.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="207.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.80">
        <vehicle id="east" x="-192.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="208.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-192.00" angle="0.00" type="car" speed="10.00" pos="208.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="192.00" angle="180.00" type="car" speed="10.00" pos="208.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="192.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="208.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="20.90">
        <vehicle id="east" x="-191.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="209.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-191.00" angle="0.00" type="car" speed="10.00" pos="209.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="191.00" angle="180.00" type="car" speed="10.00" pos="209.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="191.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="209.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.00">
        <vehicle id="east" x="-190.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="210.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-190.00" angle="0.00" type="car" speed="10.00" pos="210.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="190.00" angle="180.00" type="car" speed="10.00" pos="210.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="190.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="210.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.10">
        <vehicle id="east" x="-189.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="211.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-189.00" angle="0.00" type="car" speed="10.00" pos="211.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="189.00" angle="180.00" type="car" speed="10.00" pos="211.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="189.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="211.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.20">
        <vehicle id="east" x="-188.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="212.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-188.00" angle="0.00" type="car" speed="10.00" pos="212.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="188.00" angle="180.00" type="car" speed="10.00" pos="212.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="188.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="212.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.30">
        <vehicle id="east" x="-187.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="213.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-187.00" angle="0.00" type="car" speed="10.00" pos="213.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="187.00" angle="180.00" type="car" speed="10.00" pos="213.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="187.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="213.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.40">
        <vehicle id="east" x="-186.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="214.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-186.00" angle="0.00" type="car" speed="10.00" pos="214.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="186.00" angle="180.00" type="car" speed="10.00" pos="214.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="186.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="214.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.50">
        <vehicle id="east" x="-185.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="215.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-185.00" angle="0.00" type="car" speed="10.00" pos="215.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="185.00" angle="180.00" type="car" speed="10.00" pos="215.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="185.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="215.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.60">
        <vehicle id="east" x="-184.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="216.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-184.00" angle="0.00" type="car" speed="10.00" pos="216.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="184.00" angle="180.00" type="car" speed="10.00" pos="216.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="184.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="216.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.70">
        <vehicle id="east" x="-183.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="217.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-183.00" angle="0.00" type="car" speed="10.00" pos="217.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="183.00" angle="180.00" type="car" speed="10.00" pos="217.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="183.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="217.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.80">
        <vehicle id="east" x="-182.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="218.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-182.00" angle="0.00" type="car" speed="10.00" pos="218.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="182.00" angle="180.00" type="car" speed="10.00" pos="218.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="182.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="218.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="21.90">
        <vehicle id="east" x="-181.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="219.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-181.00" angle="0.00" type="car" speed="10.00" pos="219.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="181.00" angle="180.00" type="car" speed="10.00" pos="219.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="181.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="219.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.00">
        <vehicle id="east" x="-180.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="220.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-180.00" angle="0.00" type="car" speed="10.00" pos="220.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="180.00" angle="180.00" type="car" speed="10.00" pos="220.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="180.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="220.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.10">
        <vehicle id="east" x="-179.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="221.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-179.00" angle="0.00" type="car" speed="10.00" pos="221.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="179.00" angle="180.00" type="car" speed="10.00" pos="221.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="179.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="221.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.20">
        <vehicle id="east" x="-178.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="222.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-178.00" angle="0.00" type="car" speed="10.00" pos="222.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="178.00" angle="180.00" type="car" speed="10.00" pos="222.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="178.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="222.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.30">
        <vehicle id="east" x="-177.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="223.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-177.00" angle="0.00" type="car" speed="10.00" pos="223.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="177.00" angle="180.00" type="car" speed="10.00" pos="223.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="177.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="223.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.40">
        <vehicle id="east" x="-176.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="224.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-176.00" angle="0.00" type="car" speed="10.00" pos="224.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="176.00" angle="180.00" type="car" speed="10.00" pos="224.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="176.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="224.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.50">
        <vehicle id="east" x="-175.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="225.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-175.00" angle="0.00" type="car" speed="10.00" pos="225.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="175.00" angle="180.00" type="car" speed="10.00" pos="225.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="175.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="225.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.60">
        <vehicle id="east" x="-174.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="226.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-174.00" angle="0.00" type="car" speed="10.00" pos="226.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="174.00" angle="180.00" type="car" speed="10.00" pos="226.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="174.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="226.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.70">
        <vehicle id="east" x="-173.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="227.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-173.00" angle="0.00" type="car" speed="10.00" pos="227.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="173.00" angle="180.00" type="car" speed="10.00" pos="227.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="173.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="227.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.80">
        <vehicle id="east" x="-172.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="228.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-172.00" angle="0.00" type="car" speed="10.00" pos="228.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="172.00" angle="180.00" type="car" speed="10.00" pos="228.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="172.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="228.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="22.90">
        <vehicle id="east" x="-171.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="229.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-171.00" angle="0.00" type="car" speed="10.00" pos="229.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="171.00" angle="180.00" type="car" speed="10.00" pos="229.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="171.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="229.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.00">
        <vehicle id="east" x="-170.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="230.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-170.00" angle="0.00" type="car" speed="10.00" pos="230.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="170.00" angle="180.00" type="car" speed="10.00" pos="230.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="170.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="230.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.10">
        <vehicle id="east" x="-169.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="231.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-169.00" angle="0.00" type="car" speed="10.00" pos="231.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="169.00" angle="180.00" type="car" speed="10.00" pos="231.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="169.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="231.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.20">
        <vehicle id="east" x="-168.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="232.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-168.00" angle="0.00" type="car" speed="10.00" pos="232.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="168.00" angle="180.00" type="car" speed="10.00" pos="232.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="168.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="232.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.30">
        <vehicle id="east" x="-167.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="233.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-167.00" angle="0.00" type="car" speed="10.00" pos="233.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="167.00" angle="180.00" type="car" speed="10.00" pos="233.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="167.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="233.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.40">
        <vehicle id="east" x="-166.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="234.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-166.00" angle="0.00" type="car" speed="10.00" pos="234.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="166.00" angle="180.00" type="car" speed="10.00" pos="234.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="166.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="234.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.50">
        <vehicle id="east" x="-165.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="235.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-165.00" angle="0.00" type="car" speed="10.00" pos="235.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="165.00" angle="180.00" type="car" speed="10.00" pos="235.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="165.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="235.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.60">
        <vehicle id="east" x="-164.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="236.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-164.00" angle="0.00" type="car" speed="10.00" pos="236.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="164.00" angle="180.00" type="car" speed="10.00" pos="236.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="164.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="236.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.70">
        <vehicle id="east" x="-163.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="237.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-163.00" angle="0.00" type="car" speed="10.00" pos="237.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="163.00" angle="180.00" type="car" speed="10.00" pos="237.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="163.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="237.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.80">
        <vehicle id="east" x="-162.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="238.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-162.00" angle="0.00" type="car" speed="10.00" pos="238.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="162.00" angle="180.00" type="car" speed="10.00" pos="238.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="162.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="238.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="23.90">
        <vehicle id="east" x="-161.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="239.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-161.00" angle="0.00" type="car" speed="10.00" pos="239.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="161.00" angle="180.00" type="car" speed="10.00" pos="239.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="161.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="239.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.00">
        <vehicle id="east" x="-160.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="240.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-160.00" angle="0.00" type="car" speed="10.00" pos="240.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="160.00" angle="180.00" type="car" speed="10.00" pos="240.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="160.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="240.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.10">
        <vehicle id="east" x="-159.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="241.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-159.00" angle="0.00" type="car" speed="10.00" pos="241.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="159.00" angle="180.00" type="car" speed="10.00" pos="241.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="159.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="241.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.20">
        <vehicle id="east" x="-158.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="242.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-158.00" angle="0.00" type="car" speed="10.00" pos="242.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="158.00" angle="180.00" type="car" speed="10.00" pos="242.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="158.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="242.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.30">
        <vehicle id="east" x="-157.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="243.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-157.00" angle="0.00" type="car" speed="10.00" pos="243.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="157.00" angle="180.00" type="car" speed="10.00" pos="243.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="157.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="243.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.40">
        <vehicle id="east" x="-156.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="244.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-156.00" angle="0.00" type="car" speed="10.00" pos="244.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="156.00" angle="180.00" type="car" speed="10.00" pos="244.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="156.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="244.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.50">
        <vehicle id="east" x="-155.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="245.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-155.00" angle="0.00" type="car" speed="10.00" pos="245.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="155.00" angle="180.00" type="car" speed="10.00" pos="245.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="155.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="245.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.60">
        <vehicle id="east" x="-154.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="246.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-154.00" angle="0.00" type="car" speed="10.00" pos="246.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="154.00" angle="180.00" type="car" speed="10.00" pos="246.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="154.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="246.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.70">
        <vehicle id="east" x="-153.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="247.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-153.00" angle="0.00" type="car" speed="10.00" pos="247.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="153.00" angle="180.00" type="car" speed="10.00" pos="247.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="153.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="247.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.80">
        <vehicle id="east" x="-152.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="248.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-152.00" angle="0.00" type="car" speed="10.00" pos="248.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="152.00" angle="180.00" type="car" speed="10.00" pos="248.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="152.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="248.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="24.90">
        <vehicle id="east" x="-151.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="249.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-151.00" angle="0.00" type="car" speed="10.00" pos="249.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="151.00" angle="180.00" type="car" speed="10.00" pos="249.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="151.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="249.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.00">
        <vehicle id="east" x="-150.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="250.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-150.00" angle="0.00" type="car" speed="10.00" pos="250.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="150.00" angle="180.00" type="car" speed="10.00" pos="250.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="150.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="250.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.10">
        <vehicle id="east" x="-149.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="251.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-149.00" angle="0.00" type="car" speed="10.00" pos="251.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="149.00" angle="180.00" type="car" speed="10.00" pos="251.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="149.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="251.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.20">
        <vehicle id="east" x="-148.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="252.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-148.00" angle="0.00" type="car" speed="10.00" pos="252.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="148.00" angle="180.00" type="car" speed="10.00" pos="252.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="148.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="252.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.30">
        <vehicle id="east" x="-147.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="253.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-147.00" angle="0.00" type="car" speed="10.00" pos="253.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="147.00" angle="180.00" type="car" speed="10.00" pos="253.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="147.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="253.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.40">
        <vehicle id="east" x="-146.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="254.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-146.00" angle="0.00" type="car" speed="10.00" pos="254.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="146.00" angle="180.00" type="car" speed="10.00" pos="254.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="146.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="254.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.50">
        <vehicle id="east" x="-145.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="255.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-145.00" angle="0.00" type="car" speed="10.00" pos="255.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="145.00" angle="180.00" type="car" speed="10.00" pos="255.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="145.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="255.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.60">
        <vehicle id="east" x="-144.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="256.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-144.00" angle="0.00" type="car" speed="10.00" pos="256.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="144.00" angle="180.00" type="car" speed="10.00" pos="256.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="144.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="256.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.70">
        <vehicle id="east" x="-143.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="257.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-143.00" angle="0.00" type="car" speed="10.00" pos="257.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="143.00" angle="180.00" type="car" speed="10.00" pos="257.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="143.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="257.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.80">
        <vehicle id="east" x="-142.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="258.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-142.00" angle="0.00" type="car" speed="10.00" pos="258.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="142.00" angle="180.00" type="car" speed="10.00" pos="258.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="142.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="258.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="25.90">
        <vehicle id="east" x="-141.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="259.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-141.00" angle="0.00" type="car" speed="10.00" pos="259.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="141.00" angle="180.00" type="car" speed="10.00" pos="259.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="141.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="259.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.00">
        <vehicle id="east" x="-140.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="260.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-140.00" angle="0.00" type="car" speed="10.00" pos="260.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="140.00" angle="180.00" type="car" speed="10.00" pos="260.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="140.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="260.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.10">
        <vehicle id="east" x="-139.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="261.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-139.00" angle="0.00" type="car" speed="10.00" pos="261.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="139.00" angle="180.00" type="car" speed="10.00" pos="261.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="139.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="261.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.20">
        <vehicle id="east" x="-138.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="262.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-138.00" angle="0.00" type="car" speed="10.00" pos="262.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="138.00" angle="180.00" type="car" speed="10.00" pos="262.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="138.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="262.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.30">
        <vehicle id="east" x="-137.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="263.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-137.00" angle="0.00" type="car" speed="10.00" pos="263.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="137.00" angle="180.00" type="car" speed="10.00" pos="263.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="137.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="263.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.40">
        <vehicle id="east" x="-136.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="264.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-136.00" angle="0.00" type="car" speed="10.00" pos="264.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="136.00" angle="180.00" type="car" speed="10.00" pos="264.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="136.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="264.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.50">
        <vehicle id="east" x="-135.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="265.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-135.00" angle="0.00" type="car" speed="10.00" pos="265.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="135.00" angle="180.00" type="car" speed="10.00" pos="265.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="135.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="265.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.60">
        <vehicle id="east" x="-134.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="266.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-134.00" angle="0.00" type="car" speed="10.00" pos="266.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="134.00" angle="180.00" type="car" speed="10.00" pos="266.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="134.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="266.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.70">
        <vehicle id="east" x="-133.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="267.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-133.00" angle="0.00" type="car" speed="10.00" pos="267.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="133.00" angle="180.00" type="car" speed="10.00" pos="267.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="133.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="267.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.80">
        <vehicle id="east" x="-132.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="268.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-132.00" angle="0.00" type="car" speed="10.00" pos="268.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="132.00" angle="180.00" type="car" speed="10.00" pos="268.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="132.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="268.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="26.90">
        <vehicle id="east" x="-131.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="269.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-131.00" angle="0.00" type="car" speed="10.00" pos="269.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="131.00" angle="180.00" type="car" speed="10.00" pos="269.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="131.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="269.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.00">
        <vehicle id="east" x="-130.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="270.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-130.00" angle="0.00" type="car" speed="10.00" pos="270.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="130.00" angle="180.00" type="car" speed="10.00" pos="270.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="130.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="270.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.10">
        <vehicle id="east" x="-129.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="271.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-129.00" angle="0.00" type="car" speed="10.00" pos="271.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="129.00" angle="180.00" type="car" speed="10.00" pos="271.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="129.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="271.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.20">
        <vehicle id="east" x="-128.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="272.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-128.00" angle="0.00" type="car" speed="10.00" pos="272.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="128.00" angle="180.00" type="car" speed="10.00" pos="272.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="128.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="272.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.30">
        <vehicle id="east" x="-127.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="273.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-127.00" angle="0.00" type="car" speed="10.00" pos="273.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="127.00" angle="180.00" type="car" speed="10.00" pos="273.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="127.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="273.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.40">
        <vehicle id="east" x="-126.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="274.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-126.00" angle="0.00" type="car" speed="10.00" pos="274.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="126.00" angle="180.00" type="car" speed="10.00" pos="274.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="126.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="274.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.50">
        <vehicle id="east" x="-125.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="275.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-125.00" angle="0.00" type="car" speed="10.00" pos="275.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="125.00" angle="180.00" type="car" speed="10.00" pos="275.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="125.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="275.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.60">
        <vehicle id="east" x="-124.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="276.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-124.00" angle="0.00" type="car" speed="10.00" pos="276.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="124.00" angle="180.00" type="car" speed="10.00" pos="276.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="124.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="276.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.70">
        <vehicle id="east" x="-123.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="277.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-123.00" angle="0.00" type="car" speed="10.00" pos="277.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="123.00" angle="180.00" type="car" speed="10.00" pos="277.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="123.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="277.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.80">
        <vehicle id="east" x="-122.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="278.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-122.00" angle="0.00" type="car" speed="10.00" pos="278.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="122.00" angle="180.00" type="car" speed="10.00" pos="278.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="122.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="278.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="27.90">
        <vehicle id="east" x="-121.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="279.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-121.00" angle="0.00" type="car" speed="10.00" pos="279.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="121.00" angle="180.00" type="car" speed="10.00" pos="279.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="121.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="279.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.00">
        <vehicle id="east" x="-120.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="280.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-120.00" angle="0.00" type="car" speed="10.00" pos="280.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="120.00" angle="180.00" type="car" speed="10.00" pos="280.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="120.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="280.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.10">
        <vehicle id="east" x="-119.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="281.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-119.00" angle="0.00" type="car" speed="10.00" pos="281.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="119.00" angle="180.00" type="car" speed="10.00" pos="281.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="119.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="281.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.20">
        <vehicle id="east" x="-118.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="282.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-118.00" angle="0.00" type="car" speed="10.00" pos="282.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="118.00" angle="180.00" type="car" speed="10.00" pos="282.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="118.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="282.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.30">
        <vehicle id="east" x="-117.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="283.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-117.00" angle="0.00" type="car" speed="10.00" pos="283.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="117.00" angle="180.00" type="car" speed="10.00" pos="283.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="117.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="283.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.40">
        <vehicle id="east" x="-116.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="284.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-116.00" angle="0.00" type="car" speed="10.00" pos="284.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="116.00" angle="180.00" type="car" speed="10.00" pos="284.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="116.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="284.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.50">
        <vehicle id="east" x="-115.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="285.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-115.00" angle="0.00" type="car" speed="10.00" pos="285.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="115.00" angle="180.00" type="car" speed="10.00" pos="285.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="115.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="285.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.60">
        <vehicle id="east" x="-114.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="286.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-114.00" angle="0.00" type="car" speed="10.00" pos="286.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="114.00" angle="180.00" type="car" speed="10.00" pos="286.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="114.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="286.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.70">
        <vehicle id="east" x="-113.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="287.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-113.00" angle="0.00" type="car" speed="10.00" pos="287.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="113.00" angle="180.00" type="car" speed="10.00" pos="287.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="113.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="287.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.80">
        <vehicle id="east" x="-112.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="288.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-112.00" angle="0.00" type="car" speed="10.00" pos="288.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="112.00" angle="180.00" type="car" speed="10.00" pos="288.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="112.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="288.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="28.90">
        <vehicle id="east" x="-111.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="289.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-111.00" angle="0.00" type="car" speed="10.00" pos="289.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="111.00" angle="180.00" type="car" speed="10.00" pos="289.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="111.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="289.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.00">
        <vehicle id="east" x="-110.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="290.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-110.00" angle="0.00" type="car" speed="10.00" pos="290.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="110.00" angle="180.00" type="car" speed="10.00" pos="290.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="110.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="290.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.10">
        <vehicle id="east" x="-109.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="291.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-109.00" angle="0.00" type="car" speed="10.00" pos="291.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="109.00" angle="180.00" type="car" speed="10.00" pos="291.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="109.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="291.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.20">
        <vehicle id="east" x="-108.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="292.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-108.00" angle="0.00" type="car" speed="10.00" pos="292.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="108.00" angle="180.00" type="car" speed="10.00" pos="292.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="108.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="292.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.30">
        <vehicle id="east" x="-107.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="293.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-107.00" angle="0.00" type="car" speed="10.00" pos="293.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="107.00" angle="180.00" type="car" speed="10.00" pos="293.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="107.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="293.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.40">
        <vehicle id="east" x="-106.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="294.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-106.00" angle="0.00" type="car" speed="10.00" pos="294.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="106.00" angle="180.00" type="car" speed="10.00" pos="294.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="106.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="294.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.50">
        <vehicle id="east" x="-105.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="295.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-105.00" angle="0.00" type="car" speed="10.00" pos="295.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="105.00" angle="180.00" type="car" speed="10.00" pos="295.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="105.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="295.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.60">
        <vehicle id="east" x="-104.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="296.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-104.00" angle="0.00" type="car" speed="10.00" pos="296.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="104.00" angle="180.00" type="car" speed="10.00" pos="296.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="104.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="296.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.70">
        <vehicle id="east" x="-103.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="297.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-103.00" angle="0.00" type="car" speed="10.00" pos="297.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="103.00" angle="180.00" type="car" speed="10.00" pos="297.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="103.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="297.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.80">
        <vehicle id="east" x="-102.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="298.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-102.00" angle="0.00" type="car" speed="10.00" pos="298.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="102.00" angle="180.00" type="car" speed="10.00" pos="298.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="102.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="298.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="29.90">
        <vehicle id="east" x="-101.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="299.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-101.00" angle="0.00" type="car" speed="10.00" pos="299.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="101.00" angle="180.00" type="car" speed="10.00" pos="299.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="101.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="299.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.00">
        <vehicle id="east" x="-100.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="300.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-100.00" angle="0.00" type="car" speed="10.00" pos="300.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="100.00" angle="180.00" type="car" speed="10.00" pos="300.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="100.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="300.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.10">
        <vehicle id="east" x="-99.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="301.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-99.00" angle="0.00" type="car" speed="10.00" pos="301.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="99.00" angle="180.00" type="car" speed="10.00" pos="301.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="99.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="301.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.20">
        <vehicle id="east" x="-98.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="302.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-98.00" angle="0.00" type="car" speed="10.00" pos="302.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="98.00" angle="180.00" type="car" speed="10.00" pos="302.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="98.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="302.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.30">
        <vehicle id="east" x="-97.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="303.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-97.00" angle="0.00" type="car" speed="10.00" pos="303.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="97.00" angle="180.00" type="car" speed="10.00" pos="303.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="97.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="303.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.40">
        <vehicle id="east" x="-96.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="304.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-96.00" angle="0.00" type="car" speed="10.00" pos="304.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="96.00" angle="180.00" type="car" speed="10.00" pos="304.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="96.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="304.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.50">
        <vehicle id="east" x="-95.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="305.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-95.00" angle="0.00" type="car" speed="10.00" pos="305.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="95.00" angle="180.00" type="car" speed="10.00" pos="305.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="95.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="305.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.60">
        <vehicle id="east" x="-94.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="306.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-94.00" angle="0.00" type="car" speed="10.00" pos="306.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="94.00" angle="180.00" type="car" speed="10.00" pos="306.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="94.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="306.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.70">
        <vehicle id="east" x="-93.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="307.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-93.00" angle="0.00" type="car" speed="10.00" pos="307.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="93.00" angle="180.00" type="car" speed="10.00" pos="307.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="93.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="307.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.80">
        <vehicle id="east" x="-92.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="308.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-92.00" angle="0.00" type="car" speed="10.00" pos="308.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="92.00" angle="180.00" type="car" speed="10.00" pos="308.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="92.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="308.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="30.90">
        <vehicle id="east" x="-91.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="309.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-91.00" angle="0.00" type="car" speed="10.00" pos="309.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="91.00" angle="180.00" type="car" speed="10.00" pos="309.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="91.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="309.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.00">
        <vehicle id="east" x="-90.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="310.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-90.00" angle="0.00" type="car" speed="10.00" pos="310.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="90.00" angle="180.00" type="car" speed="10.00" pos="310.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="90.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="310.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.10">
        <vehicle id="east" x="-89.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="311.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-89.00" angle="0.00" type="car" speed="10.00" pos="311.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="89.00" angle="180.00" type="car" speed="10.00" pos="311.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="89.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="311.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.20">
        <vehicle id="east" x="-88.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="312.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-88.00" angle="0.00" type="car" speed="10.00" pos="312.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="88.00" angle="180.00" type="car" speed="10.00" pos="312.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="88.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="312.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.30">
        <vehicle id="east" x="-87.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="313.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-87.00" angle="0.00" type="car" speed="10.00" pos="313.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="87.00" angle="180.00" type="car" speed="10.00" pos="313.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="87.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="313.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.40">
        <vehicle id="east" x="-86.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="314.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-86.00" angle="0.00" type="car" speed="10.00" pos="314.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="86.00" angle="180.00" type="car" speed="10.00" pos="314.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="86.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="314.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.50">
        <vehicle id="east" x="-85.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="315.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-85.00" angle="0.00" type="car" speed="10.00" pos="315.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="85.00" angle="180.00" type="car" speed="10.00" pos="315.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="85.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="315.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.60">
        <vehicle id="east" x="-84.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="316.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-84.00" angle="0.00" type="car" speed="10.00" pos="316.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="84.00" angle="180.00" type="car" speed="10.00" pos="316.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="84.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="316.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.70">
        <vehicle id="east" x="-83.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="317.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-83.00" angle="0.00" type="car" speed="10.00" pos="317.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="83.00" angle="180.00" type="car" speed="10.00" pos="317.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="83.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="317.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.80">
        <vehicle id="east" x="-82.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="318.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-82.00" angle="0.00" type="car" speed="10.00" pos="318.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="82.00" angle="180.00" type="car" speed="10.00" pos="318.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="82.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="318.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="31.90">
        <vehicle id="east" x="-81.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="319.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-81.00" angle="0.00" type="car" speed="10.00" pos="319.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="81.00" angle="180.00" type="car" speed="10.00" pos="319.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="81.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="319.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.00">
        <vehicle id="east" x="-80.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="320.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-80.00" angle="0.00" type="car" speed="10.00" pos="320.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="80.00" angle="180.00" type="car" speed="10.00" pos="320.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="80.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="320.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.10">
        <vehicle id="east" x="-79.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="321.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-79.00" angle="0.00" type="car" speed="10.00" pos="321.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="79.00" angle="180.00" type="car" speed="10.00" pos="321.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="79.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="321.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.20">
        <vehicle id="east" x="-78.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="322.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-78.00" angle="0.00" type="car" speed="10.00" pos="322.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="78.00" angle="180.00" type="car" speed="10.00" pos="322.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="78.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="322.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.30">
        <vehicle id="east" x="-77.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="323.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-77.00" angle="0.00" type="car" speed="10.00" pos="323.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="77.00" angle="180.00" type="car" speed="10.00" pos="323.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="77.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="323.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.40">
        <vehicle id="east" x="-76.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="324.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-76.00" angle="0.00" type="car" speed="10.00" pos="324.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="76.00" angle="180.00" type="car" speed="10.00" pos="324.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="76.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="324.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.50">
        <vehicle id="east" x="-75.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="325.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-75.00" angle="0.00" type="car" speed="10.00" pos="325.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="75.00" angle="180.00" type="car" speed="10.00" pos="325.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="75.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="325.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.60">
        <vehicle id="east" x="-74.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="326.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-74.00" angle="0.00" type="car" speed="10.00" pos="326.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="74.00" angle="180.00" type="car" speed="10.00" pos="326.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="74.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="326.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.70">
        <vehicle id="east" x="-73.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="327.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-73.00" angle="0.00" type="car" speed="10.00" pos="327.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="73.00" angle="180.00" type="car" speed="10.00" pos="327.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="73.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="327.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.80">
        <vehicle id="east" x="-72.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="328.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-72.00" angle="0.00" type="car" speed="10.00" pos="328.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="72.00" angle="180.00" type="car" speed="10.00" pos="328.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="72.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="328.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="32.90">
        <vehicle id="east" x="-71.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="329.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-71.00" angle="0.00" type="car" speed="10.00" pos="329.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="71.00" angle="180.00" type="car" speed="10.00" pos="329.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="71.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="329.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.00">
        <vehicle id="east" x="-70.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="330.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-70.00" angle="0.00" type="car" speed="10.00" pos="330.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="70.00" angle="180.00" type="car" speed="10.00" pos="330.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="70.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="330.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.10">
        <vehicle id="east" x="-69.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="331.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-69.00" angle="0.00" type="car" speed="10.00" pos="331.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="69.00" angle="180.00" type="car" speed="10.00" pos="331.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="69.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="331.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.20">
        <vehicle id="east" x="-68.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="332.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-68.00" angle="0.00" type="car" speed="10.00" pos="332.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="68.00" angle="180.00" type="car" speed="10.00" pos="332.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="68.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="332.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.30">
        <vehicle id="east" x="-67.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="333.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-67.00" angle="0.00" type="car" speed="10.00" pos="333.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="67.00" angle="180.00" type="car" speed="10.00" pos="333.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="67.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="333.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.40">
        <vehicle id="east" x="-66.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="334.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-66.00" angle="0.00" type="car" speed="10.00" pos="334.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="66.00" angle="180.00" type="car" speed="10.00" pos="334.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="66.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="334.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.50">
        <vehicle id="east" x="-65.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="335.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-65.00" angle="0.00" type="car" speed="10.00" pos="335.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="65.00" angle="180.00" type="car" speed="10.00" pos="335.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="65.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="335.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.60">
        <vehicle id="east" x="-64.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="336.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-64.00" angle="0.00" type="car" speed="10.00" pos="336.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="64.00" angle="180.00" type="car" speed="10.00" pos="336.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="64.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="336.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.70">
        <vehicle id="east" x="-63.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="337.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-63.00" angle="0.00" type="car" speed="10.00" pos="337.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="63.00" angle="180.00" type="car" speed="10.00" pos="337.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="63.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="337.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.80">
        <vehicle id="east" x="-62.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="338.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-62.00" angle="0.00" type="car" speed="10.00" pos="338.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="62.00" angle="180.00" type="car" speed="10.00" pos="338.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="62.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="338.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="33.90">
        <vehicle id="east" x="-61.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="339.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-61.00" angle="0.00" type="car" speed="10.00" pos="339.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="61.00" angle="180.00" type="car" speed="10.00" pos="339.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="61.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="339.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.00">
        <vehicle id="east" x="-60.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="340.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-60.00" angle="0.00" type="car" speed="10.00" pos="340.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="60.00" angle="180.00" type="car" speed="10.00" pos="340.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="60.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="340.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.10">
        <vehicle id="east" x="-59.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="341.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-59.00" angle="0.00" type="car" speed="10.00" pos="341.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="59.00" angle="180.00" type="car" speed="10.00" pos="341.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="59.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="341.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.20">
        <vehicle id="east" x="-58.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="342.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-58.00" angle="0.00" type="car" speed="10.00" pos="342.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="58.00" angle="180.00" type="car" speed="10.00" pos="342.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="58.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="342.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.30">
        <vehicle id="east" x="-57.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="343.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-57.00" angle="0.00" type="car" speed="10.00" pos="343.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="57.00" angle="180.00" type="car" speed="10.00" pos="343.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="57.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="343.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.40">
        <vehicle id="east" x="-56.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="344.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-56.00" angle="0.00" type="car" speed="10.00" pos="344.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="56.00" angle="180.00" type="car" speed="10.00" pos="344.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="56.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="344.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.50">
        <vehicle id="east" x="-55.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="345.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-55.00" angle="0.00" type="car" speed="10.00" pos="345.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="55.00" angle="180.00" type="car" speed="10.00" pos="345.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="55.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="345.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.60">
        <vehicle id="east" x="-54.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="346.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-54.00" angle="0.00" type="car" speed="10.00" pos="346.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="54.00" angle="180.00" type="car" speed="10.00" pos="346.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="54.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="346.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.70">
        <vehicle id="east" x="-53.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="347.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-53.00" angle="0.00" type="car" speed="10.00" pos="347.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="53.00" angle="180.00" type="car" speed="10.00" pos="347.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="53.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="347.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.80">
        <vehicle id="east" x="-52.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="348.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-52.00" angle="0.00" type="car" speed="10.00" pos="348.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="52.00" angle="180.00" type="car" speed="10.00" pos="348.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="52.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="348.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="34.90">
        <vehicle id="east" x="-51.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="349.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-51.00" angle="0.00" type="car" speed="10.00" pos="349.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="51.00" angle="180.00" type="car" speed="10.00" pos="349.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="51.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="349.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.00">
        <vehicle id="east" x="-50.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="350.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-50.00" angle="0.00" type="car" speed="10.00" pos="350.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="50.00" angle="180.00" type="car" speed="10.00" pos="350.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="50.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="350.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.10">
        <vehicle id="east" x="-49.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="351.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-49.00" angle="0.00" type="car" speed="10.00" pos="351.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="49.00" angle="180.00" type="car" speed="10.00" pos="351.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="49.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="351.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.20">
        <vehicle id="east" x="-48.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="352.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-48.00" angle="0.00" type="car" speed="10.00" pos="352.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="48.00" angle="180.00" type="car" speed="10.00" pos="352.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="48.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="352.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.30">
        <vehicle id="east" x="-47.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="353.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-47.00" angle="0.00" type="car" speed="10.00" pos="353.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="47.00" angle="180.00" type="car" speed="10.00" pos="353.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="47.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="353.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.40">
        <vehicle id="east" x="-46.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="354.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-46.00" angle="0.00" type="car" speed="10.00" pos="354.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="46.00" angle="180.00" type="car" speed="10.00" pos="354.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="46.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="354.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.50">
        <vehicle id="east" x="-45.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="355.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-45.00" angle="0.00" type="car" speed="10.00" pos="355.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="45.00" angle="180.00" type="car" speed="10.00" pos="355.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="45.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="355.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.60">
        <vehicle id="east" x="-44.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="356.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-44.00" angle="0.00" type="car" speed="10.00" pos="356.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="44.00" angle="180.00" type="car" speed="10.00" pos="356.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="44.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="356.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.70">
        <vehicle id="east" x="-43.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="357.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-43.00" angle="0.00" type="car" speed="10.00" pos="357.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="43.00" angle="180.00" type="car" speed="10.00" pos="357.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="43.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="357.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.80">
        <vehicle id="east" x="-42.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="358.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-42.00" angle="0.00" type="car" speed="10.00" pos="358.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="42.00" angle="180.00" type="car" speed="10.00" pos="358.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="42.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="358.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="35.90">
        <vehicle id="east" x="-41.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="359.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-41.00" angle="0.00" type="car" speed="10.00" pos="359.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="41.00" angle="180.00" type="car" speed="10.00" pos="359.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="41.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="359.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.00">
        <vehicle id="east" x="-40.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="360.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-40.00" angle="0.00" type="car" speed="10.00" pos="360.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="40.00" angle="180.00" type="car" speed="10.00" pos="360.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="40.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="360.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.10">
        <vehicle id="east" x="-39.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="361.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-39.00" angle="0.00" type="car" speed="10.00" pos="361.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="39.00" angle="180.00" type="car" speed="10.00" pos="361.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="39.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="361.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.20">
        <vehicle id="east" x="-38.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="362.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-38.00" angle="0.00" type="car" speed="10.00" pos="362.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="38.00" angle="180.00" type="car" speed="10.00" pos="362.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="38.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="362.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.30">
        <vehicle id="east" x="-37.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="363.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-37.00" angle="0.00" type="car" speed="10.00" pos="363.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="37.00" angle="180.00" type="car" speed="10.00" pos="363.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="37.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="363.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.40">
        <vehicle id="east" x="-36.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="364.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-36.00" angle="0.00" type="car" speed="10.00" pos="364.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="36.00" angle="180.00" type="car" speed="10.00" pos="364.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="36.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="364.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.50">
        <vehicle id="east" x="-35.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="365.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-35.00" angle="0.00" type="car" speed="10.00" pos="365.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="35.00" angle="180.00" type="car" speed="10.00" pos="365.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="35.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="365.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.60">
        <vehicle id="east" x="-34.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="366.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-34.00" angle="0.00" type="car" speed="10.00" pos="366.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="34.00" angle="180.00" type="car" speed="10.00" pos="366.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="34.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="366.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.70">
        <vehicle id="east" x="-33.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="367.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-33.00" angle="0.00" type="car" speed="10.00" pos="367.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="33.00" angle="180.00" type="car" speed="10.00" pos="367.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="33.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="367.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.80">
        <vehicle id="east" x="-32.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="368.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-32.00" angle="0.00" type="car" speed="10.00" pos="368.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="32.00" angle="180.00" type="car" speed="10.00" pos="368.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="32.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="368.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="36.90">
        <vehicle id="east" x="-31.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="369.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-31.00" angle="0.00" type="car" speed="10.00" pos="369.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="31.00" angle="180.00" type="car" speed="10.00" pos="369.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="31.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="369.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.00">
        <vehicle id="east" x="-30.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="370.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-30.00" angle="0.00" type="car" speed="10.00" pos="370.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="30.00" angle="180.00" type="car" speed="10.00" pos="370.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="30.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="370.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.10">
        <vehicle id="east" x="-29.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="371.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-29.00" angle="0.00" type="car" speed="10.00" pos="371.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="29.00" angle="180.00" type="car" speed="10.00" pos="371.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="29.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="371.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.20">
        <vehicle id="east" x="-28.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="372.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-28.00" angle="0.00" type="car" speed="10.00" pos="372.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="28.00" angle="180.00" type="car" speed="10.00" pos="372.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="28.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="372.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.30">
        <vehicle id="east" x="-27.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="373.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-27.00" angle="0.00" type="car" speed="10.00" pos="373.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="27.00" angle="180.00" type="car" speed="10.00" pos="373.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="27.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="373.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.40">
        <vehicle id="east" x="-26.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="374.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-26.00" angle="0.00" type="car" speed="10.00" pos="374.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="26.00" angle="180.00" type="car" speed="10.00" pos="374.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="26.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="374.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.50">
        <vehicle id="east" x="-25.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="375.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-25.00" angle="0.00" type="car" speed="10.00" pos="375.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="25.00" angle="180.00" type="car" speed="10.00" pos="375.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="25.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="375.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.60">
        <vehicle id="east" x="-24.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="376.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-24.00" angle="0.00" type="car" speed="10.00" pos="376.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="24.00" angle="180.00" type="car" speed="10.00" pos="376.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="24.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="376.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.70">
        <vehicle id="east" x="-23.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="377.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-23.00" angle="0.00" type="car" speed="10.00" pos="377.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="23.00" angle="180.00" type="car" speed="10.00" pos="377.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="23.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="377.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.80">
        <vehicle id="east" x="-22.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="378.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-22.00" angle="0.00" type="car" speed="10.00" pos="378.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="22.00" angle="180.00" type="car" speed="10.00" pos="378.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="22.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="378.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="37.90">
        <vehicle id="east" x="-21.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="379.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-21.00" angle="0.00" type="car" speed="10.00" pos="379.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="21.00" angle="180.00" type="car" speed="10.00" pos="379.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="21.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="379.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.00">
        <vehicle id="east" x="-20.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="380.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-20.00" angle="0.00" type="car" speed="10.00" pos="380.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="20.00" angle="180.00" type="car" speed="10.00" pos="380.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="20.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="380.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.10">
        <vehicle id="east" x="-19.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="381.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-19.00" angle="0.00" type="car" speed="10.00" pos="381.00" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="19.00" angle="180.00" type="car" speed="10.00" pos="381.00" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="19.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="381.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.20">
        <vehicle id="east" x="-18.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="382.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-18.01" angle="0.00" type="car" speed="9.91" pos="381.99" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="18.01" angle="180.00" type="car" speed="9.91" pos="381.99" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="18.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="382.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.30">
        <vehicle id="east" x="-17.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="383.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-17.06" angle="0.00" type="car" speed="9.46" pos="382.94" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="17.06" angle="180.00" type="car" speed="9.46" pos="382.94" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="17.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="383.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.40">
        <vehicle id="east" x="-16.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="384.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-16.16" angle="0.00" type="car" speed="9.01" pos="383.84" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="16.16" angle="180.00" type="car" speed="9.01" pos="383.84" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="16.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="384.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.50">
        <vehicle id="east" x="-15.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="385.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-15.31" angle="0.00" type="car" speed="8.56" pos="384.69" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="15.31" angle="180.00" type="car" speed="8.56" pos="384.69" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="15.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="385.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.60">
        <vehicle id="east" x="-14.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="386.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-14.50" angle="0.00" type="car" speed="8.11" pos="385.50" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="14.50" angle="180.00" type="car" speed="8.11" pos="385.50" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="14.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="386.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.70">
        <vehicle id="east" x="-13.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="387.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-13.73" angle="0.00" type="car" speed="7.66" pos="386.27" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="13.73" angle="180.00" type="car" speed="7.66" pos="386.27" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="13.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="387.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.80">
        <vehicle id="east" x="-12.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="388.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-13.01" angle="0.00" type="car" speed="7.21" pos="386.99" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="13.01" angle="180.00" type="car" speed="7.21" pos="386.99" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="12.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="388.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="38.90">
        <vehicle id="east" x="-11.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="389.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-12.34" angle="0.00" type="car" speed="6.76" pos="387.66" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="12.34" angle="180.00" type="car" speed="6.76" pos="387.66" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="11.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="389.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="39.00">
        <vehicle id="east" x="-10.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="390.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-11.70" angle="0.00" type="car" speed="6.31" pos="388.30" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="11.70" angle="180.00" type="car" speed="6.31" pos="388.30" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="10.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="390.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="39.10">
        <vehicle id="east" x="-9.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="391.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-11.12" angle="0.00" type="car" speed="5.86" pos="388.88" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="11.12" angle="180.00" type="car" speed="5.86" pos="388.88" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="9.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="391.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="39.20">
        <vehicle id="east" x="-8.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="392.00" lane="WC_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-10.58" angle="0.00" type="car" speed="5.41" pos="389.42" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="10.58" angle="180.00" type="car" speed="5.41" pos="389.42" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="8.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="392.00" lane="EC_0" slope="0.00"/>
    </timestep>
    <timestep time="39.30">
        <vehicle id="east" x="-7.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="0.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-10.08" angle="0.00" type="car" speed="4.96" pos="389.92" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="10.08" angle="180.00" type="car" speed="4.96" pos="389.92" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="7.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="0.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="39.40">
        <vehicle id="east" x="-6.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="1.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-9.59" angle="0.00" type="car" speed="4.96" pos="390.41" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="9.59" angle="180.00" type="car" speed="4.96" pos="390.41" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="6.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="1.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="39.50">
        <vehicle id="east" x="-5.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="2.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-9.09" angle="0.00" type="car" speed="4.96" pos="390.91" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="9.09" angle="180.00" type="car" speed="4.96" pos="390.91" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="5.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="2.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="39.60">
        <vehicle id="east" x="-4.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="3.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-8.60" angle="0.00" type="car" speed="4.96" pos="391.40" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="8.60" angle="180.00" type="car" speed="4.96" pos="391.40" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="4.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="3.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="39.70">
        <vehicle id="east" x="-3.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="4.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-8.13" angle="0.00" type="car" speed="4.61" pos="391.87" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="8.13" angle="180.00" type="car" speed="4.61" pos="391.87" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="3.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="4.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="39.80">
        <vehicle id="east" x="-2.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="5.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-7.72" angle="0.00" type="car" speed="4.16" pos="392.28" lane="SC_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="7.72" angle="180.00" type="car" speed="4.16" pos="392.28" lane="NC_0" slope="0.00"/>
        <vehicle id="west" x="2.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="5.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="39.90">
        <vehicle id="east" x="-1.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="6.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-7.35" angle="0.00" type="car" speed="3.71" pos="0.15" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="7.35" angle="180.00" type="car" speed="3.71" pos="0.15" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="1.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="6.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.00">
        <vehicle id="east" x="0.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="7.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-7.02" angle="0.00" type="car" speed="3.26" pos="0.48" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="7.02" angle="180.00" type="car" speed="3.26" pos="0.48" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="0.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="7.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.10">
        <vehicle id="east" x="1.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="8.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-6.74" angle="0.00" type="car" speed="2.81" pos="0.76" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="6.74" angle="180.00" type="car" speed="2.81" pos="0.76" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-1.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="8.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.20">
        <vehicle id="east" x="2.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="9.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-6.51" angle="0.00" type="car" speed="2.36" pos="0.99" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="6.51" angle="180.00" type="car" speed="2.36" pos="0.99" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-2.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="9.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.30">
        <vehicle id="east" x="3.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="10.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-6.31" angle="0.00" type="car" speed="1.91" pos="1.19" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="6.31" angle="180.00" type="car" speed="1.91" pos="1.19" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-3.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="10.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.40">
        <vehicle id="east" x="4.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="11.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-6.17" angle="0.00" type="car" speed="1.46" pos="1.33" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="6.17" angle="180.00" type="car" speed="1.46" pos="1.33" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-4.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="11.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.50">
        <vehicle id="east" x="5.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="12.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-6.07" angle="0.00" type="car" speed="1.01" pos="1.43" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="6.07" angle="180.00" type="car" speed="1.01" pos="1.43" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-5.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="12.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.60">
        <vehicle id="east" x="6.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="13.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-6.01" angle="0.00" type="car" speed="0.56" pos="1.49" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="6.01" angle="180.00" type="car" speed="0.56" pos="1.49" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-6.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="13.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.70">
        <vehicle id="east" x="7.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="14.50" lane=":C_10_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-6.00" angle="0.00" type="car" speed="0.11" pos="1.50" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="6.00" angle="180.00" type="car" speed="0.11" pos="1.50" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-7.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="14.50" lane=":C_4_0" slope="0.00"/>
    </timestep>
    <timestep time="40.80">
        <vehicle id="east" x="8.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="0.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-6.00" angle="0.00" type="car" speed="0.00" pos="1.50" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="6.00" angle="180.00" type="car" speed="0.00" pos="1.50" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-8.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="0.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="40.90">
        <vehicle id="east" x="9.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="1.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-5.97" angle="0.00" type="car" speed="0.26" pos="1.53" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="5.97" angle="180.00" type="car" speed="0.26" pos="1.53" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-9.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="1.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.00">
        <vehicle id="east" x="10.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="2.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-5.92" angle="0.00" type="car" speed="0.52" pos="1.58" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="5.92" angle="180.00" type="car" speed="0.52" pos="1.58" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-10.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="2.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.10">
        <vehicle id="east" x="11.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="3.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-5.84" angle="0.00" type="car" speed="0.78" pos="1.66" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="5.84" angle="180.00" type="car" speed="0.78" pos="1.66" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-11.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="3.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.20">
        <vehicle id="east" x="12.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="4.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-5.74" angle="0.00" type="car" speed="1.04" pos="1.76" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="5.74" angle="180.00" type="car" speed="1.04" pos="1.76" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-12.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="4.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.30">
        <vehicle id="east" x="13.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="5.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-5.61" angle="0.00" type="car" speed="1.30" pos="1.89" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="5.61" angle="180.00" type="car" speed="1.30" pos="1.89" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-13.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="5.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.40">
        <vehicle id="east" x="14.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="6.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-5.46" angle="0.00" type="car" speed="1.56" pos="2.05" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="5.46" angle="180.00" type="car" speed="1.56" pos="2.05" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-14.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="6.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.50">
        <vehicle id="east" x="15.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="7.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-5.27" angle="0.00" type="car" speed="1.82" pos="2.23" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="5.27" angle="180.00" type="car" speed="1.82" pos="2.23" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-15.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="7.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.60">
        <vehicle id="east" x="16.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="8.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-5.06" angle="0.00" type="car" speed="2.08" pos="2.44" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="5.06" angle="180.00" type="car" speed="2.08" pos="2.44" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-16.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="8.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.70">
        <vehicle id="east" x="17.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="9.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-4.83" angle="0.00" type="car" speed="2.34" pos="2.67" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="4.83" angle="180.00" type="car" speed="2.34" pos="2.67" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-17.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="9.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.80">
        <vehicle id="east" x="18.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="10.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-4.57" angle="0.00" type="car" speed="2.60" pos="2.93" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="4.57" angle="180.00" type="car" speed="2.60" pos="2.93" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-18.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="10.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="41.90">
        <vehicle id="east" x="19.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="11.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-4.29" angle="0.00" type="car" speed="2.86" pos="3.22" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="4.29" angle="180.00" type="car" speed="2.86" pos="3.22" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-19.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="11.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.00">
        <vehicle id="east" x="20.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="12.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-3.97" angle="0.00" type="car" speed="3.12" pos="3.53" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="3.97" angle="180.00" type="car" speed="3.12" pos="3.53" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-20.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="12.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.10">
        <vehicle id="east" x="21.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="13.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-3.64" angle="0.00" type="car" speed="3.38" pos="3.87" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="3.64" angle="180.00" type="car" speed="3.38" pos="3.87" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-21.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="13.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.20">
        <vehicle id="east" x="22.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="14.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-3.27" angle="0.00" type="car" speed="3.64" pos="4.23" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="3.27" angle="180.00" type="car" speed="3.64" pos="4.23" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-22.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="14.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.30">
        <vehicle id="east" x="23.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="15.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-2.88" angle="0.00" type="car" speed="3.90" pos="4.62" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="2.88" angle="180.00" type="car" speed="3.90" pos="4.62" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-23.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="15.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.40">
        <vehicle id="east" x="24.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="16.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-2.47" angle="0.00" type="car" speed="4.16" pos="5.03" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="2.47" angle="180.00" type="car" speed="4.16" pos="5.03" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-24.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="16.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.50">
        <vehicle id="east" x="25.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="17.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-2.02" angle="0.00" type="car" speed="4.42" pos="5.48" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="2.02" angle="180.00" type="car" speed="4.42" pos="5.48" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-25.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="17.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.60">
        <vehicle id="east" x="26.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="18.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-1.56" angle="0.00" type="car" speed="4.68" pos="5.94" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="1.56" angle="180.00" type="car" speed="4.68" pos="5.94" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-26.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="18.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.70">
        <vehicle id="east" x="27.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="19.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-1.06" angle="0.00" type="car" speed="4.94" pos="6.44" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="1.06" angle="180.00" type="car" speed="4.94" pos="6.44" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-27.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="19.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.80">
        <vehicle id="east" x="28.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="20.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="-0.54" angle="0.00" type="car" speed="5.20" pos="6.96" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="0.54" angle="180.00" type="car" speed="5.20" pos="6.96" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-28.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="20.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="42.90">
        <vehicle id="east" x="29.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="21.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="0.00" angle="0.00" type="car" speed="5.46" pos="7.50" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-0.00" angle="180.00" type="car" speed="5.46" pos="7.50" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-29.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="21.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.00">
        <vehicle id="east" x="30.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="22.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="0.58" angle="0.00" type="car" speed="5.72" pos="8.08" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-0.58" angle="180.00" type="car" speed="5.72" pos="8.08" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-30.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="22.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.10">
        <vehicle id="east" x="31.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="23.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="1.17" angle="0.00" type="car" speed="5.98" pos="8.67" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-1.17" angle="180.00" type="car" speed="5.98" pos="8.67" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-31.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="23.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.20">
        <vehicle id="east" x="32.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="24.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="1.80" angle="0.00" type="car" speed="6.24" pos="9.30" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-1.80" angle="180.00" type="car" speed="6.24" pos="9.30" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-32.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="24.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.30">
        <vehicle id="east" x="33.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="25.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="2.45" angle="0.00" type="car" speed="6.50" pos="9.95" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-2.45" angle="180.00" type="car" speed="6.50" pos="9.95" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-33.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="25.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.40">
        <vehicle id="east" x="34.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="26.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="3.12" angle="0.00" type="car" speed="6.76" pos="10.62" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-3.12" angle="180.00" type="car" speed="6.76" pos="10.62" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-34.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="26.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.50">
        <vehicle id="east" x="35.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="27.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="3.83" angle="0.00" type="car" speed="7.02" pos="11.33" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-3.83" angle="180.00" type="car" speed="7.02" pos="11.33" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-35.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="27.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.60">
        <vehicle id="east" x="36.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="28.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="4.55" angle="0.00" type="car" speed="7.28" pos="12.05" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-4.55" angle="180.00" type="car" speed="7.28" pos="12.05" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-36.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="28.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.70">
        <vehicle id="east" x="37.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="29.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="5.31" angle="0.00" type="car" speed="7.54" pos="12.81" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-5.31" angle="180.00" type="car" speed="7.54" pos="12.81" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-37.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="29.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.80">
        <vehicle id="east" x="38.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="30.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="6.09" angle="0.00" type="car" speed="7.80" pos="13.59" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-6.09" angle="180.00" type="car" speed="7.80" pos="13.59" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-38.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="30.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="43.90">
        <vehicle id="east" x="39.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="31.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="6.89" angle="0.00" type="car" speed="8.06" pos="14.39" lane=":C_7_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-6.89" angle="180.00" type="car" speed="8.06" pos="14.39" lane=":C_1_0" slope="0.00"/>
        <vehicle id="west" x="-39.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="31.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.00">
        <vehicle id="east" x="40.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="32.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="7.73" angle="0.00" type="car" speed="8.32" pos="0.23" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-7.73" angle="180.00" type="car" speed="8.32" pos="0.23" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-40.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="32.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.10">
        <vehicle id="east" x="41.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="33.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="8.58" angle="0.00" type="car" speed="8.58" pos="1.08" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-8.58" angle="180.00" type="car" speed="8.58" pos="1.08" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-41.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="33.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.20">
        <vehicle id="east" x="42.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="34.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="9.47" angle="0.00" type="car" speed="8.84" pos="1.97" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-9.47" angle="180.00" type="car" speed="8.84" pos="1.97" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-42.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="34.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.30">
        <vehicle id="east" x="43.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="35.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="10.38" angle="0.00" type="car" speed="9.10" pos="2.88" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-10.38" angle="180.00" type="car" speed="9.10" pos="2.88" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-43.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="35.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.40">
        <vehicle id="east" x="44.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="36.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="11.31" angle="0.00" type="car" speed="9.36" pos="3.81" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-11.31" angle="180.00" type="car" speed="9.36" pos="3.81" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-44.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="36.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.50">
        <vehicle id="east" x="45.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="37.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="12.28" angle="0.00" type="car" speed="9.62" pos="4.78" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-12.28" angle="180.00" type="car" speed="9.62" pos="4.78" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-45.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="37.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.60">
        <vehicle id="east" x="46.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="38.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="13.26" angle="0.00" type="car" speed="9.88" pos="5.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-13.26" angle="180.00" type="car" speed="9.88" pos="5.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-46.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="38.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.70">
        <vehicle id="east" x="47.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="39.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="14.26" angle="0.00" type="car" speed="10.00" pos="6.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-14.26" angle="180.00" type="car" speed="10.00" pos="6.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-47.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="39.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.80">
        <vehicle id="east" x="48.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="40.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="15.26" angle="0.00" type="car" speed="10.00" pos="7.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-15.26" angle="180.00" type="car" speed="10.00" pos="7.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-48.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="40.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="44.90">
        <vehicle id="east" x="49.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="41.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="16.26" angle="0.00" type="car" speed="10.00" pos="8.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-16.26" angle="180.00" type="car" speed="10.00" pos="8.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-49.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="41.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.00">
        <vehicle id="east" x="50.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="42.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="17.26" angle="0.00" type="car" speed="10.00" pos="9.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-17.26" angle="180.00" type="car" speed="10.00" pos="9.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-50.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="42.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.10">
        <vehicle id="east" x="51.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="43.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="18.26" angle="0.00" type="car" speed="10.00" pos="10.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-18.26" angle="180.00" type="car" speed="10.00" pos="10.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-51.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="43.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.20">
        <vehicle id="east" x="52.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="44.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="19.26" angle="0.00" type="car" speed="10.00" pos="11.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-19.26" angle="180.00" type="car" speed="10.00" pos="11.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-52.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="44.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.30">
        <vehicle id="east" x="53.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="45.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="20.26" angle="0.00" type="car" speed="10.00" pos="12.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-20.26" angle="180.00" type="car" speed="10.00" pos="12.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-53.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="45.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.40">
        <vehicle id="east" x="54.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="46.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="21.26" angle="0.00" type="car" speed="10.00" pos="13.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-21.26" angle="180.00" type="car" speed="10.00" pos="13.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-54.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="46.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.50">
        <vehicle id="east" x="55.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="47.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="22.26" angle="0.00" type="car" speed="10.00" pos="14.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-22.26" angle="180.00" type="car" speed="10.00" pos="14.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-55.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="47.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.60">
        <vehicle id="east" x="56.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="48.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="23.26" angle="0.00" type="car" speed="10.00" pos="15.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-23.26" angle="180.00" type="car" speed="10.00" pos="15.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-56.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="48.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.70">
        <vehicle id="east" x="57.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="49.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="24.26" angle="0.00" type="car" speed="10.00" pos="16.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-24.26" angle="180.00" type="car" speed="10.00" pos="16.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-57.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="49.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.80">
        <vehicle id="east" x="58.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="50.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="25.26" angle="0.00" type="car" speed="10.00" pos="17.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-25.26" angle="180.00" type="car" speed="10.00" pos="17.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-58.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="50.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="45.90">
        <vehicle id="east" x="59.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="51.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="26.26" angle="0.00" type="car" speed="10.00" pos="18.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-26.26" angle="180.00" type="car" speed="10.00" pos="18.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-59.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="51.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.00">
        <vehicle id="east" x="60.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="52.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="27.26" angle="0.00" type="car" speed="10.00" pos="19.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-27.26" angle="180.00" type="car" speed="10.00" pos="19.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-60.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="52.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.10">
        <vehicle id="east" x="61.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="53.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="28.26" angle="0.00" type="car" speed="10.00" pos="20.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-28.26" angle="180.00" type="car" speed="10.00" pos="20.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-61.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="53.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.20">
        <vehicle id="east" x="62.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="54.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="29.26" angle="0.00" type="car" speed="10.00" pos="21.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-29.26" angle="180.00" type="car" speed="10.00" pos="21.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-62.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="54.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.30">
        <vehicle id="east" x="63.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="55.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="30.26" angle="0.00" type="car" speed="10.00" pos="22.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-30.26" angle="180.00" type="car" speed="10.00" pos="22.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-63.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="55.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.40">
        <vehicle id="east" x="64.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="56.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="31.26" angle="0.00" type="car" speed="10.00" pos="23.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-31.26" angle="180.00" type="car" speed="10.00" pos="23.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-64.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="56.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.50">
        <vehicle id="east" x="65.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="57.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="32.26" angle="0.00" type="car" speed="10.00" pos="24.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-32.26" angle="180.00" type="car" speed="10.00" pos="24.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-65.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="57.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.60">
        <vehicle id="east" x="66.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="58.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="33.26" angle="0.00" type="car" speed="10.00" pos="25.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-33.26" angle="180.00" type="car" speed="10.00" pos="25.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-66.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="58.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.70">
        <vehicle id="east" x="67.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="59.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="34.26" angle="0.00" type="car" speed="10.00" pos="26.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-34.26" angle="180.00" type="car" speed="10.00" pos="26.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-67.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="59.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.80">
        <vehicle id="east" x="68.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="60.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="35.26" angle="0.00" type="car" speed="10.00" pos="27.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-35.26" angle="180.00" type="car" speed="10.00" pos="27.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-68.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="60.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="46.90">
        <vehicle id="east" x="69.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="61.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="36.26" angle="0.00" type="car" speed="10.00" pos="28.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-36.26" angle="180.00" type="car" speed="10.00" pos="28.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-69.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="61.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.00">
        <vehicle id="east" x="70.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="62.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="37.26" angle="0.00" type="car" speed="10.00" pos="29.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-37.26" angle="180.00" type="car" speed="10.00" pos="29.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-70.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="62.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.10">
        <vehicle id="east" x="71.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="63.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="38.26" angle="0.00" type="car" speed="10.00" pos="30.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-38.26" angle="180.00" type="car" speed="10.00" pos="30.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-71.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="63.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.20">
        <vehicle id="east" x="72.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="64.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="39.26" angle="0.00" type="car" speed="10.00" pos="31.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-39.26" angle="180.00" type="car" speed="10.00" pos="31.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-72.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="64.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.30">
        <vehicle id="east" x="73.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="65.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="40.26" angle="0.00" type="car" speed="10.00" pos="32.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-40.26" angle="180.00" type="car" speed="10.00" pos="32.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-73.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="65.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.40">
        <vehicle id="east" x="74.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="66.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="41.26" angle="0.00" type="car" speed="10.00" pos="33.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-41.26" angle="180.00" type="car" speed="10.00" pos="33.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-74.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="66.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.50">
        <vehicle id="east" x="75.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="67.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="42.26" angle="0.00" type="car" speed="10.00" pos="34.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-42.26" angle="180.00" type="car" speed="10.00" pos="34.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-75.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="67.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.60">
        <vehicle id="east" x="76.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="68.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="43.26" angle="0.00" type="car" speed="10.00" pos="35.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-43.26" angle="180.00" type="car" speed="10.00" pos="35.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-76.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="68.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.70">
        <vehicle id="east" x="77.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="69.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="44.26" angle="0.00" type="car" speed="10.00" pos="36.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-44.26" angle="180.00" type="car" speed="10.00" pos="36.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-77.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="69.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.80">
        <vehicle id="east" x="78.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="70.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="45.26" angle="0.00" type="car" speed="10.00" pos="37.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-45.26" angle="180.00" type="car" speed="10.00" pos="37.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-78.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="70.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="47.90">
        <vehicle id="east" x="79.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="71.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="46.26" angle="0.00" type="car" speed="10.00" pos="38.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-46.26" angle="180.00" type="car" speed="10.00" pos="38.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-79.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="71.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.00">
        <vehicle id="east" x="80.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="72.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="47.26" angle="0.00" type="car" speed="10.00" pos="39.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-47.26" angle="180.00" type="car" speed="10.00" pos="39.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-80.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="72.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.10">
        <vehicle id="east" x="81.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="73.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="48.26" angle="0.00" type="car" speed="10.00" pos="40.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-48.26" angle="180.00" type="car" speed="10.00" pos="40.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-81.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="73.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.20">
        <vehicle id="east" x="82.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="74.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="49.26" angle="0.00" type="car" speed="10.00" pos="41.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-49.26" angle="180.00" type="car" speed="10.00" pos="41.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-82.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="74.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.30">
        <vehicle id="east" x="83.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="75.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="50.26" angle="0.00" type="car" speed="10.00" pos="42.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-50.26" angle="180.00" type="car" speed="10.00" pos="42.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-83.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="75.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.40">
        <vehicle id="east" x="84.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="76.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="51.26" angle="0.00" type="car" speed="10.00" pos="43.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-51.26" angle="180.00" type="car" speed="10.00" pos="43.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-84.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="76.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.50">
        <vehicle id="east" x="85.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="77.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="52.26" angle="0.00" type="car" speed="10.00" pos="44.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-52.26" angle="180.00" type="car" speed="10.00" pos="44.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-85.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="77.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.60">
        <vehicle id="east" x="86.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="78.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="53.26" angle="0.00" type="car" speed="10.00" pos="45.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-53.26" angle="180.00" type="car" speed="10.00" pos="45.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-86.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="78.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.70">
        <vehicle id="east" x="87.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="79.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="54.26" angle="0.00" type="car" speed="10.00" pos="46.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-54.26" angle="180.00" type="car" speed="10.00" pos="46.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-87.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="79.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.80">
        <vehicle id="east" x="88.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="80.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="55.26" angle="0.00" type="car" speed="10.00" pos="47.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-55.26" angle="180.00" type="car" speed="10.00" pos="47.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-88.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="80.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="48.90">
        <vehicle id="east" x="89.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="81.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="56.26" angle="0.00" type="car" speed="10.00" pos="48.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-56.26" angle="180.00" type="car" speed="10.00" pos="48.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-89.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="81.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.00">
        <vehicle id="east" x="90.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="82.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="57.26" angle="0.00" type="car" speed="10.00" pos="49.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-57.26" angle="180.00" type="car" speed="10.00" pos="49.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-90.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="82.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.10">
        <vehicle id="east" x="91.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="83.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="58.26" angle="0.00" type="car" speed="10.00" pos="50.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-58.26" angle="180.00" type="car" speed="10.00" pos="50.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-91.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="83.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.20">
        <vehicle id="east" x="92.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="84.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="59.26" angle="0.00" type="car" speed="10.00" pos="51.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-59.26" angle="180.00" type="car" speed="10.00" pos="51.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-92.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="84.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.30">
        <vehicle id="east" x="93.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="85.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="60.26" angle="0.00" type="car" speed="10.00" pos="52.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-60.26" angle="180.00" type="car" speed="10.00" pos="52.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-93.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="85.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.40">
        <vehicle id="east" x="94.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="86.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="61.26" angle="0.00" type="car" speed="10.00" pos="53.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-61.26" angle="180.00" type="car" speed="10.00" pos="53.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-94.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="86.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.50">
        <vehicle id="east" x="95.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="87.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="62.26" angle="0.00" type="car" speed="10.00" pos="54.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-62.26" angle="180.00" type="car" speed="10.00" pos="54.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-95.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="87.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.60">
        <vehicle id="east" x="96.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="88.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="63.26" angle="0.00" type="car" speed="10.00" pos="55.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-63.26" angle="180.00" type="car" speed="10.00" pos="55.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-96.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="88.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.70">
        <vehicle id="east" x="97.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="89.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="64.26" angle="0.00" type="car" speed="10.00" pos="56.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-64.26" angle="180.00" type="car" speed="10.00" pos="56.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-97.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="89.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.80">
        <vehicle id="east" x="98.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="90.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="65.26" angle="0.00" type="car" speed="10.00" pos="57.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-65.26" angle="180.00" type="car" speed="10.00" pos="57.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-98.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="90.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="49.90">
        <vehicle id="east" x="99.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="91.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="66.26" angle="0.00" type="car" speed="10.00" pos="58.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-66.26" angle="180.00" type="car" speed="10.00" pos="58.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-99.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="91.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.00">
        <vehicle id="east" x="100.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="92.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="67.26" angle="0.00" type="car" speed="10.00" pos="59.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-67.26" angle="180.00" type="car" speed="10.00" pos="59.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-100.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="92.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.10">
        <vehicle id="east" x="101.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="93.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="68.26" angle="0.00" type="car" speed="10.00" pos="60.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-68.26" angle="180.00" type="car" speed="10.00" pos="60.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-101.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="93.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.20">
        <vehicle id="east" x="102.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="94.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="69.26" angle="0.00" type="car" speed="10.00" pos="61.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-69.26" angle="180.00" type="car" speed="10.00" pos="61.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-102.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="94.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.30">
        <vehicle id="east" x="103.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="95.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="70.26" angle="0.00" type="car" speed="10.00" pos="62.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-70.26" angle="180.00" type="car" speed="10.00" pos="62.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-103.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="95.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.40">
        <vehicle id="east" x="104.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="96.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="71.26" angle="0.00" type="car" speed="10.00" pos="63.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-71.26" angle="180.00" type="car" speed="10.00" pos="63.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-104.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="96.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.50">
        <vehicle id="east" x="105.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="97.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="72.26" angle="0.00" type="car" speed="10.00" pos="64.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-72.26" angle="180.00" type="car" speed="10.00" pos="64.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-105.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="97.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.60">
        <vehicle id="east" x="106.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="98.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="73.26" angle="0.00" type="car" speed="10.00" pos="65.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-73.26" angle="180.00" type="car" speed="10.00" pos="65.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-106.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="98.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.70">
        <vehicle id="east" x="107.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="99.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="74.26" angle="0.00" type="car" speed="10.00" pos="66.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-74.26" angle="180.00" type="car" speed="10.00" pos="66.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-107.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="99.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.80">
        <vehicle id="east" x="108.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="100.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="75.26" angle="0.00" type="car" speed="10.00" pos="67.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-75.26" angle="180.00" type="car" speed="10.00" pos="67.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-108.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="100.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="50.90">
        <vehicle id="east" x="109.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="101.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="76.26" angle="0.00" type="car" speed="10.00" pos="68.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-76.26" angle="180.00" type="car" speed="10.00" pos="68.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-109.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="101.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.00">
        <vehicle id="east" x="110.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="102.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="77.26" angle="0.00" type="car" speed="10.00" pos="69.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-77.26" angle="180.00" type="car" speed="10.00" pos="69.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-110.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="102.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.10">
        <vehicle id="east" x="111.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="103.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="78.26" angle="0.00" type="car" speed="10.00" pos="70.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-78.26" angle="180.00" type="car" speed="10.00" pos="70.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-111.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="103.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.20">
        <vehicle id="east" x="112.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="104.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="79.26" angle="0.00" type="car" speed="10.00" pos="71.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-79.26" angle="180.00" type="car" speed="10.00" pos="71.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-112.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="104.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.30">
        <vehicle id="east" x="113.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="105.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="80.26" angle="0.00" type="car" speed="10.00" pos="72.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-80.26" angle="180.00" type="car" speed="10.00" pos="72.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-113.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="105.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.40">
        <vehicle id="east" x="114.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="106.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="81.26" angle="0.00" type="car" speed="10.00" pos="73.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-81.26" angle="180.00" type="car" speed="10.00" pos="73.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-114.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="106.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.50">
        <vehicle id="east" x="115.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="107.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="82.26" angle="0.00" type="car" speed="10.00" pos="74.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-82.26" angle="180.00" type="car" speed="10.00" pos="74.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-115.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="107.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.60">
        <vehicle id="east" x="116.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="108.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="83.26" angle="0.00" type="car" speed="10.00" pos="75.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-83.26" angle="180.00" type="car" speed="10.00" pos="75.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-116.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="108.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.70">
        <vehicle id="east" x="117.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="109.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="84.26" angle="0.00" type="car" speed="10.00" pos="76.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-84.26" angle="180.00" type="car" speed="10.00" pos="76.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-117.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="109.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.80">
        <vehicle id="east" x="118.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="110.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="85.26" angle="0.00" type="car" speed="10.00" pos="77.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-85.26" angle="180.00" type="car" speed="10.00" pos="77.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-118.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="110.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="51.90">
        <vehicle id="east" x="119.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="111.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="86.26" angle="0.00" type="car" speed="10.00" pos="78.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-86.26" angle="180.00" type="car" speed="10.00" pos="78.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-119.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="111.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.00">
        <vehicle id="east" x="120.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="112.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="87.26" angle="0.00" type="car" speed="10.00" pos="79.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-87.26" angle="180.00" type="car" speed="10.00" pos="79.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-120.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="112.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.10">
        <vehicle id="east" x="121.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="113.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="88.26" angle="0.00" type="car" speed="10.00" pos="80.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-88.26" angle="180.00" type="car" speed="10.00" pos="80.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-121.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="113.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.20">
        <vehicle id="east" x="122.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="114.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="89.26" angle="0.00" type="car" speed="10.00" pos="81.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-89.26" angle="180.00" type="car" speed="10.00" pos="81.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-122.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="114.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.30">
        <vehicle id="east" x="123.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="115.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="90.26" angle="0.00" type="car" speed="10.00" pos="82.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-90.26" angle="180.00" type="car" speed="10.00" pos="82.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-123.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="115.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.40">
        <vehicle id="east" x="124.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="116.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="91.26" angle="0.00" type="car" speed="10.00" pos="83.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-91.26" angle="180.00" type="car" speed="10.00" pos="83.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-124.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="116.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.50">
        <vehicle id="east" x="125.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="117.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="92.26" angle="0.00" type="car" speed="10.00" pos="84.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-92.26" angle="180.00" type="car" speed="10.00" pos="84.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-125.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="117.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.60">
        <vehicle id="east" x="126.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="118.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="93.26" angle="0.00" type="car" speed="10.00" pos="85.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-93.26" angle="180.00" type="car" speed="10.00" pos="85.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-126.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="118.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.70">
        <vehicle id="east" x="127.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="119.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="94.26" angle="0.00" type="car" speed="10.00" pos="86.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-94.26" angle="180.00" type="car" speed="10.00" pos="86.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-127.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="119.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.80">
        <vehicle id="east" x="128.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="120.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="95.26" angle="0.00" type="car" speed="10.00" pos="87.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-95.26" angle="180.00" type="car" speed="10.00" pos="87.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-128.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="120.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="52.90">
        <vehicle id="east" x="129.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="121.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="96.26" angle="0.00" type="car" speed="10.00" pos="88.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-96.26" angle="180.00" type="car" speed="10.00" pos="88.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-129.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="121.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.00">
        <vehicle id="east" x="130.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="122.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="97.26" angle="0.00" type="car" speed="10.00" pos="89.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-97.26" angle="180.00" type="car" speed="10.00" pos="89.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-130.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="122.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.10">
        <vehicle id="east" x="131.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="123.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="98.26" angle="0.00" type="car" speed="10.00" pos="90.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-98.26" angle="180.00" type="car" speed="10.00" pos="90.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-131.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="123.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.20">
        <vehicle id="east" x="132.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="124.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="99.26" angle="0.00" type="car" speed="10.00" pos="91.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-99.26" angle="180.00" type="car" speed="10.00" pos="91.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-132.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="124.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.30">
        <vehicle id="east" x="133.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="125.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="100.26" angle="0.00" type="car" speed="10.00" pos="92.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-100.26" angle="180.00" type="car" speed="10.00" pos="92.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-133.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="125.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.40">
        <vehicle id="east" x="134.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="126.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="101.26" angle="0.00" type="car" speed="10.00" pos="93.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-101.26" angle="180.00" type="car" speed="10.00" pos="93.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-134.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="126.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.50">
        <vehicle id="east" x="135.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="127.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="102.26" angle="0.00" type="car" speed="10.00" pos="94.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-102.26" angle="180.00" type="car" speed="10.00" pos="94.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-135.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="127.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.60">
        <vehicle id="east" x="136.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="128.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="103.26" angle="0.00" type="car" speed="10.00" pos="95.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-103.26" angle="180.00" type="car" speed="10.00" pos="95.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-136.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="128.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.70">
        <vehicle id="east" x="137.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="129.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="104.26" angle="0.00" type="car" speed="10.00" pos="96.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-104.26" angle="180.00" type="car" speed="10.00" pos="96.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-137.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="129.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.80">
        <vehicle id="east" x="138.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="130.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="105.26" angle="0.00" type="car" speed="10.00" pos="97.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-105.26" angle="180.00" type="car" speed="10.00" pos="97.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-138.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="130.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="53.90">
        <vehicle id="east" x="139.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="131.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="106.26" angle="0.00" type="car" speed="10.00" pos="98.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-106.26" angle="180.00" type="car" speed="10.00" pos="98.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-139.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="131.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.00">
        <vehicle id="east" x="140.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="132.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="107.26" angle="0.00" type="car" speed="10.00" pos="99.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-107.26" angle="180.00" type="car" speed="10.00" pos="99.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-140.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="132.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.10">
        <vehicle id="east" x="141.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="133.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="108.26" angle="0.00" type="car" speed="10.00" pos="100.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-108.26" angle="180.00" type="car" speed="10.00" pos="100.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-141.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="133.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.20">
        <vehicle id="east" x="142.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="134.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="109.26" angle="0.00" type="car" speed="10.00" pos="101.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-109.26" angle="180.00" type="car" speed="10.00" pos="101.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-142.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="134.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.30">
        <vehicle id="east" x="143.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="135.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="110.26" angle="0.00" type="car" speed="10.00" pos="102.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-110.26" angle="180.00" type="car" speed="10.00" pos="102.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-143.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="135.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.40">
        <vehicle id="east" x="144.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="136.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="111.26" angle="0.00" type="car" speed="10.00" pos="103.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-111.26" angle="180.00" type="car" speed="10.00" pos="103.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-144.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="136.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.50">
        <vehicle id="east" x="145.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="137.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="112.26" angle="0.00" type="car" speed="10.00" pos="104.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-112.26" angle="180.00" type="car" speed="10.00" pos="104.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-145.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="137.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.60">
        <vehicle id="east" x="146.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="138.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="113.26" angle="0.00" type="car" speed="10.00" pos="105.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-113.26" angle="180.00" type="car" speed="10.00" pos="105.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-146.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="138.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.70">
        <vehicle id="east" x="147.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="139.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="114.26" angle="0.00" type="car" speed="10.00" pos="106.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-114.26" angle="180.00" type="car" speed="10.00" pos="106.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-147.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="139.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.80">
        <vehicle id="east" x="148.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="140.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="115.26" angle="0.00" type="car" speed="10.00" pos="107.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-115.26" angle="180.00" type="car" speed="10.00" pos="107.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-148.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="140.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="54.90">
        <vehicle id="east" x="149.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="141.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="116.26" angle="0.00" type="car" speed="10.00" pos="108.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-116.26" angle="180.00" type="car" speed="10.00" pos="108.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-149.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="141.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.00">
        <vehicle id="east" x="150.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="142.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="117.26" angle="0.00" type="car" speed="10.00" pos="109.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-117.26" angle="180.00" type="car" speed="10.00" pos="109.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-150.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="142.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.10">
        <vehicle id="east" x="151.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="143.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="118.26" angle="0.00" type="car" speed="10.00" pos="110.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-118.26" angle="180.00" type="car" speed="10.00" pos="110.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-151.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="143.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.20">
        <vehicle id="east" x="152.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="144.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="119.26" angle="0.00" type="car" speed="10.00" pos="111.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-119.26" angle="180.00" type="car" speed="10.00" pos="111.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-152.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="144.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.30">
        <vehicle id="east" x="153.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="145.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="120.26" angle="0.00" type="car" speed="10.00" pos="112.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-120.26" angle="180.00" type="car" speed="10.00" pos="112.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-153.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="145.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.40">
        <vehicle id="east" x="154.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="146.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="121.26" angle="0.00" type="car" speed="10.00" pos="113.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-121.26" angle="180.00" type="car" speed="10.00" pos="113.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-154.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="146.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.50">
        <vehicle id="east" x="155.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="147.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="122.26" angle="0.00" type="car" speed="10.00" pos="114.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-122.26" angle="180.00" type="car" speed="10.00" pos="114.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-155.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="147.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.60">
        <vehicle id="east" x="156.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="148.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="123.26" angle="0.00" type="car" speed="10.00" pos="115.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-123.26" angle="180.00" type="car" speed="10.00" pos="115.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-156.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="148.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.70">
        <vehicle id="east" x="157.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="149.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="124.26" angle="0.00" type="car" speed="10.00" pos="116.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-124.26" angle="180.00" type="car" speed="10.00" pos="116.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-157.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="149.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.80">
        <vehicle id="east" x="158.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="150.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="125.26" angle="0.00" type="car" speed="10.00" pos="117.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-125.26" angle="180.00" type="car" speed="10.00" pos="117.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-158.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="150.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="55.90">
        <vehicle id="east" x="159.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="151.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="126.26" angle="0.00" type="car" speed="10.00" pos="118.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-126.26" angle="180.00" type="car" speed="10.00" pos="118.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-159.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="151.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.00">
        <vehicle id="east" x="160.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="152.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="127.26" angle="0.00" type="car" speed="10.00" pos="119.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-127.26" angle="180.00" type="car" speed="10.00" pos="119.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-160.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="152.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.10">
        <vehicle id="east" x="161.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="153.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="128.26" angle="0.00" type="car" speed="10.00" pos="120.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-128.26" angle="180.00" type="car" speed="10.00" pos="120.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-161.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="153.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.20">
        <vehicle id="east" x="162.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="154.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="129.26" angle="0.00" type="car" speed="10.00" pos="121.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-129.26" angle="180.00" type="car" speed="10.00" pos="121.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-162.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="154.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.30">
        <vehicle id="east" x="163.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="155.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="130.26" angle="0.00" type="car" speed="10.00" pos="122.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-130.26" angle="180.00" type="car" speed="10.00" pos="122.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-163.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="155.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.40">
        <vehicle id="east" x="164.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="156.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="131.26" angle="0.00" type="car" speed="10.00" pos="123.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-131.26" angle="180.00" type="car" speed="10.00" pos="123.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-164.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="156.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.50">
        <vehicle id="east" x="165.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="157.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="132.26" angle="0.00" type="car" speed="10.00" pos="124.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-132.26" angle="180.00" type="car" speed="10.00" pos="124.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-165.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="157.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.60">
        <vehicle id="east" x="166.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="158.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="133.26" angle="0.00" type="car" speed="10.00" pos="125.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-133.26" angle="180.00" type="car" speed="10.00" pos="125.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-166.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="158.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.70">
        <vehicle id="east" x="167.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="159.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="134.26" angle="0.00" type="car" speed="10.00" pos="126.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-134.26" angle="180.00" type="car" speed="10.00" pos="126.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-167.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="159.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.80">
        <vehicle id="east" x="168.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="160.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="135.26" angle="0.00" type="car" speed="10.00" pos="127.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-135.26" angle="180.00" type="car" speed="10.00" pos="127.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-168.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="160.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="56.90">
        <vehicle id="east" x="169.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="161.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="136.26" angle="0.00" type="car" speed="10.00" pos="128.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-136.26" angle="180.00" type="car" speed="10.00" pos="128.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-169.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="161.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.00">
        <vehicle id="east" x="170.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="162.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="137.26" angle="0.00" type="car" speed="10.00" pos="129.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-137.26" angle="180.00" type="car" speed="10.00" pos="129.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-170.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="162.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.10">
        <vehicle id="east" x="171.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="163.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="138.26" angle="0.00" type="car" speed="10.00" pos="130.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-138.26" angle="180.00" type="car" speed="10.00" pos="130.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-171.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="163.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.20">
        <vehicle id="east" x="172.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="164.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="139.26" angle="0.00" type="car" speed="10.00" pos="131.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-139.26" angle="180.00" type="car" speed="10.00" pos="131.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-172.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="164.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.30">
        <vehicle id="east" x="173.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="165.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="140.26" angle="0.00" type="car" speed="10.00" pos="132.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-140.26" angle="180.00" type="car" speed="10.00" pos="132.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-173.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="165.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.40">
        <vehicle id="east" x="174.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="166.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="141.26" angle="0.00" type="car" speed="10.00" pos="133.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-141.26" angle="180.00" type="car" speed="10.00" pos="133.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-174.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="166.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.50">
        <vehicle id="east" x="175.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="167.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="142.26" angle="0.00" type="car" speed="10.00" pos="134.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-142.26" angle="180.00" type="car" speed="10.00" pos="134.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-175.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="167.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.60">
        <vehicle id="east" x="176.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="168.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="143.26" angle="0.00" type="car" speed="10.00" pos="135.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-143.26" angle="180.00" type="car" speed="10.00" pos="135.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-176.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="168.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.70">
        <vehicle id="east" x="177.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="169.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="144.26" angle="0.00" type="car" speed="10.00" pos="136.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-144.26" angle="180.00" type="car" speed="10.00" pos="136.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-177.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="169.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.80">
        <vehicle id="east" x="178.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="170.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="145.26" angle="0.00" type="car" speed="10.00" pos="137.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-145.26" angle="180.00" type="car" speed="10.00" pos="137.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-178.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="170.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="57.90">
        <vehicle id="east" x="179.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="171.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="146.26" angle="0.00" type="car" speed="10.00" pos="138.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-146.26" angle="180.00" type="car" speed="10.00" pos="138.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-179.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="171.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.00">
        <vehicle id="east" x="180.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="172.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="147.26" angle="0.00" type="car" speed="10.00" pos="139.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-147.26" angle="180.00" type="car" speed="10.00" pos="139.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-180.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="172.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.10">
        <vehicle id="east" x="181.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="173.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="148.26" angle="0.00" type="car" speed="10.00" pos="140.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-148.26" angle="180.00" type="car" speed="10.00" pos="140.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-181.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="173.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.20">
        <vehicle id="east" x="182.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="174.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="149.26" angle="0.00" type="car" speed="10.00" pos="141.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-149.26" angle="180.00" type="car" speed="10.00" pos="141.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-182.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="174.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.30">
        <vehicle id="east" x="183.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="175.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="150.26" angle="0.00" type="car" speed="10.00" pos="142.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-150.26" angle="180.00" type="car" speed="10.00" pos="142.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-183.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="175.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.40">
        <vehicle id="east" x="184.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="176.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="151.26" angle="0.00" type="car" speed="10.00" pos="143.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-151.26" angle="180.00" type="car" speed="10.00" pos="143.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-184.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="176.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.50">
        <vehicle id="east" x="185.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="177.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="152.26" angle="0.00" type="car" speed="10.00" pos="144.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-152.26" angle="180.00" type="car" speed="10.00" pos="144.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-185.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="177.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.60">
        <vehicle id="east" x="186.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="178.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="153.26" angle="0.00" type="car" speed="10.00" pos="145.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-153.26" angle="180.00" type="car" speed="10.00" pos="145.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-186.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="178.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.70">
        <vehicle id="east" x="187.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="179.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="154.26" angle="0.00" type="car" speed="10.00" pos="146.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-154.26" angle="180.00" type="car" speed="10.00" pos="146.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-187.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="179.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.80">
        <vehicle id="east" x="188.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="180.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="155.26" angle="0.00" type="car" speed="10.00" pos="147.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-155.26" angle="180.00" type="car" speed="10.00" pos="147.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-188.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="180.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="58.90">
        <vehicle id="east" x="189.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="181.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="156.26" angle="0.00" type="car" speed="10.00" pos="148.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-156.26" angle="180.00" type="car" speed="10.00" pos="148.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-189.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="181.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.00">
        <vehicle id="east" x="190.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="182.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="157.26" angle="0.00" type="car" speed="10.00" pos="149.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-157.26" angle="180.00" type="car" speed="10.00" pos="149.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-190.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="182.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.10">
        <vehicle id="east" x="191.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="183.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="158.26" angle="0.00" type="car" speed="10.00" pos="150.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-158.26" angle="180.00" type="car" speed="10.00" pos="150.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-191.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="183.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.20">
        <vehicle id="east" x="192.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="184.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="159.26" angle="0.00" type="car" speed="10.00" pos="151.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-159.26" angle="180.00" type="car" speed="10.00" pos="151.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-192.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="184.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.30">
        <vehicle id="east" x="193.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="185.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="160.26" angle="0.00" type="car" speed="10.00" pos="152.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-160.26" angle="180.00" type="car" speed="10.00" pos="152.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-193.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="185.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.40">
        <vehicle id="east" x="194.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="186.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="161.26" angle="0.00" type="car" speed="10.00" pos="153.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-161.26" angle="180.00" type="car" speed="10.00" pos="153.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-194.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="186.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.50">
        <vehicle id="east" x="195.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="187.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="162.26" angle="0.00" type="car" speed="10.00" pos="154.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-162.26" angle="180.00" type="car" speed="10.00" pos="154.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-195.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="187.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.60">
        <vehicle id="east" x="196.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="188.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="163.26" angle="0.00" type="car" speed="10.00" pos="155.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-163.26" angle="180.00" type="car" speed="10.00" pos="155.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-196.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="188.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.70">
        <vehicle id="east" x="197.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="189.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="164.26" angle="0.00" type="car" speed="10.00" pos="156.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-164.26" angle="180.00" type="car" speed="10.00" pos="156.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-197.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="189.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.80">
        <vehicle id="east" x="198.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="190.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="165.26" angle="0.00" type="car" speed="10.00" pos="157.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-165.26" angle="180.00" type="car" speed="10.00" pos="157.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-198.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="190.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="59.90">
        <vehicle id="east" x="199.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="191.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="166.26" angle="0.00" type="car" speed="10.00" pos="158.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-166.26" angle="180.00" type="car" speed="10.00" pos="158.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-199.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="191.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.00">
        <vehicle id="east" x="200.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="192.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="167.26" angle="0.00" type="car" speed="10.00" pos="159.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-167.26" angle="180.00" type="car" speed="10.00" pos="159.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-200.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="192.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.10">
        <vehicle id="east" x="201.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="193.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="168.26" angle="0.00" type="car" speed="10.00" pos="160.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-168.26" angle="180.00" type="car" speed="10.00" pos="160.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-201.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="193.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.20">
        <vehicle id="east" x="202.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="194.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="169.26" angle="0.00" type="car" speed="10.00" pos="161.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-169.26" angle="180.00" type="car" speed="10.00" pos="161.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-202.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="194.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.30">
        <vehicle id="east" x="203.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="195.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="170.26" angle="0.00" type="car" speed="10.00" pos="162.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-170.26" angle="180.00" type="car" speed="10.00" pos="162.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-203.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="195.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.40">
        <vehicle id="east" x="204.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="196.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="171.26" angle="0.00" type="car" speed="10.00" pos="163.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-171.26" angle="180.00" type="car" speed="10.00" pos="163.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-204.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="196.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.50">
        <vehicle id="east" x="205.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="197.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="172.26" angle="0.00" type="car" speed="10.00" pos="164.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-172.26" angle="180.00" type="car" speed="10.00" pos="164.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-205.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="197.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.60">
        <vehicle id="east" x="206.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="198.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="173.26" angle="0.00" type="car" speed="10.00" pos="165.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-173.26" angle="180.00" type="car" speed="10.00" pos="165.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-206.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="198.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.70">
        <vehicle id="east" x="207.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="199.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="174.26" angle="0.00" type="car" speed="10.00" pos="166.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-174.26" angle="180.00" type="car" speed="10.00" pos="166.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-207.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="199.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.80">
        <vehicle id="east" x="208.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="200.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="175.26" angle="0.00" type="car" speed="10.00" pos="167.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-175.26" angle="180.00" type="car" speed="10.00" pos="167.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-208.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="200.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="60.90">
        <vehicle id="east" x="209.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="201.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="176.26" angle="0.00" type="car" speed="10.00" pos="168.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-176.26" angle="180.00" type="car" speed="10.00" pos="168.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-209.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="201.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.00">
        <vehicle id="east" x="210.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="202.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="177.26" angle="0.00" type="car" speed="10.00" pos="169.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-177.26" angle="180.00" type="car" speed="10.00" pos="169.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-210.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="202.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.10">
        <vehicle id="east" x="211.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="203.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="178.26" angle="0.00" type="car" speed="10.00" pos="170.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-178.26" angle="180.00" type="car" speed="10.00" pos="170.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-211.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="203.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.20">
        <vehicle id="east" x="212.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="204.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="179.26" angle="0.00" type="car" speed="10.00" pos="171.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-179.26" angle="180.00" type="car" speed="10.00" pos="171.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-212.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="204.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.30">
        <vehicle id="east" x="213.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="205.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="180.26" angle="0.00" type="car" speed="10.00" pos="172.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-180.26" angle="180.00" type="car" speed="10.00" pos="172.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-213.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="205.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.40">
        <vehicle id="east" x="214.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="206.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="181.26" angle="0.00" type="car" speed="10.00" pos="173.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-181.26" angle="180.00" type="car" speed="10.00" pos="173.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-214.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="206.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.50">
        <vehicle id="east" x="215.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="207.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="182.26" angle="0.00" type="car" speed="10.00" pos="174.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-182.26" angle="180.00" type="car" speed="10.00" pos="174.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-215.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="207.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.60">
        <vehicle id="east" x="216.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="208.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="183.26" angle="0.00" type="car" speed="10.00" pos="175.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-183.26" angle="180.00" type="car" speed="10.00" pos="175.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-216.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="208.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.70">
        <vehicle id="east" x="217.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="209.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="184.26" angle="0.00" type="car" speed="10.00" pos="176.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-184.26" angle="180.00" type="car" speed="10.00" pos="176.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-217.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="209.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.80">
        <vehicle id="east" x="218.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="210.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="185.26" angle="0.00" type="car" speed="10.00" pos="177.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-185.26" angle="180.00" type="car" speed="10.00" pos="177.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-218.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="210.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="61.90">
        <vehicle id="east" x="219.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="211.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="186.26" angle="0.00" type="car" speed="10.00" pos="178.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-186.26" angle="180.00" type="car" speed="10.00" pos="178.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-219.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="211.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.00">
        <vehicle id="east" x="220.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="212.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="187.26" angle="0.00" type="car" speed="10.00" pos="179.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-187.26" angle="180.00" type="car" speed="10.00" pos="179.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-220.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="212.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.10">
        <vehicle id="east" x="221.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="213.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="188.26" angle="0.00" type="car" speed="10.00" pos="180.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-188.26" angle="180.00" type="car" speed="10.00" pos="180.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-221.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="213.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.20">
        <vehicle id="east" x="222.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="214.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="189.26" angle="0.00" type="car" speed="10.00" pos="181.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-189.26" angle="180.00" type="car" speed="10.00" pos="181.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-222.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="214.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.30">
        <vehicle id="east" x="223.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="215.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="190.26" angle="0.00" type="car" speed="10.00" pos="182.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-190.26" angle="180.00" type="car" speed="10.00" pos="182.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-223.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="215.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.40">
        <vehicle id="east" x="224.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="216.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="191.26" angle="0.00" type="car" speed="10.00" pos="183.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-191.26" angle="180.00" type="car" speed="10.00" pos="183.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-224.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="216.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.50">
        <vehicle id="east" x="225.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="217.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="192.26" angle="0.00" type="car" speed="10.00" pos="184.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-192.26" angle="180.00" type="car" speed="10.00" pos="184.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-225.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="217.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.60">
        <vehicle id="east" x="226.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="218.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="193.26" angle="0.00" type="car" speed="10.00" pos="185.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-193.26" angle="180.00" type="car" speed="10.00" pos="185.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-226.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="218.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.70">
        <vehicle id="east" x="227.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="219.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="194.26" angle="0.00" type="car" speed="10.00" pos="186.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-194.26" angle="180.00" type="car" speed="10.00" pos="186.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-227.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="219.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.80">
        <vehicle id="east" x="228.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="220.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="195.26" angle="0.00" type="car" speed="10.00" pos="187.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-195.26" angle="180.00" type="car" speed="10.00" pos="187.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-228.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="220.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="62.90">
        <vehicle id="east" x="229.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="221.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="196.26" angle="0.00" type="car" speed="10.00" pos="188.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-196.26" angle="180.00" type="car" speed="10.00" pos="188.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-229.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="221.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.00">
        <vehicle id="east" x="230.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="222.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="197.26" angle="0.00" type="car" speed="10.00" pos="189.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-197.26" angle="180.00" type="car" speed="10.00" pos="189.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-230.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="222.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.10">
        <vehicle id="east" x="231.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="223.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="198.26" angle="0.00" type="car" speed="10.00" pos="190.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-198.26" angle="180.00" type="car" speed="10.00" pos="190.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-231.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="223.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.20">
        <vehicle id="east" x="232.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="224.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="199.26" angle="0.00" type="car" speed="10.00" pos="191.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-199.26" angle="180.00" type="car" speed="10.00" pos="191.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-232.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="224.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.30">
        <vehicle id="east" x="233.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="225.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="200.26" angle="0.00" type="car" speed="10.00" pos="192.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-200.26" angle="180.00" type="car" speed="10.00" pos="192.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-233.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="225.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.40">
        <vehicle id="east" x="234.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="226.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="201.26" angle="0.00" type="car" speed="10.00" pos="193.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-201.26" angle="180.00" type="car" speed="10.00" pos="193.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-234.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="226.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.50">
        <vehicle id="east" x="235.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="227.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="202.26" angle="0.00" type="car" speed="10.00" pos="194.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-202.26" angle="180.00" type="car" speed="10.00" pos="194.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-235.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="227.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.60">
        <vehicle id="east" x="236.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="228.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="203.26" angle="0.00" type="car" speed="10.00" pos="195.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-203.26" angle="180.00" type="car" speed="10.00" pos="195.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-236.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="228.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.70">
        <vehicle id="east" x="237.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="229.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="204.26" angle="0.00" type="car" speed="10.00" pos="196.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-204.26" angle="180.00" type="car" speed="10.00" pos="196.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-237.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="229.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.80">
        <vehicle id="east" x="238.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="230.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="205.26" angle="0.00" type="car" speed="10.00" pos="197.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-205.26" angle="180.00" type="car" speed="10.00" pos="197.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-238.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="230.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="63.90">
        <vehicle id="east" x="239.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="231.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="206.26" angle="0.00" type="car" speed="10.00" pos="198.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-206.26" angle="180.00" type="car" speed="10.00" pos="198.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-239.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="231.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.00">
        <vehicle id="east" x="240.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="232.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="207.26" angle="0.00" type="car" speed="10.00" pos="199.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-207.26" angle="180.00" type="car" speed="10.00" pos="199.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-240.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="232.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.10">
        <vehicle id="east" x="241.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="233.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="208.26" angle="0.00" type="car" speed="10.00" pos="200.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-208.26" angle="180.00" type="car" speed="10.00" pos="200.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-241.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="233.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.20">
        <vehicle id="east" x="242.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="234.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="209.26" angle="0.00" type="car" speed="10.00" pos="201.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-209.26" angle="180.00" type="car" speed="10.00" pos="201.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-242.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="234.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.30">
        <vehicle id="east" x="243.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="235.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="210.26" angle="0.00" type="car" speed="10.00" pos="202.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-210.26" angle="180.00" type="car" speed="10.00" pos="202.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-243.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="235.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.40">
        <vehicle id="east" x="244.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="236.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="211.26" angle="0.00" type="car" speed="10.00" pos="203.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-211.26" angle="180.00" type="car" speed="10.00" pos="203.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-244.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="236.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.50">
        <vehicle id="east" x="245.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="237.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="212.26" angle="0.00" type="car" speed="10.00" pos="204.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-212.26" angle="180.00" type="car" speed="10.00" pos="204.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-245.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="237.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.60">
        <vehicle id="east" x="246.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="238.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="213.26" angle="0.00" type="car" speed="10.00" pos="205.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-213.26" angle="180.00" type="car" speed="10.00" pos="205.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-246.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="238.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.70">
        <vehicle id="east" x="247.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="239.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="214.26" angle="0.00" type="car" speed="10.00" pos="206.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-214.26" angle="180.00" type="car" speed="10.00" pos="206.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-247.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="239.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.80">
        <vehicle id="east" x="248.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="240.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="215.26" angle="0.00" type="car" speed="10.00" pos="207.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-215.26" angle="180.00" type="car" speed="10.00" pos="207.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-248.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="240.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="64.90">
        <vehicle id="east" x="249.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="241.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="216.26" angle="0.00" type="car" speed="10.00" pos="208.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-216.26" angle="180.00" type="car" speed="10.00" pos="208.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-249.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="241.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.00">
        <vehicle id="east" x="250.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="242.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="217.26" angle="0.00" type="car" speed="10.00" pos="209.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-217.26" angle="180.00" type="car" speed="10.00" pos="209.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-250.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="242.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.10">
        <vehicle id="east" x="251.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="243.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="218.26" angle="0.00" type="car" speed="10.00" pos="210.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-218.26" angle="180.00" type="car" speed="10.00" pos="210.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-251.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="243.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.20">
        <vehicle id="east" x="252.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="244.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="219.26" angle="0.00" type="car" speed="10.00" pos="211.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-219.26" angle="180.00" type="car" speed="10.00" pos="211.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-252.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="244.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.30">
        <vehicle id="east" x="253.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="245.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="220.26" angle="0.00" type="car" speed="10.00" pos="212.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-220.26" angle="180.00" type="car" speed="10.00" pos="212.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-253.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="245.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.40">
        <vehicle id="east" x="254.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="246.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="221.26" angle="0.00" type="car" speed="10.00" pos="213.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-221.26" angle="180.00" type="car" speed="10.00" pos="213.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-254.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="246.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.50">
        <vehicle id="east" x="255.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="247.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="222.26" angle="0.00" type="car" speed="10.00" pos="214.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-222.26" angle="180.00" type="car" speed="10.00" pos="214.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-255.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="247.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.60">
        <vehicle id="east" x="256.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="248.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="223.26" angle="0.00" type="car" speed="10.00" pos="215.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-223.26" angle="180.00" type="car" speed="10.00" pos="215.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-256.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="248.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.70">
        <vehicle id="east" x="257.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="249.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="224.26" angle="0.00" type="car" speed="10.00" pos="216.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-224.26" angle="180.00" type="car" speed="10.00" pos="216.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-257.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="249.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.80">
        <vehicle id="east" x="258.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="250.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="225.26" angle="0.00" type="car" speed="10.00" pos="217.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-225.26" angle="180.00" type="car" speed="10.00" pos="217.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-258.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="250.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="65.90">
        <vehicle id="east" x="259.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="251.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="226.26" angle="0.00" type="car" speed="10.00" pos="218.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-226.26" angle="180.00" type="car" speed="10.00" pos="218.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-259.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="251.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.00">
        <vehicle id="east" x="260.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="252.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="227.26" angle="0.00" type="car" speed="10.00" pos="219.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-227.26" angle="180.00" type="car" speed="10.00" pos="219.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-260.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="252.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.10">
        <vehicle id="east" x="261.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="253.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="228.26" angle="0.00" type="car" speed="10.00" pos="220.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-228.26" angle="180.00" type="car" speed="10.00" pos="220.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-261.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="253.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.20">
        <vehicle id="east" x="262.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="254.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="229.26" angle="0.00" type="car" speed="10.00" pos="221.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-229.26" angle="180.00" type="car" speed="10.00" pos="221.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-262.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="254.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.30">
        <vehicle id="east" x="263.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="255.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="230.26" angle="0.00" type="car" speed="10.00" pos="222.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-230.26" angle="180.00" type="car" speed="10.00" pos="222.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-263.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="255.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.40">
        <vehicle id="east" x="264.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="256.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="231.26" angle="0.00" type="car" speed="10.00" pos="223.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-231.26" angle="180.00" type="car" speed="10.00" pos="223.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-264.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="256.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.50">
        <vehicle id="east" x="265.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="257.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="232.26" angle="0.00" type="car" speed="10.00" pos="224.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-232.26" angle="180.00" type="car" speed="10.00" pos="224.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-265.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="257.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.60">
        <vehicle id="east" x="266.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="258.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="233.26" angle="0.00" type="car" speed="10.00" pos="225.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-233.26" angle="180.00" type="car" speed="10.00" pos="225.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-266.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="258.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.70">
        <vehicle id="east" x="267.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="259.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="234.26" angle="0.00" type="car" speed="10.00" pos="226.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-234.26" angle="180.00" type="car" speed="10.00" pos="226.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-267.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="259.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.80">
        <vehicle id="east" x="268.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="260.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="235.26" angle="0.00" type="car" speed="10.00" pos="227.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-235.26" angle="180.00" type="car" speed="10.00" pos="227.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-268.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="260.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="66.90">
        <vehicle id="east" x="269.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="261.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="236.26" angle="0.00" type="car" speed="10.00" pos="228.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-236.26" angle="180.00" type="car" speed="10.00" pos="228.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-269.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="261.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.00">
        <vehicle id="east" x="270.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="262.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="237.26" angle="0.00" type="car" speed="10.00" pos="229.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-237.26" angle="180.00" type="car" speed="10.00" pos="229.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-270.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="262.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.10">
        <vehicle id="east" x="271.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="263.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="238.26" angle="0.00" type="car" speed="10.00" pos="230.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-238.26" angle="180.00" type="car" speed="10.00" pos="230.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-271.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="263.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.20">
        <vehicle id="east" x="272.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="264.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="239.26" angle="0.00" type="car" speed="10.00" pos="231.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-239.26" angle="180.00" type="car" speed="10.00" pos="231.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-272.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="264.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.30">
        <vehicle id="east" x="273.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="265.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="240.26" angle="0.00" type="car" speed="10.00" pos="232.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-240.26" angle="180.00" type="car" speed="10.00" pos="232.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-273.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="265.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.40">
        <vehicle id="east" x="274.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="266.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="241.26" angle="0.00" type="car" speed="10.00" pos="233.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-241.26" angle="180.00" type="car" speed="10.00" pos="233.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-274.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="266.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.50">
        <vehicle id="east" x="275.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="267.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="242.26" angle="0.00" type="car" speed="10.00" pos="234.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-242.26" angle="180.00" type="car" speed="10.00" pos="234.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-275.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="267.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.60">
        <vehicle id="east" x="276.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="268.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="243.26" angle="0.00" type="car" speed="10.00" pos="235.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-243.26" angle="180.00" type="car" speed="10.00" pos="235.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-276.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="268.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.70">
        <vehicle id="east" x="277.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="269.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="244.26" angle="0.00" type="car" speed="10.00" pos="236.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-244.26" angle="180.00" type="car" speed="10.00" pos="236.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-277.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="269.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.80">
        <vehicle id="east" x="278.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="270.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="245.26" angle="0.00" type="car" speed="10.00" pos="237.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-245.26" angle="180.00" type="car" speed="10.00" pos="237.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-278.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="270.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="67.90">
        <vehicle id="east" x="279.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="271.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="246.26" angle="0.00" type="car" speed="10.00" pos="238.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-246.26" angle="180.00" type="car" speed="10.00" pos="238.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-279.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="271.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.00">
        <vehicle id="east" x="280.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="272.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="247.26" angle="0.00" type="car" speed="10.00" pos="239.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-247.26" angle="180.00" type="car" speed="10.00" pos="239.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-280.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="272.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.10">
        <vehicle id="east" x="281.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="273.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="248.26" angle="0.00" type="car" speed="10.00" pos="240.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-248.26" angle="180.00" type="car" speed="10.00" pos="240.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-281.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="273.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.20">
        <vehicle id="east" x="282.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="274.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="249.26" angle="0.00" type="car" speed="10.00" pos="241.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-249.26" angle="180.00" type="car" speed="10.00" pos="241.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-282.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="274.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.30">
        <vehicle id="east" x="283.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="275.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="250.26" angle="0.00" type="car" speed="10.00" pos="242.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-250.26" angle="180.00" type="car" speed="10.00" pos="242.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-283.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="275.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.40">
        <vehicle id="east" x="284.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="276.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="251.26" angle="0.00" type="car" speed="10.00" pos="243.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-251.26" angle="180.00" type="car" speed="10.00" pos="243.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-284.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="276.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.50">
        <vehicle id="east" x="285.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="277.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="252.26" angle="0.00" type="car" speed="10.00" pos="244.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-252.26" angle="180.00" type="car" speed="10.00" pos="244.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-285.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="277.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.60">
        <vehicle id="east" x="286.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="278.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="253.26" angle="0.00" type="car" speed="10.00" pos="245.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-253.26" angle="180.00" type="car" speed="10.00" pos="245.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-286.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="278.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.70">
        <vehicle id="east" x="287.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="279.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="254.26" angle="0.00" type="car" speed="10.00" pos="246.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-254.26" angle="180.00" type="car" speed="10.00" pos="246.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-287.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="279.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.80">
        <vehicle id="east" x="288.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="280.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="255.26" angle="0.00" type="car" speed="10.00" pos="247.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-255.26" angle="180.00" type="car" speed="10.00" pos="247.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-288.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="280.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="68.90">
        <vehicle id="east" x="289.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="281.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="256.26" angle="0.00" type="car" speed="10.00" pos="248.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-256.26" angle="180.00" type="car" speed="10.00" pos="248.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-289.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="281.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.00">
        <vehicle id="east" x="290.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="282.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="257.26" angle="0.00" type="car" speed="10.00" pos="249.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-257.26" angle="180.00" type="car" speed="10.00" pos="249.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-290.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="282.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.10">
        <vehicle id="east" x="291.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="283.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="258.26" angle="0.00" type="car" speed="10.00" pos="250.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-258.26" angle="180.00" type="car" speed="10.00" pos="250.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-291.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="283.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.20">
        <vehicle id="east" x="292.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="284.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="259.26" angle="0.00" type="car" speed="10.00" pos="251.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-259.26" angle="180.00" type="car" speed="10.00" pos="251.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-292.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="284.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.30">
        <vehicle id="east" x="293.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="285.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="260.26" angle="0.00" type="car" speed="10.00" pos="252.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-260.26" angle="180.00" type="car" speed="10.00" pos="252.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-293.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="285.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.40">
        <vehicle id="east" x="294.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="286.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="261.26" angle="0.00" type="car" speed="10.00" pos="253.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-261.26" angle="180.00" type="car" speed="10.00" pos="253.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-294.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="286.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.50">
        <vehicle id="east" x="295.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="287.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="262.26" angle="0.00" type="car" speed="10.00" pos="254.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-262.26" angle="180.00" type="car" speed="10.00" pos="254.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-295.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="287.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.60">
        <vehicle id="east" x="296.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="288.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="263.26" angle="0.00" type="car" speed="10.00" pos="255.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-263.26" angle="180.00" type="car" speed="10.00" pos="255.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-296.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="288.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.70">
        <vehicle id="east" x="297.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="289.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="264.26" angle="0.00" type="car" speed="10.00" pos="256.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-264.26" angle="180.00" type="car" speed="10.00" pos="256.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-297.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="289.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.80">
        <vehicle id="east" x="298.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="290.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="265.26" angle="0.00" type="car" speed="10.00" pos="257.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-265.26" angle="180.00" type="car" speed="10.00" pos="257.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-298.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="290.50" lane="CW_0" slope="0.00"/>
    </timestep>
    <timestep time="69.90">
        <vehicle id="east" x="299.00" y="-1.75" angle="90.00" type="car" speed="10.00" pos="291.50" lane="CE_0" slope="0.00"/>
        <vehicle id="north" x="1.75" y="266.26" angle="0.00" type="car" speed="10.00" pos="258.76" lane="CN_0" slope="0.00"/>
        <vehicle id="south" x="-1.75" y="-266.26" angle="180.00" type="car" speed="10.00" pos="258.76" lane="CS_0" slope="0.00"/>
        <vehicle id="west" x="-299.00" y="1.75" angle="270.00" type="car" speed="10.00" pos="291.50" lane="CW_0" slope="0.00"/>
    </timestep>
</fcd-export>
