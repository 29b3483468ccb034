<?xml version="1.0" encoding="UTF-8"?>
<!-- real_berlin: written by scenarios/real_build.py. Berlin (DRT game network from OpenStreetMap, cut 450 m x 400 m): 205 m, the bend and the right turn at the signalised junction. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <vType id="stopped_car" length="4.5" width="1.8" vClass="passenger" color="255,200,0"/>
    <vType id="parked_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>
    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200"/>
    <route id="r_ego" edges="143308590#0 143308542#0 143308542#3"/>
    <vehicle id="stopped_1" type="stopped_car" depart="0.00" departLane="1" departPos="60.00" departSpeed="0.00">
        <route edges="143308542#0"/>
        <stop lane="143308542#0_1" endPos="60.00" duration="100000"/>
    </vehicle>
    <vehicle id="stopped_2" type="stopped_car" depart="0.00" departLane="1" departPos="29.00" departSpeed="0.00">
        <route edges="143308542#3"/>
        <stop parkingArea="pa_onroad_2" duration="100000"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car" depart="0.00" departLane="1" departPos="85.00" departSpeed="0.00">
        <route edges="143308542#0"/>
        <stop lane="143308542#0_1" endPos="85.00" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car" depart="0.00" departLane="1" departPos="70.00" departSpeed="0.00">
        <route edges="143308590#0"/>
        <stop lane="143308590#0_1" endPos="70.00" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_3" type="parked_car" depart="0.00" departLane="1" departPos="14.00" departSpeed="0.00">
        <route edges="143308542#3"/>
        <stop parkingArea="pa_side_3" duration="100000"/>
    </vehicle>
    <flow id="traffic_1" type="traffic_car" begin="0" end="200" period="12" departLane="best" departSpeed="max">
        <route edges="670062907#6 143308542#11"/>
    </flow>
    <flow id="traffic_2" type="traffic_car" begin="0" end="200" period="12" departLane="best" departSpeed="max">
        <route edges="143308590#0 143308542#0 143308542#3 143308542#4 143308542#6 143308542#7 143308542#8 143308542#11"/>
    </flow>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="3.00" departLane="1" departPos="40.00" departSpeed="0.00">
        <param key="goal" value="1205.26,554.41"/>
    </vehicle>
</routes>
