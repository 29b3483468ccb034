<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T17:30:12.548903+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="plaza.nod.xml"/>
        <edge-files value="plaza.edg.xml"/>
    </input>

    <output>
        <output-file value="plaza.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="25.00,0.00,25.00,50.00" origBoundary="25.00,0.00,25.00,50.00" projParameter="!"/>

    <edge id="plaza" from="S" to="N" priority="1" spreadType="center">
        <lane id="plaza_0" index="0" speed="13.89" length="50.00" width="50.00" shape="25.00,0.00 25.00,50.00"/>
    </edge>

    <junction id="N" type="dead_end" x="25.00" y="50.00" incLanes="plaza_0" intLanes="" shape="50.00,50.00 0.00,50.00"/>
    <junction id="S" type="dead_end" x="25.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 50.00,0.00"/>

</net>
