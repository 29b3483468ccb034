<?xml version="1.0" encoding="UTF-8"?>
<!-- real_braunschweig: written by scenarios/real_build.py. Braunschweig (bs3d game network, cut to the 410 m x 370 m around the route, signal plans rebuilt): 265 m, left at the signalised junction, left again into the side street. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <vType id="stopped_car" length="4.5" width="1.8" vClass="passenger" color="255,200,0"/>
    <vType id="parked_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>
    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200"/>
    <route id="r_ego" edges="166445406 166445405 30425847#0 -25363135#2"/>
    <vehicle id="stopped_1" type="stopped_car" depart="0.00" departLane="0" departPos="85.00" departSpeed="0.00">
        <route edges="30425847#0"/>
        <stop lane="30425847#0_0" endPos="85.00" duration="100000"/>
    </vehicle>
    <vehicle id="stopped_2" type="stopped_car" depart="0.00" departLane="1" departPos="29.00" departSpeed="0.00">
        <route edges="166445406"/>
        <stop parkingArea="pa_onroad_2" duration="100000"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car" depart="0.00" departLane="0" departPos="20.00" departSpeed="0.00">
        <route edges="166445405"/>
        <stop lane="166445405_0" endPos="20.00" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car" depart="0.00" departLane="0" departPos="59.00" departSpeed="0.00">
        <route edges="30425847#0"/>
        <stop parkingArea="pa_side_2" duration="100000"/>
    </vehicle>
    <flow id="traffic_1" type="traffic_car" begin="0" end="200" period="12" departLane="best" departSpeed="max">
        <route edges="4314834#3 29136063#0 29136063#1 29136063#2 29136063#3"/>
    </flow>
    <flow id="traffic_2" type="traffic_car" begin="0" end="200" period="12" departLane="best" departSpeed="max">
        <route edges="61734682#3 166445407 30425847#0 30425847#1"/>
    </flow>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="40.00" departLane="0" departPos="10.00" departSpeed="0.00">
        <param key="goal" value="546.12,576.82"/>
    </vehicle>
</routes>
