<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T05:01:45.273731+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="twoway.nod.xml"/>
        <edge-files value="twoway.edg.xml"/>
    </input>

    <output>
        <output-file value="twoway.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,0.00" origBoundary="0.00,0.00,200.00,0.00" projParameter="!"/>

    <edge id="AB" from="A" to="B" priority="1">
        <lane id="AB_0" index="0" speed="13.89" length="200.00" width="3.50" shape="0.00,-1.75 200.00,-1.75"/>
    </edge>
    <edge id="BA" from="B" to="A" priority="1">
        <lane id="BA_0" index="0" speed="13.89" length="200.00" width="3.50" shape="200.00,1.75 0.00,1.75"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="BA_0" intLanes="" shape="0.00,0.00 0.00,3.50 0.00,0.00"/>
    <junction id="B" type="dead_end" x="200.00" y="0.00" incLanes="AB_0" intLanes="" shape="200.00,0.00 200.00,-3.50 200.00,0.00"/>

</net>
