<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T17:30:12.904157+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="grid.nod.xml"/>
        <edge-files value="grid.edg.xml"/>
    </input>

    <output>
        <output-file value="grid.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="0.00,0.00,200.00,200.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="-5.25,7.00 -4.48,1.64 -2.19,-2.19 1.64,-4.48 7.00,-5.25"/>
        <lane id=":A0_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="-1.75,7.00 -1.20,3.17 0.44,0.44 3.17,-1.20 7.00,-1.75"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="7.00,5.25 6.23,5.36 5.69,5.69 5.36,6.23 5.25,7.00"/>
        <lane id=":A0_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="7.00,1.75 4.70,2.08 3.06,3.06 2.08,4.70 1.75,7.00"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="-5.25,111.00 -5.25,89.00"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="-1.75,111.00 -1.75,89.00"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="-1.75,111.00 -0.95,105.42"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="-0.95,105.42 1.44,101.44 5.42,99.05 11.00,98.25"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="11.00,105.25 8.48,105.61 6.69,106.69 5.61,108.48 5.25,111.00"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="11.00,101.75 5.42,100.95 1.44,98.56 -0.95,94.58 -1.75,89.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="5.25,89.00 5.61,91.52 6.69,93.31 8.48,94.39 11.00,94.75"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="5.25,89.00 5.25,111.00"/>
        <lane id=":A1_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="1.75,89.00 1.75,111.00"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="7.00,205.25 1.64,204.48 -2.19,202.19 -4.48,198.36 -5.25,193.00"/>
        <lane id=":A2_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="7.00,201.75 3.17,201.20 0.44,199.56 -1.20,196.83 -1.75,193.00"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="5.25,193.00 5.36,193.77 5.69,194.31 6.23,194.64 7.00,194.75"/>
        <lane id=":A2_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="1.75,193.00 2.08,195.30 3.06,196.94 4.70,197.92 7.00,198.25"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="94.75,11.00 94.39,8.48 93.31,6.69 91.52,5.61 89.00,5.25"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="9.55" length="20.56" width="3.50" shape="98.25,11.00 99.05,5.42 101.44,1.44 105.42,-0.95 111.00,-1.75"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="111.00,5.25 108.48,5.61 106.69,6.69 105.61,8.48 105.25,11.00"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="111.00,5.25 89.00,5.25"/>
        <lane id=":B0_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="111.00,1.75 89.00,1.75"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="89.00,-5.25 111.00,-5.25"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="89.00,-1.75 111.00,-1.75"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="89.00,-1.75 94.58,-0.95"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="94.58,-0.95 98.56,1.44 100.95,5.42 101.75,11.00"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="94.75,111.00 94.39,108.48 93.31,106.69 91.52,105.61 89.00,105.25"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="94.75,111.00 94.75,89.00"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="98.25,111.00 98.25,89.00"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.55" length="5.63" width="3.50" shape="98.25,111.00 99.05,105.42"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.55" length="14.93" width="3.50" shape="99.05,105.42 101.44,101.44 105.42,99.05 111.00,98.25"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="111.00,105.25 108.48,105.61 106.69,106.69 105.61,108.48 105.25,111.00"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="22.00" width="3.50" shape="111.00,105.25 89.00,105.25"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="22.00" width="3.50" shape="111.00,101.75 89.00,101.75"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.55" length="5.63" width="3.50" shape="111.00,101.75 105.42,100.95"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.55" length="14.93" width="3.50" shape="105.42,100.95 101.44,98.56 99.05,94.58 98.25,89.00"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="105.25,89.00 105.61,91.52 106.69,93.31 108.48,94.39 111.00,94.75"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="22.00" width="3.50" shape="105.25,89.00 105.25,111.00"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="22.00" width="3.50" shape="101.75,89.00 101.75,111.00"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.55" length="5.63" width="3.50" shape="101.75,89.00 100.95,94.58"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.55" length="14.93" width="3.50" shape="100.95,94.58 98.56,98.56 94.58,100.95 89.00,101.75"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.62" length="9.27" width="3.50" shape="89.00,94.75 91.52,94.39 93.31,93.31 94.39,91.52 94.75,89.00"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="22.00" width="3.50" shape="89.00,94.75 111.00,94.75"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="22.00" width="3.50" shape="89.00,98.25 111.00,98.25"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.55" length="5.63" width="3.50" shape="89.00,98.25 94.58,99.05"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.55" length="14.93" width="3.50" shape="94.58,99.05 98.56,101.44 100.95,105.42 101.75,111.00"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="13.89" length="22.00" width="3.50" shape="111.00,205.25 89.00,205.25"/>
        <lane id=":B2_0_1" index="1" speed="13.89" length="22.00" width="3.50" shape="111.00,201.75 89.00,201.75"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="9.55" length="5.63" width="3.50" shape="111.00,201.75 105.42,200.95"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="105.42,200.95 101.44,198.56 99.05,194.58 98.25,189.00"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="105.25,189.00 105.61,191.52 106.69,193.31 108.48,194.39 111.00,194.75"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="9.55" length="20.56" width="3.50" shape="101.75,189.00 100.95,194.58 98.56,198.56 94.58,200.95 89.00,201.75"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.62" length="9.27" width="3.50" shape="89.00,194.75 91.52,194.39 93.31,193.31 94.39,191.52 94.75,189.00"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="22.00" width="3.50" shape="89.00,194.75 111.00,194.75"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="22.00" width="3.50" shape="89.00,198.25 111.00,198.25"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="194.75,7.00 194.64,6.23 194.31,5.69 193.77,5.36 193.00,5.25"/>
        <lane id=":C0_0_1" index="1" speed="6.36" length="8.47" width="3.50" shape="198.25,7.00 197.92,4.70 196.94,3.06 195.30,2.08 193.00,1.75"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="9.37" length="19.76" width="3.50" shape="193.00,-5.25 198.36,-4.48 202.19,-2.19 204.48,1.64 205.25,7.00"/>
        <lane id=":C0_2_1" index="1" speed="8.01" length="14.11" width="3.50" shape="193.00,-1.75 196.83,-1.20 199.56,0.44 201.20,3.17 201.75,7.00"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="194.75,111.00 194.39,108.48 193.31,106.69 191.52,105.61 189.00,105.25"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="22.00" width="3.50" shape="194.75,111.00 194.75,89.00"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="22.00" width="3.50" shape="198.25,111.00 198.25,89.00"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="22.00" width="3.50" shape="205.25,89.00 205.25,111.00"/>
        <lane id=":C1_3_1" index="1" speed="13.89" length="22.00" width="3.50" shape="201.75,89.00 201.75,111.00"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="9.55" length="5.63" width="3.50" shape="201.75,89.00 200.95,94.58"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.55" length="14.93" width="3.50" shape="200.95,94.58 198.56,98.56 194.58,100.95 189.00,101.75"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="189.00,94.75 191.52,94.39 193.31,93.31 194.39,91.52 194.75,89.00"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.55" length="20.56" width="3.50" shape="189.00,98.25 194.58,99.05 198.56,101.44 200.95,105.42 201.75,111.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="9.37" length="19.76" width="3.50" shape="205.25,193.00 204.48,198.36 202.19,202.19 198.36,204.48 193.00,205.25"/>
        <lane id=":C2_0_1" index="1" speed="8.01" length="14.11" width="3.50" shape="201.75,193.00 201.20,196.83 199.56,199.56 196.83,201.20 193.00,201.75"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="4.08" length="2.82" width="3.50" shape="193.00,194.75 193.77,194.64 194.31,194.31 194.64,193.77 194.75,193.00"/>
        <lane id=":C2_2_1" index="1" speed="6.36" length="8.47" width="3.50" shape="193.00,198.25 195.30,197.92 196.94,196.94 197.92,195.30 198.25,193.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="82.00" width="3.50" shape="5.25,7.00 5.25,89.00"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="82.00" width="3.50" shape="1.75,7.00 1.75,89.00"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="82.00" width="3.50" shape="7.00,-5.25 89.00,-5.25"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="82.00" width="3.50" shape="7.00,-1.75 89.00,-1.75"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="82.00" width="3.50" shape="-5.25,89.00 -5.25,7.00"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="82.00" width="3.50" shape="-1.75,89.00 -1.75,7.00"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="82.00" width="3.50" shape="5.25,111.00 5.25,193.00"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="82.00" width="3.50" shape="1.75,111.00 1.75,193.00"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="78.00" width="3.50" shape="11.00,94.75 89.00,94.75"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="78.00" width="3.50" shape="11.00,98.25 89.00,98.25"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="82.00" width="3.50" shape="-5.25,193.00 -5.25,111.00"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="82.00" width="3.50" shape="-1.75,193.00 -1.75,111.00"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="82.00" width="3.50" shape="7.00,194.75 89.00,194.75"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="82.00" width="3.50" shape="7.00,198.25 89.00,198.25"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="82.00" width="3.50" shape="89.00,5.25 7.00,5.25"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="82.00" width="3.50" shape="89.00,1.75 7.00,1.75"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="78.00" width="3.50" shape="105.25,11.00 105.25,89.00"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="78.00" width="3.50" shape="101.75,11.00 101.75,89.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="82.00" width="3.50" shape="111.00,-5.25 193.00,-5.25"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="82.00" width="3.50" shape="111.00,-1.75 193.00,-1.75"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="78.00" width="3.50" shape="89.00,105.25 11.00,105.25"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="78.00" width="3.50" shape="89.00,101.75 11.00,101.75"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="78.00" width="3.50" shape="94.75,89.00 94.75,11.00"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="78.00" width="3.50" shape="98.25,89.00 98.25,11.00"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="78.00" width="3.50" shape="105.25,111.00 105.25,189.00"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="78.00" width="3.50" shape="101.75,111.00 101.75,189.00"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="78.00" width="3.50" shape="111.00,94.75 189.00,94.75"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="78.00" width="3.50" shape="111.00,98.25 189.00,98.25"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="82.00" width="3.50" shape="89.00,205.25 7.00,205.25"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="82.00" width="3.50" shape="89.00,201.75 7.00,201.75"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="78.00" width="3.50" shape="94.75,189.00 94.75,111.00"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="78.00" width="3.50" shape="98.25,189.00 98.25,111.00"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="82.00" width="3.50" shape="111.00,194.75 193.00,194.75"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="82.00" width="3.50" shape="111.00,198.25 193.00,198.25"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="82.00" width="3.50" shape="193.00,5.25 111.00,5.25"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="82.00" width="3.50" shape="193.00,1.75 111.00,1.75"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="82.00" width="3.50" shape="205.25,7.00 205.25,89.00"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="82.00" width="3.50" shape="201.75,7.00 201.75,89.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="78.00" width="3.50" shape="189.00,105.25 111.00,105.25"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="78.00" width="3.50" shape="189.00,101.75 111.00,101.75"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="82.00" width="3.50" shape="194.75,89.00 194.75,7.00"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="82.00" width="3.50" shape="198.25,89.00 198.25,7.00"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="82.00" width="3.50" shape="205.25,111.00 205.25,193.00"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="82.00" width="3.50" shape="201.75,111.00 201.75,193.00"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="82.00" width="3.50" shape="193.00,205.25 111.00,205.25"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="82.00" width="3.50" shape="193.00,201.75 111.00,201.75"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="82.00" width="3.50" shape="194.75,193.00 194.75,111.00"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="82.00" width="3.50" shape="198.25,193.00 198.25,111.00"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-7.00,7.00 7.00,7.00 7.00,-7.00 2.72,-6.61 -0.78,-5.44 -3.50,-3.50 -5.44,-0.78 -6.61,2.72">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="100.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_8_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1" shape="-7.00,111.00 7.00,111.00 7.44,108.78 8.00,108.00 8.78,107.44 9.78,107.11 11.00,107.00 11.00,93.00 8.78,92.56 8.00,92.00 7.44,91.22 7.11,90.22 7.00,89.00 -7.00,89.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="200.00" incLanes="B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_2_1" shape="7.00,207.00 7.00,193.00 -7.00,193.00 -6.61,197.28 -5.44,200.78 -3.50,203.50 -0.78,205.44 2.72,206.61">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="100.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_3_1 :B0_5_0 :B0_5_1 :B0_8_0" shape="93.00,11.00 107.00,11.00 107.44,8.78 108.00,8.00 108.78,7.44 109.78,7.11 111.00,7.00 111.00,-7.00 89.00,-7.00 89.00,7.00 91.22,7.44 92.00,8.00 92.56,8.78 92.89,9.78">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="100.00" y="100.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="93.00,111.00 107.00,111.00 107.44,108.78 108.00,108.00 108.78,107.44 109.78,107.11 111.00,107.00 111.00,93.00 108.78,92.56 108.00,92.00 107.44,91.22 107.11,90.22 107.00,89.00 93.00,89.00 92.56,91.22 92.00,92.00 91.22,92.56 90.22,92.89 89.00,93.00 89.00,107.00 91.22,107.44 92.00,108.00 92.56,108.78 92.89,109.78">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B2" type="priority" x="100.00" y="200.00" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="111.00,207.00 111.00,193.00 108.78,192.56 108.00,192.00 107.44,191.22 107.11,190.22 107.00,189.00 93.00,189.00 92.56,191.22 92.00,192.00 91.22,192.56 90.22,192.89 89.00,193.00 89.00,207.00">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="200.00" y="0.00" incLanes="C1C0_0 C1C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_2_1" shape="193.00,7.00 207.00,7.00 206.61,2.72 205.44,-0.78 203.50,-3.50 200.78,-5.44 197.28,-6.61 193.00,-7.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="200.00" y="100.00" incLanes="C2C1_0 C2C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_8_0 :C1_6_0 :C1_7_0" shape="193.00,111.00 207.00,111.00 207.00,89.00 193.00,89.00 192.56,91.22 192.00,92.00 191.22,92.56 190.22,92.89 189.00,93.00 189.00,107.00 191.22,107.44 192.00,108.00 192.56,108.78 192.89,109.78">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="200.00" y="200.00" incLanes="C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_0_1 :C2_2_0 :C2_2_1" shape="207.00,193.00 193.00,193.00 193.00,207.00 197.28,206.61 200.78,205.44 203.50,203.50 205.44,200.78 206.61,197.28">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_8_0" type="internal" x="-0.95" y="105.42" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_4_0 :A1_6_0 :A1_6_1"/>
    <junction id=":B0_8_0" type="internal" x="94.58" y="-0.95" incLanes=":B0_7_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_3_0 :B0_3_1"/>
    <junction id=":B1_16_0" type="internal" x="99.05" y="105.42" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="105.42" y="100.95" incLanes=":B1_7_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="100.95" y="94.58" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="94.58" y="99.05" incLanes=":B1_15_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_8_0" type="internal" x="105.42" y="200.95" incLanes=":B2_2_0 A2B2_0 A2B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":C1_8_0" type="internal" x="200.95" y="94.58" incLanes=":C1_5_0 C2C1_0 C2C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_7_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_6_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_6_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_1" dir="r" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" dir="s" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_1" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="l" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_1" dir="l" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_7_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_1" dir="r" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="l" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_1" dir="l" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_8_0" dir="l" state="m"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" via=":B0_8_0" dir="l" state="m"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" via=":C1_8_0" dir="l" state="m"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
