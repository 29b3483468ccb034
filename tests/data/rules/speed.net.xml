<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:13:24.554202+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="speed.nod.xml"/>
        <edge-files value="speed.edg.xml"/>
    </input>

    <output>
        <output-file value="speed.net.xml"/>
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
        <lane id=":B_0_0" index="0" speed="11.11" length="0.10" width="3.50" shape="150.00,5.25 150.00,5.25"/>
        <lane id=":B_0_1" index="1" speed="11.11" length="0.10" width="3.50" shape="150.00,1.75 150.00,1.75"/>
    </edge>
    <edge id=":B_2" function="internal">
        <lane id=":B_2_0" index="0" speed="11.11" length="0.10" width="3.50" shape="150.00,-5.25 150.00,-5.25"/>
        <lane id=":B_2_1" index="1" speed="11.11" length="0.10" width="3.50" shape="150.00,-1.75 150.00,-1.75"/>
    </edge>

    <edge id="fast" from="A" to="B" priority="1">
        <lane id="fast_0" index="0" speed="13.89" length="150.00" width="3.50" shape="0.00,-5.25 150.00,-5.25"/>
        <lane id="fast_1" index="1" speed="13.89" length="150.00" width="3.50" shape="0.00,-1.75 150.00,-1.75"/>
    </edge>
    <edge id="fast_back" from="B" to="A" priority="1">
        <lane id="fast_back_0" index="0" speed="13.89" length="150.00" width="3.50" shape="150.00,5.25 0.00,5.25"/>
        <lane id="fast_back_1" index="1" speed="13.89" length="150.00" width="3.50" shape="150.00,1.75 0.00,1.75"/>
    </edge>
    <edge id="slow" from="B" to="C" priority="1">
        <lane id="slow_0" index="0" speed="8.33" length="150.00" width="3.50" shape="150.00,-5.25 300.00,-5.25"/>
        <lane id="slow_1" index="1" speed="8.33" length="150.00" width="3.50" shape="150.00,-1.75 300.00,-1.75"/>
    </edge>
    <edge id="slow_back" from="C" to="B" priority="1">
        <lane id="slow_back_0" index="0" speed="8.33" length="150.00" width="3.50" shape="300.00,5.25 150.00,5.25"/>
        <lane id="slow_back_1" index="1" speed="8.33" length="150.00" width="3.50" shape="300.00,1.75 150.00,1.75"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="fast_back_0 fast_back_1" intLanes="" shape="0.00,0.00 0.00,7.00 0.00,0.00"/>
    <junction id="B" type="priority" x="150.00" y="0.00" incLanes="slow_back_0 slow_back_1 fast_0 fast_1" intLanes=":B_0_0 :B_0_1 :B_2_0 :B_2_1" shape="150.00,7.00 150.00,-7.00 150.00,7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="C" type="dead_end" x="300.00" y="0.00" incLanes="slow_0 slow_1" intLanes="" shape="300.00,0.00 300.00,-7.00 300.00,0.00"/>

    <connection from="fast" to="slow" fromLane="0" toLane="0" via=":B_2_0" dir="s" state="M"/>
    <connection from="fast" to="slow" fromLane="1" toLane="1" via=":B_2_1" dir="s" state="M"/>
    <connection from="slow_back" to="fast_back" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>
    <connection from="slow_back" to="fast_back" fromLane="1" toLane="1" via=":B_0_1" dir="s" state="M"/>

    <connection from=":B_0" to="fast_back" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_0" to="fast_back" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B_2" to="slow" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_2" to="slow" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
