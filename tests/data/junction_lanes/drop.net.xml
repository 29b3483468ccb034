<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T00:02:53.160994+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="drop.nod.xml"/>
        <edge-files value="drop.edg.xml"/>
        <connection-files value="drop.con.xml"/>
    </input>

    <output>
        <output-file value="drop.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,0.00" origBoundary="0.00,0.00,300.00,0.00" projParameter="!"/>

    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="13.89" length="8.96" width="3.50" shape="196.00,-5.25 198.48,-4.70 200.00,-3.50 201.52,-2.30 204.00,-1.75"/>
    </edge>

    <edge id="AB" from="A" to="B" priority="-1">
        <lane id="AB_0" index="0" speed="13.89" length="196.00" width="3.50" shape="0.00,-5.25 196.00,-5.25"/>
        <lane id="AB_1" index="1" speed="13.89" length="196.00" width="3.50" shape="0.00,-1.75 196.00,-1.75"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" speed="13.89" length="96.00" width="3.50" shape="204.00,-1.75 300.00,-1.75"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>
    <junction id="B" type="priority" x="200.00" y="0.00" incLanes="AB_0 AB_1" intLanes=":B_0_0" shape="204.00,0.00 204.00,-3.50 200.96,-4.41 199.04,-6.09 197.81,-6.74 196.00,-7.00 196.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="C" type="dead_end" x="300.00" y="0.00" incLanes="BC_0" intLanes="" shape="300.00,-3.50 300.00,0.00"/>

    <connection from="AB" to="BC" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>

    <connection from=":B_0" to="BC" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
