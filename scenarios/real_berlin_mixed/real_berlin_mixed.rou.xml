<?xml version="1.0" encoding="UTF-8"?>
<!-- real_berlin_mixed: real_berlin's street (the parked and stopped cars, the cones, the bend and the signalised
     junction) with two flows along it: 13 vehicles of vType "commuter" (one every 8 s for 100 s, 280 m to the
     end of 143308542#4), the vType a penetration-rate study automates a share of (the run option
     "automate commuter=SHARE"; scenarios/studies/penetration.toml), and 8 "traffic_car" (one every 12 s,
     338 m) that SUMO's driver always drives. real_berlin itself is unchanged. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="commuter" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <vType id="stopped_car" length="4.5" width="1.8" vClass="passenger" color="255,200,0"/>
    <vType id="parked_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>
    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200"/>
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
    <flow id="commuter" type="commuter" begin="0" end="100" period="8" departLane="best" departSpeed="max">
        <route edges="143308590#0 143308542#0 143308542#3 143308542#4"/>
    </flow>
    <flow id="background" type="traffic_car" begin="4" end="100" period="12" departLane="best" departSpeed="max">
        <route edges="143308590#0 143308542#0 143308542#3 143308542#4 143308542#6"/>
    </flow>
</routes>
