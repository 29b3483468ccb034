<?xml version="1.0" encoding="UTF-8"?>
<!-- tls: the ego drives west to east through the crossroads C; its light is red until t = 15 s. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0"/>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <route id="r_ego" edges="W2C C2E"/>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="0" departPos="90.00" departSpeed="10.00">
        <param key="start" value="-62.25,-5.25,90.00"/>
        <param key="goal" value="15.00,-5.25"/>
    </vehicle>
</routes>
