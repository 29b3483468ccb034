<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:13:24.429755+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="priority.nod.xml"/>
        <edge-files value="priority.edg.xml"/>
    </input>

    <output>
        <output-file value="priority.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-150.00,-150.00,150.00,150.00" origBoundary="-150.00,-150.00,150.00,150.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-5.25,11.00 -5.61,8.48 -6.69,6.69 -8.48,5.61 -11.00,5.25"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-5.25,11.00 -5.25,-11.00"/>
        <lane id=":C_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-1.75,11.00 -1.75,-11.00"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="9.55" length="20.56" width="3.50" shape="-1.75,11.00 -0.95,5.42 1.44,1.44 5.42,-0.95 11.00,-1.75"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="11.00,5.25 8.48,5.61 6.69,6.69 5.61,8.48 5.25,11.00"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="11.00,5.25 -11.00,5.25"/>
        <lane id=":C_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="11.00,1.75 -11.00,1.75"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="11.00,1.75 5.42,0.95"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="5.42,0.95 1.44,-1.44 -0.95,-5.42 -1.75,-11.00"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="5.25,-11.00 5.61,-8.48 6.69,-6.69 8.48,-5.61 11.00,-5.25"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="5.25,-11.00 5.25,11.00"/>
        <lane id=":C_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="1.75,-11.00 1.75,11.00"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="9.55" length="20.56" width="3.50" shape="1.75,-11.00 0.95,-5.42 -1.44,-1.44 -5.42,0.95 -11.00,1.75"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-11.00,-5.25 -8.48,-5.61 -6.69,-6.69 -5.61,-8.48 -5.25,-11.00"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-11.00,-5.25 11.00,-5.25"/>
        <lane id=":C_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-11.00,-1.75 11.00,-1.75"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" speed="9.55" length="5.63" width="3.50" shape="-11.00,-1.75 -5.42,-0.95"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="-5.42,-0.95 -1.44,1.44 0.95,5.42 1.75,11.00"/>
    </edge>

    <edge id="C2E" from="C" to="E" priority="3">
        <lane id="C2E_0" index="0" speed="13.89" length="139.00" width="3.50" shape="11.00,-5.25 150.00,-5.25"/>
        <lane id="C2E_1" index="1" speed="13.89" length="139.00" width="3.50" shape="11.00,-1.75 150.00,-1.75"/>
    </edge>
    <edge id="C2N" from="C" to="N" priority="1">
        <lane id="C2N_0" index="0" speed="13.89" length="139.00" width="3.50" shape="5.25,11.00 5.25,150.00"/>
        <lane id="C2N_1" index="1" speed="13.89" length="139.00" width="3.50" shape="1.75,11.00 1.75,150.00"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="1">
        <lane id="C2S_0" index="0" speed="13.89" length="139.00" width="3.50" shape="-5.25,-11.00 -5.25,-150.00"/>
        <lane id="C2S_1" index="1" speed="13.89" length="139.00" width="3.50" shape="-1.75,-11.00 -1.75,-150.00"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="3">
        <lane id="C2W_0" index="0" speed="13.89" length="139.00" width="3.50" shape="-11.00,5.25 -150.00,5.25"/>
        <lane id="C2W_1" index="1" speed="13.89" length="139.00" width="3.50" shape="-11.00,1.75 -150.00,1.75"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="3">
        <lane id="E2C_0" index="0" speed="13.89" length="139.00" width="3.50" shape="150.00,5.25 11.00,5.25"/>
        <lane id="E2C_1" index="1" speed="13.89" length="139.00" width="3.50" shape="150.00,1.75 11.00,1.75"/>
    </edge>
    <edge id="N2C" from="N" to="C" priority="1">
        <lane id="N2C_0" index="0" speed="13.89" length="139.00" width="3.50" shape="-5.25,150.00 -5.25,11.00"/>
        <lane id="N2C_1" index="1" speed="13.89" length="139.00" width="3.50" shape="-1.75,150.00 -1.75,11.00"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="1">
        <lane id="S2C_0" index="0" speed="13.89" length="139.00" width="3.50" shape="5.25,-150.00 5.25,-11.00"/>
        <lane id="S2C_1" index="1" speed="13.89" length="139.00" width="3.50" shape="1.75,-150.00 1.75,-11.00"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="3">
        <lane id="W2C_0" index="0" speed="13.89" length="139.00" width="3.50" shape="-150.00,-5.25 -11.00,-5.25"/>
        <lane id="W2C_1" index="1" speed="13.89" length="139.00" width="3.50" shape="-150.00,-1.75 -11.00,-1.75"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="N2C_0 N2C_1 E2C_0 E2C_1 S2C_0 S2C_1 W2C_0 W2C_1" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_3_0 :C_4_0 :C_5_0 :C_5_1 :C_16_0 :C_8_0 :C_9_0 :C_9_1 :C_11_0 :C_12_0 :C_13_0 :C_13_1 :C_17_0" shape="-7.00,11.00 7.00,11.00 7.44,8.78 8.00,8.00 8.78,7.44 9.78,7.11 11.00,7.00 11.00,-7.00 8.78,-7.44 8.00,-8.00 7.44,-8.78 7.11,-9.78 7.00,-11.00 -7.00,-11.00 -7.44,-8.78 -8.00,-8.00 -8.78,-7.44 -9.78,-7.11 -11.00,-7.00 -11.00,7.00 -8.78,7.44 -8.00,8.00 -7.44,8.78 -7.11,9.78">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="C2E_0 C2E_1" intLanes="" shape="150.00,0.00 150.00,-7.00 150.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="150.00" incLanes="C2N_0 C2N_1" intLanes="" shape="0.00,150.00 7.00,150.00 0.00,150.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="C2S_0 C2S_1" intLanes="" shape="0.00,-150.00 -7.00,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="C2W_0 C2W_1" intLanes="" shape="-150.00,0.00 -150.00,7.00 -150.00,0.00"/>

    <junction id=":C_16_0" type="internal" x="5.42" y="0.95" incLanes=":C_7_0 W2C_0 W2C_1" intLanes=":C_1_0 :C_1_1 :C_3_0 :C_9_0 :C_9_1 :C_11_0 :C_12_0 :C_13_0 :C_13_1"/>
    <junction id=":C_17_0" type="internal" x="-5.42" y="-0.95" incLanes=":C_15_0 E2C_0 E2C_1" intLanes=":C_1_0 :C_1_1 :C_3_0 :C_4_0 :C_5_0 :C_5_1 :C_9_0 :C_9_1 :C_11_0"/>

    <connection from="E2C" to="C2N" fromLane="0" toLane="0" via=":C_4_0" dir="r" state="M"/>
    <connection from="E2C" to="C2W" fromLane="0" toLane="0" via=":C_5_0" dir="s" state="M"/>
    <connection from="E2C" to="C2W" fromLane="1" toLane="1" via=":C_5_1" dir="s" state="M"/>
    <connection from="E2C" to="C2S" fromLane="1" toLane="1" via=":C_7_0" dir="l" state="m"/>
    <connection from="N2C" to="C2W" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="m"/>
    <connection from="N2C" to="C2S" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="m"/>
    <connection from="N2C" to="C2S" fromLane="1" toLane="1" via=":C_1_1" dir="s" state="m"/>
    <connection from="N2C" to="C2E" fromLane="1" toLane="1" via=":C_3_0" dir="l" state="m"/>
    <connection from="S2C" to="C2E" fromLane="0" toLane="0" via=":C_8_0" dir="r" state="m"/>
    <connection from="S2C" to="C2N" fromLane="0" toLane="0" via=":C_9_0" dir="s" state="m"/>
    <connection from="S2C" to="C2N" fromLane="1" toLane="1" via=":C_9_1" dir="s" state="m"/>
    <connection from="S2C" to="C2W" fromLane="1" toLane="1" via=":C_11_0" dir="l" state="m"/>
    <connection from="W2C" to="C2S" fromLane="0" toLane="0" via=":C_12_0" dir="r" state="M"/>
    <connection from="W2C" to="C2E" fromLane="0" toLane="0" via=":C_13_0" dir="s" state="M"/>
    <connection from="W2C" to="C2E" fromLane="1" toLane="1" via=":C_13_1" dir="s" state="M"/>
    <connection from="W2C" to="C2N" fromLane="1" toLane="1" via=":C_15_0" dir="l" state="m"/>

    <connection from=":C_0" to="C2W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_3" to="C2E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_4" to="C2N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_5" to="C2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="C2W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_7" to="C2S" fromLane="0" toLane="1" via=":C_16_0" dir="l" state="m"/>
    <connection from=":C_16" to="C2S" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_8" to="C2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_9" to="C2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_9" to="C2N" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="C2W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_12" to="C2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_13" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_13" to="C2E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C_15" to="C2N" fromLane="0" toLane="1" via=":C_17_0" dir="l" state="m"/>
    <connection from=":C_17" to="C2N" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
