<?xml version="1.0" encoding="UTF-8"?>
<!-- real_braunschweig: parking areas and cones, written by scenarios/real_build.py -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_onroad_2" lane="166445406_1" startPos="24.00" endPos="30.00" roadsideCapacity="1" onRoad="true"/>
    <parkingArea id="pa_side_2" lane="30425847#0_0" startPos="54.00" endPos="60.00" roadsideCapacity="1"/>
    <poi id="cone_1" type="cone" x="624.96" y="636.79" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_2" type="cone" x="547.66" y="599.14" color="orange" width="0.60" height="0.60"/>
</additional>
