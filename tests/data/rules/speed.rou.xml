<?xml version="1.0" encoding="UTF-8"?>
<!-- speed: the ego drives east on "fast" (13.89 m/s) into "slow" (8.33 m/s) from x = 150 m. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0"/>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <route id="r_ego" edges="fast slow"/>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="0" departPos="12.25" departSpeed="10.00">
        <param key="start" value="10.00,-5.25,90.00"/>
        <param key="goal" value="280.00,-5.25"/>
    </vehicle>
</routes>
