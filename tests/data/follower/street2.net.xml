<?xml version="1.0" encoding="UTF-8"?>

<!-- two 3.2 m lanes each way, 200 m straight (as the street generator draws a street of two lanes each way) -->
<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,0.00" origBoundary="0.00,0.00,200.00,0.00" projParameter="!"/>

    <edge id="back" from="B" to="A" priority="1">
        <lane id="back_0" index="0" speed="13.89" length="200.00" width="3.20" shape="200.00,4.80 0.00,4.80"/>
        <lane id="back_1" index="1" speed="13.89" length="200.00" width="3.20" shape="200.00,1.60 0.00,1.60">
            <neigh lane="fwd_1"/>
        </lane>
    </edge>
    <edge id="fwd" from="A" to="B" priority="1">
        <lane id="fwd_0" index="0" speed="13.89" length="200.00" width="3.20" shape="0.00,-4.80 200.00,-4.80"/>
        <lane id="fwd_1" index="1" speed="13.89" length="200.00" width="3.20" shape="0.00,-1.60 200.00,-1.60">
            <neigh lane="back_1"/>
        </lane>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="back_0 back_1" intLanes="" shape="0.00,0.00 0.00,6.40 0.00,0.00"/>
    <junction id="B" type="dead_end" x="200.00" y="0.00" incLanes="fwd_0 fwd_1" intLanes="" shape="200.00,0.00 200.00,-6.40 200.00,0.00"/>

</net>
