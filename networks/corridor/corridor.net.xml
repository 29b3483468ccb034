<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T17:30:12.743080+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="corridor.nod.xml"/>
        <edge-files value="corridor.edg.xml"/>
    </input>

    <output>
        <output-file value="corridor.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,250.00,0.00" origBoundary="0.00,0.00,250.00,0.00" projParameter="!"/>

    <edge id="east" from="W" to="E" priority="1">
        <lane id="east_0" index="0" speed="13.89" length="250.00" width="3.50" shape="0.00,-12.25 250.00,-12.25"/>
        <lane id="east_1" index="1" speed="13.89" length="250.00" width="3.50" shape="0.00,-8.75 250.00,-8.75"/>
        <lane id="east_2" index="2" speed="13.89" length="250.00" width="3.50" shape="0.00,-5.25 250.00,-5.25"/>
        <lane id="east_3" index="3" speed="13.89" length="250.00" width="3.50" shape="0.00,-1.75 250.00,-1.75"/>
    </edge>
    <edge id="west" from="E" to="W" priority="1">
        <lane id="west_0" index="0" speed="13.89" length="250.00" width="3.50" shape="250.00,5.25 0.00,5.25"/>
        <lane id="west_1" index="1" speed="13.89" length="250.00" width="3.50" shape="250.00,1.75 0.00,1.75"/>
    </edge>

    <junction id="E" type="dead_end" x="250.00" y="0.00" incLanes="east_0 east_1 east_2 east_3" intLanes="" shape="250.00,0.00 250.00,-14.00 250.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="west_0 west_1" intLanes="" shape="0.00,0.00 0.00,7.00 0.00,0.00"/>

</net>
