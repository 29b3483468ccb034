<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,256.40,0.00" origBoundary="0.00,0.00,256.40,0.00" projParameter="!"/>

    <edge id="back" from="B" to="A" priority="1">
        <lane id="back_0" index="0" speed="13.89" length="256.40" width="3.20" shape="256.40,1.60 0.00,1.60">
            <neigh lane="fwd_0"/>
        </lane>
    </edge>
    <edge id="fwd" from="A" to="B" priority="1">
        <lane id="fwd_0" index="0" speed="13.89" length="256.40" width="3.20" shape="0.00,-1.60 256.40,-1.60">
            <neigh lane="back_0"/>
        </lane>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="back_0" intLanes="" shape="0.00,0.00 0.00,3.20 0.00,0.00"/>
    <junction id="B" type="dead_end" x="256.40" y="0.00" incLanes="fwd_0" intLanes="" shape="256.40,0.00 256.40,-3.20 256.40,0.00"/>

</net>
