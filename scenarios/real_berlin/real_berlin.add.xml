<?xml version="1.0" encoding="UTF-8"?>
<!-- real_berlin: parking areas and cones, written by scenarios/real_build.py -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_onroad_3" lane="143308542#6_1" startPos="34.00" endPos="40.00" roadsideCapacity="1" onRoad="true"/>
    <parkingArea id="pa_side_3" lane="143308542#8_1" startPos="104.00" endPos="110.00" roadsideCapacity="1"/>
    <poi id="cone_1" type="cone" x="1190.36" y="551.72" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_2" type="cone" x="1352.74" y="648.39" color="orange" width="0.60" height="0.60"/>
</additional>
