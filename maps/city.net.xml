<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T22:45:49.657548+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="ingolstadt.net.xml.gz"/>
    </input>

    <output>
        <output-file value="city.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.ignore-internal-junction-jam value="1"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <walkingareas value="1"/>
    </pedestrian>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" tlsIgnoreInternalJunctionJam="1" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-672401.23,-5399632.08" convBoundary="5525.68,5517.09,5934.45,5826.03" origBoundary="11.274814,48.715766,11.611141,48.814343" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="cycleway.track|highway.primary" priority="12" numLanes="2" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric ship" oneway="1" sidewalkWidth="-1.00" bikeLaneWidth="-1.00"/>
    <type id="cycleway.track|highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric ship" oneway="1" sidewalkWidth="-1.00" bikeLaneWidth="-1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="12" numLanes="2" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric ship" oneway="1" sidewalkWidth="-1.00"/>
    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric ship" oneway="1" sidewalkWidth="-1.00"/>
    <type id="highway.service" priority="1" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="1"/>
    <type id="highway.unclassified" priority="4" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric ship" oneway="1" sidewalkWidth="-1.00"/>

    <edge id=":1611608463_0" function="internal">
        <lane id=":1611608463_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="5852.23,5516.80 5853.23,5515.76 5854.09,5515.52 5854.81,5516.06 5855.37,5517.38"/>
    </edge>
    <edge id=":1611608463_c0" function="crossing" crossingEdges="306431310#1 -306431310#1">
        <lane id=":1611608463_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="5857.31,5515.71 5851.02,5514.54" outlineShape="5856.95,5517.68 5850.65,5516.50 5851.39,5512.57 5857.68,5513.74 5856.95,5517.68 5857.04,5517.69"/>
    </edge>
    <edge id=":1611608463_w0" function="walkingarea">
        <lane id=":1611608463_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="5857.68,5513.74 5856.95,5517.68 5858.91,5518.04"/>
    </edge>
    <edge id=":1611608463_w1" function="walkingarea">
        <lane id=":1611608463_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="5848.69,5516.14 5850.65,5516.50 5851.39,5512.57"/>
    </edge>
    <edge id=":1611608472_0" function="internal">
        <lane id=":1611608472_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="2.92" shape="5849.48,5549.06 5849.31,5549.91 5849.13,5550.48 5848.85,5551.01 5848.36,5551.72"/>
    </edge>
    <edge id=":1611608472_1" function="internal">
        <lane id=":1611608472_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="5849.48,5549.06 5848.47,5550.10 5847.61,5550.35 5846.90,5549.81 5846.33,5548.48"/>
    </edge>
    <edge id=":1611608472_2" function="internal">
        <lane id=":1611608472_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.48" length="1.55" shape="5845.74,5549.89 5846.00,5549.51 5846.15,5549.23 5846.24,5548.93 5846.33,5548.48"/>
    </edge>
    <edge id=":1611608472_3" function="internal">
        <lane id=":1611608472_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="5845.74,5549.89 5847.09,5549.36 5847.97,5549.49 5848.40,5550.28 5848.36,5551.72"/>
    </edge>
    <edge id=":1611608472_w0" function="walkingarea">
        <lane id=":1611608472_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.98" width="2.00" shape="5849.68,5552.64 5851.31,5553.79 5851.85,5553.01 5852.23,5552.41 5852.49,5551.89 5852.68,5551.34 5852.84,5550.65 5853.02,5549.72 5851.05,5549.36 5850.91,5550.11 5850.78,5550.66 5850.62,5551.11 5850.41,5551.53 5850.11,5552.01"/>
    </edge>
    <edge id=":1611608472_w1" function="walkingarea">
        <lane id=":1611608472_w1_0" index="0" allow="pedestrian" speed="2.78" length="0.42" width="2.00" shape="5844.76,5548.19 5842.79,5547.82 5844.43,5548.97 5844.54,5548.82 5844.61,5548.70 5844.66,5548.60 5844.69,5548.50 5844.73,5548.37"/>
    </edge>
    <edge id=":270448346_0" function="internal">
        <lane id=":270448346_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.11" length="16.44" shape="5906.57,5752.69 5911.34,5752.38 5913.94,5753.86 5914.37,5757.13 5912.62,5762.20"/>
    </edge>
    <edge id=":270448346_w0" function="walkingarea">
        <lane id=":270448346_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.20" width="2.00" shape="5914.06,5762.89 5915.87,5763.75 5916.46,5760.36 5915.59,5756.55 5913.61,5752.83 5910.85,5749.73 5907.63,5747.76 5904.31,5747.43 5904.71,5749.39 5907.86,5749.58 5910.37,5751.25 5912.49,5753.85 5913.98,5756.95 5914.58,5760.11"/>
    </edge>
    <edge id=":270448442_0" function="internal">
        <lane id=":270448442_0_0" index="0" allow="bicycle" speed="11.18" length="11.24" width="2.00" shape="5908.75,5775.88 5907.93,5779.16 5907.27,5781.56 5907.36,5783.80 5908.76,5786.60"/>
        <lane id=":270448442_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="12.03" length="13.08" shape="5908.16,5775.78 5906.97,5779.55 5905.67,5782.28 5905.23,5784.84 5906.61,5788.06"/>
    </edge>
    <edge id=":270448442_2" function="internal">
        <lane id=":270448442_2_0" index="0" allow="bicycle" speed="13.89" length="11.15" width="2.00" shape="5902.98,5777.24 5908.76,5786.60"/>
        <lane id=":270448442_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="11.15" shape="5900.76,5778.59 5906.61,5788.06"/>
        <lane id=":270448442_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="11.15" shape="5898.02,5780.24 5903.96,5789.86"/>
    </edge>
    <edge id=":270448442_w0" function="walkingarea">
        <lane id=":270448442_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.25" width="2.00" shape="5909.59,5786.04 5911.24,5784.92 5911.71,5776.41 5909.74,5776.06 5909.23,5778.22 5908.68,5779.91 5908.28,5781.34 5908.19,5782.71 5908.57,5784.21"/>
    </edge>
    <edge id=":276184048_0" function="internal">
        <lane id=":276184048_0_0" index="0" allow="bicycle" speed="8.33" length="8.80" width="2.00" shape="5803.27,5612.06 5802.38,5614.55 5803.00,5616.70 5803.64,5618.87 5802.83,5621.42"/>
        <lane id=":276184048_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="8.80" shape="5802.79,5611.70 5801.72,5613.91 5801.70,5615.77 5801.71,5617.64 5800.71,5619.91"/>
        <lane id=":276184048_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="8.80" shape="5802.79,5611.70 5798.10,5618.06"/>
    </edge>
    <edge id=":276184048_3" function="internal">
        <lane id=":276184048_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="5802.79,5611.70 5801.43,5612.16"/>
    </edge>
    <edge id=":276184048_7" function="internal">
        <lane id=":276184048_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="5801.43,5612.16 5800.55,5611.99 5800.16,5611.19 5800.25,5609.75"/>
    </edge>
    <edge id=":276184048_4" function="internal">
        <lane id=":276184048_4_0" index="0" allow="bicycle" speed="8.33" length="8.15" width="1.50" shape="5793.57,5614.85 5795.16,5613.02 5796.53,5612.01 5797.92,5611.02 5799.58,5609.23"/>
        <lane id=":276184048_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="8.15" shape="5795.49,5616.21 5800.25,5609.75"/>
    </edge>
    <edge id=":276184048_6" function="internal">
        <lane id=":276184048_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="5795.49,5616.21 5796.84,5615.69"/>
    </edge>
    <edge id=":276184048_8" function="internal">
        <lane id=":276184048_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="5796.84,5615.69 5797.72,5615.83 5798.14,5616.62 5798.10,5618.06"/>
    </edge>
    <edge id=":276184048_w0" function="walkingarea">
        <lane id=":276184048_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.30" width="2.00" shape="5803.65,5621.99 5805.28,5623.15 5805.65,5613.88 5804.06,5612.67 5803.23,5614.38 5803.29,5615.89 5803.80,5617.29 5804.32,5618.71 5804.42,5620.24"/>
    </edge>
    <edge id=":276184048_w1" function="walkingarea">
        <lane id=":276184048_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.28" width="2.00" shape="5798.98,5608.78 5797.39,5607.56 5796.23,5608.90 5795.23,5609.75 5794.32,5610.38 5793.41,5611.01 5792.44,5611.89 5791.33,5613.26 5792.96,5614.42 5794.06,5613.06 5795.03,5612.19 5795.93,5611.56 5796.84,5610.95 5797.83,5610.10"/>
    </edge>
    <edge id=":307836291_0" function="internal">
        <lane id=":307836291_0_0" index="0" allow="bicycle" speed="13.89" length="7.38" width="1.50" shape="5764.97,5752.89 5763.92,5760.19"/>
    </edge>
    <edge id=":307836291_1" function="internal">
        <lane id=":307836291_1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="7.42" shape="5762.32,5752.59 5761.58,5759.97"/>
    </edge>
    <edge id=":307836291_2" function="internal">
        <lane id=":307836291_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="7.47" shape="5759.06,5752.23 5758.40,5759.67"/>
    </edge>
    <edge id=":307836291_3" function="internal">
        <lane id=":307836291_3_0" index="0" allow="bicycle" speed="13.89" length="8.33" width="1.50" shape="5752.96,5759.16 5752.51,5756.71 5751.32,5755.17 5750.18,5753.63 5749.86,5751.20"/>
        <lane id=":307836291_3_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.33" shape="5755.30,5759.38 5754.89,5756.97 5753.79,5755.43 5752.72,5753.89 5752.44,5751.49"/>
        <lane id=":307836291_3_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.33" shape="5755.30,5759.38 5755.62,5751.84"/>
    </edge>
    <edge id=":307836291_c0" function="crossing" crossingEdges="-137246371#2 137246371#2">
        <lane id=":307836291_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.58" width="4.00" shape="5764.86,5758.27 5752.33,5757.12" outlineShape="5764.68,5760.26 5752.15,5759.11 5752.05,5759.04 5752.22,5759.05 5752.02,5757.31 5751.35,5756.07 5750.45,5755.10 5750.30,5754.93 5765.04,5756.28"/>
    </edge>
    <edge id=":307836291_w0" function="walkingarea">
        <lane id=":307836291_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.06" width="4.00" shape="5765.04,5756.28 5764.67,5760.26 5766.66,5760.45 5767.95,5753.23 5765.96,5752.99"/>
    </edge>
    <edge id=":307836291_w1" function="walkingarea">
        <lane id=":307836291_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.15" width="4.00" shape="5748.86,5751.09 5746.87,5750.87 5746.97,5752.67 5747.58,5753.92 5748.46,5754.90 5749.36,5755.87 5750.03,5757.13 5750.22,5758.94 5752.22,5759.05 5752.02,5757.31 5751.35,5756.07 5750.45,5755.10 5749.57,5754.13 5748.96,5752.88"/>
    </edge>
    <edge id=":335525545_0" function="internal">
        <lane id=":335525545_0_0" index="0" allow="bicycle" speed="13.89" length="27.37" width="2.00" shape="5882.09,5778.77 5878.63,5771.42 5876.52,5766.20 5873.96,5761.27 5869.17,5754.80"/>
    </edge>
    <edge id=":335525545_1" function="internal">
        <lane id=":335525545_1_0" index="0" allow="bicycle" speed="11.73" length="21.69" width="2.00" shape="5882.09,5778.77 5878.78,5768.48 5880.74,5760.73 5882.98,5758.90"/>
    </edge>
    <edge id=":335525545_2" function="internal">
        <lane id=":335525545_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="27.57" shape="5884.32,5777.43 5880.84,5770.03 5878.72,5764.79 5876.15,5759.85 5871.34,5753.34"/>
        <lane id=":335525545_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="27.57" shape="5887.07,5775.77 5883.56,5768.33 5881.43,5763.06 5878.85,5758.09 5874.01,5751.55"/>
    </edge>
    <edge id=":335525545_4" function="internal">
        <lane id=":335525545_4_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="9.88" length="7.79" shape="5889.81,5774.11 5887.18,5766.78"/>
    </edge>
    <edge id=":335525545_10" function="internal">
        <lane id=":335525545_10_0" index="0" allow="bicycle" speed="11.73" length="17.30" width="2.00" shape="5882.98,5758.90 5887.46,5755.24 5898.41,5751.71"/>
    </edge>
    <edge id=":335525545_11" function="internal">
        <lane id=":335525545_11_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="9.88" length="19.14" shape="5887.18,5766.78 5887.83,5761.02 5891.74,5756.85 5898.92,5754.26"/>
    </edge>
    <edge id=":335525545_5" function="internal">
        <lane id=":335525545_5_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="12.66" length="30.75" shape="5900.42,5761.87 5894.04,5763.61 5887.51,5762.47 5880.83,5758.45 5874.01,5751.55"/>
    </edge>
    <edge id=":335525545_6" function="internal">
        <lane id=":335525545_6_0" index="0" allow="bicycle" speed="10.54" length="12.72" width="2.00" shape="5884.09,5744.77 5887.45,5748.40 5890.96,5750.77 5894.35,5751.79"/>
    </edge>
    <edge id=":335525545_7" function="internal">
        <lane id=":335525545_7_0" index="0" allow="bicycle" speed="13.89" length="27.99" width="2.00" shape="5884.09,5744.77 5888.87,5751.57 5891.57,5756.60 5894.02,5761.80 5898.06,5769.11"/>
        <lane id=":335525545_7_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="27.99" shape="5881.92,5746.22 5886.68,5752.99 5889.37,5758.00 5891.81,5763.18 5895.84,5770.46"/>
        <lane id=":335525545_7_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="27.99" shape="5879.26,5748.01 5884.00,5754.75 5886.67,5759.73 5889.10,5764.88 5893.10,5772.11"/>
    </edge>
    <edge id=":335525545_12" function="internal">
        <lane id=":335525545_12_0" index="0" allow="bicycle" speed="10.54" length="4.07" width="2.00" shape="5894.35,5751.79 5894.61,5751.87 5898.41,5751.71"/>
    </edge>
    <edge id=":335525545_c0" function="crossing" crossingEdges="-gneE9 gneE9">
        <lane id=":335525545_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.43" width="4.00" shape="5896.25,5751.13 5899.36,5764.20" outlineShape="5898.21,5750.73 5901.31,5763.73 5899.93,5764.03 5899.05,5764.82 5898.51,5765.67 5898.31,5766.58 5897.41,5764.66 5894.30,5751.59 5894.10,5750.72 5895.86,5750.95"/>
    </edge>
    <edge id=":335525545_w0" function="walkingarea">
        <lane id=":335525545_w0_0" index="0" allow="pedestrian" speed="2.78" length="27.14" width="2.00" shape="5868.27,5755.28 5866.73,5756.56 5879.49,5780.28 5881.26,5779.35 5878.68,5774.04 5877.01,5770.06 5875.68,5766.75 5874.15,5763.57 5871.90,5759.98"/>
    </edge>
    <edge id=":335525545_w1" function="walkingarea">
        <lane id=":335525545_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.09" width="4.00" shape="5898.92,5768.59 5900.63,5767.56 5901.40,5765.41 5900.50,5763.62 5901.31,5763.73 5899.93,5764.03 5899.05,5764.82 5898.51,5765.67 5898.31,5766.58 5898.44,5767.56"/>
    </edge>
    <edge id=":335525545_w2" function="walkingarea">
        <lane id=":335525545_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.61" width="4.00" shape="5898.22,5750.73 5897.82,5748.77 5886.54,5743.04 5884.96,5744.26 5886.97,5746.57 5889.12,5748.46 5891.31,5749.82 5893.56,5750.65 5895.86,5750.95"/>
    </edge>
    <edge id=":335525554_0" function="internal">
        <lane id=":335525554_0_0" index="0" allow="bicycle" speed="13.89" length="3.60" width="2.00" shape="5846.05,5703.99 5846.99,5704.66 5847.63,5705.12 5848.25,5705.61 5849.12,5706.38"/>
        <lane id=":335525554_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="3.60" shape="5844.50,5706.07 5845.37,5706.70 5845.97,5707.13 5846.55,5707.58 5847.36,5708.29"/>
        <lane id=":335525554_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="3.60" shape="5842.59,5708.64 5843.38,5709.21 5843.93,5709.59 5844.46,5710.00 5845.19,5710.64"/>
    </edge>
    <edge id=":335525554_w0" function="walkingarea">
        <lane id=":335525554_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.59" width="2.00" shape="5849.80,5705.64 5851.15,5704.17 5851.54,5702.32 5849.87,5701.22 5847.84,5701.58 5846.64,5703.18 5847.33,5703.68 5847.85,5704.05 5848.27,5704.35 5848.68,5704.67 5849.16,5705.07"/>
    </edge>
    <edge id=":335525557_0" function="internal">
        <lane id=":335525557_0_0" index="0" allow="bicycle" speed="13.89" length="0.57" width="2.00" shape="5810.64,5677.63 5810.88,5677.77 5811.03,5677.87 5811.18,5677.98 5811.40,5678.14"/>
        <lane id=":335525557_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.57" shape="5809.32,5679.86 5809.47,5679.95 5809.57,5680.02 5809.67,5680.09 5809.81,5680.20"/>
        <lane id=":335525557_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.57" shape="5807.69,5682.62 5807.74,5682.65 5807.77,5682.67 5807.80,5682.69 5807.85,5682.73"/>
    </edge>
    <edge id=":335525557_w0" function="walkingarea">
        <lane id=":335525557_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.16" width="2.00" shape="5812.01,5677.35 5813.24,5675.77 5813.02,5675.60 5812.86,5675.48 5812.72,5675.38 5812.58,5675.29 5812.41,5675.19 5812.17,5675.05 5811.15,5676.77 5811.34,5676.88 5811.48,5676.97 5811.60,5677.04 5811.71,5677.12 5811.84,5677.22"/>
    </edge>
    <edge id=":362156766_0" function="internal">
        <lane id=":362156766_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.06" length="6.12" shape="5908.83,5734.59 5909.89,5734.74 5911.07,5734.31 5912.39,5733.31 5913.84,5731.74"/>
    </edge>
    <edge id=":362156802_0" function="internal">
        <lane id=":362156802_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="5920.32,5723.77 5921.70,5723.34 5922.57,5723.54 5922.94,5724.35 5922.80,5725.79"/>
    </edge>
    <edge id=":683260397_0" function="internal">
        <lane id=":683260397_0_0" index="0" allow="bicycle" speed="13.89" length="0.64" width="1.50" shape="5592.09,5646.68 5591.98,5646.69 5591.90,5646.70 5591.82,5646.71 5591.72,5646.74"/>
        <lane id=":683260397_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.64" shape="5591.82,5644.34 5591.64,5644.36 5591.51,5644.38 5591.39,5644.40 5591.21,5644.44"/>
        <lane id=":683260397_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.64" shape="5591.45,5641.16 5591.18,5641.19 5590.99,5641.22 5590.80,5641.26 5590.53,5641.32"/>
    </edge>
    <edge id=":683260397_w0" function="walkingarea">
        <lane id=":683260397_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.15" width="3.00" shape="5591.88,5647.47 5592.52,5650.40 5592.17,5647.42 5592.11,5647.43 5592.06,5647.43 5592.02,5647.44 5591.99,5647.45 5591.94,5647.46"/>
    </edge>
    <edge id=":683260410_0" function="internal">
        <lane id=":683260410_0_0" index="0" allow="bicycle" speed="13.89" length="2.00" width="1.50" shape="5737.13,5666.04 5736.60,5665.82 5736.25,5665.62 5735.90,5665.42 5735.36,5665.20"/>
        <lane id=":683260410_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="2.00" shape="5737.92,5663.83 5737.37,5663.60 5737.02,5663.40 5736.67,5663.20 5736.12,5662.97"/>
        <lane id=":683260410_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="2.00" shape="5738.98,5660.81 5738.43,5660.58 5738.07,5660.37 5737.71,5660.17 5737.15,5659.95"/>
    </edge>
    <edge id=":683260410_w0" function="walkingarea">
        <lane id=":683260410_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.94" width="3.00" shape="5735.12,5665.91 5734.15,5668.75 5735.88,5669.58 5736.88,5666.75 5736.50,5666.60 5736.22,5666.46 5736.00,5666.33 5735.78,5666.19 5735.51,5666.06"/>
    </edge>
    <edge id=":7625457181_0" function="internal">
        <lane id=":7625457181_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="5558.32,5592.74 5557.19,5591.85 5556.86,5591.02 5557.32,5590.25 5558.58,5589.56"/>
    </edge>
    <edge id=":7625457182_0" function="internal">
        <lane id=":7625457182_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.08" length="7.77" shape="5595.00,5592.58 5596.33,5593.09 5597.20,5594.34 5597.61,5596.36 5597.56,5599.12"/>
    </edge>
    <edge id=":7625457182_1" function="internal">
        <lane id=":7625457182_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="5595.00,5592.58 5596.13,5593.48 5596.46,5594.31 5596.00,5595.07 5594.74,5595.77"/>
    </edge>
    <edge id=":cluster_1505457072_1853002525_7692757969_7692757971_w0" function="walkingarea">
        <lane id=":cluster_1505457072_1853002525_7692757969_7692757971_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.63" width="2.00" shape="5748.20,5801.38 5746.21,5801.17 5762.76,5802.77 5760.77,5802.58"/>
    </edge>
    <edge id=":cluster_1853002508_7692758097_0" function="internal">
        <lane id=":cluster_1853002508_7692758097_0_0" index="0" allow="bicycle" speed="13.89" length="0.85" width="1.50" shape="5763.30,5766.83 5763.33,5767.13 5763.43,5767.32 5763.53,5767.52 5763.55,5767.81"/>
        <lane id=":cluster_1853002508_7692758097_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.85" shape="5760.95,5766.70 5761.22,5767.52"/>
        <lane id=":cluster_1853002508_7692758097_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.85" shape="5757.75,5766.53 5758.04,5767.13"/>
    </edge>
    <edge id=":cluster_1853002508_7692758097_3" function="internal">
        <lane id=":cluster_1853002508_7692758097_3_0" index="0" allow="bicycle" speed="13.89" length="0.32" width="1.50" shape="5752.54,5766.45 5752.56,5766.21"/>
        <lane id=":cluster_1853002508_7692758097_3_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.32" shape="5754.87,5766.74 5754.90,5766.35"/>
    </edge>
    <edge id=":cluster_1853002508_7692758097_w0" function="walkingarea">
        <lane id=":cluster_1853002508_7692758097_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.12" width="2.00" shape="5764.29,5767.90 5766.28,5768.15 5766.28,5767.91 5766.24,5767.73 5766.17,5767.59 5766.10,5767.44 5766.05,5767.27 5766.04,5767.03 5764.05,5766.84 5764.05,5767.12 5764.10,5767.28 5764.17,5767.40 5764.25,5767.53 5764.29,5767.69"/>
    </edge>
    <edge id=":cluster_1853002508_7692758097_w1" function="walkingarea">
        <lane id=":cluster_1853002508_7692758097_w1_0" index="0" allow="pedestrian" speed="2.78" length="0.13" width="2.00" shape="5751.81,5766.17 5749.81,5766.05 5751.79,5766.34"/>
    </edge>
    <edge id=":cluster_267517493_270447343_270448610_335525552_0" function="internal">
        <lane id=":cluster_267517493_270447343_270448610_335525552_0_0" index="0" allow="bicycle" speed="13.89" length="20.31" width="2.00" shape="5849.27,5706.51 5863.45,5721.04"/>
    </edge>
    <edge id=":cluster_267517493_270447343_270448610_335525552_1" function="internal">
        <lane id=":cluster_267517493_270447343_270448610_335525552_1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.25" shape="5847.50,5708.43 5854.24,5713.20"/>
    </edge>
    <edge id=":cluster_267517493_270447343_270448610_335525552_2" function="internal">
        <lane id=":cluster_267517493_270447343_270448610_335525552_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.11" shape="5847.50,5708.43 5861.60,5722.87"/>
        <lane id=":cluster_267517493_270447343_270448610_335525552_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.11" shape="5845.34,5710.78 5859.33,5725.12"/>
    </edge>
    <edge id=":cluster_267517493_270447343_270448610_335525552_4" function="internal">
        <lane id=":cluster_267517493_270447343_270448610_335525552_4_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="29.05" shape="5854.24,5713.20 5857.25,5715.33 5866.15,5718.67 5874.24,5720.42 5881.51,5722.58"/>
    </edge>
    <edge id=":cluster_267517493_270447343_270448610_335525552_w1" function="walkingarea">
        <lane id=":cluster_267517493_270447343_270448610_335525552_w1_0" index="0" allow="pedestrian" speed="2.78" length="35.35" width="2.00" shape="5882.15,5721.11 5882.96,5719.28 5851.30,5704.31 5849.94,5705.78 5855.75,5710.61 5860.50,5713.53 5864.84,5715.28 5869.46,5716.63 5875.01,5718.32"/>
    </edge>
    <edge id=":cluster_32564066_7610014959_0" function="internal">
        <lane id=":cluster_32564066_7610014959_0_0" index="0" allow="bicycle" speed="6.03" length="8.19" width="1.50" shape="5596.09,5625.47 5596.18,5627.89 5596.95,5629.60 5598.39,5630.62 5600.50,5630.93"/>
        <lane id=":cluster_32564066_7610014959_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.88" length="11.01" shape="5595.24,5625.40 5595.31,5628.88 5596.21,5631.35 5597.95,5632.82 5600.53,5633.28"/>
    </edge>
    <edge id=":cluster_32564066_7610014959_2" function="internal">
        <lane id=":cluster_32564066_7610014959_2_0" index="0" allow="bicycle" speed="13.89" length="7.76" width="1.50" shape="5592.45,5631.54 5594.83,5631.22 5596.46,5631.05 5598.10,5630.97 5600.50,5630.93"/>
        <lane id=":cluster_32564066_7610014959_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="7.76" shape="5592.77,5633.87 5595.06,5633.56 5596.64,5633.40 5598.22,5633.32 5600.53,5633.28"/>
        <lane id=":cluster_32564066_7610014959_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="7.76" shape="5593.19,5637.04 5595.37,5636.75 5596.87,5636.59 5598.37,5636.52 5600.57,5636.48"/>
    </edge>
    <edge id=":cluster_32564066_7610014959_w0" function="walkingarea">
        <lane id=":cluster_32564066_7610014959_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.13" width="3.00" shape="5600.49,5630.18 5600.45,5627.18 5598.95,5624.30 5596.96,5624.13 5596.82,5626.97 5597.06,5628.14 5597.54,5629.05 5598.28,5629.69 5599.26,5630.07"/>
    </edge>
    <edge id=":gneJ18_0" function="internal">
        <lane id=":gneJ18_0_0" index="0" allow="bicycle" speed="12.21" length="11.91" width="2.00" shape="5808.58,5700.26 5805.58,5698.76 5803.20,5698.60 5800.66,5699.16 5797.15,5699.84"/>
    </edge>
    <edge id=":gneJ18_1" function="internal">
        <lane id=":gneJ18_1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.04" shape="5809.98,5698.07 5807.36,5696.79 5805.31,5696.49 5803.21,5696.26 5800.46,5695.21"/>
    </edge>
    <edge id=":gneJ18_2" function="internal">
        <lane id=":gneJ18_2_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.23" shape="5811.71,5695.38 5809.05,5694.07 5806.97,5693.74 5804.85,5693.47 5802.06,5692.38"/>
        <lane id=":gneJ18_2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.23" shape="5813.44,5692.68 5810.74,5691.35 5808.63,5690.99 5806.47,5690.71 5803.64,5689.59"/>
        <lane id=":gneJ18_2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.23" shape="5813.44,5692.68 5805.22,5686.80"/>
    </edge>
    <edge id=":gneJ18_w0" function="walkingarea">
        <lane id=":gneJ18_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.01" width="2.00" shape="5796.36,5700.94 5796.61,5702.93 5806.94,5702.77 5808.05,5701.11 5806.04,5699.99 5804.43,5699.55 5802.97,5699.60 5801.44,5699.94 5799.61,5700.41"/>
    </edge>
    <edge id=":gneJ21_0" function="internal">
        <lane id=":gneJ21_0_0" index="0" allow="bicycle" speed="6.62" length="3.86" width="1.50" shape="5750.34,5673.25 5748.28,5669.98"/>
    </edge>
    <edge id=":gneJ21_1" function="internal">
        <lane id=":gneJ21_1_0" index="0" allow="bicycle" speed="11.11" length="37.49" width="1.50" shape="5750.34,5673.25 5759.97,5650.25 5764.86,5649.02 5768.09,5649.59 5770.11,5649.10 5771.55,5647.49"/>
    </edge>
    <edge id=":gneJ21_2" function="internal">
        <lane id=":gneJ21_2_0" index="0" allow="bicycle" speed="12.63" length="35.00" width="1.50" shape="5750.34,5673.25 5759.97,5650.19 5764.73,5649.11 5768.23,5649.46 5769.83,5649.68"/>
    </edge>
    <edge id=":gneJ21_3" function="internal">
        <lane id=":gneJ21_3_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.63" length="14.00" shape="5757.95,5683.66 5757.90,5678.06 5756.04,5673.42 5753.64,5671.00"/>
    </edge>
    <edge id=":gneJ21_4" function="internal">
        <lane id=":gneJ21_4_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.11" length="39.52" shape="5757.95,5683.66 5760.75,5670.90 5764.72,5661.91 5769.71,5654.41 5774.10,5648.18"/>
    </edge>
    <edge id=":gneJ21_5" function="internal">
        <lane id=":gneJ21_5_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.89" length="39.51" shape="5761.08,5684.42 5764.62,5672.83 5771.09,5666.22 5780.11,5664.89 5788.54,5668.12"/>
        <lane id=":gneJ21_5_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.99" length="33.13" shape="5764.20,5685.18 5767.20,5675.29 5772.67,5669.60 5780.30,5668.40 5787.01,5670.95"/>
    </edge>
    <edge id=":gneJ21_7" function="internal">
        <lane id=":gneJ21_7_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.30" length="7.11" shape="5764.20,5685.18 5765.82,5683.69 5767.15,5683.38 5768.18,5684.26 5768.94,5686.33"/>
    </edge>
    <edge id=":gneJ21_27" function="internal">
        <lane id=":gneJ21_27_0" index="0" allow="bicycle" speed="12.63" length="30.95" width="1.50" shape="5769.83,5649.68 5771.00,5649.84 5788.30,5657.18 5789.54,5659.03 5789.97,5662.90 5790.71,5665.18 5792.49,5666.87"/>
    </edge>
    <edge id=":gneJ21_28" function="internal">
        <lane id=":gneJ21_28_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.63" length="7.88" shape="5753.64,5671.00 5752.39,5669.74 5746.93,5667.01"/>
    </edge>
    <edge id=":gneJ21_29" function="internal">
        <lane id=":gneJ21_29_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.11" length="2.48" shape="5774.10,5648.18 5775.53,5646.15"/>
    </edge>
    <edge id=":gneJ21_30" function="internal">
        <lane id=":gneJ21_30_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.89" length="2.94" shape="5788.54,5668.12 5791.28,5669.17"/>
        <lane id=":gneJ21_30_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.99" length="2.97" shape="5787.01,5670.95 5789.79,5672.00"/>
    </edge>
    <edge id=":gneJ21_8" function="internal">
        <lane id=":gneJ21_8_0" index="0" allow="bicycle" speed="13.89" length="29.76" width="1.50" shape="5772.34,5683.84 5753.97,5679.06 5752.39,5677.30 5750.43,5673.37 5748.28,5669.98"/>
    </edge>
    <edge id=":gneJ21_9" function="internal">
        <lane id=":gneJ21_9_0" index="0" allow="bicycle" speed="11.11" length="27.30" width="1.50" shape="5772.34,5683.84 5754.02,5679.10 5752.04,5677.00 5750.21,5672.97 5750.63,5671.99"/>
    </edge>
    <edge id=":gneJ21_31" function="internal">
        <lane id=":gneJ21_31_0" index="0" allow="bicycle" speed="11.11" length="36.47" width="1.50" shape="5750.63,5671.99 5759.92,5650.31 5764.63,5648.95 5769.57,5649.61 5771.77,5647.58"/>
    </edge>
    <edge id=":gneJ21_10" function="internal">
        <lane id=":gneJ21_10_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="40.64" shape="5784.19,5682.62 5775.46,5678.09 5767.69,5674.62 5758.85,5671.25 5746.93,5667.01"/>
        <lane id=":gneJ21_10_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="40.64" shape="5785.68,5679.79 5776.90,5675.24 5769.02,5671.71 5760.07,5668.29 5748.09,5664.03"/>
    </edge>
    <edge id=":gneJ21_12" function="internal">
        <lane id=":gneJ21_12_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.11" length="17.00" shape="5787.17,5676.96 5777.64,5670.23 5774.60,5665.85"/>
    </edge>
    <edge id=":gneJ21_13" function="internal">
        <lane id=":gneJ21_13_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="5.41" length="5.03" shape="5787.17,5676.96 5785.28,5673.47 5785.31,5672.23"/>
        <lane id=":gneJ21_13_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.50" length="5.03" shape="5787.17,5676.96 5785.97,5674.74 5786.00,5673.18 5786.62,5672.74"/>
    </edge>
    <edge id=":gneJ21_32" function="internal">
        <lane id=":gneJ21_32_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.11" length="21.15" shape="5774.60,5665.85 5772.52,5662.85 5771.82,5654.82 5775.53,5646.15"/>
    </edge>
    <edge id=":gneJ21_33" function="internal">
        <lane id=":gneJ21_33_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="5.41" length="7.65" shape="5785.31,5672.23 5785.33,5671.01 5787.33,5669.58 5791.28,5669.17"/>
        <lane id=":gneJ21_33_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.50" length="3.34" shape="5786.62,5672.74 5787.27,5672.26 5789.79,5672.00"/>
    </edge>
    <edge id=":gneJ21_15" function="internal">
        <lane id=":gneJ21_15_0" index="0" allow="bicycle" speed="6.87" length="2.42" width="2.00" shape="5789.87,5662.20 5790.14,5663.72 5790.47,5664.54"/>
    </edge>
    <edge id=":gneJ21_16" function="internal">
        <lane id=":gneJ21_16_0" index="0" allow="bicycle" speed="11.11" length="20.00" width="2.00" shape="5789.87,5662.20 5780.63,5679.94"/>
    </edge>
    <edge id=":gneJ21_17" function="internal">
        <lane id=":gneJ21_17_0" index="0" allow="bicycle" speed="11.11" length="30.00" width="1.50" shape="5789.87,5662.20 5779.07,5682.95 5776.58,5684.32 5773.71,5683.93 5772.86,5683.72"/>
    </edge>
    <edge id=":gneJ21_18" function="internal">
        <lane id=":gneJ21_18_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.86" length="16.00" shape="5783.04,5649.90 5781.76,5654.20 5782.12,5658.91 5783.41,5662.51 5785.40,5664.71"/>
    </edge>
    <edge id=":gneJ21_19" function="internal">
        <lane id=":gneJ21_19_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.11" length="39.51" shape="5780.16,5648.46 5775.77,5661.54 5772.51,5672.55 5770.27,5680.98 5768.94,5686.33"/>
    </edge>
    <edge id=":gneJ21_34" function="internal">
        <lane id=":gneJ21_34_0" index="0" allow="bicycle" speed="6.87" length="3.14" width="2.00" shape="5790.47,5664.54 5790.67,5665.01 5791.45,5666.05 5792.49,5666.87"/>
    </edge>
    <edge id=":gneJ21_35" function="internal">
        <lane id=":gneJ21_35_0" index="0" allow="bicycle" speed="11.11" length="8.39" width="2.00" shape="5780.63,5679.94 5779.01,5683.06 5779.91,5685.56 5780.52,5687.69"/>
    </edge>
    <edge id=":gneJ21_36" function="internal">
        <lane id=":gneJ21_36_0" index="0" allow="bicycle" speed="11.11" length="30.05" width="1.50" shape="5772.86,5683.72 5754.02,5679.10 5752.11,5676.75 5750.40,5673.27 5748.32,5670.16"/>
    </edge>
    <edge id=":gneJ21_37" function="internal">
        <lane id=":gneJ21_37_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.86" length="7.06" shape="5785.40,5664.71 5785.97,5665.34 5788.35,5667.47 5790.96,5668.98"/>
    </edge>
    <edge id=":gneJ21_20" function="internal">
        <lane id=":gneJ21_20_0" index="0" allow="bicycle" speed="5.49" length="4.29" width="1.50" shape="5768.15,5649.48 5770.19,5649.12 5771.70,5647.50"/>
    </edge>
    <edge id=":gneJ21_21" function="internal">
        <lane id=":gneJ21_21_0" index="0" allow="bicycle" speed="13.89" length="33.33" width="1.50" shape="5768.14,5649.63 5770.97,5649.79 5788.26,5657.17 5789.65,5659.40 5789.92,5662.87 5790.79,5665.43 5793.07,5667.19"/>
    </edge>
    <edge id=":gneJ21_22" function="internal">
        <lane id=":gneJ21_22_0" index="0" allow="bicycle" speed="13.89" length="30.00" width="1.50" shape="5768.12,5649.62 5770.77,5649.77 5788.56,5657.29 5789.87,5660.03 5789.69,5662.76 5788.64,5664.76"/>
    </edge>
    <edge id=":gneJ21_23" function="internal">
        <lane id=":gneJ21_23_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.11" length="17.00" shape="5752.48,5652.76 5759.89,5653.93 5766.20,5653.22 5769.02,5651.82"/>
    </edge>
    <edge id=":gneJ21_24" function="internal">
        <lane id=":gneJ21_24_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="42.18" shape="5752.48,5652.76 5764.71,5656.17 5773.06,5659.17 5780.82,5663.06 5791.28,5669.17"/>
        <lane id=":gneJ21_24_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="42.18" shape="5751.31,5655.76 5763.42,5659.13 5771.67,5662.07 5779.36,5665.92 5789.79,5672.00"/>
    </edge>
    <edge id=":gneJ21_26" function="internal">
        <lane id=":gneJ21_26_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="12.84" length="35.36" shape="5750.14,5658.76 5760.39,5662.89 5766.93,5668.86 5769.78,5676.67 5769.16,5683.79"/>
    </edge>
    <edge id=":gneJ21_38" function="internal">
        <lane id=":gneJ21_38_0" index="0" allow="bicycle" speed="13.89" length="25.48" width="1.50" shape="5788.64,5664.76 5779.14,5682.81 5779.59,5685.27 5780.49,5687.69"/>
    </edge>
    <edge id=":gneJ21_39" function="internal">
        <lane id=":gneJ21_39_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.11" length="8.76" shape="5769.02,5651.82 5771.41,5650.63 5775.53,5646.15"/>
    </edge>
    <edge id=":gneJ21_40" function="internal">
        <lane id=":gneJ21_40_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="12.84" length="2.55" shape="5769.16,5683.79 5768.94,5686.33"/>
    </edge>
    <edge id=":gneJ21_c0" function="crossing" crossingEdges="gneE12">
        <lane id=":gneJ21_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.88" width="2.80" customShape="1" shape="5786.46,5674.80 5781.79,5683.51" outlineShape="5787.74,5675.37 5782.98,5684.26 5783.02,5684.17 5782.66,5683.82 5782.11,5684.08 5781.75,5684.69 5780.56,5682.85 5785.23,5674.14 5787.69,5675.46 5785.23,5674.14"/>
    </edge>
    <edge id=":gneJ21_c1" function="crossing" crossingEdges="28639688#1">
        <lane id=":gneJ21_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.55" width="2.80" customShape="1" shape="5790.74,5666.99 5787.63,5672.75" outlineShape="5791.97,5667.66 5788.86,5673.42 5787.69,5675.46 5785.23,5674.14 5786.40,5672.08 5789.51,5666.32 5791.52,5664.47 5791.92,5665.07 5792.42,5665.59"/>
    </edge>
    <edge id=":gneJ21_c2" function="crossing" crossingEdges="148050455#1">
        <lane id=":gneJ21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.85" width="2.20" customShape="1" shape="5778.38,5649.00 5784.52,5652.04" outlineShape="5778.87,5648.01 5785.01,5651.05 5786.00,5653.02 5784.03,5653.03 5777.89,5649.99 5778.78,5647.97 5777.89,5649.99"/>
    </edge>
    <edge id=":gneJ21_c3" function="crossing" crossingEdges="-148050455#1">
        <lane id=":gneJ21_c3_0" index="0" allow="pedestrian" speed="2.78" length="3.16" width="2.20" customShape="1" shape="5773.50,5646.64 5776.32,5648.07" outlineShape="5774.00,5645.66 5776.82,5647.09 5778.87,5648.01 5777.89,5649.99 5775.82,5649.05 5771.84,5647.03"/>
    </edge>
    <edge id=":gneJ21_c4" function="crossing" crossingEdges="737320747#4.146">
        <lane id=":gneJ21_c4_0" index="0" allow="pedestrian" speed="2.78" length="9.24" width="2.80" customShape="1" shape="5751.73,5660.89 5755.03,5652.26" outlineShape="5750.42,5660.39 5753.72,5651.76 5756.96,5651.12 5753.77,5651.75 5756.96,5651.14 5753.04,5661.39 5750.42,5660.39 5753.04,5661.39"/>
    </edge>
    <edge id=":gneJ21_c5" function="crossing" crossingEdges="54169280#0">
        <lane id=":gneJ21_c5_0" index="0" allow="pedestrian" speed="2.78" length="6.43" width="2.80" customShape="1" shape="5748.37,5669.13 5750.69,5663.13" outlineShape="5747.06,5668.63 5749.38,5662.63 5750.42,5660.39 5753.04,5661.39 5752.00,5663.63 5749.68,5669.63"/>
    </edge>
    <edge id=":gneJ21_c6" function="crossing" crossingEdges="30399663#1">
        <lane id=":gneJ21_c6_0" index="0" allow="pedestrian" speed="2.78" length="9.04" width="2.50" customShape="1" shape="5765.89,5684.03 5757.08,5682.02" outlineShape="5765.61,5685.25 5756.80,5683.24 5757.36,5680.80 5766.17,5682.81 5765.61,5685.25 5766.17,5682.81"/>
    </edge>
    <edge id=":gneJ21_c7" function="crossing" crossingEdges="-30399663#1">
        <lane id=":gneJ21_c7_0" index="0" allow="pedestrian" speed="2.78" length="3.21" width="2.50" customShape="1" shape="5770.91,5685.52 5767.80,5684.73" outlineShape="5770.60,5686.73 5767.49,5685.94 5768.11,5683.52 5767.49,5685.94 5768.11,5683.52 5771.22,5684.31 5771.84,5684.77 5771.63,5684.80 5771.25,5684.94 5770.98,5685.23 5770.78,5685.64 5770.63,5686.14"/>
    </edge>
    <edge id=":gneJ21_w0" function="walkingarea">
        <lane id=":gneJ21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.47" width="2.80" shape="5781.50,5687.03 5783.49,5686.79 5783.02,5684.17 5782.66,5683.82 5782.11,5684.08 5781.75,5684.69 5781.55,5685.55 5781.50,5686.55"/>
    </edge>
    <edge id=":gneJ21_w1" function="walkingarea">
        <lane id=":gneJ21_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.34" width="2.80" shape="5791.97,5667.66 5792.92,5665.96 5793.94,5664.24 5792.87,5662.14 5790.88,5662.31 5785.01,5651.05 5790.99,5662.99 5791.21,5663.78 5791.52,5664.47 5791.92,5665.07 5792.42,5665.59"/>
    </edge>
    <edge id=":gneJ21_w2" function="walkingarea">
        <lane id=":gneJ21_w2_0" index="0" allow="pedestrian" speed="2.78" length="10.01" width="3.00" shape="5774.00,5645.66 5771.08,5647.27 5769.41,5646.17 5768.58,5645.91 5768.25,5648.89 5753.72,5651.76 5768.77,5648.89 5769.29,5648.78 5769.79,5648.55 5770.26,5648.21 5770.72,5647.75"/>
    </edge>
    <edge id=":gneJ21_w3" function="walkingarea">
        <lane id=":gneJ21_w3_0" index="0" allow="pedestrian" speed="2.78" length="8.73" width="3.00" shape="5749.68,5669.63 5747.06,5668.63 5747.35,5670.45 5746.35,5673.28 5747.84,5674.39 5749.63,5673.50 5756.80,5683.24 5757.36,5680.80"/>
    </edge>
    <edge id=":gneJ21_w4" function="walkingarea">
        <lane id=":gneJ21_w4_0" index="0" allow="pedestrian" speed="2.78" length="0.78" width="2.50" shape="5770.60,5686.73 5771.48,5686.73 5771.84,5684.77 5771.63,5684.80 5771.25,5684.94 5770.98,5685.23 5770.78,5685.64 5770.63,5686.14"/>
    </edge>
    <edge id=":gneJ21_w5" function="walkingarea">
        <lane id=":gneJ21_w5_0" index="0" allow="pedestrian" speed="2.78" length="2.36" width="2.80" shape="5786.40,5672.08 5788.86,5673.42 5787.69,5675.46 5785.23,5674.14"/>
    </edge>
    <edge id=":gneJ21_w6" function="walkingarea">
        <lane id=":gneJ21_w6_0" index="0" allow="pedestrian" speed="2.78" length="2.26" width="2.20" shape="5775.82,5649.05 5776.82,5647.09 5778.87,5648.01 5777.89,5649.99"/>
    </edge>
    <edge id=":gneJ21_w7" function="walkingarea">
        <lane id=":gneJ21_w7_0" index="0" allow="pedestrian" speed="2.78" length="2.47" width="2.80" shape="5752.00,5663.63 5749.38,5662.63 5750.42,5660.39 5753.04,5661.39"/>
    </edge>
    <edge id=":gneJ21_w8" function="walkingarea">
        <lane id=":gneJ21_w8_0" index="0" allow="pedestrian" speed="2.78" length="2.03" width="2.50" shape="5768.11,5683.52 5767.49,5685.94 5765.61,5685.25 5766.17,5682.81"/>
    </edge>
    <edge id=":gneJ220_0" function="internal">
        <lane id=":gneJ220_0_0" index="0" disallow="all" speed="5.13" length="6.75" width="2.00" shape="5780.85,5699.75 5780.05,5698.26 5778.88,5697.59 5777.33,5697.75 5775.40,5698.72"/>
    </edge>
    <edge id=":gneJ220_1" function="internal">
        <lane id=":gneJ220_1_0" index="0" allow="bicycle" speed="13.89" length="8.67" width="2.00" shape="5780.85,5699.75 5780.08,5697.29 5779.62,5695.59 5779.32,5693.85 5779.00,5691.30"/>
    </edge>
    <edge id=":gneJ220_2" function="internal">
        <lane id=":gneJ220_2_0" index="0" disallow="all" speed="6.24" length="7.74" width="2.00" shape="5786.13,5693.11 5784.16,5694.20 5782.94,5695.57 5782.47,5697.21 5782.75,5699.14"/>
    </edge>
    <edge id=":gneJ220_3" function="internal">
        <lane id=":gneJ220_3_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.13" shape="5786.13,5693.11 5783.09,5694.39 5780.60,5695.59 5778.19,5696.95 5775.40,5698.72"/>
    </edge>
    <edge id=":gneJ220_4" function="internal">
        <lane id=":gneJ220_4_0" index="0" disallow="all" speed="5.93" length="8.79" width="2.00" shape="5786.13,5693.11 5783.21,5694.00 5781.05,5693.99 5779.65,5693.09 5779.00,5691.30"/>
    </edge>
    <edge id=":gneJ220_5" function="internal">
        <lane id=":gneJ220_5_0" index="0" allow="bicycle" speed="13.89" length="8.29" width="2.00" shape="5780.98,5691.06 5781.29,5693.50 5781.58,5695.16 5782.01,5696.79 5782.75,5699.14"/>
    </edge>
    <edge id=":gneJ220_6" function="internal">
        <lane id=":gneJ220_6_0" index="0" disallow="all" speed="8.18" length="9.92" width="2.00" shape="5780.98,5691.06 5780.80,5692.93 5779.81,5694.83 5778.01,5696.76 5775.40,5698.72"/>
    </edge>
    <edge id=":gneJ221_0" function="internal">
        <lane id=":gneJ221_0_0" index="0" allow="bicycle" speed="13.89" length="10.15" width="2.00" shape="5787.84,5702.18 5785.24,5703.69 5783.49,5704.79 5781.82,5706.00 5779.42,5707.82"/>
    </edge>
    <edge id=":gneJ221_1" function="internal">
        <lane id=":gneJ221_1_0" index="0" allow="bicycle" speed="5.34" length="7.11" width="2.00" shape="5787.84,5702.18 5785.49,5703.31 5783.67,5703.70 5782.39,5703.35 5781.65,5702.25"/>
    </edge>
    <edge id=":gneJ221_2" function="internal">
        <lane id=":gneJ221_2_0" index="0" allow="bicycle" speed="6.94" length="0.49" width="2.00" shape="5783.49,5701.42 5783.51,5701.90"/>
    </edge>
    <edge id=":gneJ221_3" function="internal">
        <lane id=":gneJ221_3_0" index="0" allow="bicycle" speed="6.94" length="7.51" width="2.00" shape="5783.51,5701.90 5783.55,5702.81 5782.90,5704.34 5781.52,5706.01 5779.42,5707.82"/>
    </edge>
    <edge id=":gneJ221_w0" function="walkingarea">
        <lane id=":gneJ221_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.97" width="2.00" shape="5782.02,5707.09 5783.24,5708.68 5788.99,5704.98 5788.00,5703.25 5786.49,5704.11 5785.14,5704.92 5784.05,5705.63 5782.98,5706.38 5781.72,5707.32"/>
    </edge>
    <edge id=":gneJ29_0" function="internal">
        <lane id=":gneJ29_0_0" index="0" allow="bicycle" speed="13.89" length="8.52" width="2.00" shape="5854.67,5736.82 5852.97,5735.22 5851.49,5734.50 5849.93,5733.86 5847.98,5732.51"/>
        <lane id=":gneJ29_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.52" shape="5856.67,5735.15 5854.89,5733.47 5853.36,5732.69 5851.73,5731.99 5849.70,5730.56"/>
        <lane id=":gneJ29_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.52" shape="5856.67,5735.15 5855.21,5733.07 5854.42,5731.48 5853.53,5729.97 5851.81,5728.16"/>
        <lane id=":gneJ29_0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.52" shape="5859.13,5733.11 5857.57,5730.91 5856.71,5729.25 5855.76,5727.67 5853.92,5725.75"/>
    </edge>
    <edge id=":gneJ29_w0" function="walkingarea">
        <lane id=":gneJ29_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.65" width="2.00" shape="5847.32,5733.27 5846.00,5734.77 5852.36,5738.74 5853.90,5737.46 5852.75,5736.28 5851.74,5735.61 5850.77,5735.20 5849.78,5734.83 5848.65,5734.26"/>
    </edge>
    <edge id=":gneJ30_0" function="internal">
        <lane id=":gneJ30_0_0" index="0" allow="bicycle" speed="13.89" length="8.75" width="1.50" shape="5724.07,5645.67 5726.64,5645.88 5728.46,5645.38 5730.28,5644.88 5732.85,5645.12"/>
        <lane id=":gneJ30_0_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.75" shape="5723.49,5647.95 5726.06,5648.16 5727.87,5647.65 5729.69,5647.16 5732.24,5647.39"/>
        <lane id=":gneJ30_0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.75" shape="5722.71,5651.05 5725.26,5651.26 5727.07,5650.75 5728.88,5650.25 5731.42,5650.48"/>
        <lane id=":gneJ30_0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.75" shape="5722.71,5651.05 5730.60,5653.58"/>
    </edge>
    <edge id=":gneJ30_w0" function="walkingarea">
        <lane id=":gneJ30_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.82" width="3.00" shape="5733.04,5644.40 5733.81,5641.50 5731.97,5641.22 5730.57,5641.37 5729.40,5641.75 5728.23,5642.12 5726.83,5642.29 5724.98,5642.04 5724.25,5644.94 5726.09,5645.20 5727.48,5645.03 5728.65,5644.65 5729.82,5644.28 5731.21,5644.12"/>
    </edge>
    <edge id=":gneJ506_0" function="internal">
        <lane id=":gneJ506_0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.41" shape="5760.90,5731.68 5760.50,5734.68 5760.42,5736.85 5760.40,5739.03 5760.17,5742.06"/>
    </edge>
    <edge id=":gneJ506_1" function="internal">
        <lane id=":gneJ506_1_0" index="0" allow="bicycle" speed="13.89" length="11.05" width="1.50" shape="5750.99,5741.06 5750.85,5737.77 5750.00,5735.54 5749.17,5733.32 5749.12,5730.04"/>
        <lane id=":gneJ506_1_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="11.05" shape="5753.57,5741.34 5753.39,5738.06 5752.45,5735.84 5751.54,5733.63 5751.45,5730.37"/>
        <lane id=":gneJ506_1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="11.05" shape="5756.75,5741.68 5757.79,5731.25"/>
    </edge>
    <edge id=":gneJ506_w0" function="walkingarea">
        <lane id=":gneJ506_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.16" width="2.00" shape="5748.38,5729.94 5746.40,5729.66 5746.29,5732.02 5746.61,5733.76 5747.14,5735.19 5747.69,5736.62 5748.05,5738.36 5748.01,5740.73 5749.99,5740.95 5750.03,5738.59 5749.68,5736.86 5749.13,5735.43 5748.59,5734.01 5748.27,5732.28"/>
    </edge>

    <edge id="-137246371#1" from="cluster_1853002508_7692758097" to="cluster_1505457072_1853002525_7692757969_7692757971" name="Ringlerstraße" priority="3" type="cycleway.track|highway.residential" shape="5756.49,5766.62 5755.38,5775.64 5753.27,5798.00">
        <lane id="-137246371#1_0" index="0" allow="pedestrian" speed="13.89" length="34.92" width="2.00" shape="5765.28,5768.02 5764.23,5776.60 5761.77,5802.67">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="-137246371#1_1" index="1" allow="bicycle" speed="13.89" length="34.92" width="1.50" shape="5763.55,5767.81 5762.49,5776.41 5760.03,5802.51">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="-137246371#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="34.92" shape="5761.22,5767.52 5760.15,5776.16 5757.69,5802.28">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="-137246371#1_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="34.92" shape="5758.04,5767.13 5756.97,5775.81 5754.50,5801.98">
            <param key="origId" value="137246371"/>
        </lane>
    </edge>
    <edge id="-137246371#2" from="307836291" to="cluster_1853002508_7692758097" name="Ringlerstraße" priority="3" type="cycleway.track|highway.residential" shape="5756.80,5759.58 5756.16,5766.38">
        <lane id="-137246371#2_0" index="0" allow="pedestrian" speed="13.89" length="6.73" width="2.00" shape="5765.67,5760.36 5765.05,5766.93">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="-137246371#2_1" index="1" allow="bicycle" speed="13.89" length="6.73" width="1.50" shape="5763.92,5760.19 5763.30,5766.83">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="-137246371#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="6.73" shape="5761.58,5759.97 5760.95,5766.70">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="-137246371#2_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="6.73" shape="5758.40,5759.67 5757.75,5766.53">
            <param key="origId" value="137246371"/>
        </lane>
    </edge>
    <edge id="-148050455#0" from="276184048" to="1611608472" name="Ringlerstraße" priority="3" type="highway.residential" shape="5799.09,5613.90 5843.43,5555.98 5847.70,5549.88">
        <lane id="-148050455#0_0" index="0" allow="pedestrian" speed="8.33" length="75.14" width="2.00" shape="5798.19,5608.17 5840.04,5553.50 5843.61,5548.39">
            <param key="origId" value="148050455"/>
        </lane>
        <lane id="-148050455#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="75.14" shape="5800.25,5609.75 5842.14,5555.03 5845.74,5549.89">
            <param key="origId" value="148050455"/>
        </lane>
    </edge>
    <edge id="-148050455#1" from="gneJ21" to="276184048" name="Ringlerstraße" priority="3" type="highway.residential" shape="5775.18,5649.59 5779.24,5643.42 5785.15,5633.56 5799.09,5613.90">
        <lane id="-148050455#1_0" index="0" allow="pedestrian" speed="8.33" length="38.30" width="2.00" shape="5770.25,5646.72 5774.41,5640.39 5780.37,5630.44 5792.15,5613.84">
            <param key="origId" value="148050455"/>
        </lane>
        <lane id="-148050455#1_1" index="1" allow="bicycle" speed="8.33" length="38.30" width="1.50" shape="5771.77,5647.58 5775.89,5641.32 5781.84,5631.40 5793.57,5614.85">
            <param key="origId" value="148050455"/>
        </lane>
        <lane id="-148050455#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="38.30" shape="5775.53,5646.15 5777.88,5642.57 5783.81,5632.68 5795.49,5616.21">
            <param key="origId" value="148050455"/>
        </lane>
    </edge>
    <edge id="-30399663#0" from="gneJ506" to="307836291" name="Ringlerstraße" priority="3" type="highway.residential" shape="5758.29,5744.57 5757.51,5751.72">
        <lane id="-30399663#0_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.23" shape="5760.17,5742.06 5759.06,5752.23">
            <param key="origId" value="30399663"/>
        </lane>
    </edge>
    <edge id="-30399663#1" from="gneJ21" to="gneJ506" name="Ringlerstraße" priority="3" type="highway.residential" shape="5769.74,5679.61 5767.71,5684.66 5766.56,5689.17 5759.20,5732.12">
        <lane id="-30399663#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="46.07" shape="5768.94,5686.33 5768.13,5689.50 5760.90,5731.68">
            <param key="origId" value="30399663"/>
        </lane>
    </edge>
    <edge id="-306431310#1" from="1611608472" to="1611608463" name="Ringlerstraße" priority="3" type="highway.residential">
        <lane id="-306431310#1_0" index="0" allow="pedestrian" speed="8.33" length="32.23" width="2.00" shape="5843.78,5548.00 5849.67,5516.32">
            <param key="origId" value="306431310"/>
        </lane>
        <lane id="-306431310#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="32.23" shape="5846.33,5548.48 5852.23,5516.80">
            <param key="origId" value="306431310"/>
        </lane>
    </edge>
    <edge id="-32253508" from="362156802" to="362156766" priority="1" type="highway.service">
        <lane id="-32253508_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="5.56" length="10.27" shape="5922.80,5725.79 5916.32,5733.76">
            <param key="origId" value="32253508"/>
        </lane>
    </edge>
    <edge id="-816461649" from="7625457181" to="7625457182" priority="1" type="highway.service">
        <lane id="-816461649_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="5.56" length="36.54" shape="5558.58,5589.56 5595.00,5592.58">
            <param key="origId" value="816461649"/>
        </lane>
    </edge>
    <edge id="-gneE60" from="gneJ220" to="gneJ221" priority="-1">
        <lane id="-gneE60_0" index="0" allow="pedestrian" speed="13.89" length="2.28" width="2.00" shape="5784.66,5698.52 5785.32,5700.58"/>
        <lane id="-gneE60_1" index="1" allow="bicycle" speed="13.89" length="2.28" width="2.00" shape="5782.75,5699.14 5783.49,5701.42"/>
    </edge>
    <edge id="-gneE61" from="gneJ21" to="gneJ220" priority="-1">
        <lane id="-gneE61_0" index="0" allow="pedestrian" speed="13.89" length="3.67" width="2.00" shape="5782.49,5686.91 5782.97,5690.82"/>
        <lane id="-gneE61_1" index="1" allow="bicycle" speed="13.89" length="3.67" width="2.00" shape="5780.57,5687.68 5780.98,5691.06"/>
    </edge>
    <edge id="-gneE9" from="335525545" to="270448346" priority="-1" shape="5896.33,5756.42 5901.46,5755.37 5915.47,5752.49">
        <lane id="-gneE9_0" index="0" allow="pedestrian" speed="13.89" length="7.19" width="2.00" shape="5898.02,5749.75 5900.21,5749.30 5904.51,5748.41"/>
        <lane id="-gneE9_1" index="1" allow="bicycle" speed="13.89" length="7.19" width="2.00" shape="5898.41,5751.71 5900.62,5751.26 5905.41,5750.27"/>
        <lane id="-gneE9_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="7.19" shape="5898.92,5754.26 5901.14,5753.80 5906.57,5752.69"/>
    </edge>
    <edge id="116687469#0" from="cluster_267517493_270447343_270448610_335525552" to="335525545" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5854.07,5714.67 5868.02,5728.80 5876.23,5738.55 5877.43,5740.08 5879.76,5742.77 5888.46,5754.03">
        <lane id="116687469#0_0" index="0" allow="pedestrian" speed="13.89" length="31.17" width="2.00" shape="5864.88,5719.64 5871.13,5725.97 5879.46,5735.86 5880.67,5737.41 5883.01,5740.11 5885.75,5743.65">
            <param key="origId" value="116687469"/>
        </lane>
        <lane id="116687469#0_1" index="1" allow="bicycle" speed="13.89" length="31.17" width="2.00" shape="5863.45,5721.04 5869.65,5727.32 5877.92,5737.14 5879.13,5738.68 5881.46,5741.38 5884.09,5744.77">
            <param key="origId" value="116687469"/>
        </lane>
        <lane id="116687469#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="31.17" shape="5861.60,5722.87 5867.72,5729.07 5875.92,5738.81 5877.12,5740.33 5879.45,5743.02 5881.92,5746.22">
            <param key="origId" value="116687469"/>
        </lane>
        <lane id="116687469#0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="31.17" shape="5859.33,5725.12 5865.36,5731.23 5873.47,5740.86 5874.65,5742.37 5876.97,5745.05 5879.26,5748.01">
            <param key="origId" value="116687469"/>
        </lane>
    </edge>
    <edge id="137246371#1" from="cluster_1505457072_1853002525_7692757969_7692757971" to="cluster_1853002508_7692758097" name="Ringlerstraße" priority="3" type="cycleway.track|highway.residential" shape="5753.27,5798.00 5756.49,5766.62">
        <lane id="137246371#1_0" index="0" allow="pedestrian" speed="13.89" length="35.17" width="2.00" shape="5747.20,5801.28 5750.80,5766.24">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="137246371#1_1" index="1" allow="bicycle" speed="13.89" length="35.17" width="1.50" shape="5748.95,5801.44 5752.54,5766.45">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="137246371#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="35.17" shape="5751.29,5801.67 5754.87,5766.74">
            <param key="origId" value="137246371"/>
        </lane>
    </edge>
    <edge id="137246371#2" from="cluster_1853002508_7692758097" to="307836291" name="Ringlerstraße" priority="3" type="cycleway.track|highway.residential" shape="5756.49,5766.62 5756.88,5759.85">
        <lane id="137246371#2_0" index="0" allow="pedestrian" speed="13.89" length="7.06" width="2.00" shape="5750.81,5766.11 5751.22,5759.00">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="137246371#2_1" index="1" allow="bicycle" speed="13.89" length="7.06" width="1.50" shape="5752.56,5766.21 5752.96,5759.16">
            <param key="origId" value="137246371"/>
        </lane>
        <lane id="137246371#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="7.06" shape="5754.90,5766.35 5755.30,5759.38">
            <param key="origId" value="137246371"/>
        </lane>
    </edge>
    <edge id="148050455#0" from="1611608472" to="276184048" name="Ringlerstraße" priority="3" type="highway.residential" shape="5847.70,5549.88 5843.43,5555.98 5799.09,5613.90">
        <lane id="148050455#0_0" index="0" allow="pedestrian" speed="8.33" length="75.39" width="2.00" shape="5850.49,5553.21 5846.82,5558.46 5804.86,5613.28">
            <param key="origId" value="148050455"/>
        </lane>
        <lane id="148050455#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="75.39" shape="5848.36,5551.72 5844.72,5556.93 5802.79,5611.70">
            <param key="origId" value="148050455"/>
        </lane>
    </edge>
    <edge id="148050455#1" from="276184048" to="gneJ21" name="Ringlerstraße" priority="3" type="highway.residential" shape="5799.09,5613.90 5785.15,5633.56 5780.13,5643.80 5777.85,5650.16 5779.92,5656.41 5781.48,5658.95 5782.34,5661.02 5782.58,5663.81">
        <lane id="148050455#1_0" index="0" allow="pedestrian" speed="8.33" length="40.57" width="2.00" shape="5804.46,5622.57 5793.26,5638.38 5788.80,5647.47 5787.79,5650.28 5788.50,5652.42 5789.88,5654.66 5791.58,5658.76 5791.88,5662.22">
            <param key="origId" value="148050455"/>
        </lane>
        <lane id="148050455#1_1" index="1" allow="bicycle" speed="8.33" length="40.57" width="2.00" shape="5802.83,5621.42 5791.53,5637.35 5786.96,5646.69 5785.68,5650.26 5786.67,5653.27 5788.09,5655.57 5789.61,5659.24 5789.87,5662.20">
            <param key="origId" value="148050455"/>
        </lane>
        <lane id="148050455#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="40.57" shape="5800.71,5619.91 5789.29,5636.02 5784.56,5645.67 5783.04,5649.90">
            <param key="origId" value="148050455"/>
        </lane>
        <lane id="148050455#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="40.57" shape="5798.10,5618.06 5786.53,5634.38 5781.61,5644.42 5780.16,5648.46">
            <param key="origId" value="148050455"/>
        </lane>
    </edge>
    <edge id="248012815" from="335525545" to="270448442" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5896.18,5770.25 5905.82,5786.18">
        <lane id="248012815_0" index="0" allow="pedestrian" speed="13.89" length="9.50" width="2.00" shape="5899.77,5768.08 5904.69,5776.20">
            <param key="origId" value="248012815"/>
        </lane>
        <lane id="248012815_1" index="1" allow="bicycle" speed="13.89" length="9.50" width="2.00" shape="5898.06,5769.11 5902.98,5777.24">
            <param key="origId" value="248012815"/>
        </lane>
        <lane id="248012815_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="9.50" shape="5895.84,5770.46 5900.76,5778.59">
            <param key="origId" value="248012815"/>
        </lane>
        <lane id="248012815_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="9.50" shape="5893.10,5772.11 5898.02,5780.24">
            <param key="origId" value="248012815"/>
        </lane>
    </edge>
    <edge id="24890429#2" from="cluster_267517493_270447343_270448610_335525552" to="362156766" name="Hindenburgstraße" priority="4" type="highway.unclassified" spreadType="center" shape="5881.91,5721.66 5912.73,5735.21">
        <lane id="24890429#2_0" index="0" allow="pedestrian" speed="13.89" length="29.84" width="2.00" shape="5882.55,5720.20 5909.87,5732.21">
            <param key="origId" value="24890429"/>
        </lane>
        <lane id="24890429#2_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="29.84" shape="5881.51,5722.58 5908.83,5734.59">
            <param key="origId" value="24890429"/>
        </lane>
    </edge>
    <edge id="25955175#3" from="7625457182" to="cluster_32564066_7610014959" name="Schubertstraße" priority="3" type="highway.residential" shape="5596.38,5594.30 5593.43,5627.70 5595.18,5631.37">
        <lane id="25955175#3_0" index="0" allow="pedestrian" speed="8.33" length="25.67" width="2.00" shape="5600.15,5599.35 5597.95,5624.21">
            <param key="origId" value="25955175"/>
        </lane>
        <lane id="25955175#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="25.67" shape="5597.56,5599.12 5595.24,5625.40">
            <param key="origId" value="25955175"/>
        </lane>
    </edge>
    <edge id="28639688#1" from="gneJ21" to="335525557" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5790.58,5668.29 5809.69,5679.62">
        <lane id="28639688#1_0" index="0" allow="pedestrian" speed="13.89" length="21.02" width="2.00" shape="5793.43,5665.10 5811.66,5675.91">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#1_1" index="1" allow="bicycle" speed="13.89" length="21.02" width="2.00" shape="5792.49,5666.87 5810.64,5677.63">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="21.02" shape="5791.28,5669.17 5809.32,5679.86">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#1_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="21.02" shape="5789.79,5672.00 5807.69,5682.62">
            <param key="origId" value="28639688"/>
        </lane>
    </edge>
    <edge id="28639688#2" from="335525557" to="335525554" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5809.78,5679.67 5822.37,5689.42 5828.26,5693.53 5847.04,5707.46">
        <lane id="28639688#2_0" index="0" allow="pedestrian" speed="13.89" length="43.26" width="2.00" shape="5812.62,5676.56 5824.86,5686.04 5830.71,5690.12 5847.24,5702.38">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#2_1" index="1" allow="bicycle" speed="13.89" length="43.26" width="2.00" shape="5811.40,5678.14 5823.67,5687.65 5829.55,5691.74 5846.05,5703.99">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="43.26" shape="5809.81,5680.20 5822.13,5689.74 5828.03,5693.85 5844.50,5706.07">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#2_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="43.26" shape="5807.85,5682.73 5820.24,5692.32 5826.16,5696.45 5842.59,5708.64">
            <param key="origId" value="28639688"/>
        </lane>
    </edge>
    <edge id="28639688#3" from="335525554" to="cluster_267517493_270447343_270448610_335525552" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5847.22,5707.62 5854.29,5714.13">
        <lane id="28639688#3_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="5850.47,5704.91 5850.62,5705.04">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#3_1" index="1" allow="bicycle" speed="13.89" length="0.20" width="2.00" shape="5849.12,5706.38 5849.27,5706.51">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#3_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="5847.36,5708.29 5847.50,5708.43">
            <param key="origId" value="28639688"/>
        </lane>
        <lane id="28639688#3_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="5845.19,5710.64 5845.34,5710.78">
            <param key="origId" value="28639688"/>
        </lane>
    </edge>
    <edge id="29119849#1" from="1840464400" to="335525545" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5910.83,5819.34 5905.91,5813.36 5898.34,5800.91 5892.04,5789.56 5885.80,5777.66">
        <lane id="29119849#1_0" index="0" allow="pedestrian" speed="13.89" length="56.51" width="2.00" shape="5910.61,5828.21 5901.17,5816.73 5893.32,5803.83 5886.94,5792.31 5880.38,5779.81">
            <param key="origId" value="29119849"/>
        </lane>
        <lane id="29119849#1_1" index="1" allow="bicycle" speed="13.89" length="56.51" width="2.00" shape="5912.16,5826.94 5902.80,5815.57 5895.05,5802.82 5888.70,5791.36 5882.09,5778.77">
            <param key="origId" value="29119849"/>
        </lane>
        <lane id="29119849#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="56.51" shape="5914.17,5825.28 5904.93,5814.06 5897.30,5801.51 5890.98,5790.13 5884.32,5777.43">
            <param key="origId" value="29119849"/>
        </lane>
        <lane id="29119849#1_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="56.51" shape="5916.64,5823.25 5907.54,5812.20 5900.07,5799.90 5893.80,5788.61 5887.07,5775.77">
            <param key="origId" value="29119849"/>
        </lane>
        <lane id="29119849#1_4" index="4" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="56.51" shape="5919.11,5821.22 5910.16,5810.34 5902.84,5798.30 5896.62,5787.09 5889.81,5774.11">
            <param key="origId" value="29119849"/>
        </lane>
    </edge>
    <edge id="29119850" from="335525545" to="gneJ29" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5876.12,5760.55 5873.25,5756.28 5868.44,5750.47 5865.29,5746.21 5862.27,5742.51 5856.36,5735.41">
        <lane id="29119850_0" index="0" allow="pedestrian" speed="13.89" length="23.27" width="2.00" shape="5867.50,5755.92 5865.13,5753.06 5861.97,5748.79 5859.03,5745.19 5853.13,5738.10">
            <param key="origId" value="29119850"/>
        </lane>
        <lane id="29119850_1" index="1" allow="bicycle" speed="13.89" length="23.27" width="2.00" shape="5869.17,5754.80 5866.71,5751.83 5863.55,5747.56 5860.57,5743.91 5854.67,5736.82">
            <param key="origId" value="29119850"/>
        </lane>
        <lane id="29119850_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="23.27" shape="5871.34,5753.34 5868.76,5750.22 5865.61,5745.96 5862.58,5742.26 5856.67,5735.15">
            <param key="origId" value="29119850"/>
        </lane>
        <lane id="29119850_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="23.27" shape="5874.01,5751.55 5871.28,5748.25 5868.13,5744.00 5865.04,5740.22 5859.13,5733.11">
            <param key="origId" value="29119850"/>
        </lane>
    </edge>
    <edge id="29119850.76" from="gneJ29" to="gneJ18" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5849.42,5728.72 5833.02,5714.32 5818.24,5702.11 5802.96,5691.97">
        <lane id="29119850.76_0" index="0" allow="pedestrian" speed="13.89" length="51.44" width="2.00" shape="5846.66,5734.02 5829.26,5718.74 5814.78,5706.77 5807.49,5701.94">
            <param key="origId" value="29119850"/>
        </lane>
        <lane id="29119850.76_1" index="1" allow="bicycle" speed="13.89" length="51.44" width="2.00" shape="5847.98,5732.51 5830.56,5717.21 5815.97,5705.17 5808.58,5700.26">
            <param key="origId" value="29119850"/>
        </lane>
        <lane id="29119850.76_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="51.44" shape="5849.70,5730.56 5832.24,5715.23 5817.52,5703.08 5809.98,5698.07">
            <param key="origId" value="29119850"/>
        </lane>
        <lane id="29119850.76_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="51.44" shape="5851.81,5728.16 5834.32,5712.80 5819.43,5700.50 5811.71,5695.38">
            <param key="origId" value="29119850"/>
        </lane>
        <lane id="29119850.76_4" index="4" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="51.44" shape="5853.92,5725.75 5836.39,5710.36 5821.34,5697.93 5813.44,5692.68">
            <param key="origId" value="29119850"/>
        </lane>
    </edge>
    <edge id="30399326#1" from="gneJ18" to="gneJ220" name="Ringlerstraße" priority="3" type="highway.residential" spreadType="center" shape="5800.08,5695.00 5796.07,5692.84 5791.08,5692.29 5786.35,5693.02 5780.50,5695.39">
        <lane id="30399326#1_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="15.03" shape="5800.46,5695.21 5796.07,5692.84 5791.08,5692.29 5786.35,5693.02 5786.13,5693.11">
            <param key="origId" value="30399326"/>
        </lane>
    </edge>
    <edge id="30399326#1.23" from="gneJ220" to="307836291" name="Ringlerstraße" priority="3" type="highway.residential" spreadType="center" shape="5780.50,5695.39 5774.74,5699.15 5770.45,5704.08 5767.39,5710.92 5765.78,5719.50 5762.60,5749.93">
        <lane id="30399326#1.23_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="56.82" shape="5775.40,5698.72 5774.74,5699.15 5770.45,5704.08 5767.39,5710.92 5765.78,5719.50 5762.32,5752.59">
            <param key="origId" value="30399326"/>
        </lane>
    </edge>
    <edge id="30399663#0" from="307836291" to="gneJ506" name="Ringlerstraße" priority="3" type="highway.residential" shape="5757.21,5752.02 5758.26,5742.61">
        <lane id="30399663#0_0" index="0" allow="pedestrian" speed="13.89" length="10.21" width="2.00" shape="5747.87,5750.98 5749.00,5740.84">
            <param key="origId" value="30399663"/>
        </lane>
        <lane id="30399663#0_1" index="1" allow="bicycle" speed="13.89" length="10.21" width="2.00" shape="5749.86,5751.20 5750.99,5741.06">
            <param key="origId" value="30399663"/>
        </lane>
        <lane id="30399663#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.21" shape="5752.44,5751.49 5753.57,5741.34">
            <param key="origId" value="30399663"/>
        </lane>
        <lane id="30399663#0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.21" shape="5755.62,5751.84 5756.75,5741.68">
            <param key="origId" value="30399663"/>
        </lane>
    </edge>
    <edge id="30399663#1" from="gneJ506" to="gneJ21" name="Ringlerstraße" priority="-1" type="highway.residential" shape="5759.37,5731.47 5766.12,5683.01 5765.66,5679.62 5763.42,5674.29 5760.96,5671.37 5759.27,5667.96">
        <lane id="30399663#1_0" index="0" allow="pedestrian" speed="13.89" length="51.41" width="2.00" shape="5747.39,5729.80 5753.91,5682.99 5753.89,5682.83 5752.98,5680.68 5750.77,5678.05 5748.73,5673.95">
            <param key="origId" value="30399663"/>
        </lane>
        <lane id="30399663#1_1" index="1" allow="bicycle" speed="13.89" length="51.41" width="1.50" shape="5749.12,5730.04 5755.67,5682.99 5755.59,5682.37 5754.49,5679.75 5752.24,5677.08 5750.34,5673.25">
            <param key="origId" value="30399663"/>
        </lane>
        <lane id="30399663#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="51.41" shape="5751.45,5730.37 5757.95,5683.66">
            <param key="origId" value="30399663"/>
        </lane>
        <lane id="30399663#1_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="51.41" shape="5754.62,5730.81 5761.08,5684.42">
            <param key="origId" value="30399663"/>
        </lane>
        <lane id="30399663#1_4" index="4" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="51.41" shape="5757.79,5731.25 5764.20,5685.18">
            <param key="origId" value="30399663"/>
        </lane>
    </edge>
    <edge id="306431310#1" from="1611608463" to="1611608472" name="Ringlerstraße" priority="3" type="highway.residential">
        <lane id="306431310#1_0" index="0" allow="pedestrian" speed="8.33" length="32.23" width="2.00" shape="5857.93,5517.86 5852.04,5549.54">
            <param key="origId" value="306431310"/>
        </lane>
        <lane id="306431310#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.33" length="32.23" shape="5855.37,5517.38 5849.48,5549.06">
            <param key="origId" value="306431310"/>
        </lane>
    </edge>
    <edge id="32253508" from="362156766" to="362156802" priority="1" type="highway.service">
        <lane id="32253508_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="5.56" length="10.27" shape="5913.84,5731.74 5920.32,5723.77">
            <param key="origId" value="32253508"/>
        </lane>
    </edge>
    <edge id="54169280#0" from="gneJ21" to="683260410" name="Hindenburgstraße" priority="12" type="cycleway.track|highway.primary" spreadType="center" shape="5750.55,5668.98 5737.70,5664.44">
        <lane id="54169280#0_0" index="0" allow="pedestrian" speed="13.89" length="10.53" width="3.00" shape="5746.85,5671.86 5736.38,5668.16">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#0_1" index="1" allow="bicycle" speed="13.89" length="10.53" width="1.50" shape="5748.28,5669.98 5737.13,5666.04">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#0_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.53" shape="5746.93,5667.01 5737.92,5663.83">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#0_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.53" shape="5748.09,5664.03 5738.98,5660.81">
            <param key="origId" value="54169280"/>
        </lane>
    </edge>
    <edge id="54169280#1" from="683260410" to="683260397" name="Hindenburgstraße" priority="12" type="cycleway.track|highway.primary" spreadType="center" shape="5735.91,5663.59 5728.03,5660.90 5719.14,5657.80 5710.89,5655.55 5699.05,5652.61 5682.38,5648.13 5662.92,5646.49 5646.45,5645.11 5607.87,5643.16 5596.81,5644.42 5591.52,5645.03">
        <lane id="54169280#1_0" index="0" allow="pedestrian" speed="13.89" length="146.39" width="3.00" shape="5734.63,5667.33 5726.74,5664.63 5717.97,5661.57 5709.89,5659.37 5698.06,5656.43 5681.70,5652.04 5662.59,5650.43 5646.19,5649.05 5607.99,5647.12 5597.26,5648.34 5592.35,5648.91">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#1_1" index="1" allow="bicycle" speed="13.89" length="146.39" width="1.50" shape="5735.36,5665.20 5727.48,5662.51 5718.64,5659.42 5710.46,5657.20 5698.62,5654.26 5682.09,5649.81 5662.78,5648.18 5646.34,5646.81 5607.92,5644.86 5597.00,5646.11 5592.09,5646.68">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#1_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="146.39" shape="5736.12,5662.97 5728.24,5660.29 5719.33,5657.18 5711.05,5654.92 5699.21,5651.98 5682.49,5647.49 5662.97,5645.84 5646.49,5644.46 5607.85,5642.51 5596.74,5643.77 5591.82,5644.34">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#1_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="146.39" shape="5737.15,5659.95 5729.29,5657.26 5720.28,5654.12 5711.86,5651.82 5700.01,5648.88 5683.05,5644.32 5663.24,5642.65 5646.71,5641.27 5607.75,5639.30 5596.37,5640.59 5591.45,5641.16">
            <param key="origId" value="54169280"/>
        </lane>
    </edge>
    <edge id="54169280#2" from="683260397" to="cluster_1853002486_32564067" name="Hindenburgstraße" priority="12" type="cycleway.track|highway.primary" spreadType="center" shape="5591.75,5644.99 5581.80,5647.17 5542.79,5660.88 5525.68,5666.00">
        <lane id="54169280#2_0" index="0" allow="pedestrian" speed="13.89" length="64.48" width="3.00" shape="5592.20,5648.94 5582.88,5650.98 5544.01,5664.64 5531.11,5668.50">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#2_1" index="1" allow="bicycle" speed="13.89" length="64.48" width="1.50" shape="5591.72,5646.74 5582.27,5648.81 5543.32,5662.50 5530.46,5666.34">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#2_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="64.48" shape="5591.21,5644.44 5581.62,5646.54 5542.59,5660.26 5529.79,5664.09">
            <param key="origId" value="54169280"/>
        </lane>
        <lane id="54169280#2_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="64.48" shape="5590.53,5641.32 5580.75,5643.46 5541.60,5657.22 5528.87,5661.03">
            <param key="origId" value="54169280"/>
        </lane>
    </edge>
    <edge id="726514449" from="270448442" to="335525539" name="Hindenburgstraße" priority="12" type="highway.primary" spreadType="center" shape="5905.77,5786.11 5915.55,5800.52 5923.48,5812.25 5934.45,5825.06">
        <lane id="726514449_0" index="0" allow="pedestrian" speed="13.89" length="46.29" width="2.00" shape="5910.42,5785.48 5919.03,5798.16 5926.83,5809.70 5937.64,5822.33">
            <param key="origId" value="726514449"/>
        </lane>
        <lane id="726514449_1" index="1" allow="bicycle" speed="13.89" length="46.29" width="2.00" shape="5908.76,5786.60 5917.37,5799.29 5925.23,5810.91 5936.12,5823.63">
            <param key="origId" value="726514449"/>
        </lane>
        <lane id="726514449_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="46.29" shape="5906.61,5788.06 5915.22,5800.74 5923.16,5812.49 5934.15,5825.32">
            <param key="origId" value="726514449"/>
        </lane>
        <lane id="726514449_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="46.29" shape="5903.96,5789.86 5912.57,5802.54 5920.61,5814.44 5931.72,5827.40">
            <param key="origId" value="726514449"/>
        </lane>
    </edge>
    <edge id="737320747#3" from="7625457158" to="cluster_32564066_7610014959" name="Hindenburgstraße" priority="12" type="cycleway.track|highway.primary" spreadType="center" shape="5539.53,5634.84 5547.42,5635.15 5577.89,5635.22 5596.56,5632.70">
        <lane id="737320747#3_0" index="0" allow="pedestrian" speed="13.89" length="53.24" width="3.00" shape="5539.68,5630.89 5547.50,5631.20 5577.63,5631.27 5592.15,5629.31">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#3_1" index="1" allow="bicycle" speed="13.89" length="53.24" width="1.50" shape="5539.60,5633.14 5547.46,5633.45 5577.78,5633.52 5592.45,5631.54">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#3_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="53.24" shape="5539.50,5635.49 5547.41,5635.80 5577.93,5635.87 5592.77,5633.87">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#3_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="53.24" shape="5539.38,5638.69 5547.34,5639.00 5578.14,5639.07 5593.19,5637.04">
            <param key="origId" value="737320747"/>
        </lane>
    </edge>
    <edge id="737320747#4" from="cluster_32564066_7610014959" to="gneJ30" name="Hindenburgstraße" priority="12" type="cycleway.track|highway.primary" spreadType="center" shape="5596.83,5632.68 5619.41,5632.39 5653.77,5634.68 5685.10,5638.06 5708.04,5643.47 5716.64,5645.55 5723.65,5647.32">
        <lane id="737320747#4_0" index="0" allow="pedestrian" speed="13.89" length="124.56" width="3.00" shape="5600.47,5628.68 5619.52,5628.44 5654.11,5630.74 5685.77,5634.16 5708.95,5639.63 5717.59,5641.71 5724.62,5643.49">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#4_1" index="1" allow="bicycle" speed="13.89" length="124.56" width="1.50" shape="5600.50,5630.93 5619.46,5630.69 5653.92,5632.99 5685.39,5636.38 5708.43,5641.82 5717.05,5643.90 5724.07,5645.67">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#4_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="124.56" shape="5600.53,5633.28 5619.39,5633.04 5653.71,5635.33 5684.99,5638.70 5707.89,5644.10 5716.48,5646.18 5723.49,5647.95">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#4_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="124.56" shape="5600.57,5636.48 5619.31,5636.24 5653.44,5638.52 5684.45,5641.86 5707.15,5647.22 5715.72,5649.29 5722.71,5651.05">
            <param key="origId" value="737320747"/>
        </lane>
    </edge>
    <edge id="737320747#4.146" from="gneJ30" to="gneJ21" name="Hindenburgstraße" priority="2" type="cycleway.track|highway.primary" spreadType="center" shape="5732.00,5648.31 5756.53,5654.82 5759.84,5654.17 5762.28,5652.84 5764.60,5652.56 5767.73,5652.91">
        <lane id="737320747#4.146_0" index="0" allow="pedestrian" speed="13.89" length="26.91" width="3.00" shape="5733.42,5642.95 5756.72,5649.13 5757.93,5648.89 5760.56,5647.46 5764.58,5646.97 5768.42,5647.40">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#4.146_1" index="1" allow="bicycle" speed="13.89" length="26.91" width="1.50" shape="5732.85,5645.12 5756.64,5651.44 5758.71,5651.03 5761.26,5649.64 5764.59,5649.24 5768.14,5649.63">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#4.146_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="26.91" shape="5732.24,5647.39 5752.48,5652.76">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#4.146_3" index="3" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="26.91" shape="5731.42,5650.48 5751.31,5655.76">
            <param key="origId" value="737320747"/>
        </lane>
        <lane id="737320747#4.146_4" index="4" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="26.91" shape="5730.60,5653.58 5750.14,5658.76">
            <param key="origId" value="737320747"/>
        </lane>
    </edge>
    <edge id="816461649" from="7625457182" to="7625457181" priority="1" type="highway.service">
        <lane id="816461649_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="5.56" length="36.54" shape="5594.74,5595.77 5558.32,5592.74">
            <param key="origId" value="816461649"/>
        </lane>
    </edge>
    <edge id="823935990" from="7610014964" to="335525554" priority="1" type="highway.footway" spreadType="center">
        <lane id="823935990_0" index="0" allow="pedestrian" speed="2.78" length="0.29" width="2.00" shape="5850.86,5701.53 5850.70,5701.77">
            <param key="origId" value="823935990"/>
        </lane>
    </edge>
    <edge id="gneE11" from="270448346" to="270448442" priority="-1" shape="5915.47,5752.49 5907.85,5768.48 5904.53,5786.95">
        <lane id="gneE11_0" index="0" allow="pedestrian" speed="13.89" length="14.07" width="2.00" shape="5914.96,5763.32 5911.88,5769.78 5910.72,5776.24"/>
        <lane id="gneE11_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.07" shape="5912.62,5762.20 5909.39,5768.97 5908.16,5775.78"/>
    </edge>
    <edge id="gneE12" from="gneJ18" to="gneJ21" priority="0" shape="5805.47,5685.12 5786.59,5674.82">
        <lane id="gneE12_0" index="0" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.46" shape="5802.06,5692.38 5784.19,5682.62"/>
        <lane id="gneE12_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.46" shape="5803.64,5689.59 5785.68,5679.79"/>
        <lane id="gneE12_2" index="2" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.46" shape="5805.22,5686.80 5787.17,5676.96"/>
    </edge>
    <edge id="gneE59" from="gneJ18" to="gneJ221" priority="-1" shape="5798.10,5698.71 5792.86,5699.36 5787.83,5701.04 5783.17,5703.70">
        <lane id="gneE59_0" index="0" allow="pedestrian" speed="13.89" length="9.00" width="2.00" shape="5796.49,5701.93 5793.53,5702.30 5789.06,5703.79 5788.50,5704.11"/>
        <lane id="gneE59_1" index="1" allow="bicycle" speed="13.89" length="9.00" width="2.00" shape="5797.15,5699.84 5793.08,5700.34 5788.24,5701.96 5787.84,5702.18"/>
    </edge>
    <edge id="gneE59.16" from="gneJ221" to="307836291" priority="-1" shape="5783.17,5703.70 5772.93,5711.52 5770.04,5716.35 5767.77,5721.11 5764.29,5750.14">
        <lane id="gneE59.16_0" index="0" allow="pedestrian" speed="13.89" length="49.82" width="2.00" shape="5782.63,5707.89 5775.21,5713.55 5772.69,5717.77 5770.69,5721.96 5766.96,5753.11"/>
        <lane id="gneE59.16_1" index="1" allow="bicycle" speed="13.89" length="49.82" width="2.00" shape="5779.42,5707.82 5773.69,5712.20 5770.92,5716.82 5768.74,5721.39 5764.97,5752.89"/>
    </edge>
    <edge id="gneE60" from="gneJ221" to="gneJ220" priority="-1">
        <lane id="gneE60_0" index="0" allow="pedestrian" speed="13.89" length="2.75" width="2.00" shape="5779.82,5703.09 5778.95,5700.36"/>
        <lane id="gneE60_1" index="1" allow="bicycle" speed="13.89" length="2.75" width="2.00" shape="5781.65,5702.25 5780.85,5699.75"/>
    </edge>
    <edge id="gneE61" from="gneJ220" to="gneJ21" priority="-1" shape="5780.50,5695.39 5779.42,5686.46 5777.83,5684.84 5775.96,5683.48 5773.03,5682.95 5776.47,5662.14">
        <lane id="gneE61_0" index="0" allow="pedestrian" speed="13.89" length="10.39" width="2.00" shape="5777.01,5691.54 5776.56,5687.83 5775.86,5687.12 5774.75,5686.31 5771.66,5685.75"/>
        <lane id="gneE61_1" index="1" allow="bicycle" speed="13.89" length="10.39" width="2.00" shape="5779.00,5691.30 5778.47,5686.92 5777.17,5685.60 5775.56,5684.42 5772.34,5683.84"/>
    </edge>
    <edge id="gneE9" from="270448346" to="335525545" priority="-1" shape="5915.47,5752.49 5898.91,5760.84">
        <lane id="gneE9_0" index="0" allow="pedestrian" speed="13.89" length="9.85" width="2.00" shape="5910.04,5759.93 5900.95,5764.52"/>
        <lane id="gneE9_1" index="1" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="9.85" shape="5908.92,5757.59 5900.42,5761.87"/>
    </edge>

    <tlLogic id="335525545" type="static" programID="0" offset="0">
        <phase duration="33" state="GgGGgrgGGGGrr"/>
        <phase duration="5"  state="GgGGgrgGGGrrr"/>
        <phase duration="3"  state="yyyygryyyyrrr"/>
        <phase duration="6"  state="GgGGGrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_10" offset="0">
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="35" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="8"  state="ggGGgrrrrrrrr"/>
        <phase duration="2"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="yyYYyrrrrrrrr"/>
        <phase duration="2"  state="rrrryrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="9"  state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_11" offset="0">
        <phase duration="9"  state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="36" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="8"  state="ggGGgrrrrrrrr"/>
        <phase duration="2"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="yyYYyrrrrrrrr"/>
        <phase duration="2"  state="rrrryrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_12" offset="0">
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="36" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="8"  state="ggGGgrrrrrrrr"/>
        <phase duration="2"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="yyYYyrrrrrrrr"/>
        <phase duration="2"  state="rrrryrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrr"/>
        <phase duration="11" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_13" offset="0">
        <phase duration="6"  state="ggGGgrrrrrrrr"/>
        <phase duration="3"  state="yyYYgrrrrrrrr"/>
        <phase duration="3"  state="rrrrgrrrrrrrr"/>
        <phase duration="3"  state="rrrrygrrrrrrr"/>
        <phase duration="16" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="46" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="6"  state="ggGGrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_14" offset="0">
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="54" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="8"  state="ggGGgrrrrrrrr"/>
        <phase duration="2"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="yyYYyrrrrrrrr"/>
        <phase duration="2"  state="rrrryrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="10" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_15" offset="0">
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="55" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="6"  state="ggGGgrrrrrrrr"/>
        <phase duration="3"  state="yyYYgrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="11" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_16" offset="0">
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="56" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="6"  state="ggGGgrrrrrrrr"/>
        <phase duration="3"  state="yyYYgrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="11" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_17" offset="0">
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="55" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="6"  state="ggGGgrrrrrrrr"/>
        <phase duration="3"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="rrrrgrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="12" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_18" offset="0">
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="52" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="27" state="ggGGgrrrrrrrr"/>
        <phase duration="2"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="yyYYyrrrrrrrr"/>
        <phase duration="2"  state="rrrryrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="12" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_19" offset="0">
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="52" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="8"  state="ggGGgrrrrrrrr"/>
        <phase duration="2"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="yyYYyrrrrrrrr"/>
        <phase duration="2"  state="rrrryrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="11" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_20" offset="0">
        <phase duration="8"  state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrgGGrrr"/>
        <phase duration="33" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="4"  state="ggGGrrrrrrrrr"/>
        <phase duration="3"  state="ggGGgrrrrrrrr"/>
        <phase duration="3"  state="yyYYgrrrrrrrr"/>
        <phase duration="2"  state="rrrrgrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_5" offset="0">
        <phase duration="10" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="53" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="10" state="ggGGgrrrrrrrr"/>
        <phase duration="3"  state="yyYYgrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_6" offset="0">
        <phase duration="13" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="50" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="10" state="ggGGgrrrrrrrr"/>
        <phase duration="2"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="yyYYyrrrrrrrr"/>
        <phase duration="2"  state="rrrryrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_7" offset="0">
        <phase duration="13" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="48" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="10" state="ggGGgrrrrrrrr"/>
        <phase duration="3"  state="yyYYgrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_8" offset="0">
        <phase duration="14" state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="49" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="9"  state="ggGGgrrrrrrrr"/>
        <phase duration="3"  state="yyYYgrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="335525545" type="static" programID="real_tl_4050_9" offset="0">
        <phase duration="9"  state="rrrrrgrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrgGGrrr"/>
        <phase duration="36" state="ggGGrrrgGGrrr"/>
        <phase duration="3"  state="ggGGrrryYYrrr"/>
        <phase duration="3"  state="ggGGrrrrrrrrr"/>
        <phase duration="8"  state="ggGGgrrrrrrrr"/>
        <phase duration="2"  state="yyYYgrrrrrrrr"/>
        <phase duration="1"  state="yyYYyrrrrrrrr"/>
        <phase duration="2"  state="rrrryrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="gneJ21" type="static" programID="P0" offset="0">
        <phase duration="33" state="gGgrrrGgrrrrrGGrGG" name="1"/>
        <phase duration="1"  state="gGgrrrGgrrrrrGrrGr" name="1.2"/>
        <phase duration="3"  state="yyyrrryyrrrrrrrrrr" name="1.2"/>
        <phase duration="6"  state="rrrrrrrrrrrrrrrrrr" name="1.2"/>
        <phase duration="1"  state="rrrrrrrrrrGrrrrGrr" name="1.2"/>
        <phase duration="1"  state="rrruurrruuGrrrrGrr" name="1.2"/>
        <phase duration="5"  state="rrrgGrrrgGGrrrrGrr" name="1.2"/>
        <phase duration="6"  state="rrrgGrrrgGGGGrrGrr" name="2"/>
        <phase duration="3"  state="rrrgGrrryyGrrrrGrr" name="2.3"/>
        <phase duration="1"  state="rrrgGrrrrrGrrrrGrr" name="2.3"/>
        <phase duration="1"  state="rrrgGurrrrGrrrrGrr" name="2.3"/>
        <phase duration="2"  state="rrrgGGrrrrGrrrrGrr" name="2.3"/>
        <phase duration="33" state="rrrgGGrrrrGrrrrGrr" name="3"/>
        <phase duration="3"  state="rrryyGrrrrrrrrrrrr" name="3.1"/>
        <phase duration="3"  state="rrrrryrrrrrrrrrrrr" name="3.1"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrr" name="3.1"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrGrrG" name="3.1"/>
        <phase duration="1"  state="uuurrruurrrrrGGrGG" name="3.1"/>
        <phase duration="3"  state="gGgrrrGgrrrrrGGrGG" name="3.1"/>
    </tlLogic>

    <junction id="1611608463" type="right_before_left" x="5853.80" y="5517.09" incLanes="-306431310#1_0 -306431310#1_1 :1611608463_w0_0" intLanes=":1611608463_0_0 :1611608463_c0_0" shape="5853.80,5517.09 5848.69,5516.14 5853.80,5517.09">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="1611608472" type="right_before_left" x="5847.70" y="5549.88" incLanes="306431310#1_0 306431310#1_1 -148050455#0_0 -148050455#0_1" intLanes=":1611608472_0_0 :1611608472_1_0 :1611608472_2_0 :1611608472_3_0" shape="5853.02,5549.72 5842.79,5547.82 5851.31,5553.79 5852.23,5552.41 5852.49,5551.89 5852.68,5551.34 5852.84,5550.65">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1840464400" type="dead_end" x="5916.59" y="5823.29" incLanes="" intLanes="" shape="5920.34,5820.20 5909.84,5828.84"/>
    <junction id="270448346" type="priority" x="5915.47" y="5752.49" incLanes="-gneE9_0 -gneE9_1 -gneE9_2" intLanes=":270448346_0_0" shape="5904.07,5747.48 5910.48,5760.83 5911.15,5760.61 5911.32,5760.66 5911.38,5760.83 5911.33,5761.11 5911.17,5761.51 5915.87,5763.75 5918.28,5757.54 5918.94,5752.73 5917.85,5749.32 5915.01,5747.31 5910.41,5746.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="270448442" type="priority" x="5904.53" y="5786.95" incLanes="gneE11_0 gneE11_1 248012815_0 248012815_1 248012815_2 248012815_3" intLanes=":270448442_0_0 :270448442_0_1 :270448442_2_0 :270448442_2_1 :270448442_2_2" shape="5902.64,5790.76 5911.24,5784.92 5910.13,5782.08 5910.30,5780.91 5910.72,5779.70 5911.25,5778.25 5911.71,5776.41 5906.59,5775.49 5906.36,5776.17 5906.20,5776.28 5906.01,5776.23 5905.79,5776.04 5905.55,5775.69 5896.65,5781.07">
        <request index="0" response="00100" foes="00100" cont="0"/>
        <request index="1" response="11100" foes="11100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="276184048" type="priority" x="5799.09" y="5613.90" incLanes="148050455#0_0 148050455#0_1 -148050455#1_0 -148050455#1_1 -148050455#1_2" intLanes=":276184048_0_0 :276184048_0_1 :276184048_0_2 :276184048_7_0 :276184048_4_0 :276184048_4_1 :276184048_8_0" shape="5805.65,5613.88 5797.39,5607.56 5795.23,5609.75 5794.32,5610.38 5793.41,5611.01 5792.44,5611.89 5791.33,5613.26 5805.28,5623.15 5805.94,5619.89 5805.41,5618.48 5804.90,5617.08 5804.83,5615.59">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="0000000" foes="1000000" cont="0"/>
        <request index="2" response="0000000" foes="1000000" cont="0"/>
        <request index="3" response="0110000" foes="0110000" cont="1"/>
        <request index="4" response="0100000" foes="0101000" cont="0"/>
        <request index="5" response="0000000" foes="0011000" cont="0"/>
        <request index="6" response="0000110" foes="0000110" cont="1"/>
    </junction>
    <junction id="307836291" type="priority" x="5757.09" y="5757.17" incLanes="gneE59.16_0 gneE59.16_1 30399326#1.23_0 -30399663#0_0 137246371#2_0 137246371#2_1 137246371#2_2 :307836291_w0_0" intLanes=":307836291_0_0 :307836291_1_0 :307836291_2_0 :307836291_3_0 :307836291_3_1 :307836291_3_2 :307836291_c0_0" shape="5767.95,5753.22 5746.87,5750.87 5747.58,5753.91 5748.46,5754.88 5749.36,5755.85 5750.03,5757.10 5750.22,5758.90 5766.66,5760.45">
        <request index="0" response="0000000" foes="1000000" cont="0"/>
        <request index="1" response="0000000" foes="1000000" cont="0"/>
        <request index="2" response="0000000" foes="1000000" cont="0"/>
        <request index="3" response="0000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="1000000" cont="0"/>
        <request index="5" response="0000000" foes="1000000" cont="0"/>
        <request index="6" response="0111111" foes="0111111" cont="0"/>
    </junction>
    <junction id="335525539" type="dead_end" x="5933.32" y="5826.03" incLanes="726514449_0 726514449_1 726514449_2 726514449_3" intLanes="" shape="5938.40,5821.68 5930.50,5828.44"/>
    <junction id="335525545" type="traffic_light" x="5883.83" y="5768.86" incLanes="29119849#1_0 29119849#1_1 29119849#1_2 29119849#1_3 29119849#1_4 gneE9_0 gneE9_1 116687469#0_0 116687469#0_1 116687469#0_2 116687469#0_3 :335525545_w2_0" intLanes=":335525545_0_0 :335525545_10_0 :335525545_2_0 :335525545_2_1 :335525545_11_0 :335525545_5_0 :335525545_12_0 :335525545_7_0 :335525545_7_1 :335525545_7_2 :335525545_c0_0" shape="5879.52,5780.33 5900.63,5767.56 5900.32,5766.73 5900.35,5766.38 5900.50,5766.06 5900.77,5765.78 5901.15,5765.53 5897.83,5748.76 5893.94,5748.67 5892.05,5747.95 5890.19,5746.78 5888.37,5745.16 5886.58,5743.09 5866.67,5756.48 5870.18,5761.04 5872.44,5764.64 5873.97,5767.82 5875.31,5771.13 5876.99,5775.12">
        <request index="0"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="1"  response="11110001100" foes="11111101100" cont="1"/>
        <request index="2"  response="00000000000" foes="00000100010" cont="0"/>
        <request index="3"  response="00000000000" foes="00000100010" cont="0"/>
        <request index="4"  response="11110000000" foes="11110100000" cont="1"/>
        <request index="5"  response="11110011110" foes="11110011110" cont="0"/>
        <request index="6"  response="10000000010" foes="10000000010" cont="1"/>
        <request index="7"  response="00000000000" foes="00000110010" cont="0"/>
        <request index="8"  response="00000000000" foes="00000110010" cont="0"/>
        <request index="9"  response="00000000000" foes="00000110010" cont="0"/>
        <request index="10" response="00000000000" foes="00001110010" cont="0"/>
    </junction>
    <junction id="335525554" type="priority" x="5846.14" y="5708.67" incLanes="823935990_0 28639688#2_0 28639688#2_1 28639688#2_2 28639688#2_3" intLanes=":335525554_0_0 :335525554_0_1 :335525554_0_2" shape="5844.86,5712.51 5851.90,5704.86 5851.30,5704.06 5851.17,5703.64 5851.17,5703.21 5851.29,5702.77 5851.54,5702.32 5849.87,5701.22 5849.27,5701.81 5848.95,5701.93 5848.60,5701.93 5848.23,5701.81 5847.84,5701.58 5841.64,5709.93 5842.87,5710.83 5843.30,5711.16 5843.72,5711.49 5844.21,5711.92">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="335525557" type="priority" x="5808.95" y="5680.92" incLanes="28639688#1_0 28639688#1_1 28639688#1_2 28639688#1_3" intLanes=":335525557_0_0 :335525557_0_1 :335525557_0_2" shape="5806.87,5683.99 5813.24,5675.77 5812.86,5675.48 5812.72,5675.38 5812.58,5675.29 5812.41,5675.19 5812.17,5675.05">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="362156766" type="priority" x="5912.33" y="5736.13" incLanes="-32253508_0 24890429#2_0 24890429#2_1" intLanes=":362156766_0_0" shape="5917.56,5734.77 5912.60,5730.73 5911.92,5731.31 5911.54,5731.45 5911.14,5731.50 5910.72,5731.44 5910.28,5731.29 5908.18,5736.05 5910.15,5736.77 5911.95,5737.11 5913.60,5737.08 5915.08,5736.68 5916.40,5735.91">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="362156802" type="priority" x="5921.56" y="5724.78" incLanes="32253508_0" intLanes=":362156802_0_0" shape="5921.56,5724.78 5919.08,5722.76 5921.56,5724.78">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="683260397" type="priority" x="5591.27" y="5642.80" incLanes="54169280#1_0 54169280#1_1 54169280#1_2 54169280#1_3" intLanes=":683260397_0_0 :683260397_0_1 :683260397_0_2" shape="5592.52,5650.40 5591.27,5639.57 5590.86,5639.62 5590.72,5639.64 5590.58,5639.67 5590.18,5639.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="683260410" type="priority" x="5738.70" y="5662.41" incLanes="54169280#0_0 54169280#0_1 54169280#0_2 54169280#0_3" intLanes=":683260410_0_0 :683260410_0_1 :683260410_0_2" shape="5735.88,5669.58 5739.52,5659.30 5738.82,5659.00 5738.36,5658.73 5738.08,5658.59 5737.67,5658.43 5734.15,5668.75 5734.80,5669.03 5735.23,5669.29 5735.50,5669.43">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="7610014964" type="dead_end" x="5850.86" y="5701.53" incLanes="" intLanes="" shape="5850.03,5700.98 5851.69,5702.08"/>
    <junction id="7625457158" type="dead_end" x="5539.44" y="5637.09" incLanes="" intLanes="" shape="5539.31,5640.29 5539.74,5629.39"/>
    <junction id="7625457181" type="priority" x="5558.45" y="5591.15" incLanes="816461649_0" intLanes=":7625457181_0_0" shape="5558.45,5591.15 5558.19,5594.34 5558.45,5591.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="7625457182" type="priority" x="5596.38" y="5594.30" incLanes="-816461649_0" intLanes=":7625457182_0_0 :7625457182_1_0" shape="5595.13,5590.99 5594.60,5597.36 5595.42,5597.60 5595.69,5597.83 5595.87,5598.14 5595.97,5598.52 5595.97,5598.98 5601.15,5599.44 5601.17,5597.01 5600.79,5594.99 5599.99,5593.38 5598.78,5592.17 5597.16,5591.38">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cluster_1505457072_1853002525_7692757969_7692757971" type="dead_end" x="5749.42" y="5801.51" incLanes="-137246371#1_0 -137246371#1_1 -137246371#1_2 -137246371#1_3" intLanes="" shape="5752.87,5801.86 5746.21,5801.18 5762.76,5802.77 5752.91,5801.84"/>
    <junction id="cluster_1853002486_32564067" type="dead_end" x="5530.67" y="5667.04" incLanes="54169280#2_0 54169280#2_1 54169280#2_2 54169280#2_3" intLanes="" shape="5531.54,5669.94 5528.41,5659.49"/>
    <junction id="cluster_1853002508_7692758097" type="priority" x="5761.42" y="5766.87" incLanes="-137246371#2_0 -137246371#2_1 -137246371#2_2 -137246371#2_3 137246371#1_0 137246371#1_1 137246371#1_2" intLanes=":cluster_1853002508_7692758097_0_0 :cluster_1853002508_7692758097_0_1 :cluster_1853002508_7692758097_0_2 :cluster_1853002508_7692758097_3_0 :cluster_1853002508_7692758097_3_1" shape="5766.05,5766.99 5749.81,5766.05 5766.28,5768.15 5766.24,5767.72 5766.10,5767.42 5766.05,5767.24">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="cluster_267517493_270447343_270448610_335525552" type="priority" x="5871.63" y="5716.66" incLanes="28639688#3_0 28639688#3_1 28639688#3_2 28639688#3_3" intLanes=":cluster_267517493_270447343_270448610_335525552_0_0 :cluster_267517493_270447343_270448610_335525552_4_0 :cluster_267517493_270447343_270448610_335525552_2_0 :cluster_267517493_270447343_270448610_335525552_2_1" shape="5858.19,5726.24 5865.59,5718.94 5866.04,5718.24 5868.00,5718.79 5871.13,5719.94 5875.42,5721.69 5880.86,5724.04 5882.96,5719.28 5850.55,5703.62 5843.50,5711.27">
        <request index="0" response="0000" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="1"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="cluster_32564066_7610014959" type="priority" x="5596.02" y="5633.15" incLanes="25955175#3_0 25955175#3_1 737320747#3_0 737320747#3_1 737320747#3_2 737320747#3_3" intLanes=":cluster_32564066_7610014959_0_0 :cluster_32564066_7610014959_0_1 :cluster_32564066_7610014959_2_0 :cluster_32564066_7610014959_2_1 :cluster_32564066_7610014959_2_2" shape="5600.59,5638.08 5600.45,5627.18 5599.51,5626.81 5599.21,5626.34 5599.02,5625.67 5598.95,5624.81 5599.00,5623.76 5593.57,5626.13 5593.33,5626.98 5593.10,5627.30 5592.79,5627.55 5592.41,5627.72 5591.95,5627.82 5593.41,5638.62 5596.06,5638.28 5596.99,5638.19 5597.92,5638.14 5599.06,5638.10">
        <request index="0" response="00100" foes="00100" cont="0"/>
        <request index="1" response="11100" foes="11100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="gneJ18" type="priority" x="5802.96" y="5691.97" incLanes="29119850.76_0 29119850.76_1 29119850.76_2 29119850.76_3 29119850.76_4" intLanes=":gneJ18_0_0 :gneJ18_1_0 :gneJ18_2_0 :gneJ18_2_1 :gneJ18_2_2" shape="5806.80,5703.02 5814.33,5691.30 5805.80,5685.77 5799.97,5696.08 5797.42,5698.98 5796.13,5703.06 5799.39,5702.62 5803.70,5702.63" customShape="1">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="gneJ21" type="traffic_light" x="5776.47" y="5662.14" incLanes="30399663#1_0 30399663#1_1 30399663#1_2 30399663#1_3 30399663#1_4 gneE61_0 gneE61_1 gneE12_0 gneE12_1 gneE12_2 148050455#1_0 148050455#1_1 148050455#1_2 148050455#1_3 737320747#4.146_0 737320747#4.146_1 737320747#4.146_2 737320747#4.146_3 737320747#4.146_4 :gneJ21_w5_0 :gneJ21_w1_0 :gneJ21_w6_0 :gneJ21_w2_0 :gneJ21_w7_0 :gneJ21_w3_0 :gneJ21_w8_0 :gneJ21_w4_0" intLanes=":gneJ21_0_0 :gneJ21_1_0 :gneJ21_27_0 :gneJ21_28_0 :gneJ21_29_0 :gneJ21_30_0 :gneJ21_30_1 :gneJ21_7_0 :gneJ21_8_0 :gneJ21_31_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_32_0 :gneJ21_33_0 :gneJ21_33_1 :gneJ21_34_0 :gneJ21_35_0 :gneJ21_36_0 :gneJ21_37_0 :gneJ21_19_0 :gneJ21_20_0 :gneJ21_21_0 :gneJ21_38_0 :gneJ21_39_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_40_0 :gneJ21_c0_0 :gneJ21_c1_0 :gneJ21_c2_0 :gneJ21_c3_0 :gneJ21_c4_0 :gneJ21_c5_0 :gneJ21_c6_0 :gneJ21_c7_0" shape="5772.62,5683.07 5776.56,5683.97 5779.07,5685.41 5780.21,5687.83 5782.64,5686.85 5783.19,5684.52 5793.89,5664.22 5792.60,5662.23 5788.50,5662.19 5788.58,5659.30 5786.93,5655.80 5785.73,5653.29 5784.97,5650.86 5774.51,5645.64 5772.77,5648.15 5768.62,5645.80 5768.01,5650.64 5764.91,5650.22 5761.58,5650.60 5759.32,5652.06 5756.77,5652.62 5753.00,5651.43 5746.36,5668.47 5748.71,5669.41 5745.96,5673.03 5747.88,5674.32 5751.36,5672.80 5753.29,5676.55 5755.34,5679.39 5756.40,5681.28 5756.78,5683.37 5771.25,5686.89" customShape="1">
        <request index="0"  response="01100000000000000100000000100000000" foes="01100000000000000100000000100000000" cont="0"/>
        <request index="1"  response="01001000111011000100000111100000000" foes="01001000111111100100000111100001000" cont="0"/>
        <request index="2"  response="01000010111011010010000111100010000" foes="01000010111011011111001111100011000" cont="1"/>
        <request index="3"  response="01100000000000000100000110000000110" foes="01100000000000000100000110000000110" cont="1"/>
        <request index="4"  response="01001000111011000100000110100000000" foes="01001000111111000100001110100000100" cont="1"/>
        <request index="5"  response="01000010111010010010000111100000000" foes="01000010111010011110111111100000000" cont="1"/>
        <request index="6"  response="01000010111010010010000111100000000" foes="01000010111010011110111111100000000" cont="1"/>
        <request index="7"  response="11000000100000010000000000000000000" foes="11000000100000010000000000000000000" cont="0"/>
        <request index="8"  response="00100000000000010000000000000000000" foes="00100000100000010100000000001110111" cont="0"/>
        <request index="9"  response="00001000000000000000000000000000000" foes="00001000011111110100000110001100110" cont="1"/>
        <request index="10" response="00100001000000010110000001000000000" foes="00100001100010010110000001001111110" cont="0"/>
        <request index="11" response="00100001000000010110000001000000000" foes="00100001100010010110000001001111110" cont="0"/>
        <request index="12" response="00001001011001010110000000001110100" foes="00001001011111010110000000001110100" cont="1"/>
        <request index="13" response="00000011011000000000000000001100000" foes="00000011011000001000000000001100000" cont="1"/>
        <request index="14" response="00000011011000000000000000001100000" foes="00000011011000001000000000001100000" cont="1"/>
        <request index="15" response="00000110000001000000000000000000100" foes="00000110000001000000000000000000100" cont="1"/>
        <request index="16" response="00000100000000000000000000000000000" foes="00000100011011001000001110001100100" cont="1"/>
        <request index="17" response="00100100000000010000000001101100100" foes="00100100111011011000001111101111111" cont="1"/>
        <request index="18" response="00000110011001000110110000001100100" foes="00000110011001000110110000001100100" cont="1"/>
        <request index="19" response="10000100000000000000000001000000000" foes="10000100111011000100001111111100100" cont="0"/>
        <request index="20" response="00011000000000000000000001000000010" foes="00011000000000000000000001000000010" cont="0"/>
        <request index="21" response="00010010000100010110000001000000000" foes="00010010000100011111001001000010110" cont="0"/>
        <request index="22" response="00010000011100010110001111000000000" foes="00010000011100010110001111001110110" cont="1"/>
        <request index="23" response="00011000000000000000000000000000000" foes="00011000000011000000001001000010010" cont="1"/>
        <request index="24" response="00010010000000010110000001000000000" foes="00010010000010011110111001001110110" cont="0"/>
        <request index="25" response="00010010000000010110000001000000000" foes="00010010000010011110111001001110110" cont="0"/>
        <request index="26" response="10010000000000010100000110100000000" foes="10010000000000010100000110111110110" cont="1"/>
        <request index="27" response="00000000000000000000000000000000000" foes="00000000000000000000111110000000000" cont="0"/>
        <request index="28" response="00000000000000000000000000000000000" foes="00000000011001001001110000001100100" cont="0"/>
        <request index="29" response="00000000000000000000000000000000000" foes="00000000000000011111000000000000000" cont="0"/>
        <request index="30" response="00000000000000000000000000000000000" foes="00000000000100100000001001000010010" cont="0"/>
        <request index="31" response="00000000000000000000000000000000000" foes="00000000111111100000000000000000000" cont="0"/>
        <request index="32" response="00000000000000000000000000000000000" foes="00000000000000000100000110100001001" cont="0"/>
        <request index="33" response="00000000000000000000000000000000000" foes="00000000000000000000000000011111111" cont="0"/>
        <request index="34" response="00000000000000000000000000000000000" foes="00000000100000010000000000010000000" cont="0"/>
    </junction>
    <junction id="gneJ220" type="priority" x="5780.50" y="5695.39" incLanes="gneE60_0 gneE60_1 30399326#1_0 -gneE61_0 -gneE61_1" intLanes=":gneJ220_0_0 :gneJ220_1_0 :gneJ220_2_0 :gneJ220_3_0 :gneJ220_4_0 :gneJ220_5_0 :gneJ220_6_0" shape="5777.99,5700.66 5785.61,5698.22 5785.27,5696.35 5785.37,5695.66 5785.66,5695.13 5786.13,5694.77 5786.73,5694.59 5785.53,5691.63 5784.74,5691.77 5784.44,5691.68 5784.22,5691.46 5784.05,5691.14 5783.96,5690.70 5776.02,5691.66 5776.09,5694.25 5775.91,5695.29 5775.59,5696.15 5775.13,5696.85 5774.53,5697.38 5776.28,5700.06 5777.03,5699.76 5777.34,5699.80 5777.60,5699.96 5777.82,5700.25">
        <request index="0" response="0001000" foes="1001000" cont="0"/>
        <request index="1" response="0011000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0100000" cont="0"/>
        <request index="3" response="0000000" foes="1100011" cont="0"/>
        <request index="4" response="0000000" foes="1100010" cont="0"/>
        <request index="5" response="0011100" foes="0011100" cont="0"/>
        <request index="6" response="0011011" foes="0011011" cont="0"/>
    </junction>
    <junction id="gneJ221" type="priority" x="5783.17" y="5703.70" incLanes="gneE59_0 gneE59_1 -gneE60_0 -gneE60_1" intLanes=":gneJ221_0_0 :gneJ221_1_0 :gneJ221_3_0" shape="5788.98,5705.54 5787.69,5701.73 5786.64,5699.98 5779.36,5703.30 5779.55,5704.11 5779.47,5704.44 5779.28,5704.72 5778.97,5704.95 5778.56,5705.13 5779.78,5708.94" customShape="1">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="1"/>
    </junction>
    <junction id="gneJ29" type="priority" x="5849.42" y="5728.72" incLanes="29119850_0 29119850_1 29119850_2 29119850_3" intLanes=":gneJ29_0_0 :gneJ29_0_1 :gneJ29_0_2 :gneJ29_0_3" shape="5852.36,5738.74 5860.36,5732.08 5858.42,5729.23 5857.86,5728.13 5857.26,5727.07 5856.38,5725.92 5854.98,5724.55 5846.00,5734.77 5848.37,5736.26 5849.34,5736.60 5850.27,5736.98 5851.26,5737.61">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ30" type="priority" x="5725.41" y="5647.80" incLanes="737320747#4_0 737320747#4_1 737320747#4_2 737320747#4_3" intLanes=":gneJ30_0_0 :gneJ30_0_1 :gneJ30_0_2 :gneJ30_0_3" shape="5730.19,5655.12 5733.81,5641.50 5730.57,5641.37 5729.40,5641.75 5728.23,5642.12 5726.83,5642.29 5724.98,5642.04 5722.32,5652.60">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ506" type="priority" x="5758.26" y="5742.61" incLanes="-30399663#1_0 30399663#0_0 30399663#0_1 30399663#0_2 30399663#0_3" intLanes=":gneJ506_0_0 :gneJ506_1_0 :gneJ506_1_1 :gneJ506_1_2" shape="5762.48,5731.90 5746.40,5729.66 5746.29,5732.02 5746.61,5733.76 5747.14,5735.19 5747.69,5736.62 5748.05,5738.37 5748.01,5740.73 5761.76,5742.23">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":276184048_7_0" type="internal" x="5801.43" y="5612.16" incLanes=":276184048_3_0 -148050455#1_1 -148050455#1_2" intLanes=":276184048_4_0 :276184048_4_1"/>
    <junction id=":276184048_8_0" type="internal" x="5796.84" y="5615.69" incLanes=":276184048_6_0 148050455#0_1" intLanes=":276184048_0_0 :276184048_0_1 :276184048_0_2"/>
    <junction id=":335525545_10_0" type="internal" x="5882.98" y="5758.90" incLanes=":335525545_1_0 116687469#0_1 116687469#0_2 116687469#0_3" intLanes=":335525545_2_0 :335525545_2_1 :335525545_5_0 :335525545_6_0 :335525545_7_0 :335525545_7_1 :335525545_7_2 :335525545_c0_0"/>
    <junction id=":335525545_11_0" type="internal" x="5887.18" y="5766.78" incLanes=":335525545_4_0 116687469#0_1 116687469#0_2 116687469#0_3" intLanes=":335525545_5_0 :335525545_6_0 :335525545_7_0 :335525545_7_1 :335525545_7_2 :335525545_c0_0"/>
    <junction id=":335525545_12_0" type="internal" x="5894.35" y="5751.79" incLanes=":335525545_6_0 29119849#1_1 29119849#1_4" intLanes=":335525545_1_0 :335525545_4_0 :335525545_c0_0"/>
    <junction id=":cluster_267517493_270447343_270448610_335525552_4_0" type="internal" x="5854.24" y="5713.20" incLanes=":cluster_267517493_270447343_270448610_335525552_1_0 28639688#3_1" intLanes=":cluster_267517493_270447343_270448610_335525552_0_0"/>
    <junction id=":gneJ21_27_0" type="internal" x="5769.83" y="5649.68" incLanes=":gneJ21_2_0 148050455#1_1 148050455#1_3 30399663#1_2 737320747#4.146_1 737320747#4.146_2 737320747#4.146_3 737320747#4.146_4 gneE12_0 gneE12_1 gneE61_1" intLanes=":gneJ21_4_0 :gneJ21_8_0 :gneJ21_9_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_12_0 :gneJ21_13_0 :gneJ21_13_1 :gneJ21_15_0 :gneJ21_16_0 :gneJ21_17_0 :gneJ21_18_0 :gneJ21_19_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_26_0 :gneJ21_c1_0 :gneJ21_c6_0"/>
    <junction id=":gneJ21_28_0" type="internal" x="5753.64" y="5671.00" incLanes=":gneJ21_3_0 148050455#1_1 30399663#1_1 gneE12_0 gneE12_1 gneE61_1" intLanes=":gneJ21_1_0 :gneJ21_2_0 :gneJ21_8_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_17_0 :gneJ21_c5_0 :gneJ21_c6_0"/>
    <junction id=":gneJ21_29_0" type="internal" x="5774.10" y="5648.18" incLanes=":gneJ21_4_0" intLanes=":gneJ21_8_0 :gneJ21_9_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_12_0 :gneJ21_17_0 :gneJ21_20_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_23_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_26_0 :gneJ21_c3_0 :gneJ21_c6_0"/>
    <junction id=":gneJ21_30_0" type="internal" x="5788.54" y="5668.12" incLanes=":gneJ21_5_0" intLanes=":gneJ21_8_0 :gneJ21_9_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_12_0 :gneJ21_13_0 :gneJ21_13_1 :gneJ21_15_0 :gneJ21_16_0 :gneJ21_17_0 :gneJ21_18_0 :gneJ21_19_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_26_0 :gneJ21_c1_0 :gneJ21_c6_0"/>
    <junction id=":gneJ21_30_1" type="internal" x="5787.01" y="5670.95" incLanes=":gneJ21_5_1" intLanes=":gneJ21_8_0 :gneJ21_9_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_12_0 :gneJ21_13_0 :gneJ21_13_1 :gneJ21_15_0 :gneJ21_16_0 :gneJ21_17_0 :gneJ21_18_0 :gneJ21_19_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_26_0 :gneJ21_c1_0 :gneJ21_c6_0"/>
    <junction id=":gneJ21_31_0" type="internal" x="5750.63" y="5671.99" incLanes=":gneJ21_9_0" intLanes=":gneJ21_1_0 :gneJ21_2_0 :gneJ21_4_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_12_0 :gneJ21_17_0 :gneJ21_19_0 :gneJ21_20_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_23_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_c3_0"/>
    <junction id=":gneJ21_32_0" type="internal" x="5774.60" y="5665.85" incLanes=":gneJ21_12_0 148050455#1_1 148050455#1_3 30399663#1_1 30399663#1_2 30399663#1_3 30399663#1_4 737320747#4.146_1 737320747#4.146_2 737320747#4.146_3 gneE61_1" intLanes=":gneJ21_1_0 :gneJ21_2_0 :gneJ21_4_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_9_0 :gneJ21_16_0 :gneJ21_17_0 :gneJ21_19_0 :gneJ21_20_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_23_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_c0_0 :gneJ21_c3_0"/>
    <junction id=":gneJ21_33_0" type="internal" x="5785.31" y="5672.23" incLanes=":gneJ21_13_0 30399663#1_1 30399663#1_3 30399663#1_4 737320747#4.146_1 737320747#4.146_2 737320747#4.146_3" intLanes=":gneJ21_2_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_15_0 :gneJ21_18_0 :gneJ21_21_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_c0_0 :gneJ21_c1_0"/>
    <junction id=":gneJ21_33_1" type="internal" x="5786.62" y="5672.74" incLanes=":gneJ21_13_1 30399663#1_1 30399663#1_3 30399663#1_4 737320747#4.146_1 737320747#4.146_2 737320747#4.146_3" intLanes=":gneJ21_2_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_15_0 :gneJ21_18_0 :gneJ21_21_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_c0_0 :gneJ21_c1_0"/>
    <junction id=":gneJ21_34_0" type="internal" x="5790.47" y="5664.54" incLanes=":gneJ21_15_0" intLanes=":gneJ21_2_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_13_0 :gneJ21_13_1 :gneJ21_21_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_c1_0 :gneJ21_c2_0"/>
    <junction id=":gneJ21_35_0" type="internal" x="5780.63" y="5679.94" incLanes=":gneJ21_16_0" intLanes=":gneJ21_2_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_12_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_c2_0"/>
    <junction id=":gneJ21_36_0" type="internal" x="5772.86" y="5683.72" incLanes=":gneJ21_17_0 148050455#1_3 gneE61_1" intLanes=":gneJ21_0_0 :gneJ21_1_0 :gneJ21_2_0 :gneJ21_3_0 :gneJ21_4_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_8_0 :gneJ21_9_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_12_0 :gneJ21_19_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_26_0 :gneJ21_c2_0 :gneJ21_c5_0"/>
    <junction id=":gneJ21_37_0" type="internal" x="5785.40" y="5664.71" incLanes=":gneJ21_18_0 148050455#1_1 30399663#1_1 30399663#1_3 30399663#1_4 737320747#4.146_1 737320747#4.146_2 737320747#4.146_3 gneE12_2" intLanes=":gneJ21_2_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_13_0 :gneJ21_13_1 :gneJ21_16_0 :gneJ21_17_0 :gneJ21_21_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_c1_0 :gneJ21_c2_0"/>
    <junction id=":gneJ21_38_0" type="internal" x="5788.64" y="5664.76" incLanes=":gneJ21_22_0 148050455#1_1 148050455#1_3 737320747#4.146_2 737320747#4.146_3 gneE12_0 gneE12_1 gneE61_1" intLanes=":gneJ21_1_0 :gneJ21_2_0 :gneJ21_4_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_9_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_12_0 :gneJ21_16_0 :gneJ21_17_0 :gneJ21_19_0 :gneJ21_24_0 :gneJ21_24_1 :gneJ21_c4_0"/>
    <junction id=":gneJ21_39_0" type="internal" x="5769.02" y="5651.82" incLanes=":gneJ21_23_0 30399663#1_1 30399663#1_2 737320747#4.146_1 gneE12_2 gneE61_1" intLanes=":gneJ21_1_0 :gneJ21_4_0 :gneJ21_9_0 :gneJ21_12_0 :gneJ21_21_0 :gneJ21_22_0 :gneJ21_c3_0 :gneJ21_c4_0"/>
    <junction id=":gneJ21_40_0" type="internal" x="5769.16" y="5683.79" incLanes=":gneJ21_26_0" intLanes=":gneJ21_1_0 :gneJ21_2_0 :gneJ21_4_0 :gneJ21_5_0 :gneJ21_5_1 :gneJ21_7_0 :gneJ21_8_0 :gneJ21_10_0 :gneJ21_10_1 :gneJ21_17_0 :gneJ21_19_0 :gneJ21_c4_0 :gneJ21_c7_0"/>
    <junction id=":gneJ221_3_0" type="internal" x="5783.51" y="5701.90" incLanes=":gneJ221_2_0 gneE59_1" intLanes=":gneJ221_0_0 :gneJ221_1_0"/>

    <connection from="-137246371#2" to="-137246371#1" fromLane="1" toLane="1" via=":cluster_1853002508_7692758097_0_0" dir="s" state="M"/>
    <connection from="-137246371#2" to="-137246371#1" fromLane="2" toLane="2" via=":cluster_1853002508_7692758097_0_1" dir="s" state="M"/>
    <connection from="-137246371#2" to="-137246371#1" fromLane="3" toLane="3" via=":cluster_1853002508_7692758097_0_2" dir="s" state="M"/>
    <connection from="-148050455#0" to="-306431310#1" fromLane="1" toLane="1" keepClear="0" via=":1611608472_2_0" dir="s" state="M"/>
    <connection from="-148050455#0" to="148050455#0" fromLane="1" toLane="1" via=":1611608472_3_0" dir="t" state="="/>
    <connection from="-148050455#1" to="-148050455#0" fromLane="1" toLane="1" via=":276184048_4_0" dir="s" state="m"/>
    <connection from="-148050455#1" to="-148050455#0" fromLane="2" toLane="1" keepClear="0" via=":276184048_4_1" dir="s" state="M"/>
    <connection from="-148050455#1" to="148050455#1" fromLane="2" toLane="3" via=":276184048_6_0" dir="t" state="m"/>
    <connection from="-30399663#0" to="-137246371#2" fromLane="0" toLane="3" keepClear="0" via=":307836291_2_0" dir="s" state="M"/>
    <connection from="-30399663#1" to="-30399663#0" fromLane="0" toLane="0" via=":gneJ506_0_0" dir="s" state="M"/>
    <connection from="-306431310#1" to="306431310#1" fromLane="1" toLane="1" via=":1611608463_0_0" dir="t" state="M"/>
    <connection from="-816461649" to="25955175#3" fromLane="0" toLane="1" via=":7625457182_0_0" dir="l" state="M"/>
    <connection from="-816461649" to="816461649" fromLane="0" toLane="0" via=":7625457182_1_0" dir="t" state="M"/>
    <connection from="-gneE60" to="gneE59.16" fromLane="1" toLane="1" via=":gneJ221_2_0" dir="l" state="m"/>
    <connection from="-gneE61" to="-gneE60" fromLane="1" toLane="1" via=":gneJ220_5_0" dir="s" state="m"/>
    <connection from="-gneE61" to="30399326#1.23" fromLane="1" toLane="0" via=":gneJ220_6_0" dir="l" state="m"/>
    <connection from="-gneE9" to="gneE11" fromLane="2" toLane="1" via=":270448346_0_0" dir="l" state="M"/>
    <connection from="116687469#0" to="-gneE9" fromLane="1" toLane="1" uncontrolled="1" via=":335525545_6_0" dir="r" state="m"/>
    <connection from="116687469#0" to="248012815" fromLane="1" toLane="1" via=":335525545_7_0" tl="335525545" linkIndex="7" dir="s" state="O"/>
    <connection from="116687469#0" to="248012815" fromLane="2" toLane="2" via=":335525545_7_1" tl="335525545" linkIndex="8" dir="s" state="O"/>
    <connection from="116687469#0" to="248012815" fromLane="3" toLane="3" via=":335525545_7_2" tl="335525545" linkIndex="9" dir="s" state="O"/>
    <connection from="137246371#1" to="137246371#2" fromLane="1" toLane="1" via=":cluster_1853002508_7692758097_3_0" dir="s" state="M"/>
    <connection from="137246371#1" to="137246371#2" fromLane="2" toLane="2" via=":cluster_1853002508_7692758097_3_1" dir="s" state="M"/>
    <connection from="137246371#2" to="30399663#0" fromLane="1" toLane="1" keepClear="0" via=":307836291_3_0" dir="s" state="M"/>
    <connection from="137246371#2" to="30399663#0" fromLane="2" toLane="2" keepClear="0" via=":307836291_3_1" dir="s" state="M"/>
    <connection from="137246371#2" to="30399663#0" fromLane="2" toLane="3" keepClear="0" via=":307836291_3_2" dir="s" state="M"/>
    <connection from="148050455#0" to="148050455#1" fromLane="1" toLane="1" via=":276184048_0_0" dir="s" state="M"/>
    <connection from="148050455#0" to="148050455#1" fromLane="1" toLane="2" via=":276184048_0_1" dir="s" state="M"/>
    <connection from="148050455#0" to="148050455#1" fromLane="1" toLane="3" via=":276184048_0_2" dir="s" state="M"/>
    <connection from="148050455#0" to="-148050455#0" fromLane="1" toLane="1" via=":276184048_3_0" dir="t" state="m"/>
    <connection from="148050455#1" to="28639688#1" fromLane="1" toLane="1" uncontrolled="1" via=":gneJ21_15_0" dir="r" state="m"/>
    <connection from="148050455#1" to="-gneE61" fromLane="1" toLane="1" contPos="20.00" shape="5789.89,5662.40 5779.01,5683.06 5779.91,5685.56 5780.61,5688.01" via=":gneJ21_16_0" tl="gneJ21" linkIndex="11" dir="s" state="o"/>
    <connection from="148050455#1" to="54169280#0" fromLane="1" toLane="1" contPos="30.00" shape="5789.75,5662.69 5779.07,5682.95 5776.58,5684.32 5773.71,5683.93 5754.02,5679.10 5752.11,5676.75 5750.40,5673.27 5748.32,5670.16" via=":gneJ21_17_0" tl="gneJ21" linkIndex="11" linkIndex2="17" dir="l" state="o"/>
    <connection from="148050455#1" to="28639688#1" fromLane="2" toLane="2" contPos="16.00" shape="5782.94,5650.54 5781.76,5654.20 5782.12,5658.91 5783.41,5662.51 5785.97,5665.34 5788.35,5667.47 5790.96,5668.98" via=":gneJ21_18_0" tl="gneJ21" linkIndex="8" dir="r" state="o"/>
    <connection from="148050455#1" to="-30399663#1" fromLane="3" toLane="0" via=":gneJ21_19_0" tl="gneJ21" linkIndex="9" dir="s" state="o"/>
    <connection from="248012815" to="726514449" fromLane="1" toLane="1" via=":270448442_2_0" dir="s" state="M"/>
    <connection from="248012815" to="726514449" fromLane="2" toLane="2" via=":270448442_2_1" dir="s" state="M"/>
    <connection from="248012815" to="726514449" fromLane="3" toLane="3" via=":270448442_2_2" dir="s" state="M"/>
    <connection from="24890429#2" to="32253508" fromLane="1" toLane="0" via=":362156766_0_0" dir="r" state="M"/>
    <connection from="25955175#3" to="737320747#4" fromLane="1" toLane="1" via=":cluster_32564066_7610014959_0_0" dir="r" state="m"/>
    <connection from="25955175#3" to="737320747#4" fromLane="1" toLane="2" via=":cluster_32564066_7610014959_0_1" dir="r" state="m"/>
    <connection from="28639688#1" to="28639688#2" fromLane="1" toLane="1" via=":335525557_0_0" dir="s" state="M"/>
    <connection from="28639688#1" to="28639688#2" fromLane="2" toLane="2" via=":335525557_0_1" dir="s" state="M"/>
    <connection from="28639688#1" to="28639688#2" fromLane="3" toLane="3" via=":335525557_0_2" dir="s" state="M"/>
    <connection from="28639688#2" to="28639688#3" fromLane="1" toLane="1" via=":335525554_0_0" dir="s" state="M"/>
    <connection from="28639688#2" to="28639688#3" fromLane="2" toLane="2" via=":335525554_0_1" dir="s" state="M"/>
    <connection from="28639688#2" to="28639688#3" fromLane="3" toLane="3" via=":335525554_0_2" dir="s" state="M"/>
    <connection from="28639688#3" to="116687469#0" fromLane="1" toLane="1" via=":cluster_267517493_270447343_270448610_335525552_0_0" dir="s" state="M"/>
    <connection from="28639688#3" to="24890429#2" fromLane="2" toLane="1" via=":cluster_267517493_270447343_270448610_335525552_1_0" dir="R" state="m"/>
    <connection from="28639688#3" to="116687469#0" fromLane="2" toLane="2" via=":cluster_267517493_270447343_270448610_335525552_2_0" dir="s" state="M"/>
    <connection from="28639688#3" to="116687469#0" fromLane="3" toLane="3" via=":cluster_267517493_270447343_270448610_335525552_2_1" dir="s" state="M"/>
    <connection from="29119849#1" to="29119850" fromLane="1" toLane="1" via=":335525545_0_0" tl="335525545" linkIndex="0" dir="s" state="O"/>
    <connection from="29119849#1" to="-gneE9" fromLane="1" toLane="1" via=":335525545_1_0" tl="335525545" linkIndex="1" dir="l" state="o"/>
    <connection from="29119849#1" to="29119850" fromLane="2" toLane="2" via=":335525545_2_0" tl="335525545" linkIndex="2" dir="s" state="O"/>
    <connection from="29119849#1" to="29119850" fromLane="3" toLane="3" via=":335525545_2_1" tl="335525545" linkIndex="3" dir="s" state="O"/>
    <connection from="29119849#1" to="-gneE9" fromLane="4" toLane="2" via=":335525545_4_0" tl="335525545" linkIndex="4" dir="l" state="o"/>
    <connection from="29119850" to="29119850.76" fromLane="1" toLane="1" via=":gneJ29_0_0" dir="s" state="M"/>
    <connection from="29119850" to="29119850.76" fromLane="2" toLane="2" via=":gneJ29_0_1" dir="s" state="M"/>
    <connection from="29119850" to="29119850.76" fromLane="2" toLane="3" via=":gneJ29_0_2" dir="s" state="M"/>
    <connection from="29119850" to="29119850.76" fromLane="3" toLane="4" via=":gneJ29_0_3" dir="s" state="M"/>
    <connection from="29119850.76" to="gneE59" fromLane="1" toLane="1" via=":gneJ18_0_0" dir="s" state="M"/>
    <connection from="29119850.76" to="30399326#1" fromLane="2" toLane="0" via=":gneJ18_1_0" dir="s" state="M"/>
    <connection from="29119850.76" to="gneE12" fromLane="3" toLane="0" via=":gneJ18_2_0" dir="s" state="M"/>
    <connection from="29119850.76" to="gneE12" fromLane="4" toLane="1" via=":gneJ18_2_1" dir="s" state="M"/>
    <connection from="29119850.76" to="gneE12" fromLane="4" toLane="2" via=":gneJ18_2_2" dir="s" state="M"/>
    <connection from="30399326#1" to="-gneE60" fromLane="0" toLane="1" via=":gneJ220_2_0" dir="r" state="M"/>
    <connection from="30399326#1" to="30399326#1.23" fromLane="0" toLane="0" via=":gneJ220_3_0" dir="s" state="M"/>
    <connection from="30399326#1" to="gneE61" fromLane="0" toLane="1" via=":gneJ220_4_0" dir="l" state="M"/>
    <connection from="30399326#1.23" to="-137246371#2" fromLane="0" toLane="2" via=":307836291_1_0" dir="s" state="M"/>
    <connection from="30399663#0" to="30399663#1" fromLane="1" toLane="1" via=":gneJ506_1_0" dir="s" state="M"/>
    <connection from="30399663#0" to="30399663#1" fromLane="2" toLane="2" via=":gneJ506_1_1" dir="s" state="M"/>
    <connection from="30399663#0" to="30399663#1" fromLane="3" toLane="4" via=":gneJ506_1_2" dir="s" state="M"/>
    <connection from="30399663#1" to="54169280#0" fromLane="1" toLane="1" uncontrolled="1" via=":gneJ21_0_0" dir="r" state="m"/>
    <connection from="30399663#1" to="-148050455#1" fromLane="1" toLane="1" shape="5750.27,5672.96 5759.97,5650.25 5764.86,5649.02 5768.09,5649.59 5770.11,5649.10 5771.55,5647.49" via=":gneJ21_1_0" tl="gneJ21" linkIndex="15" dir="L" state="o"/>
    <connection from="30399663#1" to="28639688#1" fromLane="1" toLane="1" contPos="35.00" shape="5750.23,5673.01 5759.97,5650.19 5764.73,5649.11 5768.23,5649.46 5771.00,5649.84 5788.30,5657.18 5789.54,5659.03 5789.97,5662.90 5790.71,5665.18 5792.18,5666.87" via=":gneJ21_2_0" tl="gneJ21" linkIndex="15" linkIndex2="13" dir="l" state="o"/>
    <connection from="30399663#1" to="54169280#0" fromLane="2" toLane="2" contPos="14.00" via=":gneJ21_3_0" tl="gneJ21" linkIndex="3" dir="r" state="o"/>
    <connection from="30399663#1" to="-148050455#1" fromLane="2" toLane="2" via=":gneJ21_4_0" tl="gneJ21" linkIndex="4" dir="L" state="o"/>
    <connection from="30399663#1" to="28639688#1" fromLane="3" toLane="2" via=":gneJ21_5_0" tl="gneJ21" linkIndex="5" dir="l" state="o"/>
    <connection from="30399663#1" to="28639688#1" fromLane="4" toLane="3" via=":gneJ21_5_1" tl="gneJ21" linkIndex="5" dir="l" state="o"/>
    <connection from="30399663#1" to="-30399663#1" fromLane="4" toLane="0" via=":gneJ21_7_0" tl="gneJ21" linkIndex="5" dir="t" state="o"/>
    <connection from="306431310#1" to="148050455#0" fromLane="1" toLane="1" keepClear="0" via=":1611608472_0_0" dir="s" state="M"/>
    <connection from="306431310#1" to="-306431310#1" fromLane="1" toLane="1" via=":1611608472_1_0" dir="t" state="="/>
    <connection from="32253508" to="-32253508" fromLane="0" toLane="0" via=":362156802_0_0" dir="t" state="M"/>
    <connection from="54169280#0" to="54169280#1" fromLane="1" toLane="1" via=":683260410_0_0" dir="s" state="M"/>
    <connection from="54169280#0" to="54169280#1" fromLane="2" toLane="2" via=":683260410_0_1" dir="s" state="M"/>
    <connection from="54169280#0" to="54169280#1" fromLane="3" toLane="3" via=":683260410_0_2" dir="s" state="M"/>
    <connection from="54169280#1" to="54169280#2" fromLane="1" toLane="1" via=":683260397_0_0" dir="s" state="M"/>
    <connection from="54169280#1" to="54169280#2" fromLane="2" toLane="2" via=":683260397_0_1" dir="s" state="M"/>
    <connection from="54169280#1" to="54169280#2" fromLane="3" toLane="3" via=":683260397_0_2" dir="s" state="M"/>
    <connection from="737320747#3" to="737320747#4" fromLane="1" toLane="1" via=":cluster_32564066_7610014959_2_0" dir="s" state="M"/>
    <connection from="737320747#3" to="737320747#4" fromLane="2" toLane="2" via=":cluster_32564066_7610014959_2_1" dir="s" state="M"/>
    <connection from="737320747#3" to="737320747#4" fromLane="3" toLane="3" via=":cluster_32564066_7610014959_2_2" dir="s" state="M"/>
    <connection from="737320747#4" to="737320747#4.146" fromLane="1" toLane="1" via=":gneJ30_0_0" dir="s" state="M"/>
    <connection from="737320747#4" to="737320747#4.146" fromLane="2" toLane="2" via=":gneJ30_0_1" dir="s" state="M"/>
    <connection from="737320747#4" to="737320747#4.146" fromLane="3" toLane="3" via=":gneJ30_0_2" dir="s" state="M"/>
    <connection from="737320747#4" to="737320747#4.146" fromLane="3" toLane="4" via=":gneJ30_0_3" dir="s" state="M"/>
    <connection from="737320747#4.146" to="-148050455#1" fromLane="1" toLane="1" shape="5768.15,5649.48 5770.19,5649.12 5771.70,5647.50" uncontrolled="1" via=":gneJ21_20_0" dir="r" state="m"/>
    <connection from="737320747#4.146" to="28639688#1" fromLane="1" toLane="1" shape="5768.27,5649.50 5770.97,5649.79 5788.26,5657.17 5789.65,5659.40 5789.92,5662.87 5790.79,5665.43 5793.07,5667.19" via=":gneJ21_21_0" tl="gneJ21" linkIndex="13" dir="s" state="o"/>
    <connection from="737320747#4.146" to="-gneE61" fromLane="1" toLane="1" contPos="30.00" shape="5768.12,5649.62 5770.77,5649.77 5788.56,5657.29 5789.87,5660.03 5789.69,5662.76 5779.14,5682.81 5779.59,5685.27 5780.61,5688.01" via=":gneJ21_22_0" tl="gneJ21" linkIndex="13" linkIndex2="11" dir="l" state="o"/>
    <connection from="737320747#4.146" to="-148050455#1" fromLane="2" toLane="2" pass="1" contPos="17.00" via=":gneJ21_23_0" tl="gneJ21" linkIndex="0" dir="r" state="o"/>
    <connection from="737320747#4.146" to="28639688#1" fromLane="2" toLane="2" via=":gneJ21_24_0" tl="gneJ21" linkIndex="1" dir="s" state="o"/>
    <connection from="737320747#4.146" to="28639688#1" fromLane="3" toLane="3" via=":gneJ21_24_1" tl="gneJ21" linkIndex="1" dir="s" state="o"/>
    <connection from="737320747#4.146" to="-30399663#1" fromLane="4" toLane="0" via=":gneJ21_26_0" tl="gneJ21" linkIndex="1" dir="l" state="o"/>
    <connection from="816461649" to="-816461649" fromLane="0" toLane="0" via=":7625457181_0_0" dir="t" state="M"/>
    <connection from="gneE11" to="726514449" fromLane="1" toLane="1" via=":270448442_0_0" dir="r" state="m"/>
    <connection from="gneE11" to="726514449" fromLane="1" toLane="2" via=":270448442_0_1" dir="r" state="m"/>
    <connection from="gneE12" to="54169280#0" fromLane="0" toLane="2" via=":gneJ21_10_0" tl="gneJ21" linkIndex="6" dir="s" state="o"/>
    <connection from="gneE12" to="54169280#0" fromLane="1" toLane="3" via=":gneJ21_10_1" tl="gneJ21" linkIndex="6" dir="s" state="o"/>
    <connection from="gneE12" to="-148050455#1" fromLane="2" toLane="2" contPos="17.00" via=":gneJ21_12_0" tl="gneJ21" linkIndex="7" dir="l" state="o"/>
    <connection from="gneE12" to="28639688#1" fromLane="2" toLane="2" via=":gneJ21_13_0" tl="gneJ21" linkIndex="7" dir="t" state="o"/>
    <connection from="gneE12" to="28639688#1" fromLane="2" toLane="3" via=":gneJ21_13_1" tl="gneJ21" linkIndex="7" dir="t" state="o"/>
    <connection from="gneE59" to="gneE59.16" fromLane="1" toLane="1" via=":gneJ221_0_0" dir="s" state="M"/>
    <connection from="gneE59" to="gneE60" fromLane="1" toLane="1" via=":gneJ221_1_0" dir="l" state="M"/>
    <connection from="gneE59.16" to="-137246371#2" fromLane="1" toLane="1" keepClear="0" via=":307836291_0_0" dir="s" state="M"/>
    <connection from="gneE60" to="30399326#1.23" fromLane="1" toLane="0" via=":gneJ220_0_0" dir="r" state="m"/>
    <connection from="gneE60" to="gneE61" fromLane="1" toLane="1" via=":gneJ220_1_0" dir="s" state="m"/>
    <connection from="gneE61" to="54169280#0" fromLane="1" toLane="1" contPos="0.00" shape="5772.48,5683.88 5753.97,5679.06 5752.39,5677.30 5750.43,5673.37 5748.65,5670.35" via=":gneJ21_8_0" tl="gneJ21" linkIndex="17" dir="r" state="o"/>
    <connection from="gneE61" to="-148050455#1" fromLane="1" toLane="1" contPos="27.30" shape="5772.34,5683.84 5754.02,5679.10 5752.04,5677.00 5750.21,5672.97 5759.92,5650.31 5764.63,5648.95 5769.57,5649.61 5771.77,5647.58" via=":gneJ21_9_0" tl="gneJ21" linkIndex="17" linkIndex2="15" dir="s" state="o"/>
    <connection from="gneE9" to="29119850" fromLane="1" toLane="3" via=":335525545_5_0" tl="335525545" linkIndex="5" dir="l" state="o"/>

    <connection from=":1611608463_0" to="306431310#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1611608472_0" to="148050455#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1611608472_1" to="-306431310#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1611608472_2" to="-306431310#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1611608472_3" to="148050455#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":270448346_0" to="gneE11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":270448442_0" to="726514449" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":270448442_0" to="726514449" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":270448442_2" to="726514449" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270448442_2" to="726514449" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":270448442_2" to="726514449" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":276184048_0" to="148050455#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":276184048_0" to="148050455#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":276184048_0" to="148050455#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":276184048_3" to="-148050455#0" fromLane="0" toLane="1" via=":276184048_7_0" dir="t" state="m"/>
    <connection from=":276184048_7" to="-148050455#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":276184048_4" to="-148050455#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":276184048_4" to="-148050455#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":276184048_6" to="148050455#1" fromLane="0" toLane="3" via=":276184048_8_0" dir="t" state="m"/>
    <connection from=":276184048_8" to="148050455#1" fromLane="0" toLane="3" dir="t" state="M"/>
    <connection from=":307836291_0" to="-137246371#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":307836291_1" to="-137246371#2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":307836291_2" to="-137246371#2" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":307836291_3" to="30399663#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":307836291_3" to="30399663#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":307836291_3" to="30399663#0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":335525545_0" to="29119850" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":335525545_1" to="-gneE9" fromLane="0" toLane="1" via=":335525545_10_0" dir="l" state="m"/>
    <connection from=":335525545_10" to="-gneE9" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":335525545_2" to="29119850" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":335525545_2" to="29119850" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":335525545_4" to="-gneE9" fromLane="0" toLane="2" via=":335525545_11_0" dir="l" state="m"/>
    <connection from=":335525545_11" to="-gneE9" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":335525545_5" to="29119850" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":335525545_6" to="-gneE9" fromLane="0" toLane="1" via=":335525545_12_0" dir="r" state="m"/>
    <connection from=":335525545_12" to="-gneE9" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":335525545_7" to="248012815" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":335525545_7" to="248012815" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":335525545_7" to="248012815" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":335525554_0" to="28639688#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":335525554_0" to="28639688#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":335525554_0" to="28639688#3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":335525557_0" to="28639688#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":335525557_0" to="28639688#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":335525557_0" to="28639688#2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":362156766_0" to="32253508" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":362156802_0" to="-32253508" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":683260397_0" to="54169280#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":683260397_0" to="54169280#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":683260397_0" to="54169280#2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":683260410_0" to="54169280#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":683260410_0" to="54169280#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":683260410_0" to="54169280#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":7625457181_0" to="-816461649" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":7625457182_0" to="25955175#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":7625457182_1" to="816461649" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_1853002508_7692758097_0" to="-137246371#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1853002508_7692758097_0" to="-137246371#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1853002508_7692758097_0" to="-137246371#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":cluster_1853002508_7692758097_3" to="137246371#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1853002508_7692758097_3" to="137246371#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_267517493_270447343_270448610_335525552_0" to="116687469#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_267517493_270447343_270448610_335525552_1" to="24890429#2" fromLane="0" toLane="1" via=":cluster_267517493_270447343_270448610_335525552_4_0" dir="R" state="m"/>
    <connection from=":cluster_267517493_270447343_270448610_335525552_4" to="24890429#2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":cluster_267517493_270447343_270448610_335525552_2" to="116687469#0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_267517493_270447343_270448610_335525552_2" to="116687469#0" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":cluster_32564066_7610014959_0" to="737320747#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_32564066_7610014959_0" to="737320747#4" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_32564066_7610014959_2" to="737320747#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_32564066_7610014959_2" to="737320747#4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_32564066_7610014959_2" to="737320747#4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ18_0" to="gneE59" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ18_1" to="30399326#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ18_2" to="gneE12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ18_2" to="gneE12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ18_2" to="gneE12" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ21_0" to="54169280#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":gneJ21_1" to="-148050455#1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":gneJ21_2" to="28639688#1" fromLane="0" toLane="1" via=":gneJ21_27_0" tl="gneJ21" linkIndex="13" dir="l" state="m"/>
    <connection from=":gneJ21_27" to="28639688#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":gneJ21_3" to="54169280#0" fromLane="0" toLane="2" via=":gneJ21_28_0" dir="r" state="m"/>
    <connection from=":gneJ21_28" to="54169280#0" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":gneJ21_4" to="-148050455#1" fromLane="0" toLane="2" via=":gneJ21_29_0" dir="L" state="m"/>
    <connection from=":gneJ21_29" to="-148050455#1" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":gneJ21_5" to="28639688#1" fromLane="0" toLane="2" via=":gneJ21_30_0" dir="l" state="m"/>
    <connection from=":gneJ21_30" to="28639688#1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":gneJ21_5" to="28639688#1" fromLane="1" toLane="3" via=":gneJ21_30_1" dir="l" state="m"/>
    <connection from=":gneJ21_30" to="28639688#1" fromLane="1" toLane="3" dir="l" state="m"/>
    <connection from=":gneJ21_7" to="-30399663#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":gneJ21_8" to="54169280#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":gneJ21_9" to="-148050455#1" fromLane="0" toLane="1" via=":gneJ21_31_0" tl="gneJ21" linkIndex="15" dir="s" state="m"/>
    <connection from=":gneJ21_31" to="-148050455#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ21_10" to="54169280#0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ21_10" to="54169280#0" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ21_12" to="-148050455#1" fromLane="0" toLane="2" via=":gneJ21_32_0" dir="l" state="m"/>
    <connection from=":gneJ21_32" to="-148050455#1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":gneJ21_13" to="28639688#1" fromLane="0" toLane="2" via=":gneJ21_33_0" dir="t" state="m"/>
    <connection from=":gneJ21_33" to="28639688#1" fromLane="0" toLane="2" dir="t" state="m"/>
    <connection from=":gneJ21_13" to="28639688#1" fromLane="1" toLane="3" via=":gneJ21_33_1" dir="t" state="m"/>
    <connection from=":gneJ21_33" to="28639688#1" fromLane="1" toLane="3" dir="t" state="m"/>
    <connection from=":gneJ21_15" to="28639688#1" fromLane="0" toLane="1" via=":gneJ21_34_0" dir="r" state="m"/>
    <connection from=":gneJ21_34" to="28639688#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":gneJ21_16" to="-gneE61" fromLane="0" toLane="1" via=":gneJ21_35_0" dir="s" state="m"/>
    <connection from=":gneJ21_35" to="-gneE61" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ21_17" to="54169280#0" fromLane="0" toLane="1" via=":gneJ21_36_0" tl="gneJ21" linkIndex="17" dir="l" state="m"/>
    <connection from=":gneJ21_36" to="54169280#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":gneJ21_18" to="28639688#1" fromLane="0" toLane="2" via=":gneJ21_37_0" dir="r" state="m"/>
    <connection from=":gneJ21_37" to="28639688#1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":gneJ21_19" to="-30399663#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_20" to="-148050455#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":gneJ21_21" to="28639688#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ21_22" to="-gneE61" fromLane="0" toLane="1" via=":gneJ21_38_0" tl="gneJ21" linkIndex="11" dir="l" state="m"/>
    <connection from=":gneJ21_38" to="-gneE61" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":gneJ21_23" to="-148050455#1" fromLane="0" toLane="2" via=":gneJ21_39_0" dir="r" state="m"/>
    <connection from=":gneJ21_39" to="-148050455#1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":gneJ21_24" to="28639688#1" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ21_24" to="28639688#1" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ21_26" to="-30399663#1" fromLane="0" toLane="0" via=":gneJ21_40_0" dir="l" state="m"/>
    <connection from=":gneJ21_40" to="-30399663#1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":gneJ220_0" to="30399326#1.23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":gneJ220_1" to="gneE61" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ220_2" to="-gneE60" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":gneJ220_3" to="30399326#1.23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ220_4" to="gneE61" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":gneJ220_5" to="-gneE60" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ220_6" to="30399326#1.23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":gneJ221_0" to="gneE59.16" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ221_1" to="gneE60" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":gneJ221_2" to="gneE59.16" fromLane="0" toLane="1" via=":gneJ221_3_0" dir="l" state="m"/>
    <connection from=":gneJ221_3" to="gneE59.16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":gneJ29_0" to="29119850.76" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ29_0" to="29119850.76" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ29_0" to="29119850.76" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ29_0" to="29119850.76" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":gneJ30_0" to="737320747#4.146" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ30_0" to="737320747#4.146" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ30_0" to="737320747#4.146" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ30_0" to="737320747#4.146" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":gneJ506_0" to="-30399663#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ506_1" to="30399663#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ506_1" to="30399663#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ506_1" to="30399663#1" fromLane="2" toLane="4" dir="s" state="M"/>

    <connection from=":1611608463_c0" to=":1611608463_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1611608463_w0" to=":1611608463_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1611608463_w0" to="306431310#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-306431310#1" to=":1611608463_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1611608472_w0" to="148050455#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="306431310#1" to=":1611608472_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1611608472_w1" to="-306431310#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-148050455#0" to=":1611608472_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270448346_w0" to="gneE11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-gneE9" to=":270448346_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270448442_w0" to="726514449" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="gneE11" to=":270448442_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276184048_w0" to="148050455#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="148050455#0" to=":276184048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276184048_w1" to="-148050455#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-148050455#1" to=":276184048_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":307836291_c0" to=":307836291_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":307836291_w0" to=":307836291_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":307836291_w0" to="-137246371#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="gneE59.16" to=":307836291_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":307836291_w1" to="30399663#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="137246371#2" to=":307836291_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335525545_c0" to=":335525545_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335525545_w0" to="29119850" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="29119849#1" to=":335525545_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335525545_w1" to="248012815" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="gneE9" to=":335525545_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335525545_w2" to=":335525545_c0" fromLane="0" toLane="0" tl="335525545" linkIndex="12" dir="s" state="M"/>
    <connection from=":335525545_w2" to="-gneE9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="116687469#0" to=":335525545_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335525554_w0" to="28639688#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="823935990" to=":335525554_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="28639688#2" to=":335525554_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335525557_w0" to="28639688#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="28639688#1" to=":335525557_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":683260397_w0" to="54169280#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="54169280#1" to=":683260397_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":683260410_w0" to="54169280#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="54169280#0" to=":683260410_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1505457072_1853002525_7692757969_7692757971_w0" to="137246371#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-137246371#1" to=":cluster_1505457072_1853002525_7692757969_7692757971_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1853002508_7692758097_w0" to="-137246371#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-137246371#2" to=":cluster_1853002508_7692758097_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1853002508_7692758097_w1" to="137246371#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="137246371#1" to=":cluster_1853002508_7692758097_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_267517493_270447343_270448610_335525552_w1" to="24890429#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="28639688#3" to=":cluster_267517493_270447343_270448610_335525552_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_32564066_7610014959_w0" to="737320747#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25955175#3" to=":cluster_32564066_7610014959_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ18_w0" to="gneE59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="29119850.76" to=":gneJ18_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_c0" to=":gneJ21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_c1" to=":gneJ21_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_c2" to=":gneJ21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_c3" to=":gneJ21_w6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_c4" to=":gneJ21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_c5" to=":gneJ21_w7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_c6" to=":gneJ21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_c7" to=":gneJ21_w8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_w0" to="-gneE61" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_w1" to=":gneJ21_c1" fromLane="0" toLane="0" tl="gneJ21" linkIndex="11" dir="s" state="M"/>
    <connection from=":gneJ21_w1" to="28639688#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="148050455#1" to=":gneJ21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_w2" to=":gneJ21_c3" fromLane="0" toLane="0" tl="gneJ21" linkIndex="13" dir="s" state="M"/>
    <connection from=":gneJ21_w2" to="-148050455#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="737320747#4.146" to=":gneJ21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_w3" to=":gneJ21_c5" fromLane="0" toLane="0" tl="gneJ21" linkIndex="15" dir="s" state="M"/>
    <connection from=":gneJ21_w3" to="54169280#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="30399663#1" to=":gneJ21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_w4" to=":gneJ21_c7" fromLane="0" toLane="0" tl="gneJ21" linkIndex="17" dir="s" state="M"/>
    <connection from="gneE61" to=":gneJ21_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ21_w5" to=":gneJ21_c0" fromLane="0" toLane="0" tl="gneJ21" linkIndex="12" dir="s" state="M"/>
    <connection from=":gneJ21_w6" to=":gneJ21_c2" fromLane="0" toLane="0" tl="gneJ21" linkIndex="16" dir="s" state="M"/>
    <connection from=":gneJ21_w7" to=":gneJ21_c4" fromLane="0" toLane="0" tl="gneJ21" linkIndex="10" dir="s" state="M"/>
    <connection from=":gneJ21_w8" to=":gneJ21_c6" fromLane="0" toLane="0" tl="gneJ21" linkIndex="14" dir="s" state="M"/>
    <connection from=":gneJ221_w0" to="gneE59.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="gneE59" to=":gneJ221_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ29_w0" to="29119850.76" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="29119850" to=":gneJ29_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ30_w0" to="737320747#4.146" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="737320747#4" to=":gneJ30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gneJ506_w0" to="30399663#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="30399663#0" to=":gneJ506_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
