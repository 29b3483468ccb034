<?xml version="1.0" encoding="UTF-8"?>
<!-- real_berlin: parking areas and cones, written by scenarios/real_build.py -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_onroad_2" lane="143308542#3_1" startPos="24.00" endPos="30.00" roadsideCapacity="1" onRoad="true"/>
    <parkingArea id="pa_side_3" lane="143308542#3_1" startPos="9.00" endPos="15.00" roadsideCapacity="1"/>
    <poi id="cone_1" type="cone" x="1085.69" y="519.31" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_2" type="cone" x="1181.42" y="547.14" color="orange" width="0.60" height="0.60"/>
</additional>
