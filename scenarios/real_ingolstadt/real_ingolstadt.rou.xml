<?xml version="1.0" encoding="UTF-8"?>
<!-- real_ingolstadt: written by scenarios/real_build.py. Ingolstadt (fkk_in game network, gzipped): 310 m through two signalised junctions and their bends. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <vType id="stopped_car" length="4.5" width="1.8" vClass="passenger" color="255,200,0"/>
    <vType id="parked_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>
    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200"/>
    <route id="r_ego" edges="737320747#4 737320747#4.146 28639688#1 28639688#2 28639688#3 116687469#0 248012815 726514449"/>
    <vehicle id="stopped_1" type="stopped_car" depart="0.00" departLane="3" departPos="115.00" departSpeed="0.00">
        <route edges="737320747#4"/>
        <stop lane="737320747#4_3" endPos="115.00" duration="100000"/>
    </vehicle>
    <vehicle id="stopped_2" type="stopped_car" depart="0.00" departLane="2" departPos="37.00" departSpeed="0.00">
        <route edges="28639688#2"/>
        <stop parkingArea="pa_onroad_2" duration="100000"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car" depart="0.00" departLane="2" departPos="20.00" departSpeed="0.00">
        <route edges="28639688#2"/>
        <stop lane="28639688#2_2" endPos="20.00" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car" depart="0.00" departLane="2" departPos="15.00" departSpeed="0.00">
        <route edges="726514449"/>
        <stop lane="726514449_2" endPos="15.00" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_3" type="parked_car" depart="0.00" departLane="2" departPos="31.00" departSpeed="0.00">
        <route edges="726514449"/>
        <stop parkingArea="pa_side_3" duration="100000"/>
    </vehicle>
    <flow id="traffic_1" type="traffic_car" begin="0" end="200" period="12" departLane="best" departSpeed="max">
        <route edges="29119849#1 29119850 29119850.76 gneE12 54169280#0 54169280#1 54169280#2"/>
    </flow>
    <flow id="traffic_2" type="traffic_car" begin="0" end="200" period="12" departLane="best" departSpeed="max">
        <route edges="737320747#3 737320747#4 737320747#4.146 28639688#1 28639688#2 28639688#3 116687469#0 248012815 726514449"/>
    </flow>
    <flow id="traffic_3" type="traffic_car" begin="0" end="200" period="12" departLane="best" departSpeed="max">
        <route edges="137246371#1 137246371#2 30399663#0 30399663#1 28639688#1 28639688#2 28639688#3 24890429#2 32253508 -32253508"/>
    </flow>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="3.00" departLane="2" departPos="90.00" departSpeed="0.00">
        <param key="goal" value="5930.82,5821.44"/>
    </vehicle>
</routes>
