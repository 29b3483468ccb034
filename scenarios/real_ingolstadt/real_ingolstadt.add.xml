<?xml version="1.0" encoding="UTF-8"?>
<!-- real_ingolstadt: parking areas and cones, written by scenarios/real_build.py -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_onroad_2" lane="28639688#2_2" startPos="32.00" endPos="38.00" roadsideCapacity="1" onRoad="true"/>
    <parkingArea id="pa_side_3" lane="726514449_2" startPos="26.00" endPos="32.00" roadsideCapacity="1"/>
    <poi id="cone_1" type="cone" x="5872.71" y="5739.96" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_2" type="cone" x="5917.99" y="5810.56" color="orange" width="0.60" height="0.60"/>
</additional>
